/* adiabatic_discrete.c — moments of a power-law spectrum carried by the
 * discrete modes q_n = n pi / L of a rod of length L (adiabatic.h,
 * BK_EPS0_DISCRETE): the integral over q of the continuum is replaced by
 * the sum over modes with weight dq = pi / L.
 *
 * Scaled (adiabatic_private.h): q~_n = n D, D = (pi/L) tau^(1/4), weight
 * w_n = D q~_n^-beta = D^(1-beta) n^-beta, and
 *     C_k = sum_n w_n e^(-2 q~_n^4) (2 q~_n^2)^k / k!            (k >= 1),
 *     C_0 = sum_n w_n expm1(-2 q~_n^4),
 * summed directly over the modes with 2 q~^4 <= 745 (above, e^(-2 q~^4)
 * underflows and a mode only adds -w_n to C_0, a power sum taken by
 * Euler-Maclaurin).
 */
#include <float.h>
#include <math.h>

#include "adiabatic_private.h"

/* sum_{n=a}^{b} n^-beta for integers 1 <= a <= b (b = inf needs beta > 1):
 * the first 20 terms directly, the rest by Euler-Maclaurin with four
 * Bernoulli terms (error below 1e-16 relative from n = 21 on). */
double bkp_power_sum(double beta, double a, double b)
{
    double s = 0.0;
    double n = a;
    for (; n <= b && n < a + 20.0; n += 1.0)
        s += pow(n, -beta);
    if (n > b)
        return s;
    /* sum_{n0}^{b} f(n), f = x^-beta */
    double n0 = n;
    double I = bkp_power_integral(beta, n0, b);
    double f0 = pow(n0, -beta);
    double fb = isfinite(b) ? pow(b, -beta) : 0.0;
    /* odd derivatives f^(2j-1)(x) = -beta(beta+1)...(beta+2j-2) x^(-beta-2j+1) */
    static const double B[4] = {1.0 / 6.0, -1.0 / 30.0, 1.0 / 42.0, -1.0 / 30.0};
    double corr = 0.0, c = 1.0, fact = 1.0;
    for (int j = 1; j <= 4; j++) {
        /* c = beta (beta+1) ... (beta + 2j - 2) */
        if (j == 1)
            c = beta;
        else
            c *= (beta + 2.0 * j - 3.0) * (beta + 2.0 * j - 2.0);
        fact *= (2.0 * j - 1.0) * (2.0 * j); /* (2j)! */
        double d0 = -c * pow(n0, -beta - 2.0 * j + 1.0);
        double db = isfinite(b) ? -c * pow(b, -beta - 2.0 * j + 1.0) : 0.0;
        corr += B[j - 1] / fact * (db - d0);
    }
    return s + I + 0.5 * (f0 + fb) + corr;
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
    double nlo = 1.0, nhi = INFINITY;
    if (sp->qmin > 0.0)
        nlo = fmax(1.0, ceil(sp->qmin * m->L / BKP_PI - 1e-9));
    if (sp->qmax > 0.0)
        nhi = floor(sp->qmax * m->L / BKP_PI + 1e-9);
    if (!(nhi >= nlo))
        return bk_error_set(err, BK_EINVAL, "qmax",
                            "no mode q_n = n pi/L lies within [qmin, qmax]");
    /* modes with 2 q~^4 <= 745: q~ <= 4.3936 */
    double ncut = floor(exp(log(4.3936) - lD));
    double nmom = fmin(nhi, ncut);
    if (nmom - nlo > BKP_ADIA_MODES_MAX)
        return bk_error_set(err, BK_EDOM, "modes",
                            "%.3g live modes: the sum over discrete modes would be too long and "
                            "the discreteness is negligible there; ask modes=continuum",
                            nmom - nlo);
    for (int k = 0; k <= K + 2; k++)
        m->C[k] = 0.0;
    double lw0 = (1.0 - beta) * lD; /* ln D^(1-beta) */
    double c0 = 0.0, a0 = 0.0;
    for (double n = nlo; n <= nmom; n += 1.0) {
        double lq = lD + log(n);          /* ln q~_n */
        double q2 = exp(2.0 * lq);
        double x = 2.0 * q2 * q2;
        double w = exp(lw0 - beta * log(n));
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
        double tail = exp(lw0) * bkp_power_sum(beta, fmax(nmom + 1.0, nlo), nhi);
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
