/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sums.c — the Euler-Maclaurin power sum (sums.h). */
#include "sums.h"

/* B_2k/(2k)! to 20 digits */
const double bkp_em_coef[BKP_EM_PMAX + 1] = {
    0.0,
    8.3333333333333333333e-02,
    -1.3888888888888888889e-03,
    3.3068783068783068783e-05,
    -8.2671957671957671958e-07,
    2.0876756987868098979e-08,
    -5.2841901386874931848e-10,
    1.3382536530684678833e-11,
    -3.3896802963225828668e-13,
    8.5860620562778445641e-15,
    -2.1748686985580618730e-16,
};

double bkp_em_power_rel(double p, double A, double B, double lI, double *last_term)
{
    double lA = log(A), lB = log(B);
    /* ends, relative to the integral */
    double r = 0.5 * (exp(p * lA - lI) + exp(p * lB - lI)), rc = 0.0;
    /* f^(j)(x) = ff_j x^(p-j); carry ln|ff_j| and its sign */
    double lff = 0.0, sgn = 1.0, last = 0.0;
    int j = 0;
    for (int k = 1; k <= BKP_EM_PMAX; k++) {
        /* advance to j = 2k - 1 */
        int dead = 0;
        while (j < 2 * k - 1) {
            double f = p - (double)j;
            if (f == 0.0) {
                dead = 1; /* integer p >= 0: all higher derivatives vanish */
                break;
            }
            lff += log(fabs(f));
            if (f < 0.0)
                sgn = -sgn;
            j++;
        }
        if (dead) {
            last = 0.0;
            break;
        }
        double tB = exp(lff + (p - (double)j) * lB - lI);
        double tA = exp(lff + (p - (double)j) * lA - lI);
        double t = bkp_em_coef[k] * sgn * (tB - tA);
        bkp_neu(&r, &rc, t);
        last = fabs(t);
        if (last < 1e-19 * (1.0 + fabs(r)))
            break;
    }
    *last_term = last;
    return r + rc;
}
