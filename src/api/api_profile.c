/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api_profile.c — /profile: type I and type II boundary layers (DESIGN 3). */
#include <math.h>
#include <stdlib.h>

#include "api_private.h"
#include "buckle/boundary.h"

static const char *const profile_types[] = {"I", "II", NULL};

typedef struct {
    int type; /* 0: I, 1: II */
    double beta, alpha_inf, tol;
    const double *xi;
    size_t n;
} profile_params;

static int profile_parse(bkp_args *a, void *p)
{
    profile_params *pp = p;
    if (bkp_arg_enum(a, "type", profile_types, -1, &pp->type) ||
        bkp_arg_double_req(a, "beta", &pp->beta))
        return -1;
    if (pp->type == 0 && bkp_arg_double_req(a, "alpha_inf", &pp->alpha_inf))
        return -1;
    if (pp->type == 1 && bkp_arg_present(a, "alpha_inf"))
        return bkp_arg_fail(a, "alpha_inf",
                            "alpha_inf belongs to the type I profile; type II takes beta only");
    if (bkp_arg_tol(a, &pp->tol))
        return -1;
    double *list;
    int r = bkp_arg_list(a, "xi", &list, &pp->n);
    if (r < 0)
        return -1;
    if (r == 0) {
        if (bkp_arg_present(a, "xi_max") || bkp_arg_present(a, "n"))
            return bkp_arg_fail(a, "xi", "give either xi=a,b,c or xi_max= and n=, not both");
        for (size_t i = 0; i < pp->n; i++)
            if (list[i] < 0.0)
                return bkp_arg_fail(a, "xi", "xi must be >= 0 (item %zu is %g)", i + 1, list[i]);
        pp->xi = list;
        return 0;
    }
    double xi_max;
    long n;
    if (bkp_arg_double(a, "xi_max", 10.0, &xi_max) ||
        bkp_arg_long(a, "n", 201, 2, BKP_MAX_GRID, &n))
        return -1;
    if (!(xi_max > 0.0))
        return bkp_arg_fail(a, "xi_max", "xi_max must be > 0");
    double *g = bkp_args_alloc(a, (size_t)n * sizeof *g);
    if (g == NULL)
        return bkp_arg_fail(a, "n", "out of memory for n = %ld points", n);
    for (long i = 0; i < n; i++)
        g[i] = xi_max * (double)i / (double)(n - 1);
    pp->xi = g;
    pp->n = (size_t)n;
    return 0;
}

static void profile_compute(const void *p, bkp_out *o)
{
    const profile_params *pp = p;
    size_t n = pp->n;
    double *buf = malloc(4 * n * sizeof *buf);
    if (buf == NULL) {
        bkp_out_fail(o, BK_ENOMEM, NULL);
        return;
    }
    double *psi = buf, *dpsi = buf + n, *chi = buf + 2 * n, *sachi = buf + 3 * n;
    bk_profile_info info;
    bk_error err;
    enum bk_status st = pp->type == 1 ? bk_boundary_type2(pp->beta, pp->xi, n, pp->tol, psi, dpsi,
                                                          chi, &info, &err)
                                      : bk_boundary_type1(pp->beta, pp->alpha_inf, pp->xi, n,
                                                          pp->tol, psi, dpsi, chi, &info, &err);
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        free(buf);
        return;
    }
    json_t *b = o->body;
    bkp_set_str(o, b, "type", pp->type == 1 ? "II" : "I");
    bkp_set_real(o, b, "beta", pp->beta);
    if (pp->type == 1) {
        bkp_set_real(o, b, "alpha", info.alpha);
        bkp_set_real(o, b, "sqrt_alpha", sqrt(info.alpha));
        bkp_set_real(o, b, "psi_inf", info.psi_inf);
        bkp_set_real(o, b, "delta", info.delta);
    } else {
        bkp_set_real(o, b, "alpha_inf", pp->alpha_inf);
        bkp_set_real(o, b, "alpha_c", info.alpha_c);
    }
    bkp_set_real(o, b, "psi_prime_0", info.psi_prime_0);
    bkp_set_array(o, b, "xi", pp->xi, n);
    bkp_set_array(o, b, "psi", psi, n);
    bkp_set_array(o, b, "psi_prime", dpsi, n);
    bkp_set_array(o, b, "chi", chi, n);
    if (pp->type == 1) {
        double sa = sqrt(info.alpha);
        for (size_t i = 0; i < n; i++)
            sachi[i] = sa * chi[i];
        bkp_set_array(o, b, "sqrt_alpha_chi", sachi, n);
    }
    /* as tol: chi absolute, psi relative to psi_inf */
    bkp_set_accuracy(o, pp->tol, fmax(info.err_chi, info.err_psi / info.psi_inf));
    free(buf);
}

/* CSV columns: sqrt_alpha_chi exists for type II only. */
BKP_COLUMNS(profile_cols, {"xi", "boundary-layer coordinate xi = s/lambda [1]"},
            {"psi", "scaled integrated tension psi(xi) [1]"}, {"psi_prime", "d psi / d xi [1]"},
            {"chi", "scaled stored length chi(xi) [1]"},
            {"sqrt_alpha_chi", "sqrt(alpha_beta) chi (type II) [1]"});
static const bkp_param profile_params_t[] = {
    {"type", BKP_ENUM, 1, NULL, 0, 0, 0, profile_types, "boundary-layer type"},
    {"beta", BKP_NUMBER, 1, NULL, 0, 0, 0, NULL,
     "exponent beta of eps0(q) ~ q^-beta (type II: 1 < beta < 3)"},
    {"alpha_inf", BKP_NUMBER, 0, NULL, 0, 0, 0, NULL,
     "bulk parameter alpha_inf = Phi_inf^2/(4 tau); required for type I, refused for type II"},
    BKP_P_TOL,
    {"xi", BKP_LIST, 0, NULL, BKP_LO, 0.0, 0, NULL,
     "list of xi >= 0 (1 to 10000 values; xi=a,b or xi=a&xi=b); instead of xi_max and n"},
    {"xi_max", BKP_NUMBER, 0, "10", BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "end of the uniform grid 0 ... xi_max (without xi)"},
    {"n", BKP_INTEGER, 0, "201", BKP_LO | BKP_HI, 2, BKP_MAX_GRID, NULL,
     "points of the uniform grid (without xi)"},
    BKP_P_FORMAT_ARRAY,
    BKP_P_END};
const bkp_endpoint bkp_ep_profile = {
    BKP_ENDPOINT_CSV("profile", profile),
    .summary = "boundary-layer profile psi(xi), chi(xi) of type I or type II",
    .example = "type=II beta=2 xi=0.5,1,2"};
