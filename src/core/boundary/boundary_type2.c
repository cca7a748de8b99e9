/* SPDX-License-Identifier: GPL-3.0-or-later */
/* boundary_type2.c — type II boundary layer (Sec. ess; DESIGN 1.4).
 *
 * Energy integral of psi'' = F(psi) with F(psi_inf) = 0:
 *     psi'^2 = E(psi) = 2 [H(psi) - H(psi_inf)] = 2 sum_{k>=1} c_k b_k(psi),
 *     b_k(p) = int_p^psi_inf (psi_inf^k - x^k) dx >= 0,
 * where the term c_0 (psi - psi_inf) drops out because sum c_k psi_inf^k = 0.
 * With r = p/psi_inf, y = psi_inf - p, S_j = 1 + r + ... + r^(j-1),
 * T_k = S_1 + ... + S_k and U_k = T_0 + ... + T_(k-1):
 *     b_k = psi_inf^(k-1) y^2 T_k / (k+1),       E = 2 y^2 W(r),
 *     W(r) = sum c_k psi_inf^(k-1) T_k/(k+1),    W(1) - W(r) = (1-r) V(r),
 *     V(r) = sum c_k psi_inf^(k-1) U_k/(k+1),
 * all sums of positive terms: psi' = y sqrt(2W) and k^2 = 2 W(1) = F'(psi_inf)
 * come without cancellation, and so does the regular part of the quadrature
 *     h(y) = 1/psi' - 1/(k y) = 2 V/psi_inf / [(sqrt(2W1) + sqrt(2W)) sqrt(2W) sqrt(2W1)].
 */
#include "buckle/boundary.h"

#include <float.h>
#include <math.h>

#include "buckle/similarity.h"
#include "energy.h"
#include "fbeta.h"
#include "regime.h"
#include "tolerance.h"

typedef struct {
    const bkp_fbeta *fb;
    double psi_inf;
    double W1;    /* W(1) = F'(psi_inf)/2               */
    double noise; /* max rounding error of h (chebpanel) */
} t2ctx;

static void series_wv(const t2ctx *t, double r, double *W, double *V)
{
    const bkp_fbeta *fb = t->fb;
    double S = 0.0, T = 0.0, U = 0.0, rk = 1.0; /* r^(k-1) */
    double pk = 1.0;                            /* psi_inf^(k-1) */
    double w = 0.0, v = 0.0;
    double lim = 2.0 * t->psi_inf * t->psi_inf + 8.0;
    for (int k = 1; k <= fb->kmax; k++) {
        U += T;  /* U_k = U_{k-1} + T_{k-1} */
        S += rk; /* S_k = S_{k-1} + r^{k-1} */
        T += S;  /* T_k = T_{k-1} + S_k     */
        double ck = fb->c[k] * pk / (k + 1.0);
        double tw = ck * T, tv = ck * U;
        w += tw;
        v += tv;
        if (k > lim && tw <= 1e-18 * w && tv <= 1e-18 * v)
            break;
        rk *= r;
        pk *= t->psi_inf;
    }
    *W = w;
    *V = v;
}

static double h2(double y, void *ctx)
{
    t2ctx *t = ctx;
    double r = 1.0 - y / t->psi_inf;
    double W, V;
    series_wv(t, r, &W, &V);
    double a = sqrt(2.0 * t->W1), b = sqrt(2.0 * W);
    double h = 2.0 * V / t->psi_inf / ((a + b) * a * b);
    /* sums of positive terms: a few ulp per operation, the coefficients'
     * own relative error c_relerr */
    t->noise = (16.0 * DBL_EPSILON + 2.0 * t->fb->c_relerr) * fabs(h);
    return h;
}

static enum bk_status check_grid(const double *xi, size_t n, bk_error *err)
{
    if (n == 0)
        return bk_error_set(err, BK_EINVAL, "xi", "at least one xi is needed");
    for (size_t i = 0; i < n; i++)
        if (!isfinite(xi[i]) || xi[i] < 0.0)
            return bk_error_set(err, BK_EINVAL, "xi", "xi must be finite and >= 0 (xi[%zu] = %g)",
                                i, xi[i]);
    return BK_OK;
}

/* The arguments of bk_boundary_type2: their domain, before any work. */
static enum bk_status type2_check_args(double beta, const double *xi, size_t n, double tol,
                                       bk_error *err)
{
    enum bk_status st;
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if ((st = bkp_check_regime_II(beta,
                                  "the type II profile needs 1 < beta < 3; ask for the type I "
                                  "profile with its alpha_inf",
                                  "no boundary layer forms for beta >= 3; ask for 1 < beta < 3",
                                  err)) != BK_OK)
        return st;
    return check_grid(xi, n, err);
}

/* One point xi of the profile: psi, psi', chi and their error estimates
 * ep (psi) and ec (chi).  The error of psi_inf moves the whole profile:
 * psi by about dpsi_inf, chi by about dpsi_inf/psi_inf relative. */
static void type2_point(const bkp_fbeta *fb, bkp_energy *E, const bk_value *pinf, double delta,
                        double xi, double *ps_out, double *sp_out, double *chi_out, double *ep,
                        double *ec)
{
    double psi_inf = pinf->val, sa = 0.5 * psi_inf, rel_pinf = pinf->err / psi_inf;
    double y, sp, xerr, serr;
    bkp_energy_solve(E, xi, &y, &sp, &xerr, &serr);
    serr += sp * sp * bkp_panels_ferr(&E->P, y); /* h's noise, bounded per panel */
    double ps = psi_inf - y;
    double c = (0.5 * ps - delta * xi * sp) / sa;
    /* psi'' = F(psi) for the error estimate */
    bk_value F;
    double d2 = 0.0;
    if (bkp_fbeta_eval(fb, ps, &F, NULL, NULL) == BK_OK)
        d2 = F.val;
    /* (psi, psi') belong to xi + dxi: chi moves by (psi'/2 - delta xi psi'') dxi;
     * the speed's own error enters as delta xi dpsi' */
    *ep = sp * xerr + pinf->err + 4.0 * DBL_EPSILON * psi_inf;
    *ec = (fabs(0.5 * sp - delta * xi * d2) * xerr + delta * xi * serr) / sa +
          2.0 * rel_pinf * fabs(c) + 4.0 * DBL_EPSILON * (1.0 + fabs(c) + delta * xi * sp / sa);
    *ps_out = ps;
    *sp_out = sp;
    *chi_out = c;
}

/* type2_point as a bkp_point_fn */
typedef struct {
    const bkp_fbeta *fb;
    bkp_energy *E;
    const bk_value *pinf;
    double delta;
} t2point;

static void t2_point(const void *ctx, double xi, double *ps, double *sp, double *c, double *ep,
                     double *ec)
{
    const t2point *p = ctx;
    type2_point(p->fb, p->E, p->pinf, p->delta, xi, ps, sp, c, ep, ec);
}

enum bk_status bk_boundary_type2(double beta, const double *xi, size_t n, double tol, double *psi,
                                 double *dpsi, double *chi, bk_profile_info *info, bk_error *err)
{
    enum bk_status st;
    if ((st = type2_check_args(beta, xi, n, tol, err)) != BK_OK)
        return st;
    bkp_fbeta fb;
    if ((st = bkp_fbeta_init(&fb, beta, BKP_FBETA_K_ROOT, err)) != BK_OK)
        return st;
    bk_value pinf;
    if ((st = bkp_fbeta_root(&fb, &pinf, NULL, err)) != BK_OK)
        return st;
    double psi_inf = pinf.val;
    double alpha = 0.25 * psi_inf * psi_inf, sa = 0.5 * psi_inf;
    double delta = (3.0 - beta) / 8.0;
    t2ctx t = {&fb, psi_inf, 0.0, 0.0};
    double W0, V0;
    series_wv(&t, 1.0, &t.W1, &V0);
    series_wv(&t, 0.0, &W0, &V0);
    double k = sqrt(2.0 * t.W1);
    double dpsi0 = psi_inf * sqrt(2.0 * W0);

    /* chi' is at most of order psi'(0)/sqrt(alpha) + k: scale the xi tolerance */
    double slope = dpsi0 / sa + k * 0.5 * psi_inf / sa;
    double xitol = 0.05 * tol / fmax(1.0, slope);
    bkp_energy E;
    st = bkp_energy_build(&E, psi_inf, k, h2, &t, NULL, 0, xitol, &t.noise);
    if (st != BK_OK && st != BK_ETOL) {
        /* BK_ETOL: the panels reached what they could; the estimate below
         * says how far that is, and the final check reports it */
        bkp_energy_free(&E);
        if (st == BK_ENOMEM)
            return bk_error_set(err, st, "", "out of memory");
        return bk_error_set(err, BK_ERANGE, "beta",
                            "the energy integrand is not finite at beta = %.16g", beta);
    }

    double rel_pinf = pinf.err / psi_inf;
    double max_ep, max_ec;
    t2point pc = {&fb, &E, &pinf, delta};
    bkp_profile_fill(t2_point, &pc, &E, xi, n, psi, dpsi, chi, info, &max_ep, &max_ec);
    if (info) {
        info->alpha = alpha;
        info->alpha_err = 0.5 * psi_inf * pinf.err + DBL_EPSILON * alpha;
        info->psi_inf = psi_inf;
        info->delta = delta;
        info->psi_prime_0 = dpsi0;
        info->psi_prime_0_err = dpsi0 * (8.0 * DBL_EPSILON + 2.0 * rel_pinf);
        info->alpha_c = 0.0;
    }
    bkp_energy_free(&E);
    double worst = fmax(max_ep / psi_inf, max_ec);
    if (worst > tol)
        return bk_error_set(err, BK_ETOL, "tol",
                            "the type II profile at beta = %.16g is accurate to %.3g only; "
                            "ask tol >= %.3g",
                            beta, worst, worst);
    return BK_OK;
}
