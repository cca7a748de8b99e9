/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api_amplification.c — /amplification: A(u) = exp[2 alpha u^2 (2 - u^2)]
 * (Eq. ampl-scalingform2) on a uniform grid of u = q/Q. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "api_private.h"
#include "buckle/amplification.h"

typedef struct {
    double alpha, u_max;
    long n;
} amp_params;

static int amp_parse(bkp_args *a, void *p)
{
    amp_params *ap = p;
    if (bkp_arg_double_req(a, "alpha", &ap->alpha) ||
        bkp_arg_double(a, "u_max", 2.0, &ap->u_max) ||
        bkp_arg_long(a, "n", 201, 2, BKP_MAX_GRID, &ap->n))
        return -1;
    if (!(ap->alpha >= 0.0))
        return bkp_arg_fail(a, "alpha", "alpha must be >= 0");
    if (!(ap->u_max > 0.0))
        return bkp_arg_fail(a, "u_max", "u_max must be > 0");
    return 0;
}

/* A = exp(log A) overflows a double where log A > ln DBL_MAX; log A peaks
 * at 2 alpha (u = 1) and first reaches ln DBL_MAX at u1^2 = 1 - sqrt(1 - c),
 * = c/(1 + sqrt(1 - c)),
 * c = ln DBL_MAX/(2 alpha).  The grid is computed as log A (which the
 * library gives for any alpha) and refused only if it reaches u1, with
 * advice this endpoint can follow: a smaller u_max or alpha. */
static int amp_overflow(bkp_out *o, const amp_params *ap, const double *logA, size_t n)
{
    const double lmax = log(DBL_MAX);
    for (size_t i = 0; i < n; i++)
        if (logA[i] > lmax) {
            double c = lmax / (2.0 * ap->alpha); /* < 1 here; u1^2 without cancellation */
            double u1 = sqrt(c / (1.0 + sqrt(fmax(0.0, 1.0 - c))));
            snprintf(o->detail, sizeof o->detail,
                     "A = exp(log A) overflows a double from u = %.6g on (log A > %.6g); ask "
                     "u_max < %.6g, or alpha <= %.6g for the whole grid",
                     u1, lmax, u1, 0.5 * lmax);
            o->status = 422;
            o->slug = "out-of-range";
            o->title = "Result out of range";
            snprintf(o->param, sizeof o->param, "%s", "u_max");
            return -1;
        }
    return 0;
}

static void amp_compute(const void *p, bkp_out *o)
{
    const amp_params *ap = p;
    size_t n = (size_t)ap->n;
    double *buf = malloc(3 * n * sizeof *buf);
    if (buf == NULL) {
        bkp_out_fail(o, BK_ENOMEM, NULL);
        return;
    }
    bk_error err;
    enum bk_status st =
        bk_amplification_curve(ap->alpha, ap->u_max, n, buf, NULL, buf + 2 * n, &err);
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        free(buf);
        return;
    }
    if (amp_overflow(o, ap, buf + 2 * n, n) != 0) {
        free(buf);
        return;
    }
    for (size_t i = 0; i < n; i++)
        buf[n + i] = exp(buf[2 * n + i]); /* underflows to 0 for large u: fine */
    bkp_set_real(o, o->body, "alpha", ap->alpha);
    bkp_set_array(o, o->body, "u", buf, n);
    bkp_set_array(o, o->body, "A", buf + n, n);
    bkp_set_array(o, o->body, "log_A", buf + 2 * n, n);
    free(buf);
}

BKP_COLUMNS(amp_cols, {"u", "u = q/Q, wave number over Q = sqrt(Phi/(2 tau)) [1]"},
            {"A", "amplification factor A(u) [1]"}, {"log_A", "natural logarithm of A [1]"});
static const bkp_param amp_params_t[] = {
    {"alpha", BKP_NUMBER, 1, NULL, BKP_LO, 0.0, 0, NULL, "alpha = tau Q^4 >= 0"},
    {"u_max", BKP_NUMBER, 0, "2", BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "end of the uniform grid 0 ... u_max of u = q/Q, > 0"},
    {"n", BKP_INTEGER, 0, "201", BKP_LO | BKP_HI, 2, BKP_MAX_GRID, NULL, "grid points"},
    BKP_P_FORMAT_ARRAY,
    BKP_P_END};
const bkp_endpoint bkp_ep_amplification = {
    BKP_ENDPOINT_CSV("amplification", amp),
    .summary = "amplification factor A(u) = exp[2 alpha u^2 (2 - u^2)] on a grid of u = q/Q",
    .example = "alpha=0.5 u_max=1.5 n=4"};
