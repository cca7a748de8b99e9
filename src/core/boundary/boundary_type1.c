/* SPDX-License-Identifier: GPL-3.0-or-later */
/* boundary_type1.c — type I boundary layer (Sec. ass, corrected; DESIGN 1.5).
 *
 *   1/2 u'' = G(u) - 1,  G(v) = v^-p e^{c(v^2-1)},  p = (1+beta)/2,  c = 2 alpha_inf,
 *   u'^2 = 4 K(u),  K(u) = int_u^1 (1 - G) = K0 - u + J(u),
 *   J(u) = int_0^u G = u^(1-p)/(1-p) e^{-c(1-u^2)} 1F1(1; (3-p)/2; -c u^2),
 *   K0 = K(0) = 1 - 1F1(1; (3-p)/2; -c)/(1-p).
 * (From int_0^x t^(a-1) e^t dt = x^a/a e^x 1F1(1; a+1; -x), a = (1-p)/2, t = c v^2.)
 * Near the bulk, y = 1 - u small, K - k^2 y^2/4 cancels; there K comes from
 * the Taylor series of G(1-y) = exp(L(y)), L = -2cy + cy^2 - p ln(1-y), whose
 * coefficients follow from the recurrence for the exponential of a series.
 * The quadrature variable is y: xi = (1/k) ln(1/y) + int_y^1 h,
 *   h = 1/(2 sqrt K) - 1/(k y),  k = sqrt(2 (2c - p)).
 */
#include "buckle/boundary.h"

#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "energy.h"
#include "tolerance.h"

#define NTAYLOR 48
#define ALPHA_INF_MAX 1e4

typedef struct {
    double p, c, k;
    double K0, K0_err;
    double J1;             /* J(1) = 1 - K0, computed directly         */
    double yT;             /* Taylor below, closed form above          */
    double g[NTAYLOR + 1]; /* Taylor coefficients of G(1 - yT t) in t  */
    double gabs;           /* their largest magnitude                  */
    double noise;          /* max rounding error of h (chebpanel)      */
    int bad;
} t1ctx;

/* M(x) = 1F1(1; b; -x), b = (3-p)/2 = 1 + a, a = (1-p)/2 > 0, to a few ulp.
 *
 * GSL's gsl_sf_hyperg_1F1 loses about three digits here (measured against
 * mpmath: relative 3e-13 at b = 5/4, x = 8, with an error estimate of 9e-11),
 * so we use two representations that have no cancellation:
 *  - x <= 45: Kummer's transformation M(1;b;-x) = e^-x M(a;b;x) and
 *    M(a; 1+a; x) = a sum_n x^n / (n! (n+a)), a series of positive terms;
 *  - x > 45: the asymptotic series M(1;b;-x) ~ (b-1)/x sum_k (2-b)_k x^-k
 *    (DLMF 13.7.2), truncated at its smallest term, below 1e-18 relative
 *    there; the recessive part is O(e^-x). */
static double kummer(double p, double x, double *rel_err)
{
    double a = 0.5 * (1.0 - p), b = 1.0 + a;
    if (x <= 45.0) {
        double term = 1.0, sum = 1.0 / a; /* n = 0 */
        for (int n = 1; n < 400; n++) {
            term *= x / n;
            double t = term / (n + a);
            sum += t;
            if (n > x && t < 1e-18 * sum)
                break;
        }
        *rel_err = 2.0 * DBL_EPSILON * (2.0 + 0.02 * x);
        return a * sum * exp(-x);
    }
    double term = 1.0, sum = 1.0;
    for (int k = 1; k < 200; k++) {
        double next = term * (k - a) / x; /* (2-b)_k / x^k */
        if (fabs(next) >= fabs(term))
            break; /* past the smallest term */
        term = next;
        sum += term;
        if (fabs(term) < 1e-18 * fabs(sum))
            break;
    }
    *rel_err = 4.0 * DBL_EPSILON;
    return (b - 1.0) / x * sum;
}

/* K0 = K(0) as a function of c (for the existence bound and the profile). */
static int k0_of(double p, double c, double *K0, double *err)
{
    double re, m = kummer(p, c, &re);
    *K0 = 1.0 - m / (1.0 - p);
    *err = (re + DBL_EPSILON) * fabs(m / (1.0 - p)) + DBL_EPSILON;
    return 0;
}

/* J(u) = int_0^u G by the closed form. */
static double j_closed(t1ctx *t, double u)
{
    if (u <= 0.0)
        return 0.0;
    double re;
    double m = kummer(t->p, t->c * u * u, &re);
    return exp((1.0 - t->p) * log(u) - t->c * (1.0 - u) * (1.0 + u)) / (1.0 - t->p) * m;
}

static void taylor_init(t1ctx *t)
{
    /* L(y) = sum L_m y^m: L_1 = p - 2c, L_2 = c + p/2, L_m = p/m; scaled by yT^m */
    double L[NTAYLOR + 1];
    L[0] = 0.0;
    double ym = t->yT;
    for (int m = 1; m <= NTAYLOR; m++) {
        double Lm = t->p / m;
        if (m == 1)
            Lm = t->p - 2.0 * t->c;
        else if (m == 2)
            Lm = t->c + 0.5 * t->p;
        L[m] = Lm * ym;
        ym *= t->yT;
    }
    t->g[0] = 1.0;
    t->gabs = 1.0;
    for (int n = 1; n <= NTAYLOR; n++) {
        double s = 0.0;
        for (int m = 1; m <= n; m++)
            s += m * L[m] * t->g[n - m];
        t->g[n] = s / n;
        t->gabs = fmax(t->gabs, fabs(t->g[n]));
    }
}

/* For y <= yT: kappa = K/y^2 and D = (k^2 y^2 - 4K)/y^3 from the series. */
static void taylor_kd(const t1ctx *t, double y, double *kappa, double *D)
{
    double x = y / t->yT, xp = 1.0, sk = 0.0, sd = 0.0;
    for (int n = 1; n <= NTAYLOR; n++) {
        sk -= t->g[n] * xp / (n + 1.0); /* x^(n-1) */
        if (n >= 2)
            sd += t->g[n] * (xp / x) / (n + 1.0); /* x^(n-2) */
        xp *= x;
        if (n > 8 && fabs(t->g[n]) * xp < 1e-18 * fabs(sk))
            break;
    }
    *kappa = sk / t->yT;
    *D = 4.0 * sd / (t->yT * t->yT);
}

/* K(1 - y), any 0 < y <= 1.  Above the Taylor region K = y - (J(1) - J(1-y)):
 * for large c both J are O(1/c), so this loses far less than K0 - u + J. */
static double k_of_y(t1ctx *t, double y)
{
    if (y <= t->yT) {
        double kappa, D;
        taylor_kd(t, y, &kappa, &D);
        return kappa * y * y;
    }
    return y - (t->J1 - j_closed(t, 1.0 - y));
}

static double h1(double y, void *ctx)
{
    t1ctx *t = ctx;
    if (y <= t->yT) {
        double kappa, D;
        taylor_kd(t, y, &kappa, &D);
        double sk = sqrt(kappa);
        double h = D / ((t->k + 2.0 * sk) * 2.0 * sk * t->k);
        /* the series' terms are at most gabs (in x = y/yT <= 1) */
        double dD = 64.0 * DBL_EPSILON * t->gabs / (t->yT * t->yT);
        t->noise = dD / ((t->k + 2.0 * sk) * 2.0 * sk * t->k) + 8.0 * DBL_EPSILON * fabs(h);
        return h;
    }
    double K = k_of_y(t, y);
    if (!(K > 0.0)) {
        t->bad = 1;
        return 0.0;
    }
    /* K = y - (J(1) - J(1-y)) cancels as K gets small: dK ~ eps (y + 2 J(1)) */
    double dK = 3.0 * DBL_EPSILON * (y + 2.0 * t->J1);
    t->noise = 0.25 * dK / (K * sqrt(K)) + 4.0 * DBL_EPSILON / (t->k * y);
    return 0.5 / sqrt(K) - 1.0 / (t->k * y);
}

static double k0_root_fn(double c, void *params)
{
    double p = *(const double *)params, K0, e;
    if (k0_of(p, c, &K0, &e) != 0)
        return GSL_NAN;
    return K0;
}

/* The c at which K0(c) = 0 (0 < p < 1); K0 increases with c. */
static enum bk_status bound_c(double p, double *c_out, double *c_err, bk_error *err)
{
    double lo = 1e-3, hi = 1.0, K0, e;
    while (k0_of(p, hi, &K0, &e) == 0 && K0 <= 0.0 && hi < 1e6)
        hi *= 2.0;
    if (!(K0 > 0.0) || k0_of(p, lo, &K0, &e) != 0 || !(K0 < 0.0))
        return bk_error_set(err, BK_ERANGE, "beta",
                            "could not bracket the type I existence bound at p = %.16g", p);
    gsl_function F = {k0_root_fn, &p};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (s == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    gsl_root_fsolver_set(s, &F, lo, hi);
    int status = GSL_CONTINUE;
    for (int it = 0; it < 200 && status == GSL_CONTINUE; it++) {
        if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
            break;
        lo = gsl_root_fsolver_x_lower(s);
        hi = gsl_root_fsolver_x_upper(s);
        status = gsl_root_test_interval(lo, hi, 0.0, 2.0 * DBL_EPSILON);
    }
    double c = gsl_root_fsolver_root(s);
    gsl_root_fsolver_free(s);
    if (status != GSL_SUCCESS)
        return bk_error_set(err, BK_EMAXITER, "beta", "the existence bound did not converge");
    /* error: bracket width plus the error of K0 over its slope */
    double Kp, ep, Km, em, h = 1e-6 * c;
    k0_of(p, c + h, &Kp, &ep);
    k0_of(p, c - h, &Km, &em);
    double slope = (Kp - Km) / (2.0 * h);
    k0_of(p, c, &K0, &e);
    *c_out = c;
    *c_err = (hi - lo) + (e + fabs(K0)) / fabs(slope) + 2.0 * DBL_EPSILON * c;
    return BK_OK;
}

enum bk_status bk_boundary_type1_bound(double beta, double tol, bk_value *alpha_c, bk_error *err)
{
    enum bk_status st;
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if (!isfinite(beta))
        return bk_error_set(err, BK_EINVAL, "beta", "beta must be a finite number");
    if (beta >= 1.0)
        return bk_error_set(err, BK_EDOM, "beta",
                            "the type I profile needs beta < 1 (beta = %.16g)%s", beta,
                            beta < 3.0 ? "; for 1 < beta < 3 use the type II profile" : "");
    double p = 0.5 * (1.0 + beta);
    if (p <= 0.0) {
        alpha_c->val = 0.0;
        alpha_c->err = 0.0;
        return BK_OK;
    }
    double c, ce;
    if ((st = bound_c(p, &c, &ce, err)) != BK_OK)
        return st;
    alpha_c->val = 0.5 * c;
    alpha_c->err = 0.5 * ce;
    if (alpha_c->err > tol * alpha_c->val)
        return bk_error_set(err, BK_ETOL, "tol", "the bound is known to %.3g only",
                            alpha_c->err / alpha_c->val);
    return BK_OK;
}

/* The arguments of bk_boundary_type1: their domain, before any work. */
static enum bk_status type1_check_args(double beta, double alpha_inf, const double *xi, size_t n,
                                       double tol, bk_error *err)
{
    enum bk_status st;
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if (!isfinite(beta))
        return bk_error_set(err, BK_EINVAL, "beta", "beta must be a finite number");
    if (!isfinite(alpha_inf) || !(alpha_inf > 0.0))
        return bk_error_set(err, BK_EINVAL, "alpha_inf", "alpha_inf must be a number > 0");
    if (beta >= 1.0)
        return bk_error_set(err, BK_EDOM, "beta",
                            "the type I profile needs beta < 1 (beta = %.16g)%s", beta,
                            beta < 3.0 ? "; for 1 < beta < 3 ask for the type II profile"
                                       : "; beta >= 3 is the ground state");
    if (alpha_inf > ALPHA_INF_MAX)
        return bk_error_set(err, BK_EDOM, "alpha_inf",
                            "alpha_inf = %.6g is beyond %.0e, where the profile equals "
                            "chi = min(xi, 1) to within 1/alpha_inf; ask alpha_inf <= %.0e",
                            alpha_inf, ALPHA_INF_MAX, ALPHA_INF_MAX);
    if (n == 0)
        return bk_error_set(err, BK_EINVAL, "xi", "at least one xi is needed");
    for (size_t i = 0; i < n; i++)
        if (!isfinite(xi[i]) || xi[i] < 0.0)
            return bk_error_set(err, BK_EINVAL, "xi", "xi must be finite and >= 0 (xi[%zu] = %g)",
                                i, xi[i]);
    return BK_OK;
}

/* K0, J(1) and the existence test K0 > 0 (alpha_inf > alpha_c); on success
 * *alpha_c is the bound when info wants it (0 for p <= 0). */
static enum bk_status type1_setup(t1ctx *t, double beta, double alpha_inf, int want_bound,
                                  double *alpha_c, bk_error *err)
{
    t->p = 0.5 * (1.0 + beta);
    t->c = 2.0 * alpha_inf;
    t->bad = 0;
    t->noise = 0.0;
    *alpha_c = 0.0;
    if (k0_of(t->p, t->c, &t->K0, &t->K0_err) != 0)
        return bk_error_set(err, BK_ERANGE, "alpha_inf", "1F1 could not be evaluated");
    double re;
    t->J1 = kummer(t->p, t->c, &re) / (1.0 - t->p); /* directly: 1 - K0 would cancel */
    if (t->p > 0.0 && (t->K0 <= t->K0_err || 2.0 * t->c <= t->p)) {
        double c, ce;
        if (bound_c(t->p, &c, &ce, NULL) == BK_OK)
            *alpha_c = 0.5 * c;
        if (t->K0 > -t->K0_err && t->K0 <= t->K0_err)
            return bk_error_set(err, BK_ETOL, "alpha_inf",
                                "alpha_inf = %.16g is within rounding of the existence bound "
                                "alpha_c = %.16g for beta = %.16g; ask alpha_inf a little "
                                "larger",
                                alpha_inf, *alpha_c, beta);
        return bk_error_set(err, BK_ENOSOL, "alpha_inf",
                            "no monotone type I profile exists for beta = %.16g at alpha_inf "
                            "= %.16g: it needs alpha_inf > alpha_c = %.16g; ask a larger "
                            "alpha_inf",
                            beta, alpha_inf, *alpha_c);
    }
    if (t->p > 0.0 && want_bound) {
        double c, ce;
        if (bound_c(t->p, &c, &ce, NULL) == BK_OK)
            *alpha_c = 0.5 * c;
    }
    t->k = sqrt(2.0 * (2.0 * t->c - t->p));
    t->yT = fmin(0.25, 1.0 / (2.0 * t->c - t->p));
    taylor_init(t);
    return BK_OK;
}

/* One point xi of the profile: psi, psi', chi and their error estimates
 * ep (psi) and ec (chi). */
static void type1_point(const t1ctx *t, bkp_energy *E, double xi, double dpsi0, double *u_out,
                        double *sp_out, double *chi_out, double *ep, double *ec)
{
    double y, sp, xerr, serr;
    bkp_energy_solve(E, xi, &y, &sp, &xerr, &serr);
    double u = 1.0 - y;
    if (xi <= 0.0) {
        sp = dpsi0;
        serr = t->K0_err / sqrt(t->K0);
    } else if (y > t->yT) {
        /* closed form: psi' = 2 sqrt(K), dK from its rounding */
        double dK = 3.0 * DBL_EPSILON * (y + 2.0 * t->J1);
        serr += sp > 0.0 ? 2.0 * dK / sp : 0.0;
    } else {
        serr += sp * sp * bkp_panels_ferr(&E->P, y); /* Taylor region */
    }
    /* u'' = 2 (G(u) - 1) for the error estimate */
    double d2 = 0.0;
    if (u > 0.0)
        d2 = 2.0 * expm1(t->c * (u - 1.0) * (u + 1.0) - t->p * log(u));
    /* (u, u') belong to xi + dxi: chi moves by (u' - xi u''/2) dxi/... and
     * the speed's own error enters as xi du'/2 */
    *ep = sp * xerr + 4.0 * DBL_EPSILON;
    *ec = fabs(sp - 0.5 * xi * d2) * xerr + 0.5 * xi * serr + 4.0 * DBL_EPSILON * (1.0 + xi * sp);
    *u_out = u;
    *sp_out = sp;
    *chi_out = u - 0.5 * xi * sp;
}

/* type1_point as a bkp_point_fn */
typedef struct {
    const t1ctx *t;
    bkp_energy *E;
    double dpsi0;
} t1point;

static void t1_point(const void *ctx, double xi, double *u, double *sp, double *c, double *ep,
                     double *ec)
{
    const t1point *p = ctx;
    type1_point(p->t, p->E, xi, p->dpsi0, u, sp, c, ep, ec);
}

enum bk_status bk_boundary_type1(double beta, double alpha_inf, const double *xi, size_t n,
                                 double tol, double *psi, double *dpsi, double *chi,
                                 bk_profile_info *info, bk_error *err)
{
    enum bk_status st;
    if ((st = type1_check_args(beta, alpha_inf, xi, n, tol, err)) != BK_OK)
        return st;
    t1ctx t;
    double alpha_c;
    if ((st = type1_setup(&t, beta, alpha_inf, info != NULL, &alpha_c, err)) != BK_OK)
        return st;

    double xitol = 0.02 * tol;
    bkp_energy E;
    st = bkp_energy_build(&E, 1.0, t.k, h1, &t, &t.yT, 1, xitol, &t.noise);
    if ((st != BK_OK && st != BK_ETOL) || t.bad) {
        /* BK_ETOL: the panels reached what they could; the estimate below
         * says how far that is, and the final check reports it */
        bkp_energy_free(&E);
        if (st == BK_ENOMEM)
            return bk_error_set(err, st, "", "out of memory");
        return bk_error_set(err, BK_ERANGE, "alpha_inf",
                            "the energy integrand is not finite for beta = %.16g, alpha_inf = "
                            "%.16g",
                            beta, alpha_inf);
    }
    double dpsi0 = 2.0 * sqrt(t.K0);
    double max_ep, max_ec;
    t1point pc = {&t, &E, dpsi0};
    bkp_profile_fill(t1_point, &pc, &E, xi, n, psi, dpsi, chi, info, &max_ep, &max_ec);
    if (info) {
        info->alpha = alpha_inf;
        info->alpha_err = 0.0;
        info->psi_inf = 1.0;
        info->delta = 0.5;
        info->psi_prime_0 = dpsi0;
        info->psi_prime_0_err = t.K0_err / sqrt(t.K0) + 2.0 * DBL_EPSILON * dpsi0;
        info->alpha_c = alpha_c;
    }
    bkp_energy_free(&E);
    if (fmax(max_ep, max_ec) > tol)
        return bk_error_set(err, BK_ETOL, "tol",
                            "the type I profile is accurate to %.3g only here; ask tol >= %.3g",
                            fmax(max_ep, max_ec), fmax(max_ep, max_ec));
    return BK_OK;
}
