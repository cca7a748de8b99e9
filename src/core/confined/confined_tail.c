/* SPDX-License-Identifier: GPL-3.0-or-later */
/* confined_tail.c — closed forms for sums of the initial spectrum over a
 * range of modes: the total sum_n eps0_n that normalises the spectrum, the
 * weight of the decayed tail (each fully decayed mode contributes -eps0_n
 * to Eq. force-cond-mode-space) and the moments of the Jensen bound.
 *
 *   flat    sum_{n=a}^{b} 1 = b - a + 1                   (a count)
 *   power   sum_{n=a}^{b} n^p, any real p:
 *           - a few hundred terms: directly, in log space;
 *           - p < -1: Hurwitz zeta differences zeta(-p, A) - zeta(-p, B+1)
 *             (GSL gsl_sf_hzeta_e) when representable and not cancelling;
 *           - otherwise Euler-Maclaurin on [A, B], A >= 2|p| + 40:
 *               int_A^B x^p dx + (A^p + B^p)/2
 *               + sum_k B_2k/(2k)! [f^(2k-1)(B) - f^(2k-1)(A)],
 *             f^(j)(x) = p (p-1) ... (p-j+1) x^(p-j), in logarithms, so
 *             that p = 10 at B = 1e300 (a sum of 1e3000) is fine and the
 *             divergence with B for p >= -1 is carried exactly (the
 *             integral is expm1-stable at p -> -1).  Successive corrections
 *             shrink by ((|p| + 2k)/(2 pi A))^2 <= 1/(4 pi)^2; the first
 *             omitted one is the error.  For integer p >= 0 it terminates.
 *   peaked  sum exp(-(n-n0)^2/(2w^2)): directly over the terms within
 *           e^-745 of the largest (integer offsets from round(n0), so that
 *           n0 > 2^53 works), or for more than 4000 such terms by
 *           w sqrt(pi/2) [erf((b-n0)/(sqrt2 w)) - erf((a-n0)/(sqrt2 w))]
 *           (GSL gsl_sf_erf / gsl_sf_log_erfc, or Gauss-Legendre on
 *           e^-t^2 when the interval is shorter than 1 in t) plus
 *           Euler-Maclaurin ends with Hermite-polynomial derivatives; the
 *           aliasing error e^(-2 pi^2 w^2) is nil for w >= 50. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_erf.h>
#include <gsl/gsl_sf_zeta.h>

#include "confined_private.h"

void bkp_logw_derivs(const bkp_spec *s, double x, int kmax, double *d)
{
    for (int k = 1; k <= kmax; k++)
        d[k] = 0.0;
    if (s->kind == BK_SPECTRUM_POWER) {
        /* d^k/dx^k (-beta ln x) = -beta (-1)^(k-1) (k-1)! / x^k */
        double t = -s->beta / x;
        for (int k = 1; k <= kmax; k++) {
            d[k] = t;
            t *= -(double)k / x;
        }
    } else if (s->kind == BK_SPECTRUM_PEAKED) {
        double w2 = s->w * s->w;
        if (kmax >= 1)
            d[1] = -(x - s->n0) / w2;
        if (kmax >= 2)
            d[2] = -1.0 / w2;
    }
}

/* ln(e^x + e^y) */
static double lse2(double x, double y)
{
    if (x == -INFINITY)
        return y;
    if (y == -INFINITY)
        return x;
    return x > y ? x + log1p(exp(y - x)) : y + log1p(exp(x - y));
}

/* ln sum_{n=a}^{b} n^p directly (b - a small, b < 2^53). */
static double power_direct(double p, double a, double b)
{
    double lmax = p >= 0.0 ? p * log(b) : p * log(a), s = 0.0, c = 0.0;
    for (double n = a; n <= b; n += 1.0)
        bkp_neu(&s, &c, exp(p * log(n) - lmax));
    return lmax + log(s + c);
}

/* ln int_A^B x^p dx, B > A > 0. */
static double log_power_integral(double p, double A, double B)
{
    double e = p + 1.0, lam = log(B) - log(A);
    if (e == 0.0)
        return log(lam);
    if (e > 0.0)
        return e * log(B) + log(-expm1(-e * lam) / e);
    return e * log(A) + log(-expm1(e * lam) / -e);
}

/* Euler-Maclaurin on [A, B]: ln of the sum, *err = absolute error of it. */
static double power_em(double p, double A, double B, double *err)
{
    double lI = log_power_integral(p, A, B), last;
    double r = bkp_em_power_rel(p, A, B, lI, &last);
    *err = last + 4.0 * DBL_EPSILON * (1.0 + fabs(lI));
    return lI + log1p(r);
}

double bkp_log_power_sum_bound(double p, double a, double b)
{
    /* the integral over [a, b + 1] bounds it for p >= 0; for p < 0 the first
     * term plus the integral over [a, b] (n^p <= int_{n-1}^{n} x^p) */
    if (p >= 0.0)
        return log_power_integral(p, a, b + 1.0);
    if (b <= a)
        return p * log(a);
    double l0 = p * log(a), l1 = log_power_integral(p, a, b);
    return fmax(l0, l1) + log1p(exp(-fabs(l0 - l1)));
}

void bkp_log_power_sum(double p, double a, double b, double *val, double *err)
{
    if (b - a < 300.0 && b < BK_CONFINED_EXACT_INDEX) {
        *val = power_direct(p, a, b);
        *err = 4.0 * DBL_EPSILON * (1.0 + fabs(*val));
        return;
    }
    double K = ceil(2.0 * fabs(p) + 40.0);
    double A = fmax(a, K), lv = -INFINITY, e = 0.0;
    if (a < A) {
        double top = fmin(b, A - 1.0); /* |p| <= 1e4: at most 20040 terms */
        lv = power_direct(p, a, top);
        e += 4.0 * DBL_EPSILON * (1.0 + fabs(lv));
    }
    if (A <= b) {
        double lt = 0.0, et = 0.0;
        int done = 0;
        if (p < -1.0 && A < b) {
            double s = -p;
            double lz = (1.0 - s) * log(A) - log(s - 1.0); /* ~ ln zeta(s, A) */
            if (lz > -690.0 && lz < 690.0) {
                /* zeta(s, b + 1) ~ b^(1-s)/(s-1): zero in double below e^-700 */
                double lzb = (1.0 - s) * log(b + 1.0) - log(s - 1.0);
                gsl_sf_result zA, zB = {0.0, 0.0};
                int s1 = gsl_sf_hzeta_e(s, A, &zA);
                int s2 = lzb < -700.0 ? GSL_SUCCESS : gsl_sf_hzeta_e(s, b + 1.0, &zB);
                if (s1 == GSL_SUCCESS && s2 == GSL_SUCCESS && zA.val > 0.0 &&
                    zB.val <= 0.5 * zA.val) {
                    lt = log(zA.val) + log1p(-zB.val / zA.val);
                    et = (zA.err + zB.err) / (zA.val - zB.val) + 4.0 * DBL_EPSILON;
                    done = 1;
                }
            }
        }
        if (!done) {
            if (A == b) {
                lt = p * log(A);
                et = 2.0 * DBL_EPSILON * (1.0 + fabs(lt));
            } else {
                lt = power_em(p, A, b, &et);
            }
        }
        /* errors of the logarithms, weighted by the shares of the two parts */
        double tot = lse2(lv, lt);
        e = e * exp(lv - tot) + et * exp(lt - tot);
        lv = tot;
    }
    *val = lv;
    *err = e;
}

/* int_{za}^{zb} e^{-t^2} dt * 2/sqrt(pi) = erf(zb) - erf(za), za < zb:
 * ln of it, without cancellation. */
static double log_erf_diff(double za, double zb)
{
    if (zb - za <= 1.0) {
        gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(24);
        double s = 0.0, zm = 0.5 * (za + zb);
        if (t != NULL) {
            /* shift by the largest value on the interval */
            double zc = za > 0.0 ? za : (zb < 0.0 ? zb : 0.0);
            for (size_t i = 0; i < 24; i++) {
                double xi, wi;
                gsl_integration_glfixed_point(za, zb, i, &xi, &wi, t);
                s += wi * exp(zc * zc - xi * xi);
            }
            gsl_integration_glfixed_table_free(t);
            return log(s * 2.0 / sqrt(BKP_PI)) - zc * zc;
        }
        /* out of memory: midpoint rule, still finite */
        return log((zb - za) * 2.0 / sqrt(BKP_PI)) - zm * zm;
    }
    if (za >= 0.0) {
        double la = gsl_sf_log_erfc(za), lb = gsl_sf_log_erfc(zb);
        return la + log1p(-exp(lb - la));
    }
    if (zb <= 0.0) {
        double la = gsl_sf_log_erfc(-zb), lb = gsl_sf_log_erfc(-za);
        return la + log1p(-exp(lb - la));
    }
    return log(gsl_sf_erf(zb) + gsl_sf_erf(-za));
}

/* ln sum_{n=a}^{b} exp(-(n-n0)^2/(2w^2)).
 * Bound: the direct sum runs over at most BKP_GAUSS_DIRECT + 1 terms
 * (an integer counter, so that offsets beyond 2^53 cannot stall it); any
 * longer range of significant terms goes to the continuum branch, which is
 * O(BKP_EM_PMAX) whatever a, b, n0 and w are.  More than BKP_GAUSS_DIRECT
 * terms within e^-745 of the largest need w > 50 (on the peak the range is
 * 2 R = 77 w; beside it, w 745/|dc|), where the aliasing error is nil. */
#define BKP_GAUSS_DIRECT 4000.0
static void gauss_sum(double n0, double w, double a, double b, double *val, double *err)
{
    /* largest term: the integer of [a, b] nearest n0 */
    double nc = n0 <= a ? a : (n0 >= b ? b : floor(n0 + 0.5));
    if (nc > b)
        nc = b;
    double dc = (nc - n0) / w, gc = -0.5 * dc * dc;
    /* the terms within e^-745 of the largest: offsets j from nc with
     * (dc + j/w)^2 - dc^2 < 1490, i.e. w (-dc -+ S), S = sqrt(dc^2 + 1490);
     * the root on dc's side in the stable form 1490 w / (S + |dc|), which
     * stays right when dc is so large that S - |dc| cancels */
    double S = sqrt(dc * dc + 1490.0);
    double up = dc >= 0.0 ? 1490.0 * w / (S + dc) : w * (S - dc);
    double dn = dc <= 0.0 ? 1490.0 * w / (S - dc) : w * (S + dc);
    double R = w * S;
    double lo = fmax(a, floor(n0 - R)), hi = fmin(b, ceil(n0 + R));
    if (lo > nc)
        lo = nc;
    if (hi < nc)
        hi = nc;
    /* integer offsets j from nc, exact for any n0 (beyond 2^53 the modes
     * are not doubles, but their offsets are); their count decides */
    double off = nc - n0;
    double jlo = fmax(a - nc, floor(-dn)), jhi = fmin(b - nc, ceil(up));
    if (!(jhi - jlo > BKP_GAUSS_DIRECT)) {
        double s = 0.0, c = 0.0;
        long m = jhi >= jlo ? (long)(jhi - jlo) : -1; /* none: -inf */
        for (long i = 0; i <= m; i++) {
            double d = (off + (jlo + (double)i)) / w;
            bkp_neu(&s, &c, exp(-0.5 * d * d - gc));
        }
        *val = gc + log(s + c);
        *err = 4.0 * DBL_EPSILON * (1.0 + fabs(*val)) + 1e-300;
        return;
    }
    /* continuum over [lo, hi] (w >= 50 here) */
    double sq2w = 1.41421356237309504880 * w;
    double lI = log(w * sqrt(0.5 * BKP_PI)) + log_erf_diff((lo - n0) / sq2w, (hi - n0) / sq2w);
    double r = 0.0, rc = 0.0, last = 0.0;
    /* ends and EM corrections; f^(k)(x) = f(x) (-1)^k He_k(u) / w^k, u = (x - n0)/w */
    for (int end = 0; end < 2; end++) {
        double x = end ? hi : lo, sgn_end = end ? 1.0 : -1.0;
        double u = (x - n0) / w, lf = -0.5 * u * u - lI;
        bkp_neu(&r, &rc, 0.5 * exp(lf));
        double winv = 1.0 / w, wk = winv, Hkm1 = 1.0, Hk = u;
        for (int k = 1; k < 2 * BKP_EM_PMAX; k++) {
            if (k % 2 == 1) {
                double t = -bkp_em_coef[(k + 1) / 2] * sgn_end * Hk * wk * exp(lf);
                bkp_neu(&r, &rc, t);
                if (k == 2 * BKP_EM_PMAX - 1)
                    last += fabs(t);
            }
            double Hn = u * Hk - (double)k * Hkm1;
            Hkm1 = Hk;
            Hk = Hn;
            wk *= winv;
        }
    }
    *val = lI + log1p(r + rc);
    *err = 8.0 * DBL_EPSILON * (1.0 + fabs(lI)) + last;
}

enum bk_status bkp_log_partial_sum(const bkp_spec *s, double a, double b, double *val,
                                   double *err)
{
    switch (s->kind) {
    case BK_SPECTRUM_FLAT:
        *val = log(b - a + 1.0);
        *err = 2.0 * DBL_EPSILON * (1.0 + fabs(*val));
        return BK_OK;
    case BK_SPECTRUM_POWER: bkp_log_power_sum(-s->beta, a, b, val, err); return BK_OK;
    case BK_SPECTRUM_PEAKED: gauss_sum(s->n0, s->w, a, b, val, err); return BK_OK;
    }
    return BK_EINVAL;
}
