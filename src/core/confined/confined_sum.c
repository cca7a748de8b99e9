/* SPDX-License-Identifier: GPL-3.0-or-later */
/* confined_sum.c — the live modes summed term by term, in log space.
 *
 * Each term is e^(g(n) - m) with g(n) = ell(n) + n^2 (C - A4 (n^2 - 1))
 * (the product form keeps Phi - pi^2 tau separate from pi^2 tau, so that
 * tau = 1e300 loses nothing) and m an upper bound of g on the window, so
 * nothing overflows.  The moments r^k, r = (n / xs)^2, k = -1..3, share the
 * exponential.  Summation: blocks of 32 terms, the block sums added with
 * Neumaier's compensation (relative error ~ 2 eps for positive terms).
 * In the linear form (chosen when tau is so small that the modes barely
 * change) each term is w (1 + expm1(a)) with w = e^ell cached: one
 * transcendental per term as well, and the residual terms w expm1(a),
 * which cancel, are summed the same way. */
#include <math.h>
#include <string.h>

#include "confined_private.h"

void bkp_sums_zero(bkp_sums *S)
{
    memset(S, 0, sizeof *S);
}

double bkp_sums_get(const bkp_sums *S, int k)
{
    return S->U[k] + S->Uc[k];
}

#define BLOCK 32

void bkp_direct_sum(const bkp_expo *e, double a, double b, int full, bkp_sums *S)
{
    const double C = e->C, A4 = e->A4, m = e->m, ix2 = e->inv_xs2;
    const int flat = e->s->kind == BK_SPECTRUM_FLAT;
    const double ellf = -e->s->log_s0, wf = exp(-e->s->log_s0);
    double n = a;
    while (n <= b) {
        double top = fmin(b, n + (BLOCK - 1));
        double u0 = 0.0, u1 = 0.0, um = 0.0, u2 = 0.0, u3 = 0.0, v = 0.0, vabs = 0.0;
        for (; n <= top; n += 1.0) {
            double x2 = n * n;
            double av = x2 * (C - A4 * (x2 - 1.0));
            double t;
            if (e->linear) {
                /* one transcendental: e^ell is cached, t = w (1 + expm1(a)) */
                double w =
                    flat ? wf : (n <= e->ncache ? e->wcache[(size_t)n - 1] : exp(bkp_ell(e, n)));
                double h = w * expm1(av);
                t = w + h;
                v += h;
                vabs += fabs(h);
            } else {
                double l = flat ? ellf : bkp_ell(e, n);
                t = exp(l + av - m);
            }
            double r = x2 * ix2;
            u0 += t;
            u1 += t * r;
            if (full) {
                um += t / r;
                double t2 = t * r * r;
                u2 += t2;
                u3 += t2 * r;
            }
        }
        bkp_neu(&S->U[BKP_M(0)], &S->Uc[BKP_M(0)], u0);
        bkp_neu(&S->U[BKP_M(1)], &S->Uc[BKP_M(1)], u1);
        if (full) {
            bkp_neu(&S->U[BKP_M(-1)], &S->Uc[BKP_M(-1)], um);
            bkp_neu(&S->U[BKP_M(2)], &S->Uc[BKP_M(2)], u2);
            bkp_neu(&S->U[BKP_M(3)], &S->Uc[BKP_M(3)], u3);
        }
        if (e->linear) {
            bkp_neu(&S->V, &S->Vc, v);
            S->absU0 += vabs;
        }
    }
    S->exps += (size_t)(b - a + 1.0);
}
