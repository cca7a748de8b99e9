/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic_discrete.c — moments of a power-law spectrum carried by the
 * discrete modes of a rod of length L (adiabatic.h, BK_EPS0_FREE and
 * BK_EPS0_DISCRETE): the integral over q of the continuum is replaced by the
 * sum over modes q_n = x_n / L with weight dq = pi / L, where x_n are the
 * free rod's eigenvalues (cos x cosh x = 1) or the hinged n pi.
 *
 * Scaled (adiabatic_private.h): q~_n = x_n tau^(1/4)/L = (x_n/pi) D,
 * D = (pi/L) tau^(1/4), weight w_n = D q~_n^-beta = D^(1-beta) (x_n/pi)^-beta, and
 *     C_k = sum_n w_n e^(-2 q~_n^4) (2 q~_n^2)^k / k!            (k >= 1),
 *     C_0 = sum_n w_n expm1(-2 q~_n^4),
 * summed directly over the modes with 2 q~^4 <= 745 (above, e^(-2 q~^4)
 * underflows and a mode only adds -w_n to C_0, a power sum taken by
 * Euler-Maclaurin: x_n/pi = n + 1/2 exactly in double precision for the
 * free rod's n > 12).
 */
#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "adiabatic_private.h"
#include "sums.h"

/* beyond this n, x_n = (n + 1/2) pi to double precision */
#define FREE_EXACT_N 12

/* sum_{n=a}^{b} n^-beta for 1 <= a <= b, a and b a whole number apart or
 * b = inf (then beta > 1): the first 20 terms directly, the rest by
 * Euler-Maclaurin (sums.h; its terms fall below 1e-19 relative within
 * BKP_EM_PMAX from n = 21 on for beta < 5).  a need not be an integer:
 * sum_{n} (n + 1/2)^-beta is bkp_power_sum(beta, a + 1/2, b + 1/2). */
double bkp_power_sum(double beta, double a, double b)
{
    double s = 0.0;
    double n = a;
    for (; n <= b && n < a + 20.0; n += 1.0)
        s += pow(n, -beta);
    if (n > b)
        return s;
    /* sum_{n0}^{b} f(n) = I (1 + r), f = x^-beta, I = int_n0^b f */
    double I = bkp_power_integral(beta, n, b), last;
    double r = bkp_em_power_rel(-beta, n, b, log(I), &last);
    return s + I * (1.0 + r);
}

/* cos x - 1/cosh x: the free-free condition cos x cosh x = 1 without the
 * overflow of cosh, and its derivative */
static double ff_f(double x, void *p)
{
    (void)p;
    return cos(x) - 1.0 / cosh(x);
}

static double ff_df(double x, void *p)
{
    (void)p;
    return -sin(x) + tanh(x) / cosh(x);
}

static void ff_fdf(double x, void *p, double *f, double *df)
{
    *f = ff_f(x, p);
    *df = ff_df(x, p);
}

double bk_free_mode_x(double n)
{
    if (!(n >= 1.0) || !isfinite(n))
        return 0.0;
    n = floor(n);
    double x0 = (n + 0.5) * BKP_PI;
    if (n > FREE_EXACT_N)
        return x0;
    gsl_function_fdf fdf = {ff_f, ff_df, ff_fdf, NULL};
    gsl_root_fdfsolver *s = gsl_root_fdfsolver_alloc(gsl_root_fdfsolver_newton);
    if (s == NULL)
        return x0;
    gsl_root_fdfsolver_set(s, &fdf, x0);
    double x = x0, xp;
    int status = GSL_CONTINUE;
    for (int it = 0; it < 50 && status == GSL_CONTINUE; it++) {
        xp = x;
        if (gsl_root_fdfsolver_iterate(s) != GSL_SUCCESS)
            break;
        x = gsl_root_fdfsolver_root(s);
        status = gsl_root_test_delta(x, xp, 0.0, 2.0 * DBL_EPSILON);
    }
    gsl_root_fdfsolver_free(s);
    /* the root lies within 0.02 of (n + 1/2) pi; anything else is no root */
    return fabs(x - x0) < 0.05 ? x : x0;
}

double bkp_mode_x(enum bk_eps0_modes modes, double n)
{
    return modes == BK_EPS0_FREE ? bk_free_mode_x(n) : n * BKP_PI;
}

double bkp_mode_power_sum(enum bk_eps0_modes modes, double beta, double a, double b)
{
    if (modes != BK_EPS0_FREE)
        return bkp_power_sum(beta, a, b);
    double s = 0.0, n = a;
    for (; n <= b && n <= FREE_EXACT_N; n += 1.0)
        s += pow(bk_free_mode_x(n) / BKP_PI, -beta);
    if (n > b)
        return s;
    return s + bkp_power_sum(beta, n + 0.5, b + 0.5);
}

void bkp_mode_range(const bk_eps0 *sp, double L, double *nlo, double *nhi)
{
    /* x_n / pi lies in [n, n + 1/2 + 0.01]; the index guesses are corrected by
     * the exact x_n at the edges */
    double shift = sp->modes == BK_EPS0_FREE ? 0.5 : 0.0;
    *nlo = 1.0;
    *nhi = INFINITY;
    if (sp->qmin > 0.0) {
        double n = fmax(1.0, ceil(sp->qmin * L / BKP_PI - shift - 1e-9));
        /* a few corrections at most (the guess is within one mode); the
         * counter bounds them where n += 1 cannot move n (beyond 2^53) */
        for (int k = 0;
             k < 8 && n > 1.0 && bkp_mode_x(sp->modes, n - 1.0) >= sp->qmin * L * (1.0 - 1e-12);
             k++)
            n -= 1.0;
        for (int k = 0; k < 8 && bkp_mode_x(sp->modes, n) < sp->qmin * L * (1.0 - 1e-12); k++)
            n += 1.0;
        *nlo = n;
    }
    if (sp->qmax > 0.0) {
        double n = floor(sp->qmax * L / BKP_PI - shift + 1e-9);
        for (int k = 0;
             k < 8 && n >= 1.0 && bkp_mode_x(sp->modes, n) > sp->qmax * L * (1.0 + 1e-12); k++)
            n -= 1.0;
        for (int k = 0; k < 8 && bkp_mode_x(sp->modes, n + 1.0) <= sp->qmax * L * (1.0 + 1e-12);
             k++)
            n += 1.0;
        *nhi = n;
    }
}

enum bk_status bkp_adia_discrete_coeffs(bkp_adia_model *m, int K, bk_error *err)
{
    const bk_eps0 *sp = &m->sp;
    double beta = sp->beta, lt = log(m->tau);
    m->ln_eps_s = (1.0 - beta) * log(sp->Lambda) + 0.25 * (beta - 1.0) * lt;
    m->e_s = 0.25 * (beta - 1.0);
    m->theta_free = 0;
    if (K > BKP_ADIA_KMAX)
        K = BKP_ADIA_KMAX;
    m->K = K;
    double lD = log(BKP_PI / m->L) + 0.25 * lt; /* ln D */
    double nlo, nhi;
    bkp_mode_range(sp, m->L, &nlo, &nhi);
    if (!(nhi >= nlo))
        return bk_error_set(err, BK_EINVAL, "qmax",
                            "no mode of the rod lies within [qmin, qmax]");
    /* modes with 2 q~^4 <= 745: x_n/pi <= BKP_QT_MAX / D */
    double ncut = floor(exp(log(BKP_QT_MAX) - lD));
    double nmom = fmin(nhi, ncut);
    if (nmom - nlo > BK_ADIABATIC_MODES_MAX)
        return bk_error_set(err, BK_EDOM, "modes",
                            "%.3g live modes: the sum over discrete modes would be too long and "
                            "the discreteness is negligible there; ask the continuum of modes",
                            nmom - nlo);
    for (int k = 0; k <= K + 2; k++)
        m->C[k] = 0.0;
    double lw0 = (1.0 - beta) * lD; /* ln D^(1-beta) */
    double c0 = 0.0, a0 = 0.0;
    for (double n = nlo; n <= nmom; n += 1.0) {
        double ln_n = log(bkp_mode_x(sp->modes, n) / BKP_PI);
        double lq = lD + ln_n; /* ln q~_n */
        double q2 = exp(2.0 * lq);
        double x = 2.0 * q2 * q2;
        double w = exp(lw0 - beta * ln_n);
        double t = w * expm1(-x);
        c0 += t;
        a0 += fabs(t);
        double p = w * exp(-x), z = 2.0 * q2 * m->rho;
        for (int k = 1; k <= K + 2; k++) {
            p *= z / k;
            m->C[k] += p;
            if (p < 1e-300)
                break;
        }
    }
    if (nhi > nmom) {
        double tail = exp(lw0) * bkp_mode_power_sum(sp->modes, beta, fmax(nmom + 1.0, nlo), nhi);
        c0 -= tail;
        a0 += tail;
    }
    if (!(c0 < 0.0) || !isfinite(c0))
        return bk_error_set(err, BK_ERANGE, "tau",
                            "no stored length is released (C_0 = %g): every mode is frozen; "
                            "ask a later tau",
                            c0);
    m->C[0] = c0;
    m->Crel[0] = 8.0 * DBL_EPSILON * (1.0 + a0 / fabs(c0));
    for (int k = 1; k <= K + 2; k++)
        m->Crel[k] = 8.0 * DBL_EPSILON * (1.0 + k);
    return BK_OK;
}
