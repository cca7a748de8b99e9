/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fbeta.c — the Gamma-function series of F_beta (DESIGN 1.3), its root.
 *
 *   F_beta(psi) = sum_{k>=0} c_k psi^k,  c_k = 1/4 2^((2k-1+beta)/4) Gamma((2k+1-beta)/4) / k!
 *
 * obtained by expanding exp(2 q^2 psi) under int_0^inf q^-beta [e^{-2q^4} e^{2q^2 psi} - 1] dq
 * and using int_0^inf q^m e^{-2q^4} dq = 1/4 2^{-(m+1)/4} Gamma((m+1)/4); the k = 0 term
 * int q^-beta (e^{-2q^4} - 1) dq is the analytic continuation Gamma(s) for -1 < s < 0.
 * Every term with k >= 1 is positive for psi > 0: no cancellation inside the series.
 */
#include "fbeta.h"
#include "newton.h"

#include "regime.h"

#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_gamma.h>

enum bk_status bkp_fbeta_init(bkp_fbeta *fb, double beta, int kmax, bk_error *err)
{
    if (bkp_regime_of(beta) != BK_REGIME_II)
        return bk_error_set(err, BK_EDOM, "beta", "the F_beta series needs 1 < beta < 3");
    gsl_sf_result g0, g1;
    int s0 = gsl_sf_gamma_e(0.25 * (1.0 - beta), &g0);
    int s1 = gsl_sf_gamma_e(0.25 * (3.0 - beta), &g1);
    if (s0 != GSL_SUCCESS || s1 != GSL_SUCCESS || !isfinite(g0.val) || !isfinite(g1.val))
        return bk_error_set(err, BK_ERANGE, "beta",
                            "Gamma((1-beta)/4) or Gamma((3-beta)/4) overflows at beta = %.16g; "
                            "ask for beta within (1 + 1e-15, 3 - 1e-15)",
                            beta);
    fb->beta = beta;
    fb->kmax = kmax < 2 ? 2 : (kmax > BKP_FBETA_KMAX ? BKP_FBETA_KMAX : kmax);
    fb->c[0] = 0.25 * exp2(0.25 * (beta - 1.0)) * g0.val;
    fb->c[1] = 0.25 * exp2(0.25 * (beta + 1.0)) * g1.val;
    fb->c_relerr = fmax(fabs(g0.err / g0.val), fabs(g1.err / g1.val)) + 2.0 * DBL_EPSILON;
    for (int k = 0; k + 2 <= fb->kmax; k++)
        fb->c[k + 2] = fb->c[k] * (2.0 * k + 1.0 - beta) / (2.0 * (k + 1.0) * (k + 2.0));
    return BK_OK;
}

enum bk_status bkp_fbeta_eval(const bkp_fbeta *fb, double psi, bk_value *F, bk_value *dF,
                              bk_value *H)
{
    double f = 0.0, df = 0.0, h = 0.0;    /* sums                           */
    double af = 0.0, adf = 0.0, ah = 0.0; /* sums of |term|                 */
    double rf = 0.0, rdf = 0.0, rh = 0.0; /* sums of k |term| (recurrence)  */
    double pk = 1.0;                      /* psi^k                          */
    double pkm1 = 0.0;                    /* psi^(k-1)                      */
    double psi2 = psi * psi;
    double last = INFINITY, prev = INFINITY; /* |terms| of the last two k     */
    int k, converged = 0, want_h = H != NULL;
    for (k = 0; k <= fb->kmax; k++) {
        double c = fb->c[k];
        double tf = c * pk, tdf = k * c * pkm1;
        f += tf;
        df += tdf;
        af += fabs(tf);
        adf += fabs(tdf);
        rf += k * fabs(tf);
        rdf += k * fabs(tdf);
        prev = last;
        last = fabs(tf) + fabs(tdf);
        if (want_h) {
            double th = tf * psi / (k + 1.0);
            h += th;
            ah += fabs(th);
            rh += k * fabs(th);
            last += fabs(th);
        }
        /* past the peak the two-step ratio of the terms is ~ psi^2 / k; once it
         * is below 1/2 the tail of each parity is bounded by its last term */
        if (k >= 4 && psi2 < 0.5 * k &&
            last + prev <= 0.05 * DBL_EPSILON * (af + adf + ah + DBL_MIN)) {
            converged = 1;
            break;
        }
        pkm1 = pk;
        pk *= psi;
    }
    if (!converged)
        return BK_ERANGE;
    double e = fb->c_relerr + 2.0 * DBL_EPSILON;
    if (F) {
        F->val = f;
        F->err = e * af + DBL_EPSILON * rf;
    }
    if (dF) {
        dF->val = df;
        dF->err = e * adf + DBL_EPSILON * rdf;
    }
    if (H) {
        H->val = h;
        H->err = e * ah + DBL_EPSILON * rh;
    }
    return BK_OK;
}

/* GSL root-finder callbacks: F and F' in psi. */
static double root_f(double psi, void *params)
{
    bk_value F;
    if (bkp_fbeta_eval(params, psi, &F, NULL, NULL) != BK_OK)
        return GSL_NAN;
    return F.val;
}

static double root_df(double psi, void *params)
{
    bk_value dF;
    if (bkp_fbeta_eval(params, psi, NULL, &dF, NULL) != BK_OK)
        return GSL_NAN;
    return dF.val;
}

static void root_fdf(double psi, void *params, double *f, double *df)
{
    bk_value F, dF;
    if (bkp_fbeta_eval(params, psi, &F, &dF, NULL) != BK_OK) {
        *f = *df = GSL_NAN;
        return;
    }
    *f = F.val;
    *df = dF.val;
}

enum bk_status bkp_fbeta_root(const bkp_fbeta *fb, bk_value *psi_inf, int *evals, bk_error *err)
{
    int nev = 0;
    /* F is increasing and convex on psi >= 0 (all c_k > 0 for k >= 1) with
     * F(0) = c_0 < 0.  Newton's method started anywhere right of the root
     * decreases monotonically to it.  The tangent at 0 gives such a start,
     * -c_0/c_1; when that is far out (beta -> 1, where c_0 has its pole) the
     * growth F ~ exp(psi^2/2) suggests sqrt(2 ln|c_0|) instead. */
    double psi0 = -fb->c[0] / fb->c[1];
    if (psi0 > 3.0)
        psi0 = fmin(psi0, sqrt(2.0 * log(-fb->c[0])) + 1.0);
    bk_value F;
    for (;;) {
        nev++;
        if (bkp_fbeta_eval(fb, psi0, &F, NULL, NULL) != BK_OK || psi0 > 9.0)
            return bk_error_set(err, BK_ERANGE, "beta",
                                "the root of F_beta lies beyond psi = 9 at beta = %.16g; "
                                "ask for beta >= 1 + 1e-12",
                                fb->beta);
        if (F.val > 0.0)
            break;
        psi0 += 0.5;
    }

    gsl_function_fdf fdf = {root_f, root_df, root_fdf, (void *)fb};
    double x, x0;
    int iter, status = bkp_newton_right(&fdf, psi0, 100, &x, &x0, &iter);
    if (status == GSL_ENOMEM)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    nev += iter + 1; /* one fdf per Newton step, and the final check */
    if (evals)
        *evals = nev;
    if (status != GSL_SUCCESS || !isfinite(x))
        return bk_error_set(err, BK_EMAXITER, "beta",
                            "Newton's method for alpha_beta did not converge at beta = %.16g",
                            fb->beta);
    bk_value Fx, dFx;
    if (bkp_fbeta_eval(fb, x, &Fx, &dFx, NULL) != BK_OK || !(dFx.val > 0.0))
        return bk_error_set(err, BK_ERANGE, "beta", "F_beta could not be evaluated at its root");
    psi_inf->val = x;
    /* residual and rounding of F, mapped through F'; plus the last step */
    psi_inf->err = (fabs(Fx.val) + Fx.err) / dFx.val + fabs(x - x0) * 0.5 + 2.0 * DBL_EPSILON * x;
    return BK_OK;
}
