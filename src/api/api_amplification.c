/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api_amplification.c — /amplification: A(u) = exp[2 alpha u^2 (2 - u^2)]
 * (Eq. ampl-scalingform2) on a uniform grid of u = q/Q. */
#include <math.h>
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
        bk_amplification_curve(ap->alpha, ap->u_max, n, buf, buf + n, buf + 2 * n, &err);
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        free(buf);
        return;
    }
    bkp_set_real(o, o->body, "alpha", ap->alpha);
    bkp_set_array(o, o->body, "u", buf, n);
    bkp_set_array(o, o->body, "A", buf + n, n);
    bkp_set_array(o, o->body, "log_A", buf + 2 * n, n);
    free(buf);
}

static const bkp_column amp_cols[] = {{"u", "u = q/Q, wave number over Q = sqrt(Phi/(2 tau)) [1]"},
                                      {"A", "amplification factor A(u) [1]"},
                                      {"log_A", "natural logarithm of A [1]"},
                                      {NULL, NULL}};
const bkp_endpoint bkp_ep_amplification = {"amplification", sizeof(amp_params), amp_parse,
                                           amp_compute, amp_cols, NULL};
