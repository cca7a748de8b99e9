/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic_table.c — moments of a tabulated spectrum (adiabatic.h).
 *
 * eps0(q) is interpolated in log-log, ln eps0 = spline(ln q), with GSL's
 * monotone Steffen interpolation (gsl_interp_steffen; linear for two
 * points), and is zero outside [q_1, q_n].  Scale: eps_s = int eps0 (1 -
 * e^(-2 q^4 tau)) dq (the stored length released at zero tension, so C_0 =
 * -1 exactly) and e_s = dln eps_s/dtheta = 2 tau M_2/eps_s = C_2.
 *
 * Quadrature: composite Gauss-Legendre (gsl_integration_glfixed) in u = ln q,
 * panels split at the knots and no wider than 0.05 (the moment q^2k e^(-2
 * q^4 tau) has a relative width >= 1/sqrt(8k) in q), order 16; the same sums
 * with order 8 give the error estimate.  All moments come from one pass over
 * the nodes: C_k = sum_j w_j eps0_j e^(-x_j) (2 q~_j^2)^k / k! / eps_s with
 * the running product (no overflow for any k).
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_interp.h>

#include "adiabatic_private.h"

typedef struct {
    size_t n;
    double *u, *v; /* ln q, ln eps0 */
    gsl_interp *ip;
} table;

void bkp_adia_table_free(bkp_adia_model *m)
{
    table *t = m->tab;
    if (t == NULL)
        return;
    if (t->ip)
        gsl_interp_free(t->ip);
    free(t->u);
    free(t->v);
    free(t);
    m->tab = NULL;
}

enum bk_status bkp_adia_table_init(bkp_adia_model *m, bk_error *err)
{
    const bk_eps0 *sp = &m->sp;
    bkp_adia_table_free(m);
    table *t = calloc(1, sizeof *t);
    if (t == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    t->n = sp->n;
    t->u = malloc(sp->n * sizeof *t->u);
    t->v = malloc(sp->n * sizeof *t->v);
    t->ip = gsl_interp_alloc(sp->n >= 3 ? gsl_interp_steffen : gsl_interp_linear, sp->n);
    m->tab = t;
    if (t->u == NULL || t->v == NULL || t->ip == NULL) {
        bkp_adia_table_free(m);
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    }
    for (size_t i = 0; i < sp->n; i++) {
        t->u[i] = log(sp->q[i]);
        t->v[i] = log(sp->eps[i]);
    }
    if (gsl_interp_init(t->ip, t->u, t->v, sp->n) != GSL_SUCCESS) {
        bkp_adia_table_free(m);
        return bk_error_set(err, BK_EINVAL, "q", "the table could not be interpolated");
    }
    return BK_OK;
}

double bkp_adia_table_eval(const void *tab, double q)
{
    const table *t = tab;
    if (!(q > 0.0))
        return 0.0;
    double u = log(q);
    if (u < t->u[0] || u > t->u[t->n - 1])
        return 0.0;
    double v;
    if (gsl_interp_eval_e(t->ip, t->u, t->v, u, NULL, &v) != GSL_SUCCESS)
        return 0.0;
    return exp(v);
}

/* Sums over one quadrature rule; C[k] unnormalised (before / eps_s). */
static int table_sums(const bkp_adia_model *m, const table *t, size_t order, int K, double *C,
                      double *eps_s, double *eps_tot)
{
    gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(order);
    if (gl == NULL)
        return -1;
    double lt = log(m->tau);
    for (int k = 0; k <= K + 2; k++)
        C[k] = 0.0;
    double es = 0.0, et = 0.0;
    const double hmax = 0.05;
    for (size_t i = 0; i + 1 < t->n; i++) {
        double a = t->u[i], b = t->u[i + 1];
        int np = (int)ceil((b - a) / hmax);
        if (np < 1)
            np = 1;
        for (int p = 0; p < np; p++) {
            double lo = a + (b - a) * p / np, hi = a + (b - a) * (p + 1) / np;
            for (size_t j = 0; j < order; j++) {
                double u, w;
                gsl_integration_glfixed_point(lo, hi, j, &u, &w, gl);
                double v;
                if (gsl_interp_eval_e(t->ip, t->u, t->v, u, NULL, &v) != GSL_SUCCESS)
                    v = t->v[i];
                double we = w * exp(u + v); /* w eps0 dq/du */
                double lx = log(2.0) + 4.0 * u + lt;
                double x = lx > BKP_EXP_CAP ? INFINITY : exp(lx);
                et += we;
                es += -we * expm1(-x);
                if (x > BKP_EXP_UNDERFLOW)
                    continue;
                double z = 2.0 * exp(2.0 * u + 0.5 * lt) * m->rho; /* 2 q~^2 rho */
                double pr = we * exp(-x);
                for (int k = 1; k <= K + 2; k++) {
                    pr *= z / k;
                    C[k] += pr;
                    if (pr < 1e-300)
                        break;
                }
            }
        }
    }
    gsl_integration_glfixed_table_free(gl);
    *eps_s = es;
    *eps_tot = et;
    return 0;
}

enum bk_status bkp_adia_table_coeffs(bkp_adia_model *m, int K, bk_error *err)
{
    const table *t = m->tab;
    if (K > BKP_ADIA_KMAX)
        K = BKP_ADIA_KMAX;
    m->K = K;
    m->theta_free = 0;
    double *C2 = malloc((size_t)(K + 3) * sizeof *C2);
    if (C2 == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    double es1, et1, es2, et2;
    if (table_sums(m, t, 16, K, m->C, &es1, &et1) != 0 ||
        table_sums(m, t, 8, K, C2, &es2, &et2) != 0) {
        free(C2);
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    }
    if (!(es1 > 0.0) || !isfinite(es1)) {
        free(C2);
        return bk_error_set(err, BK_ERANGE, "tau",
                            "no stored length is released at tau = %g (every tabulated mode "
                            "is frozen, q_n^4 tau << 1): ask a later tau",
                            m->tau);
    }
    /* error: relative difference of the two rules (conservative: it is the
     * error of the lower order) */
    double r0 = fabs(es1 - es2) / es1 + 64.0 * DBL_EPSILON;
    m->Crel[0] = r0;
    for (int k = 1; k <= K + 2; k++)
        m->Crel[k] =
            r0 + (m->C[k] > 0.0 ? fabs(m->C[k] - C2[k]) / m->C[k] : 0.0) + 8.0 * DBL_EPSILON * k;
    free(C2);
    for (int k = 1; k <= K + 2; k++)
        m->C[k] /= es1;
    m->C[0] = -1.0;
    m->ln_eps_s = log(es1);
    m->e_s = m->C[2] / (m->rho * m->rho); /* C_2 */
    m->eps_total = et1;
    m->eps_total_finite = 1;
    return BK_OK;
}
