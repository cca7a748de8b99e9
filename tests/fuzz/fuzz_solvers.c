/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_solvers — every solver entry point fed arbitrary doubles: the first
 * byte picks an endpoint, the rest is read as doubles (8 bytes each) that
 * fill its numeric parameters, written with %.17g (so NaN, inf, denormals,
 * 2^53 + 1 and 1e300 all reach the parser, and what passes it reaches the
 * solver).  Each input runs under the per-input deadline (BKF_DEADLINE via
 * the interrupt hook); a loop that does not poll it is a libFuzzer timeout.
 * This is the kind of target that finds item 1 of issue 11 (gauss_sum). */
#include <stdio.h>

#include "fuzz_common.h"

typedef struct {
    const char *ep, *fixed[3];
    const char *num[6];
} shape;

static const shape shapes[] = {
    {"alpha", {NULL}, {"beta", "tol", NULL}},
    {"alpha/curve", {NULL}, {"beta_min", "beta_max", "tol", NULL}},
    {"exponents", {NULL}, {"beta", NULL}},
    {"profile", {"type=II", NULL}, {"beta", "xi_max", "tol", NULL}},
    {"profile", {"type=I", NULL}, {"beta", "alpha_inf", "xi_max", "tol", NULL}},
    {"amplification", {NULL}, {"alpha", "u_max", NULL}},
    {"bulk", {"spectrum=flat", NULL}, {"n_max", "tau", "tol", NULL}},
    {"bulk", {"spectrum=power", NULL}, {"n_max", "beta", "tau", "tol", NULL}},
    {"bulk", {"spectrum=peaked", NULL}, {"n_max", "n0", "w", "tau", "tol", NULL}},
    {"modes", {"spectrum=peaked", NULL}, {"n_max", "n0", "w", "tau", "rel_min", NULL}},
    {"modes", {"spectrum=power", NULL}, {"n_max", "beta", "tau", NULL}},
    {"tension", {"spectrum=thermal", NULL}, {"lp", "L", "tau", "qmin", "qmax", NULL}},
    {"tension", {"spectrum=power", NULL}, {"beta", "Lambda", "L", "tau", NULL}},
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    bkf_init();
    if (size < 1)
        return 0;
    const shape *s = &shapes[data[0] % (sizeof shapes / sizeof shapes[0])];
    data++;
    size--;
    bk_query *q = bk_query_new();
    for (int i = 0; i < 3 && s->fixed[i]; i++)
        bk_query_add_word(q, s->fixed[i]);
    for (int i = 0; i < 6 && s->num[i] && size >= 8; i++) {
        double v;
        memcpy(&v, data, 8);
        data += 8;
        size -= 8;
        char val[40];
        snprintf(val, sizeof val, "%.17g", v);
        bk_query_add(q, s->num[i], val);
    }
    bk_response r;
    BKF_UNDER_DEADLINE(bk_api_handle(s->ep, q, &r));
    bkf_check(&r);
    bk_response_clear(&r);
    bk_query_free(q);
    return 0;
}
