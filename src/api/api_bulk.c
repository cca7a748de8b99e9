/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api_bulk.c — /bulk (tension history of the confined rod) and /modes (its
 * mode spectrum at one tau), DESIGN 1.2 and 3; libbuckle: buckle/confined.h.
 *
 *   /bulk?spectrum=flat|power|peaked&n_max=&[beta=]|[n0=&w=]
 *         &tau=a,b,c | tau_min=&tau_max=&n= &tol=
 *     -> spectrum{}, tau[], Phi[], tension[], tension_over_phi1[], Q[], alpha[],
 *        w2[], dominant_mode[], method[], accuracy{tol, error_estimate}
 *   /modes?<spectrum>&tau=&[rel_min=]&[max_rows=]&tol=
 *     -> spectrum{}, tau, Phi, tension_over_phi1, dominant_mode, carrying,
 *        stride, mode_number[], q[], eps[], eps0[], log_A[], accuracy{}
 * (docs/API.md "Names": phi is "tension", the cutoff N is "n_max", so that
 * no two names differ by case only.)
 *
 * dominant_mode: a JSON integer up to 2^53; above, where a double cannot
 * hold every integer, the nearest double as a JSON real (JSON integers stop
 * at 2^63 anyway).  The same rule for mode_number[] of /modes.
 * accuracy.error_estimate: the largest relative error estimate over the
 * points and over Phi, phi, Q, alpha, w2. */
#include <math.h>
#include <stdlib.h>

#include "api_private.h"
#include "buckle/confined.h"

/* ---- spectrum parameters, shared -------------------------------------- */
static const char *const spectrum_kinds[] = {"flat", "power", "peaked", NULL};
#define SPECTRUM_ROWS                                                                             \
    {"spectrum",                                                                                  \
     BKP_ENUM,                                                                                    \
     1,                                                                                           \
     NULL,                                                                                        \
     0,                                                                                           \
     0,                                                                                           \
     0,                                                                                           \
     spectrum_kinds,                                                                              \
     "shape of the initial stored-length spectrum eps0_n"},                                       \
        {"n_max",                                                                                 \
         BKP_NUMBER,                                                                              \
         1,                                                                                       \
         NULL,                                                                                    \
         BKP_LO | BKP_HI,                                                                         \
         1.0,                                                                                     \
         1e300,                                                                                   \
         NULL,                                                                                    \
         "the highest mode number N (the paper's N): modes n = 1 ... floor(N)"},                  \
        {"beta",                                                                                  \
         BKP_NUMBER,                                                                              \
         0,                                                                                       \
         NULL,                                                                                    \
         0,                                                                                       \
         0,                                                                                       \
         0,                                                                                       \
         NULL,                                                                                    \
         "exponent of spectrum=power, eps0_n ~ n^-beta (required there, refused otherwise)"},     \
        {"n0", BKP_NUMBER, 0,                                                                     \
         NULL, 0,          0,                                                                     \
         0,    NULL,       "centre mode of spectrum=peaked (required there, refused otherwise)"}, \
    {                                                                                             \
        "w", BKP_NUMBER, 0, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL,                                 \
            "width of spectrum=peaked, > 0 (required there, refused otherwise)"                   \
    }

static int spectrum_parse(bkp_args *a, bk_spectrum *sp)
{
    int kind;
    if (bkp_arg_enum(a, "spectrum", spectrum_kinds, -1, &kind) ||
        bkp_arg_double_req(a, "n_max", &sp->N))
        return -1;
    sp->kind = (enum bk_spectrum_kind)kind;
    if (kind == BK_SPECTRUM_POWER) {
        if (bkp_arg_double_req(a, "beta", &sp->beta))
            return -1;
    } else if (bkp_arg_present(a, "beta")) {
        return bkp_arg_fail(a, "beta", "beta belongs to spectrum=power");
    }
    if (kind == BK_SPECTRUM_PEAKED) {
        if (bkp_arg_double_req(a, "n0", &sp->n0) || bkp_arg_double_req(a, "w", &sp->w))
            return -1;
    } else {
        if (bkp_arg_present(a, "n0"))
            return bkp_arg_fail(a, "n0", "n0 belongs to spectrum=peaked");
        if (bkp_arg_present(a, "w"))
            return bkp_arg_fail(a, "w", "w belongs to spectrum=peaked");
    }
    return 0;
}

static void put_index(json_t *arr, double n)
{
    if (n <= BK_CONFINED_EXACT_INDEX)
        json_array_append_new(arr, json_integer((json_int_t)n));
    else
        json_array_append_new(arr, json_real(n));
}

static void put_spectrum(bkp_out *o, const bk_confined *c)
{
    const bk_spectrum *sp = bk_confined_spectrum(c);
    json_t *s = json_object();
    bkp_set_str(o, s, "kind", bk_spectrum_name(sp->kind));
    bkp_set_real(o, s, "n_max", sp->N);
    double M = bk_confined_mode_count(c);
    if (M <= BK_CONFINED_EXACT_INDEX)
        bkp_set_int(o, s, "mode_count", (long long)M);
    else
        bkp_set_real(o, s, "mode_count", M);
    if (sp->kind == BK_SPECTRUM_POWER)
        bkp_set_real(o, s, "beta", sp->beta);
    if (sp->kind == BK_SPECTRUM_PEAKED) {
        bkp_set_real(o, s, "n0", sp->n0);
        bkp_set_real(o, s, "w", sp->w);
    }
    bkp_set_str(o, s, "eps0",
                sp->kind == BK_SPECTRUM_FLAT    ? "1"
                : sp->kind == BK_SPECTRUM_POWER ? "n^-beta"
                                                : "exp(-(n-n0)^2/(2 w^2))");
    bkp_set_str(o, s, "normalisation",
                "eps0_n / sum_m eps0_m (results do not depend on the scale)");
    bkp_set_real(o, s, "log_total", bk_confined_log_total(c));
    json_object_set_new(o->body, "spectrum", s);
}

static const char *method_name(unsigned m)
{
    switch (m & (BK_CONFINED_DIRECT | BK_CONFINED_CONTINUUM)) {
    case BK_CONFINED_DIRECT: return m & BK_CONFINED_LINEAR ? "direct,linear" : "direct";
    case BK_CONFINED_CONTINUUM: return m & BK_CONFINED_LINEAR ? "continuum,linear" : "continuum";
    default: return m & BK_CONFINED_LINEAR ? "direct+continuum,linear" : "direct+continuum";
    }
}

/* What the endpoints of a confined rod share: their spectrum's parameters
 * named on the wire as the request names them. */
static const char *const spectrum_names[] = {"N", "n_max", NULL};
#define CONFINED_ENDPOINT(path, x) BKP_ENDPOINT_CSV(path, x), .wire_names = spectrum_names

/* ---- /bulk --------------------------------------------------------------- */
typedef struct {
    bk_spectrum sp;
    const double *tau;
    size_t n;
    double tol;
} bulk_params;

static int bulk_parse(bkp_args *a, void *p)
{
    bulk_params *bp = p;
    if (spectrum_parse(a, &bp->sp) || bkp_arg_tol(a, &bp->tol))
        return -1;
    double *list;
    int r = bkp_arg_list(a, "tau", &list, &bp->n);
    if (r < 0)
        return -1;
    if (r == 0) {
        if (bkp_arg_present(a, "tau_min") || bkp_arg_present(a, "tau_max") ||
            bkp_arg_present(a, "n"))
            return bkp_arg_fail(a, "tau",
                                "give either tau=a,b,c or tau_min=, tau_max= and n=, "
                                "not both");
        for (size_t i = 0; i < bp->n; i++)
            if (!(list[i] > 0.0))
                return bkp_arg_fail(a, "tau", "tau must be > 0 (item %zu is %g)", i + 1, list[i]);
        bp->tau = list;
        return 0;
    }
    double lo, hi;
    long n;
    if (bkp_arg_double(a, "tau_min", 1e-12, &lo) || bkp_arg_double(a, "tau_max", 1e3, &hi) ||
        bkp_arg_long(a, "n", 200, 1, BKP_MAX_GRID, &n))
        return -1;
    if (!(lo > 0.0))
        return bkp_arg_fail(a, "tau_min", "tau_min must be > 0");
    if (!(hi >= lo))
        return bkp_arg_fail(a, "tau_max", "tau_max must be >= tau_min");
    if (n > 1 && hi == lo)
        return bkp_arg_fail(a, "n", "tau_min = tau_max: ask n=1 or widen the range");
    double *g = bkp_args_alloc(a, (size_t)n * sizeof *g);
    if (g == NULL)
        return bkp_arg_fail(a, "n", "out of memory for n = %ld points", n);
    double llo = log10(lo), lhi = log10(hi);
    for (long i = 0; i < n; i++)
        g[i] = n == 1 ? lo : pow(10.0, llo + (lhi - llo) * (double)i / (double)(n - 1));
    g[0] = lo;
    if (n > 1)
        g[n - 1] = hi;
    bp->tau = g;
    bp->n = (size_t)n;
    return 0;
}

static void bulk_compute(const void *p, bkp_out *o)
{
    const bulk_params *bp = p;
    bk_error err;
    bk_confined *c = bk_confined_alloc(&bp->sp, &err);
    if (c == NULL) {
        bkp_out_fail(o, err.status, &err);
        return;
    }
    size_t n = bp->n;
    bk_confined_point *pt = malloc(n * sizeof *pt);
    double *buf = malloc(7 * n * sizeof *buf);
    if (pt == NULL || buf == NULL) {
        free(pt);
        free(buf);
        bk_confined_free(c);
        bkp_out_fail(o, BK_ENOMEM, NULL);
        return;
    }
    enum bk_status st = bk_confined_history(c, bp->tau, n, bp->tol, pt, &err);
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        free(pt);
        free(buf);
        bk_confined_free(c);
        return;
    }
    double *Phi = buf, *phi = buf + n, *ratio = buf + 2 * n, *Q = buf + 3 * n,
           *alpha = buf + 4 * n, *w2 = buf + 5 * n, emax = 0.0;
    json_t *dom = json_array(), *meth = json_array();
    for (size_t i = 0; i < n; i++) {
        Phi[i] = pt[i].Phi.val;
        phi[i] = pt[i].phi.val;
        ratio[i] = pt[i].phi_over_phi1.val;
        Q[i] = pt[i].Q.val;
        alpha[i] = pt[i].alpha.val;
        w2[i] = pt[i].w2.val;
        put_index(dom, pt[i].dominant_mode);
        json_array_append_new(meth, json_string(method_name(pt[i].method)));
        emax = fmax(emax, pt[i].rel_err);
    }
    put_spectrum(o, c);
    bkp_set_array(o, o->body, "tau", bp->tau, n);
    bkp_set_array(o, o->body, "Phi", Phi, n);
    bkp_set_array(o, o->body, "tension", phi, n);
    bkp_set_array(o, o->body, "tension_over_phi1", ratio, n);
    bkp_set_array(o, o->body, "Q", Q, n);
    bkp_set_array(o, o->body, "alpha", alpha, n);
    bkp_set_array(o, o->body, "w2", w2, n);
    json_object_set_new(o->body, "dominant_mode", dom);
    json_object_set_new(o->body, "method", meth);
    bkp_set_accuracy(o, bp->tol, emax);
    free(pt);
    free(buf);
    bk_confined_free(c);
}

BKP_COLUMNS(bulk_cols, {"tau", "reduced time tau = kappa t/zeta_perp [l^4]"},
            {"Phi", "time-integrated tension Phi = int_0^tau phi dtau [l^2]"},
            {"tension", "tension phi = f/kappa [1/l^2]"},
            {"tension_over_phi1", "tension phi over the Euler force phi_1 = (pi/l)^2 [1]"},
            {"Q", "Q = sqrt(Phi/(2 tau)), wave number of the fastest-growing mode [1/l]"},
            {"alpha", "alpha = tau Q^4 [1]"},
            {"w2", "mean squared amplitude w^2 = 2 sum eps_n/q_n^2 [l^2]"},
            {"dominant_mode", "mode number n that carries most stored length [1]"});
static const bkp_param bulk_params_t[] = {
    SPECTRUM_ROWS,
    {"tau", BKP_LIST, 0, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "list of reduced times tau > 0 (l^4); instead of tau_min, tau_max, n"},
    {"tau_min", BKP_NUMBER, 0, "1e-12", BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "first tau of the logarithmic grid (without tau)"},
    {"tau_max", BKP_NUMBER, 0, "1000", 0, 0, 0, NULL,
     "last tau of the logarithmic grid (without tau), >= tau_min"},
    {"n", BKP_INTEGER, 0, "200", BKP_LO | BKP_HI, 1, BKP_MAX_GRID, NULL,
     "points of the logarithmic grid (without tau; tau_min = tau_max needs n = 1)"},
    BKP_P_TOL_CSV_END};
const bkp_endpoint bkp_ep_bulk = {
    CONFINED_ENDPOINT("bulk", bulk),
    .summary = "tension history of the confined rod with discrete modes (reduced units, l = 1)",
    .example = "spectrum=flat n_max=1e20 tau_min=1e-12 tau_max=1e3 n=5"};

/* ---- /modes -------------------------------------------------------------- */
#define MODES_MAX_ROWS 10000

typedef struct {
    bk_spectrum sp;
    double tau, rel_min, tol;
    long max_rows;
} modes_params;

static int modes_parse(bkp_args *a, void *p)
{
    modes_params *mp = p;
    if (spectrum_parse(a, &mp->sp) || bkp_arg_double_req(a, "tau", &mp->tau) ||
        bkp_arg_double(a, "rel_min", 1e-16, &mp->rel_min) ||
        bkp_arg_long(a, "max_rows", MODES_MAX_ROWS, 1, MODES_MAX_ROWS, &mp->max_rows) ||
        bkp_arg_tol(a, &mp->tol))
        return -1;
    if (!(mp->tau > 0.0))
        return bkp_arg_fail(a, "tau", "tau must be > 0");
    if (!(mp->rel_min >= 1e-300 && mp->rel_min <= 1.0))
        return bkp_arg_fail(a, "rel_min", "rel_min must be in [1e-300, 1]");
    return 0;
}

static void modes_compute(const void *p, bkp_out *o)
{
    const modes_params *mp = p;
    bk_error err;
    bk_confined *c = bk_confined_alloc(&mp->sp, &err);
    if (c == NULL) {
        bkp_out_fail(o, err.status, &err);
        return;
    }
    size_t rows = (size_t)mp->max_rows;
    double *buf = malloc(5 * rows * sizeof *buf);
    if (buf == NULL) {
        bk_confined_free(c);
        bkp_out_fail(o, BK_ENOMEM, NULL);
        return;
    }
    double *n = buf, *q = buf + rows, *eps = buf + 2 * rows, *eps0 = buf + 3 * rows,
           *logA = buf + 4 * rows;
    bk_confined_modes_info info;
    enum bk_status st = bk_confined_modes(c, mp->tau, mp->tol, mp->rel_min, rows, n, q, eps, eps0,
                                          logA, &info, &err);
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        free(buf);
        bk_confined_free(c);
        return;
    }
    put_spectrum(o, c);
    json_t *b = o->body;
    bkp_set_real(o, b, "tau", mp->tau);
    bkp_set_real(o, b, "Phi", info.point.Phi.val);
    bkp_set_real(o, b, "tension_over_phi1", info.point.phi_over_phi1.val);
    json_t *dm = json_array();
    put_index(dm, info.point.dominant_mode);
    json_object_set_new(b, "dominant_mode", json_incref(json_array_get(dm, 0)));
    json_decref(dm);
    bkp_set_real(o, b, "rel_min", mp->rel_min);
    bkp_set_real(o, b, "carrying", info.carrying);
    bkp_set_real(o, b, "stride", info.stride);
    bkp_set_str(o, b, "rows_rule",
                "modes with eps_n >= rel_min * max eps; at most max_rows (<= 10000) rows, "
                "sampled with a uniform stride in n when more modes carry stored length");
    json_t *na = json_array();
    for (size_t i = 0; i < info.rows; i++)
        put_index(na, n[i]);
    json_object_set_new(b, "mode_number", na);
    bkp_set_array(o, b, "q", q, info.rows);
    bkp_set_array(o, b, "eps", eps, info.rows);
    bkp_set_array(o, b, "eps0", eps0, info.rows);
    bkp_set_array(o, b, "log_A", logA, info.rows);
    bkp_set_accuracy(o, mp->tol, info.point.rel_err);
    free(buf);
    bk_confined_free(c);
}

BKP_COLUMNS(modes_cols, {"mode_number", "mode number n [1]"},
            {"q", "wave number q_n = n pi/l [1/l]"},
            {"eps", "stored length eps_n(tau), normalised to sum eps0 = 1 [1]"},
            {"eps0", "initial stored length eps0_n, normalised to sum 1 [1]"},
            {"log_A", "natural logarithm of the amplification A(q_n, tau) [1]"});
static const bkp_param modes_params_t[] = {
    SPECTRUM_ROWS,
    {"tau", BKP_NUMBER, 1, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL, "reduced time tau > 0 (l^4)"},
    {"rel_min", BKP_NUMBER, 0, "1e-16", BKP_LO | BKP_HI, 1e-300, 1.0, NULL,
     "list the modes with eps_n >= rel_min * max eps"},
    {"max_rows", BKP_INTEGER, 0, "10000", BKP_LO | BKP_HI, 1, MODES_MAX_ROWS, NULL,
     "at most this many rows (sampled with a uniform stride in n)"},
    BKP_P_TOL_CSV_END};
const bkp_endpoint bkp_ep_modes = {
    CONFINED_ENDPOINT("modes", modes),
    .summary = "mode spectrum eps_n(tau) of the confined rod at one tau",
    .example = "spectrum=power n_max=1e20 beta=1.5 tau=1e-6 max_rows=20"};
