/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api_alpha.c — /alpha, /alpha/curve and /exponents (DESIGN 3). */
#include <math.h>
#include <stdlib.h>

#include "api_private.h"
#include "buckle/similarity.h"

static void put_exponents(bkp_out *o, json_t *obj, const bk_exponents *ex)
{
    if (!ex->has_power_laws) {
        json_object_set_new(obj, "exponents", json_null());
        return;
    }
    json_t *e = json_object();
    bkp_set_real(o, e, "tension", ex->tension);
    bkp_set_real(o, e, "boundary_layer", ex->boundary_layer);
    bkp_set_real(o, e, "end_to_end_short", ex->end_to_end_short);
    bkp_set_real(o, e, "end_to_end_long", ex->end_to_end_long);
    json_object_set_new(obj, "exponents", e);
}

/* ---- /alpha ------------------------------------------------------------ */
typedef struct {
    double beta, tol;
} alpha_params;

static int alpha_parse(bkp_args *a, void *p)
{
    alpha_params *ap = p;
    if (bkp_arg_double_req(a, "beta", &ap->beta) != 0)
        return -1;
    return bkp_arg_tol(a, &ap->tol);
}

static void alpha_compute(const void *p, bkp_out *o)
{
    const alpha_params *ap = p;
    bk_error err;
    bk_value al;
    bk_exponents ex;
    enum bk_status st = bk_similarity_alpha(ap->beta, ap->tol, &al, &err);
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        return;
    }
    if ((st = bk_similarity_exponents(ap->beta, &ex, &err)) != BK_OK) {
        bkp_out_fail(o, st, &err);
        return;
    }
    bkp_set_real(o, o->body, "beta", ap->beta);
    bkp_set_str(o, o->body, "regime", bk_regime_name(ex.regime));
    bkp_set_real(o, o->body, "alpha", al.val);
    bkp_set_real(o, o->body, "sqrt_alpha", sqrt(al.val));
    bkp_set_real(o, o->body, "psi_inf", 2.0 * sqrt(al.val));
    put_exponents(o, o->body, &ex);
    /* relative, like tol */
    bkp_set_accuracy(o, ap->tol, al.err / al.val);
}

static const bkp_param alpha_params_t[] = {{"beta", BKP_NUMBER, 1, NULL, 0, 0, 0, NULL,
                                            "exponent beta of the stored-length spectrum eps0(q) "
                                            "~ q^-beta; 1 < beta < 3 has an alpha_beta"},
                                           BKP_P_TOL,
                                           BKP_P_FORMAT_JSON,
                                           BKP_P_END};
const bkp_endpoint bkp_ep_alpha = {
    BKP_ENDPOINT_CODE("alpha", alpha),
    .summary =
        "similarity amplitude alpha_beta of the type II bulk tension phi = sqrt(alpha_beta/tau)",
    .example = "beta=2"};

/* ---- /alpha/curve ------------------------------------------------------ */
typedef struct {
    double beta_min, beta_max, tol;
    long n;
} curve_params;

static int curve_parse(bkp_args *a, void *p)
{
    curve_params *cp = p;
    if (bkp_arg_double(a, "beta_min", 1.01, &cp->beta_min) ||
        bkp_arg_double(a, "beta_max", 2.99, &cp->beta_max) ||
        bkp_arg_long(a, "n", 100, 1, BKP_MAX_LIST, &cp->n) || bkp_arg_tol(a, &cp->tol))
        return -1;
    if (!(cp->beta_min <= cp->beta_max))
        return bkp_arg_fail(a, "beta_max", "beta_max must be >= beta_min");
    if (cp->n > 1 && cp->beta_min == cp->beta_max)
        return bkp_arg_fail(a, "n", "beta_min = beta_max: ask n=1 or widen the range");
    return 0;
}

static void curve_compute(const void *p, bkp_out *o)
{
    const curve_params *cp = p;
    size_t n = (size_t)cp->n;
    double *buf = malloc(3 * n * sizeof *buf);
    if (buf == NULL) {
        bkp_out_fail(o, BK_ENOMEM, NULL);
        return;
    }
    double *b = buf, *al = buf + n, *sa = buf + 2 * n, emax = 0.0;
    for (size_t i = 0; i < n; i++) {
        b[i] = n == 1
                   ? cp->beta_min
                   : cp->beta_min + (cp->beta_max - cp->beta_min) * (double)i / (double)(n - 1);
        bk_error err;
        bk_value v;
        enum bk_status st = bk_interrupted()
                                ? bk_error_set(&err, BK_ECANCELED, "n", "interrupted")
                                : bk_similarity_alpha(b[i], cp->tol, &v, &err);
        if (st != BK_OK) {
            bkp_out_fail(o, st, &err);
            free(buf);
            return;
        }
        al[i] = v.val;
        sa[i] = sqrt(v.val);
        emax = fmax(emax, v.err / v.val);
    }
    bkp_set_array(o, o->body, "beta", b, n);
    bkp_set_array(o, o->body, "alpha", al, n);
    bkp_set_array(o, o->body, "sqrt_alpha", sa, n);
    bkp_set_accuracy(o, cp->tol, emax);
    free(buf);
}

BKP_COLUMNS(curve_cols, {"beta", "spectrum exponent beta [1]"},
            {"alpha", "similarity amplitude alpha_beta of phi = sqrt(alpha_beta/tau) [1]"},
            {"sqrt_alpha", "sqrt(alpha_beta) [1]"});
static const bkp_param curve_params_t[] = {
    {"beta_min", BKP_NUMBER, 0, "1.01", BKP_LO | BKP_XLO, 1.0, 0, NULL,
     "first beta of the grid, > 1"},
    {"beta_max", BKP_NUMBER, 0, "2.99", BKP_HI | BKP_XHI, 0, 3.0, NULL,
     "last beta of the grid, < 3 and >= beta_min"},
    {"n", BKP_INTEGER, 0, "100", BKP_LO | BKP_HI, 1, BKP_MAX_LIST, NULL,
     "grid points (beta_min = beta_max needs n = 1)"},
    BKP_P_TOL_CSV_END};
const bkp_endpoint bkp_ep_alpha_curve = {
    BKP_ENDPOINT_CSV("alpha/curve", curve),
    .summary = "alpha_beta and sqrt(alpha_beta) on a uniform grid of beta",
    .example = "beta_min=1.1 beta_max=2.9 n=5"};

/* ---- /exponents -------------------------------------------------------- */
static int exp_parse(bkp_args *a, void *p)
{
    return bkp_arg_double_req(a, "beta", (double *)p);
}

static void exp_compute(const void *p, bkp_out *o)
{
    double beta = *(const double *)p;
    bk_exponents ex;
    bk_error err;
    enum bk_status st = bk_similarity_exponents(beta, &ex, &err);
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        return;
    }
    bkp_set_real(o, o->body, "beta", beta);
    bkp_set_str(o, o->body, "regime", bk_regime_name(ex.regime));
    put_exponents(o, o->body, &ex);
}

static const bkp_param exp_params_t[] = {
    {"beta", BKP_NUMBER, 1, NULL, 0, 0, 0, NULL,
     "exponent beta of the stored-length spectrum eps0(q) ~ q^-beta"},
    BKP_P_FORMAT_JSON,
    BKP_P_END};
const bkp_endpoint bkp_ep_exponents = {
    .path = "exponents",
    .params_size = sizeof(double),
    .parse = exp_parse,
    .compute = exp_compute,
    .params = exp_params_t,
    .summary = "regime and scaling exponents for a spectrum exponent beta",
    .example = "beta=0.5"};
