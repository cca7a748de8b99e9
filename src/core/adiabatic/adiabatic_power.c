/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic_power.c — moments of a power-law spectrum (adiabatic.h),
 * eps0(q) = Lambda^(1-beta) q^-beta on qmin <= q <= qmax.
 *
 * Scaled by eps_s = Lambda^(1-beta) tau^((beta-1)/4) and q~ = q tau^(1/4)
 * (adiabatic_private.h), the spectrum is q~^-beta on [a, b], a = qmin tau^(1/4),
 * b = qmax tau^(1/4), and with t = 2 q~^4:
 *
 *   mu_k = int_a^b q~^(2k-beta) e^(-2 q~^4) dq~ = (1/4) 2^(-s_k) D(s_k; 2a^4, 2b^4),
 *   D(s; x0, x1) = int_{x0}^{x1} t^(s-1) e^-t dt,   s_k = (2k+1-beta)/4,
 *   C_k = 2^k mu_k / k!,
 *   C_0 = f0 = int_a^b q~^-beta expm1(-2 q~^4) dq~ = phi0(b) - phi0(a).
 *
 * D is taken in the form that does not cancel: gamma(s,x1) - gamma(s,x0) left
 * of the peak of t^(s-1) e^-t, Gamma(s,x0) - Gamma(s,x1) right of it,
 * Gamma(s) (1 - P(s,x0) - Q(s,x1)) across it (GSL gsl_sf_gamma_inc_P_e, _Q_e,
 * gsl_sf_gamma_inc_e, gsl_sf_lngamma_e, all in logarithms: Gamma(s) overflows
 * for the k ~ 1000 a type I bulk needs), and by Gauss-Legendre quadrature
 * (gsl_integration_glfixed) when the interval is too narrow for any of them.
 *
 *   phi0(x) = int_0^x q^-beta expm1(-2 q^4) dq
 *           = sum_{m>=1} (-2)^m x^(4m+1-beta) / (m! (4m+1-beta))        (2x^4 <= 1)
 *           = phi0(x1) + (1/4) 2^(-s0) [Gamma(s0,1) - Gamma(s0,2x^4)] - int_{x1}^x q^-beta dq
 * with x1 = 2^(-1/4): neither form has the poles of Gamma(s0) at beta -> 1,
 * so a cutoff near beta = 1 costs no accuracy; beta < 5.
 */
#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_gamma.h>

#include "adiabatic_private.h"
#include "fbeta.h"

#define LN2 0.69314718055994530942

double bkp_power_integral(double beta, double a, double b)
{
    /* int_a^b q^-beta dq, 0 <= a < b <= inf (finite cases only) */
    if (!isfinite(b))
        return pow(a, 1.0 - beta) / (beta - 1.0); /* beta > 1, a > 0 */
    if (a <= 0.0)
        return pow(b, 1.0 - beta) / (1.0 - beta); /* beta < 1 */
    double e = 1.0 - beta, l = log(b / a);
    if (fabs(e * l) < 1e-300)
        return pow(a, e) * l;
    return pow(a, e) * expm1(e * l) / e;
}

/* Gauss-Legendre integral of exp(e(u)) over [lo, hi] in 8 panels of n
 * points, returned as log; e is given by a callback. */
typedef double (*logf_t)(double u, const void *p);

static double gl_log_integral(logf_t f, const void *p, double lo, double hi, int n, double *rel)
{
    gsl_integration_glfixed_table *t1 = gsl_integration_glfixed_table_alloc((size_t)n);
    gsl_integration_glfixed_table *t2 = gsl_integration_glfixed_table_alloc((size_t)(n / 2));
    if (t1 == NULL || t2 == NULL) {
        gsl_integration_glfixed_table_free(t1);
        gsl_integration_glfixed_table_free(t2);
        *rel = INFINITY;
        return -INFINITY;
    }
    const int npan = 8;
    /* the largest exponent, for scaling */
    double mx = -INFINITY;
    for (int i = 0; i <= 64; i++)
        mx = fmax(mx, f(lo + (hi - lo) * i / 64.0, p));
    double s1 = 0.0, s2 = 0.0;
    for (int k = 0; k < npan; k++) {
        double a = lo + (hi - lo) * k / npan, b = lo + (hi - lo) * (k + 1) / npan;
        for (size_t i = 0; i < (size_t)n; i++) {
            double x, w;
            gsl_integration_glfixed_point(a, b, i, &x, &w, t1);
            s1 += w * exp(f(x, p) - mx);
        }
        for (size_t i = 0; i < (size_t)(n / 2); i++) {
            double x, w;
            gsl_integration_glfixed_point(a, b, i, &x, &w, t2);
            s2 += w * exp(f(x, p) - mx);
        }
    }
    gsl_integration_glfixed_table_free(t1);
    gsl_integration_glfixed_table_free(t2);
    *rel = fabs(s1 - s2) / s1 + 64.0 * DBL_EPSILON;
    return mx + log(s1);
}

/* t^(s-1) e^-t in u = ln t: integrand t^s e^-t, log = s u - e^u */
typedef struct {
    double s;
} gpar;

static double glog(double u, const void *p)
{
    const gpar *g = p;
    return g->s * u - exp(u);
}

/* ln gamma(s, x) for 0 < x < s + 1 by its power series, s > 0 */
static double ln_lower_series(double s, double x)
{
    double term = 1.0 / s, sum = term;
    for (int n = 1; n < 2000; n++) {
        term *= x / (s + n);
        sum += term;
        if (term < DBL_EPSILON * sum)
            break;
    }
    return s * log(x) - x + log(sum);
}

/* ln Gamma(s, x) for x > s + 1 by its continued fraction (modified Lentz) */
static double ln_upper_cf(double s, double x)
{
    double b = x + 1.0 - s, c = 1.0 / DBL_MIN, d = 1.0 / b, h = d;
    for (int i = 1; i < 2000; i++) {
        double an = -i * (i - s);
        b += 2.0;
        d = an * d + b;
        if (fabs(d) < DBL_MIN)
            d = DBL_MIN;
        c = b + an / c;
        if (fabs(c) < DBL_MIN)
            c = DBL_MIN;
        d = 1.0 / d;
        double del = d * c;
        h *= del;
        if (fabs(del - 1.0) < DBL_EPSILON)
            break;
    }
    return s * log(x) - x + log(h);
}

/* ln gamma(s, x), s > 0, x > 0, with relative error */
static double ln_lower(double s, double x, double *rel)
{
    gsl_sf_result lg, P;
    if (gsl_sf_lngamma_e(s, &lg) == GSL_SUCCESS &&
        gsl_sf_gamma_inc_P_e(s, x, &P) == GSL_SUCCESS && P.val > 1e-280) {
        *rel = lg.err + P.err / P.val + 4.0 * DBL_EPSILON;
        return lg.val + log(P.val);
    }
    *rel = 1e3 * DBL_EPSILON;
    return x < s + 1.0 ? ln_lower_series(s, x) : lg.val + log1p(-exp(ln_upper_cf(s, x) - lg.val));
}

/* ln Gamma(s, x), any real s, x > 0 (s > 0 or x > 0), with relative error;
 * NaN if it cannot be computed */
static double ln_upper(double s, double x, double *rel)
{
    gsl_sf_result r;
    if (s <= 0.0 && x < 1.0) {
        /* GSL's gsl_sf_gamma_inc loses up to 7 digits for -1/2 < a < 0 at small
         * x (a = -0.3, x = 0.016: 2e-7, its estimate says 8e-15; GSL 2.7):
         * Gamma(s, x) = Gamma(s, 1) + int_x^1 t^(s-1) e^-t dt, the latter by
         * Gauss-Legendre in ln t (t^s e^-t is smooth there), no cancellation. */
        gpar g = {s};
        double r1, lI = gl_log_integral(glog, &g, log(x), 0.0, 32, &r1);
        if (gsl_sf_gamma_inc_e(s, 1.0, &r) != GSL_SUCCESS || !isfinite(lI)) {
            /* not computable: NaN (the caller refuses it), not -inf, which
             * would say Gamma(s, x) = 0; and *rel written on every path */
            *rel = 0.0;
            return NAN;
        }
        double I = exp(lI), tot = r.val + I;
        *rel = (r.err + r1 * I) / tot + 4.0 * DBL_EPSILON;
        return log(tot);
    }
    if (s > 0.0) {
        gsl_sf_result lg, Q;
        if (gsl_sf_lngamma_e(s, &lg) == GSL_SUCCESS &&
            gsl_sf_gamma_inc_Q_e(s, x, &Q) == GSL_SUCCESS && Q.val > 1e-280) {
            *rel = lg.err + Q.err / Q.val + 4.0 * DBL_EPSILON;
            return lg.val + log(Q.val);
        }
    } else if (gsl_sf_gamma_inc_e(s, x, &r) == GSL_SUCCESS && r.val > 1e-280 && isfinite(r.val)) {
        *rel = r.err / r.val + 4.0 * DBL_EPSILON;
        return log(r.val);
    }
    *rel = 1e3 * DBL_EPSILON;
    return x > s + 1.0 ? ln_upper_cf(s, x) : -INFINITY;
}

/* ln D(s; x0, x1), 0 <= x0 < x1 <= inf; s > 0 unless x0 > 0.  Returns -1 if
 * it cannot be computed. */
static int ln_gamma_int(double s, double x0, double x1, double *lnD, double *rel)
{
    int inf1 = !isfinite(x1);
    double r0, r1;
    if (x0 <= 0.0) {
        if (!(s > 0.0))
            return -1;
        if (inf1) {
            gsl_sf_result lg;
            if (gsl_sf_lngamma_e(s, &lg) != GSL_SUCCESS)
                return -1;
            *lnD = lg.val;
            *rel = lg.err + 2.0 * DBL_EPSILON;
            return 0;
        }
        *lnD = ln_lower(s, x1, rel);
        return isfinite(*lnD) ? 0 : -1;
    }
    if (inf1) {
        *lnD = ln_upper(s, x0, rel);
        return isfinite(*lnD) || *lnD == -INFINITY ? 0 : -1;
    }
    if (s > 0.0 && x1 <= s) {
        double l1 = ln_lower(s, x1, &r1), l0 = ln_lower(s, x0, &r0);
        double q = exp(l0 - l1);
        if (q < 0.5) {
            *lnD = l1 + log1p(-q);
            *rel = (r1 + q * r0) / (1.0 - q);
            return 0;
        }
    } else if (s <= 0.0 || x0 >= s) {
        double l0 = ln_upper(s, x0, &r0), l1 = ln_upper(s, x1, &r1);
        if (l0 == -INFINITY) {
            *lnD = -INFINITY;
            *rel = 0.0;
            return 0;
        }
        double q = exp(l1 - l0);
        if (q < 0.5) {
            *lnD = l0 + log1p(-q);
            *rel = (r0 + q * r1) / (1.0 - q);
            return 0;
        }
    } else {
        gsl_sf_result lg, P, Q;
        if (gsl_sf_lngamma_e(s, &lg) == GSL_SUCCESS &&
            gsl_sf_gamma_inc_P_e(s, x0, &P) == GSL_SUCCESS &&
            gsl_sf_gamma_inc_Q_e(s, x1, &Q) == GSL_SUCCESS) {
            double m = 1.0 - P.val - Q.val;
            if (m > 0.25) {
                *lnD = lg.val + log(m);
                *rel = lg.err + (P.err + Q.err) / m + 4.0 * DBL_EPSILON;
                return 0;
            }
        }
    }
    /* narrow interval: quadrature in ln t */
    gpar g = {s};
    *lnD = gl_log_integral(glog, &g, log(x0), log(x1), 32, rel);
    return isfinite(*lnD) ? 0 : -1;
}

/* phi0(x) = int_0^x q^-beta expm1(-2 q^4) dq (x may be inf for beta > 1) */
static int phi0(double beta, double x, double *val, double *err)
{
    if (x <= 0.0) {
        *val = *err = 0.0;
        return 0;
    }
    const double x1 = 0.84089641525371454303; /* 2^(-1/4): 2 x1^4 = 1 */
    double xs = fmin(x, x1);
    double z = -2.0 * xs * xs * xs * xs, pre = pow(xs, 1.0 - beta);
    double term = 1.0, sum = 0.0, asum = 0.0;
    for (int m = 1; m < 200; m++) {
        term *= z / m;
        double t = term / (4.0 * m + 1.0 - beta);
        sum += t;
        asum += fabs(t);
        if (fabs(term) < 1e-18 * fabs(sum))
            break;
    }
    double v = pre * sum, e = 4.0 * DBL_EPSILON * pre * asum;
    if (x > x1) {
        double s0 = 0.25 * (1.0 - beta);
        gsl_sf_result G1, GX;
        if (gsl_sf_gamma_inc_e(s0, 1.0, &G1) != GSL_SUCCESS)
            return -1;
        double X = isfinite(x) ? 2.0 * x * x * x * x : INFINITY;
        GX.val = GX.err = 0.0;
        if (isfinite(X) && X < 750.0 && gsl_sf_gamma_inc_e(s0, X, &GX) != GSL_SUCCESS)
            return -1;
        double sc = 0.25 * exp(-s0 * LN2);
        double pw = bkp_power_integral(beta, x1, x);
        v += sc * (G1.val - GX.val) - pw;
        e += sc * (G1.err + GX.err) + 4.0 * DBL_EPSILON * (fabs(pw) + sc * fabs(G1.val));
    }
    *val = v;
    *err = e;
    return 0;
}

/* f0 over a narrow band [a, b] by quadrature: int q^(1-beta) expm1(-2 q^4) dln q */
static double f0_narrow(double beta, double a, double b, double *err)
{
    gsl_integration_glfixed_table *t1 = gsl_integration_glfixed_table_alloc(24);
    gsl_integration_glfixed_table *t2 = gsl_integration_glfixed_table_alloc(12);
    double s1 = 0.0, s2 = 0.0;
    if (t1 && t2) {
        double lo = log(a), hi = log(b);
        for (size_t i = 0; i < 24; i++) {
            double u, w;
            gsl_integration_glfixed_point(lo, hi, i, &u, &w, t1);
            double q = exp(u);
            s1 += w * pow(q, 1.0 - beta) * expm1(-2.0 * q * q * q * q);
        }
        for (size_t i = 0; i < 12; i++) {
            double u, w;
            gsl_integration_glfixed_point(lo, hi, i, &u, &w, t2);
            double q = exp(u);
            s2 += w * pow(q, 1.0 - beta) * expm1(-2.0 * q * q * q * q);
        }
    }
    gsl_integration_glfixed_table_free(t1);
    gsl_integration_glfixed_table_free(t2);
    *err = fabs(s1 - s2) + 16.0 * DBL_EPSILON * fabs(s1);
    return s1;
}

/* The cutoffs in scaled form: x = 2 q~^4 = 2 q^4 tau (0 / inf when none)
 * and q~ = q tau^(1/4) (qa = 0 when xa underflows). */
typedef struct {
    double xa, xb, qa, qb;
} cutoffs;

static enum bk_status scaled_cutoffs(const bkp_adia_model *m, double lt, cutoffs *c,
                                     bk_error *err)
{
    const bk_eps0 *sp = &m->sp;
    double beta = sp->beta;
    c->xa = 0.0;
    c->xb = INFINITY;
    c->qa = 0.0;
    c->qb = INFINITY;
    if (sp->qmin > 0.0) {
        double l = log(2.0) + 4.0 * log(sp->qmin) + lt;
        c->xa = l < -690.0 ? 0.0 : (l > BKP_EXP_CAP ? INFINITY : exp(l));
        c->qa = exp(log(sp->qmin) + 0.25 * lt);
        if (c->xa == 0.0 && beta >= 3.0)
            return bk_error_set(err, BK_ERANGE, "qmin",
                                "qmin^4 tau = %g underflows and beta = %g >= 3 needs the lower "
                                "cutoff; ask a later tau or a larger qmin",
                                exp(4.0 * log(sp->qmin) + lt), beta);
        if (c->xa == 0.0)
            c->qa = 0.0;
    }
    if (sp->qmax > 0.0) {
        double l = log(2.0) + 4.0 * log(sp->qmax) + lt;
        c->xb = l > BKP_EXP_CAP ? INFINITY : exp(l);
        c->qb = isfinite(c->xb) ? exp(log(sp->qmax) + 0.25 * lt) : INFINITY;
        if (!isfinite(c->xb) && beta <= 1.0)
            return bk_error_set(err, BK_ERANGE, "qmax",
                                "qmax^4 tau = %g is beyond double range and beta = %g <= 1 "
                                "needs the upper cutoff; ask an earlier tau",
                                exp(4.0 * log(sp->qmax) + lt), beta);
    }
    if (!(c->xa < c->xb))
        return bk_error_set(err, BK_EINVAL, "qmax", "qmax must be larger than qmin");
    return BK_OK;
}

/* No cutoff felt: the F_beta series (fbeta.h), theta-free; K may shrink
 * to what the series holds. */
static enum bk_status fbeta_coeffs(bkp_adia_model *m, int K, bk_error *err)
{
    bkp_fbeta fb;
    enum bk_status st;
    int kf = K + 2 > BKP_FBETA_KMAX ? BKP_FBETA_KMAX : K + 2;
    if ((st = bkp_fbeta_init(&fb, m->sp.beta, kf, err)) != BK_OK)
        return st;
    if (K + 2 > fb.kmax)
        K = m->K = fb.kmax - 2;
    double rk = 1.0;
    for (int k = 0; k <= K + 2; k++, rk *= m->rho) {
        m->C[k] = fb.c[k] * rk;
        m->Crel[k] = fb.c_relerr + 4.0 * DBL_EPSILON * k;
    }
    m->theta_free = 1;
    m->c_relerr = fb.c_relerr;
    return BK_OK;
}

/* C_0 = int q^-beta expm1(-2 q^4 tau) dq between the cutoffs (< 0) */
static enum bk_status cutoff_C0(bkp_adia_model *m, const cutoffs *c, bk_error *err)
{
    double beta = m->sp.beta;
    double f0, e0;
    if (c->qa > 0.0 && isfinite(c->qb) && c->qb < 2.0 * c->qa) {
        f0 = f0_narrow(beta, c->qa, c->qb, &e0);
    } else {
        double pb, eb, pa, ea;
        if (phi0(beta, c->qb, &pb, &eb) != 0 || phi0(beta, c->qa, &pa, &ea) != 0)
            return bk_error_set(err, BK_ERANGE, "beta",
                                "the stored-length integral could not be evaluated (beta = %g)",
                                beta);
        f0 = pb - pa;
        e0 = eb + ea;
    }
    if (!(f0 < 0.0) || !isfinite(f0))
        return bk_error_set(err, BK_ERANGE, "beta",
                            "the released stored length C_0 = %g is not negative (beta = %g)", f0,
                            beta);
    m->C[0] = f0;
    m->Crel[0] = e0 / fabs(f0) + 2.0 * DBL_EPSILON;
    return BK_OK;
}

/* C_k, k = 1 .. K + 2: incomplete Gamma functions between the cutoffs */
static enum bk_status cutoff_Ck(bkp_adia_model *m, int K, const cutoffs *c, bk_error *err)
{
    double beta = m->sp.beta;
    for (int k = 1; k <= K + 2; k++) {
        double s = 0.25 * (2.0 * k + 1.0 - beta), lnD, r;
        if (ln_gamma_int(s, c->xa, c->xb, &lnD, &r) != 0)
            return bk_error_set(err, BK_ERANGE, "beta",
                                "the moment k = %d (incomplete Gamma at s = %g) could not be "
                                "evaluated",
                                k, s);
        double lf;
        gsl_sf_result lk;
        gsl_sf_lnfact_e((unsigned)k, &lk);
        lf = log(0.25) + (k - s) * LN2 + lnD - lk.val + k * log(m->rho);
        m->C[k] = lnD == -INFINITY || lf < -BKP_EXP_UNDERFLOW ? 0.0 : exp(lf);
        if (!isfinite(m->C[k]))
            return bk_error_set(err, BK_ERANGE, "tau",
                                "the moment C_%d overflows; ask a time nearer the relaxation "
                                "of the lowest mode",
                                k);
        /* the logarithm's rounding, amplified by exp */
        m->Crel[k] = r + 2.0 * DBL_EPSILON * (1.0 + fabs(lnD) + lk.val + k);
    }
    return BK_OK;
}

enum bk_status bkp_adia_power_coeffs(bkp_adia_model *m, int K, bk_error *err)
{
    const bk_eps0 *sp = &m->sp;
    double beta = sp->beta;
    double lt = log(m->tau);
    m->ln_eps_s = (1.0 - beta) * log(sp->Lambda) + 0.25 * (beta - 1.0) * lt;
    m->e_s = 0.25 * (beta - 1.0);
    if (K + 2 > BKP_ADIA_KMAX + 2)
        K = BKP_ADIA_KMAX;
    m->K = K;
    cutoffs c;
    enum bk_status st = scaled_cutoffs(m, lt, &c, err);
    if (st != BK_OK)
        return st;
    if (c.xa == 0.0 && !isfinite(c.xb))
        return fbeta_coeffs(m, K, err);
    m->theta_free = 0;
    if ((st = cutoff_C0(m, &c, err)) != BK_OK)
        return st;
    return cutoff_Ck(m, K, &c, err);
}
