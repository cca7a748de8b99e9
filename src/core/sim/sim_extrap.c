/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_extrap.c — BK_SIM_EXTRAPOLATION, the default time integrator of
 * buckle/sim.h: linearly implicit (IMEX) Euler with the bending implicit,
 *
 *     (W + h K) r_{k+1} = W r_k + h F(phi(r_k), r_k),   Phi_{k+1} = Phi_k + h phi(r_k),
 *
 * extrapolated over n = 1, 2, 3, 4 substeps (Aitken-Neville, the harmonic
 * sequence of Deuflhard's linearly implicit Euler extrapolation): T_44 is
 * the order-4 result, T_44 - T_43 the error estimate of the order-3 one.
 * The bending matrix W + (H/n) K is symmetric positive definite and
 * pentadiagonal; its LDL^T (sim_banded.c) is factored once per substep size
 * (O(M)).  An IMEX Euler substep damps every mode whose explicit rate is
 * below its bending rate, so the tension's fast response to the short grid
 * modes never limits the step (it does limit BK_SIM_ARK's).  The error
 * estimate is the RMS relative difference of the time-integrated tension Phi
 * (part of the state) and the relative difference of the mean tension
 * (solved at both values).  The contour r itself is not in the norm: its
 * T_44 - T_43 difference stalls at ~1e-9 relative on fine grids whatever H
 * (the explicit tension force couples the stiff grid modes to the
 * constraint at a rate ~ eps q^4, which the implicit bending keeps stable
 * but the extrapolation's error expansion does not cover), and a step
 * controlled by it crawls without making phi more accurate (measured,
 * hinged flat N = 8, M = 512, tol 1e-8: the same worst error of phi against
 * bk_confined, 1.525e-4 (the grid's), with 17269 steps against 743). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_private.h"

static double *tab(bkp_sim_stepper *st, int j, int l)
{
    return st->T + (size_t)(j * (j + 1) / 2 + l) * st->ny;
}

/* One IMEX Euler substep of size h from yin (whose tension is phi) to yout. */
static enum bk_status substep(bkp_sim_stepper *st, const double *yin, const double *phi, double h,
                              const gsl_matrix *AB, double *yout)
{
    bkp_sim_model *m = st->m;
    size_t d = m->d, M = m->M, nr = (M + 1) * d;
    bkp_sim_slopes(m, yin, m->t);
    bkp_sim_tension_force(m, phi, m->force);
    for (size_t c = 0; c < d; c++) {
        for (size_t i = 0; i < m->nmov; i++) {
            size_t j = i + m->j0;
            gsl_vector_set(st->b, i, m->w[j] * yin[j * d + c] + h * m->force[j * d + c]);
        }
        bkp_penta_solve(AB, st->b->data);
        for (size_t j = 0; j <= M; j++)
            yout[j * d + c] = m->iw[j] == 0.0 ? 0.0 : gsl_vector_get(st->b, j - m->j0);
    }
    for (size_t e = 0; e < M; e++)
        yout[nr + e] = yin[nr + e] + h * phi[e];
    return BK_OK;
}

/* n substeps of H/n from st->y into out (the first uses the cached phi0). */
static enum bk_status sequence(bkp_sim_stepper *st, int n, double H, double *out)
{
    bkp_sim_model *m = st->m;
    double h = H / n;
    enum bk_status s = bkp_sim_factor(m, h, st->band[n - 1]);
    if (s != BK_OK)
        return s;
    s = substep(st, st->y, st->phi0, h, st->band[n - 1], out);
    for (int k = 1; k < n && s == BK_OK; k++) {
        s = bkp_sim_tension(m, out, st->phi1);
        st->evals++;
        if (s == BK_OK)
            s = substep(st, out, st->phi1, h, st->band[n - 1], out);
    }
    return s;
}

static double rms_diff(const double *a, const double *b, size_t n, double *scale)
{
    double s = 0.0, q = 0.0;
    for (size_t i = 0; i < n; i++) {
        double dlt = a[i] - (b ? b[i] : 0.0);
        s += dlt * dlt;
        q += a[i] * a[i];
    }
    *scale = sqrt(q / (double)n);
    return sqrt(s / (double)n);
}

static double rel(double diff, double scale)
{
    if (diff == 0.0)
        return 0.0;
    return scale > 0.0 ? diff / scale : INFINITY;
}

/* One attempted step of size H: fills the tableau, returns err / tol in *e. */
enum bk_status bkp_sim_attempt_extrap(bkp_sim_stepper *st, double H, double tol, double *e)
{
    bkp_sim_model *m = st->m;
    size_t nr = (m->M + 1) * m->d, ny = st->ny;
    for (int j = 0; j < BKP_SIM_ORDER; j++) {
        enum bk_status s = sequence(st, j + 1, H, tab(st, j, 0));
        if (s != BK_OK)
            return s;
        for (int l = 1; l <= j; l++) {
            double f = 1.0 / ((double)(j + 1) / (double)(j + 1 - l) - 1.0);
            double *a = tab(st, j, l - 1), *b = tab(st, j - 1, l - 1), *o = tab(st, j, l);
            for (size_t i = 0; i < ny; i++)
                o[i] = a[i] + (a[i] - b[i]) * f;
        }
    }
    const double *hi = tab(st, BKP_SIM_ORDER - 1, BKP_SIM_ORDER - 1);
    memcpy(st->ynew, hi, ny * sizeof(double));
    const double *lo = tab(st, BKP_SIM_ORDER - 1, BKP_SIM_ORDER - 2);
    enum bk_status s = bkp_sim_tension(m, hi, st->phin);
    if (s == BK_OK)
        s = bkp_sim_tension(m, lo, st->phi2);
    st->evals += 2;
    if (s != BK_OK)
        return s;
    double sc, eP = rms_diff(hi + nr, lo + nr, m->M, &sc);
    eP = rel(eP, sc);
    double pa = 0.0, pb = 0.0, pn = 0.0; /* the mean tension */
    for (size_t k = 0; k < m->M; k++) {
        pa += st->phin[k];
        pb += st->phi2[k];
        pn += fabs(st->phin[k]);
    }
    double ep = rel(fabs(pa - pb), pn);
    double err = fmax(eP, ep) / tol;
    *e = isfinite(err) ? err : INFINITY;
    return BK_OK;
}
