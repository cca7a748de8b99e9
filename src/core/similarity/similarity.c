/* SPDX-License-Identifier: GPL-3.0-or-later */
/* similarity.c — alpha_beta (Eq. nondimforce) and the exponent table. */
#include "buckle/similarity.h"

#include <float.h>
#include <math.h>

#include "fbeta.h"
#include "regime.h"
#include "tolerance.h"

enum bk_status bk_similarity_fbeta(double beta, double psi, double tol, bk_value *F, bk_value *dF,
                                   bk_value *H, bk_error *err)
{
    enum bk_status st;
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if (!isfinite(beta))
        return bk_error_set(err, BK_EINVAL, "beta", "beta must be a finite number");
    if (!isfinite(psi))
        return bk_error_set(err, BK_EINVAL, "psi", "psi must be a finite number");
    if (bkp_regime_of(beta) != BK_REGIME_II)
        return bk_error_set(err, BK_EDOM, "beta",
                            "F_beta converges only for 1 < beta < 3 (beta = %.16g)", beta);
    if (fabs(psi) > 12.0)
        return bk_error_set(err, BK_EDOM, "psi", "F_beta is implemented for |psi| <= 12");
    bkp_fbeta fb;
    if ((st = bkp_fbeta_init(&fb, beta, BKP_FBETA_KMAX, err)) != BK_OK)
        return st;
    bk_value f, df, h;
    if (bkp_fbeta_eval(&fb, psi, &f, &df, &h) != BK_OK)
        return bk_error_set(err, BK_ERANGE, "psi", "the F_beta series did not converge");
    /* relative to the natural scale of F, max(|F|, |F(0)|): near its root F
     * is small but its absolute error is not; for psi < 0 the alternating
     * series cancels and the estimate says by how much */
    double scale = fmax(fabs(f.val), fabs(fb.c[0]));
    if (f.err > tol * scale)
        return bk_error_set(err, BK_ETOL, "tol",
                            "cancellation in the series leaves a relative error of %.3g at "
                            "psi = %.16g; ask tol >= %.3g",
                            f.err / scale, psi, f.err / scale);
    if (F)
        *F = f;
    if (dF)
        *dF = df;
    if (H)
        *H = h;
    return BK_OK;
}

enum bk_status bk_similarity_alpha_ex(double beta, double tol, bk_value *alpha, size_t *evals,
                                      bk_error *err)
{
    enum bk_status st;
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if ((st = bkp_check_regime_II(beta,
                                  "no finite similarity amplitude, the stored length needs an "
                                  "upper cutoff; use the type I profile with its alpha_inf "
                                  "instead",
                                  "no bulk power law exists for beta >= 3; ask for 1 < beta < 3",
                                  err)) != BK_OK)
        return st;
    bkp_fbeta fb;
    if ((st = bkp_fbeta_init(&fb, beta, BKP_FBETA_K_ROOT, err)) != BK_OK)
        return st;
    bk_value psi;
    int psi_evals = 0;
    if ((st = bkp_fbeta_root(&fb, &psi, &psi_evals, err)) != BK_OK)
        return st;
    double a = 0.25 * psi.val * psi.val;
    double e = 0.5 * psi.val * psi.err + DBL_EPSILON * a;
    alpha->val = a;
    alpha->err = e;
    if (evals)
        *evals = (size_t)psi_evals;
    if (e > tol * a)
        return bk_error_set(err, BK_ETOL, "tol",
                            "alpha_beta at beta = %.16g is known to a relative %.3g only; "
                            "ask tol >= %.3g",
                            beta, e / a, e / a);
    return BK_OK;
}

enum bk_status bk_similarity_alpha(double beta, double tol, bk_value *alpha, bk_error *err)
{
    return bk_similarity_alpha_ex(beta, tol, alpha, NULL, err);
}

const char *bk_regime_name(enum bk_regime regime)
{
    switch (regime) {
    case BK_REGIME_I: return "I";
    case BK_REGIME_II: return "II";
    case BK_REGIME_GROUND: return "ground";
    }
    return "?";
}

enum bk_regime bk_regime_of(double beta)
{
    return bkp_regime_of(beta);
}

enum bk_status bk_similarity_exponents(double beta, bk_exponents *out, bk_error *err)
{
    if (!isfinite(beta))
        return bk_error_set(err, BK_EINVAL, "beta", "beta must be a finite number");
    switch (bkp_regime_of(beta)) {
    case BK_REGIME_I:
        /* type I: delta = rho< = 1/4 (Sec. ass, Eqs. b-of-t, rpar); after tau_f the
         * rod has straightened (Sec. term-rel): delta R saturates at eps0 L */
        *out = (bk_exponents){BK_REGIME_I, 1, -0.5, 0.25, 0.25, 0.0};
        break;
    case BK_REGIME_II:
        /* type II: Eq. lambda-beta and Sec. simulation */
        *out = (bk_exponents){BK_REGIME_II,      1, -0.5, (3.0 - beta) / 8.0, (beta + 1.0) / 8.0,
                              (beta - 1.0) / 4.0};
        break;
    case BK_REGIME_GROUND: *out = (bk_exponents){BK_REGIME_GROUND, 0, 0.0, 0.0, 0.0, 0.0}; break;
    }
    return BK_OK;
}
