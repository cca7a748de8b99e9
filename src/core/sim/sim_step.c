/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_step.c — the time integrator of buckle/sim.h: linearly implicit
 * (IMEX) Euler with the bending implicit,
 *
 *     (W + h K) r_{k+1} = W r_k + h F(phi(r_k), r_k),   Phi_{k+1} = Phi_k + h phi(r_k),
 *
 * extrapolated over n = 1, 2, 3, 4 substeps (Aitken-Neville, the harmonic
 * sequence of Deuflhard's linearly implicit Euler extrapolation): T_44 is
 * the order-4 result, T_44 - T_43 the error estimate of the order-3 one.
 * The bending matrix W + (H/n) K is symmetric positive definite and
 * pentadiagonal; GSL's banded Cholesky factorises it once per substep size
 * (O(M)).  Local extrapolation: the step is accepted when the estimate
 * of the observables' local error -- the RMS relative differences of the
 * time-integrated tension Phi (part of the state) and of the tension phi
 * (solved at both values) -- is below tol, and the next step is
 * H 0.9 (tol/err)^(1/4), limited to [H/5, 4H].  The contour r itself is not
 * in the norm: its T_44 - T_43 difference stalls at ~1e-9 relative on fine
 * grids whatever H (the explicit tension force couples the stiff grid
 * modes to the constraint at a rate ~ eps q^4, which the implicit bending
 * keeps stable but the extrapolation's error expansion does not cover),
 * and a step controlled by it crawls without making phi more accurate
 * (measured, hinged flat N = 8, M = 512, tol 1e-8: the same worst error of
 * phi against bk_confined, 1.525e-4 (the grid's), with 17269 steps against
 * 743). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "sim_private.h"

#define SAFETY 0.9
#define GROW_MAX 4.0
#define SHRINK_MIN 0.2

static double *tab(bkp_sim_stepper *st, int j, int l)
{
    return st->T[0] + (size_t)(j * (j + 1) / 2 + l) * st->ny;
}

enum bk_status bkp_sim_stepper_init(bkp_sim_stepper *st, bkp_sim_model *m)
{
    memset(st, 0, sizeof *st);
    st->m = m;
    st->ny = (m->M + 1) * m->d + m->M;
    size_t ncell = BKP_SIM_ORDER * (BKP_SIM_ORDER + 1) / 2;
    st->T[0] = calloc(ncell * st->ny, sizeof(double));
    st->y = calloc(st->ny, sizeof *st->y);
    st->phi0 = calloc(m->M, sizeof(double));
    st->phi1 = calloc(m->M, sizeof(double));
    st->phi2 = calloc(m->M, sizeof(double));
    st->b = gsl_vector_alloc(m->nmov);
    if (!st->T[0] || !st->y || !st->phi0 || !st->phi1 || !st->phi2 || !st->b)
        return BK_ENOMEM;
    for (int k = 0; k < BKP_SIM_ORDER; k++)
        if ((st->band[k] = gsl_matrix_alloc(m->nmov, 3)) == NULL)
            return BK_ENOMEM;
    st->h_min = INFINITY;
    return BK_OK;
}

void bkp_sim_stepper_free(bkp_sim_stepper *st)
{
    if (st == NULL)
        return;
    free(st->T[0]);
    free(st->y);
    free(st->phi0);
    free(st->phi1);
    free(st->phi2);
    if (st->b)
        gsl_vector_free(st->b);
    for (int k = 0; k < BKP_SIM_ORDER; k++)
        if (st->band[k])
            gsl_matrix_free(st->band[k]);
    memset(st, 0, sizeof *st);
}

/* W + h K over the movable nodes, K = D^T D / ds^4 (D: second differences
 * at the interior nodes), in GSL's symmetric band storage AB(j, i-j), and
 * its Cholesky factor. */
static enum bk_status factor(const bkp_sim_model *m, double h, gsl_matrix *AB)
{
    gsl_matrix_set_zero(AB);
    double k = h / (m->ds * m->ds * m->ds * m->ds);
    static const double D[3] = {1.0, -2.0, 1.0};
    for (size_t j = 1; j < m->M; j++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b <= a; b++) {
                size_t na = j - 1 + (size_t)a, nb = j - 1 + (size_t)b;
                if (m->iw[na] == 0.0 || m->iw[nb] == 0.0)
                    continue;
                size_t ia = na - m->j0, ib = nb - m->j0;
                *gsl_matrix_ptr(AB, ib, ia - ib) += k * D[a] * D[b];
            }
    for (size_t i = 0; i < m->nmov; i++)
        *gsl_matrix_ptr(AB, i, 0) += m->w[i + m->j0];
    return gsl_linalg_cholesky_band_decomp(AB) == GSL_SUCCESS ? BK_OK : BK_ETOL;
}

/* One IMEX Euler substep of size h from yin (whose tension is phi) to yout. */
static enum bk_status substep(bkp_sim_stepper *st, const double *yin, const double *phi,
                              double h, const gsl_matrix *AB, double *yout)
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
        if (gsl_linalg_cholesky_band_svx(AB, st->b) != GSL_SUCCESS)
            return BK_ETOL;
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
    enum bk_status s = factor(m, h, st->band[n - 1]);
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
static enum bk_status attempt(bkp_sim_stepper *st, double H, double tol, double *e)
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
    const double *lo = tab(st, BKP_SIM_ORDER - 1, BKP_SIM_ORDER - 2);
    enum bk_status s = bkp_sim_tension(m, hi, st->phi1);
    if (s == BK_OK)
        s = bkp_sim_tension(m, lo, st->phi2);
    st->evals += 2;
    if (s != BK_OK)
        return s;
    double sc, eP = rms_diff(hi + nr, lo + nr, m->M, &sc);
    eP = rel(eP, sc);
    double pa = 0.0, pb = 0.0, pn = 0.0; /* the mean tension */
    for (size_t k = 0; k < m->M; k++) {
        pa += st->phi1[k];
        pb += st->phi2[k];
        pn += fabs(st->phi1[k]);
    }
    double ep = rel(fabs(pa - pb), pn);
    double err = fmax(eP, ep) / tol;
    *e = isfinite(err) ? err : INFINITY;
    return BK_OK;
}

enum bk_status bkp_sim_advance(bkp_sim_stepper *st, double *tau, double tau_end,
                               double tau_final,
                               double tol, size_t *steps_left, const bk_sim_params *p,
                               double done, double share, bk_error *err)
{
    while (*tau < tau_end) {
        if (bk_interrupted())
            return bk_error_set(err, BK_ECANCELED, "", "interrupted at tau = %.6g", *tau);
        if (*steps_left == 0)
            return bk_error_set(err, BK_EMAXITER, "max_steps",
                                "max_steps reached at tau = %.6g (before %.6g): ask fewer "
                                "grid points, a larger tol or a larger max_steps",
                                *tau, tau_end);
        double H = p->h_fixed > 0.0 ? p->h_fixed : st->h;
        if (H >= (tau_end - *tau) * (1.0 - 1e-6)) /* no sliver of a last step */
            H = tau_end - *tau;
        int last = H >= tau_end - *tau;
        if (!(H > 4.0 * DBL_EPSILON * *tau) || !(H > 0.0))
            return bk_error_set(err, BK_ETOL, "tol",
                                "the step fell to %.3g at tau = %.6g, below the rounding level "
                                "of tau: ask a larger tol",
                                H, *tau);
        double e = INFINITY;
        enum bk_status s = attempt(st, H, tol, &e);
        (*steps_left)--;
        if (p->h_fixed > 0.0 && s == BK_OK)
            e = 0.0; /* fixed steps: always accepted */
        if (s != BK_OK || e > 1.0) {
            st->rejected++;
            st->h = H * (s != BK_OK ? 0.25 : fmax(SHRINK_MIN, SAFETY * pow(e, -0.25)));
            continue;
        }
        memcpy(st->y, tab(st, BKP_SIM_ORDER - 1, BKP_SIM_ORDER - 1), st->ny * sizeof *st->y);
        memcpy(st->phi0, st->phi1, st->m->M * sizeof *st->phi0);
        *tau = last ? tau_end : *tau + H;
        st->steps++;
        st->h_min = fmin(st->h_min, H);
        st->h_max = fmax(st->h_max, H);
        double grow = e > 0.0 ? fmin(GROW_MAX, SAFETY * pow(e, -0.25)) : GROW_MAX;
        double hn = H * fmax(SHRINK_MIN, grow);
        st->h = last ? fmax(st->h, hn) : hn; /* a clipped last step does not shrink h */
        if (p->progress && p->progress(p->progress_ctx, done + share * (*tau / tau_final)))
            return bk_error_set(err, BK_ECANCELED, "", "cancelled by the progress callback at "
                                "tau = %.6g", *tau);
    }
    return BK_OK;
}

/* Calibration of the step-size law (hinged flat N = 8, M = 128, tau = 1e-6
 * .. 1 in half decades: 135 attempts at tol 1e-5, 1311 at 1e-9): steps per
 * decade of tau ~ STEPS_PER_DECADE tol^(-1/BKP_SIM_ORDER) once the step has
 * grown from the first step (1e-3 ds^4, GROW_MAX per step) to the accuracy
 * limit; one more per requested time, and rejections (~10 %). */
#define STEPS_PER_DECADE 0.55
#define FIRST_STEP_FACTOR 1e-3

double bkp_sim_first_step(double ds, double tau0)
{
    return fmin(tau0, FIRST_STEP_FACTOR * pow(ds, 4.0));
}

double bkp_sim_steps_estimate(const bk_sim_params *p, double ds, const double *tau, size_t n)
{
    double tend = tau[n - 1];
    if (p->h_fixed > 0.0)
        return ceil(tend / p->h_fixed) + (double)n;
    double h0 = bkp_sim_first_step(ds, tau[0]);
    double decades = log10(fmax(tend / h0, 1.0));
    double per_decade = STEPS_PER_DECADE * pow(p->tol, -1.0 / BKP_SIM_ORDER);
    double growth = log(fmax(tau[0] * pow(p->tol, 1.0 / BKP_SIM_ORDER) / h0, 1.0)) / log(GROW_MAX);
    return 1.1 * (decades * per_decade + growth) + (double)n + 1.0;
}
