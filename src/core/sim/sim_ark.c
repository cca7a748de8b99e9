/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_ark.c — BK_SIM_ARK, one of the two time integrators of buckle/sim.h:
 * the additive Runge-Kutta pair ARK4(3)6L[2]SA of Kennedy & Carpenter
 * (Appl. Numer. Math. 44, 139 (2003); the coefficients as SUNDIALS ARKODE
 * ships them, ARK436L2SA_ERK_6_3_4 / ARK436L2SA_DIRK_6_3_4), order 4 with an
 * embedded order-3 solution, on the split
 *
 *     W r' = [-K + B(phi_n)] r  +  B(phi(r) - phi_n) r,     Phi' = phi(r),
 *             implicit (F_I)       explicit (F_E)
 *
 * K the bending matrix, B(phi) r the tension force (linear in r for a given
 * phi) and phi_n the tension at the step's start: the bending and the
 * tension's phi q^2 on the grid modes are implicit and linear (one banded
 * Cholesky factorisation of W + gamma h (K - B(phi_n)) per attempt), the
 * explicit remainder is the change of the tension within the step.  The
 * split is fixed within a step, which is all the ARK order conditions need.
 * An attempt costs seven tension solves (stages 2..6, the end and the
 * embedded end, whose difference is the error estimate of phi) and five
 * banded solves per component.  The implicit part is L-stable and stiffly
 * accurate; the explicit part is not unconditionally stable: the tension's
 * instantaneous response to the short grid modes (a rate ~ eps q^4) limits
 * the step on rods that store much length in many modes (free rod, beta = 2,
 * L = 600: ten times the steps of BK_SIM_EXTRAPOLATION), while on a few
 * smooth modes it takes a third of the steps (docs/SIMULATION.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "sim_private.h"

/* ARK4(3)6L[2]SA */
#define NS BKP_SIM_STAGES
static const double GAM = 0.25;
static const double AE[NS][NS] = {
    {0},
    {0.5},
    {13861.0 / 62500.0, 6889.0 / 62500.0},
    {-116923316275.0 / 2393684061468.0, -2731218467317.0 / 15368042101831.0,
     9408046702089.0 / 11113171139209.0},
    {-451086348788.0 / 2902428689909.0, -2682348792572.0 / 7519795681897.0,
     12662868775082.0 / 11960479115383.0, 3355817975965.0 / 11060851509271.0},
    {647845179188.0 / 3216320057751.0, 73281519250.0 / 8382639484533.0,
     552539513391.0 / 3454668386233.0, 3354512671639.0 / 8306763924573.0, 4040.0 / 17871.0},
};
static const double AI[NS][NS] = {
    {0},
    {0.25, 0.25},
    {8611.0 / 62500.0, -1743.0 / 31250.0, 0.25},
    {5012029.0 / 34652500.0, -654441.0 / 2922500.0, 174375.0 / 388108.0, 0.25},
    {15267082809.0 / 155376265600.0, -71443401.0 / 120774400.0, 730878875.0 / 902184768.0,
     2285395.0 / 8070912.0, 0.25},
    {82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0, 0.25},
};
static const double B[NS] = {82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0,
                             -2260.0 / 8211.0,   0.25};
static const double BH[NS] = {4586570599.0 / 29645900160.0, 0.0,
                              178811875.0 / 945068544.0,    814220225.0 / 1159782912.0,
                              -3700637.0 / 11593932.0,      61727.0 / 225920.0};

/* W^-1 [-K + B(phi)] r per node (0 at fixed nodes) for state r, into f */
static void full_rate(bkp_sim_model *m, const double *r, const double *phi, double *f)
{
    size_t nr = (m->M + 1) * m->d;
    bkp_sim_slopes(m, r, m->t);
    bkp_sim_curvatures(m);
    bkp_sim_bend(m, r, m->Kr);
    bkp_sim_tension_force(m, phi, m->force);
    for (size_t i = 0; i < nr; i++)
        f[i] = m->iw[i / m->d] * (m->force[i] - m->Kr[i]);
}

/* Stage i's implicit solve: r part of Y = (W + gamma h (K - B))^-1 W Z,
 * Phi part Y = Z; F_I = (Y - Z)/(gamma h) for r, 0 for Phi. */
static enum bk_status implicit_stage(bkp_sim_stepper *st, double h, double *Y, double *FI)
{
    bkp_sim_model *m = st->m;
    size_t d = m->d, M = m->M, nr = (M + 1) * d;
    double *bv = st->b->data, ig = 1.0 / (GAM * h);
    for (size_t c = 0; c < d; c++) {
        for (size_t i = 0; i < m->nmov; i++)
            bv[i] = m->w[i + m->j0] * st->z[(i + m->j0) * d + c];
        if (gsl_linalg_cholesky_band_svx(st->band[0], st->b) != GSL_SUCCESS)
            return BK_ETOL;
        for (size_t j = 0; j <= M; j++)
            Y[j * d + c] = m->iw[j] == 0.0 ? 0.0 : bv[j - m->j0];
    }
    for (size_t i = 0; i < nr; i++)
        FI[i] = (Y[i] - st->z[i]) * ig;
    memcpy(Y + nr, st->z + nr, M * sizeof *Y);
    memset(FI + nr, 0, M * sizeof *FI);
    return BK_OK;
}

/* The explicit rate at stage state Y: W^-1 B(phi(Y) - phi_n) r and phi(Y). */
static enum bk_status explicit_stage(bkp_sim_stepper *st, const double *Y, double *FE)
{
    bkp_sim_model *m = st->m;
    size_t M = m->M, nr = (M + 1) * m->d;
    double *dphi = st->phi1;
    enum bk_status s = bkp_sim_tension(m, Y, FE + nr);
    st->evals++;
    if (s != BK_OK)
        return s;
    for (size_t e = 0; e < M; e++)
        dphi[e] = FE[nr + e] - st->phi0[e];
    bkp_sim_tension_force(m, dphi, m->force); /* m->t is Y's, from the tension solve */
    for (size_t i = 0; i < nr; i++)
        FE[i] = m->iw[i / m->d] * m->force[i];
    return BK_OK;
}

static double rms_rel(const double *err, const double *y, size_t n)
{
    double s = 0.0, q = 0.0;
    for (size_t i = 0; i < n; i++) {
        s += err[i] * err[i];
        q += y[i] * y[i];
    }
    if (s == 0.0)
        return 0.0;
    return q > 0.0 ? sqrt(s / q) : INFINITY;
}

/* One attempted step of size h from st->y (tension st->phi0) into
 * st->ynew; the error estimate over tol in *e. */
enum bk_status bkp_sim_attempt_ark(bkp_sim_stepper *st, double h, double tol, double *e)
{
    bkp_sim_model *m = st->m;
    size_t ny = st->ny, nr = (m->M + 1) * m->d;
    enum bk_status s = bkp_sim_factor(m, GAM * h, st->phi0, st->band[0]);
    if (s != BK_OK)
        return s;
    full_rate(m, st->y, st->phi0, st->FI[0]); /* stage 1 = y_n: F_E = (0, phi_n) */
    memset(st->FE[0], 0, nr * sizeof(double));
    memcpy(st->FE[0] + nr, st->phi0, m->M * sizeof(double));
    memset(st->FI[0] + nr, 0, m->M * sizeof(double));
    for (int i = 1; i < NS && s == BK_OK; i++) {
        memcpy(st->z, st->y, ny * sizeof(double));
        for (int j = 0; j < i; j++) {
            double ae = h * AE[i][j], ai = h * AI[i][j];
            const double *fe = st->FE[j], *fi = st->FI[j];
            for (size_t k = 0; k < ny; k++)
                st->z[k] += ae * fe[k] + ai * fi[k];
        }
        s = implicit_stage(st, h, st->ynew, st->FI[i]);
        if (s == BK_OK)
            s = explicit_stage(st, st->ynew, st->FE[i]);
    }
    if (s != BK_OK)
        return s;
    double *err = st->z;
    memcpy(st->ynew, st->y, ny * sizeof(double));
    memset(err, 0, ny * sizeof(double));
    for (int i = 0; i < NS; i++) {
        double b = h * B[i], db = h * (B[i] - BH[i]);
        const double *fe = st->FE[i], *fi = st->FI[i];
        for (size_t k = 0; k < ny; k++) {
            double f = fe[k] + fi[k];
            st->ynew[k] += b * f;
            err[k] += db * f;
        }
    }
    double eP = rms_rel(err + nr, st->ynew + nr, m->M);
    /* the tension at the end and at the embedded solution ynew - err */
    for (size_t k = 0; k < nr; k++)
        err[k] = st->ynew[k] - err[k];
    s = bkp_sim_tension(m, err, st->phi1);
    if (s == BK_OK)
        s = bkp_sim_tension(m, st->ynew, st->phin);
    st->evals += 2;
    if (s != BK_OK)
        return s;
    for (size_t k = 0; k < m->M; k++)
        st->phi1[k] -= st->phin[k];
    double ep = rms_rel(st->phi1, st->phin, m->M);
    double x = fmax(eP, ep) / tol;
    *e = isfinite(x) ? x : INFINITY;
    return BK_OK;
}
