/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api_tension.c — /tension: the whole-rod profile of the adiabatic solver
 * (issue 6; libbuckle: buckle/adiabatic.h), reduced units.
 *
 *   /tension?spectrum=power&beta=&[Lambda=1]   | spectrum=thermal&lp=[&dims=3|2]
 *            | spectrum=table&q=a,b,c&eps=a,b,c
 *            [&qmin=0&qmax=0] [&modes=continuum|free|hinged] [&zeta_hat=0.5]
 *            &L=&tau=  &s=a,b,c | &n=201  [&nk=41]  [&tol=1e-10]
 *     -> spectrum{}, L, tau, zeta_hat, s[], and as {value, error} (arrays
 *        for the profiles): Phi, tension (phi), release (Delta eps_l =
 *        Phi''/zeta_hat), Phi_bulk, tension_bulk, Phi_mid, tension_mid,
 *        lambda, tau_f (null if lambda(tau) = L has no root, with
 *        tau_f_detail), delta_R, delta_RG, Phi_prime_0, w2, bending_energy,
 *        dissipation; plain: alpha_bulk, Q_bulk, lambda_def, lambda_over_L,
 *        mode_spectrum{k[], eps{value[], error[]}, eps0[]} (at L/2 on nk wave
 *        numbers from the lowest free mode to 4 tau^(-1/4)),
 *        ends_independent, mid_deficit, regime, accuracy{}
 * modes=discrete is the older name of hinged (q_n = n pi/L); free sums over
 * the free rod's eigenmodes (adiabatic.h).
 *
 * accuracy.error_estimate: the largest relative error estimate over the
 * profile (relative to the mid-rod values) and the scalars.  CSV: s, Phi,
 * Phi_err, tension, tension_err, release, release_err.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_private.h"
#include "buckle/adiabatic.h"
#include "buckle/similarity.h"
#include "buckle/units.h"

typedef struct {
    bk_eps0 sp;
    double L, tau, tol;
    const double *s;
    size_t n;
    size_t nk;
} tension_params;

#define TENSION_NK_MAX 1000

static const char *const tension_kinds[] = {"power", "thermal", "table", NULL};
static const char *const tension_modes[] = {"continuum", "discrete", "free", "hinged", NULL};
static const char *const tension_dims[] = {"2", "3", NULL};

/* spectrum=power|thermal|table and its own parameters */
static int parse_kind(bkp_args *a, tension_params *tp, int *kind)
{
    if (bkp_arg_enum(a, "spectrum", tension_kinds, -1, kind))
        return -1;
    if (*kind == 0) {
        double beta, Lambda;
        if (bkp_arg_double_req(a, "beta", &beta) || bkp_arg_double(a, "Lambda", 1.0, &Lambda))
            return -1;
        tp->sp = bk_eps0_power(beta, Lambda);
    } else if (*kind == 1) {
        double lp;
        long dims;
        if (bkp_arg_double_req(a, "lp", &lp) || bkp_arg_long(a, "dims", 3, 2, 3, &dims))
            return -1;
        if (!(lp > 0.0))
            return bkp_arg_fail(a, "lp", "lp must be > 0");
        tp->sp = bk_eps0_thermal_dims(lp, (int)dims);
    } else {
        double *q, *e;
        size_t nq, ne;
        int rq = bkp_arg_list(a, "q", &q, &nq);
        if (rq < 0)
            return -1;
        int re = bkp_arg_list(a, "eps", &e, &ne);
        if (re < 0)
            return -1;
        if (rq != 0 || re != 0)
            return bkp_arg_fail(a, rq != 0 ? "q" : "eps",
                                "spectrum=table needs q=a,b,c and eps=a,b,c");
        if (nq != ne)
            return bkp_arg_fail(a, "eps", "q and eps must have the same length (%zu and %zu)", nq,
                                ne);
        tp->sp = bk_eps0_table(q, e, nq);
    }
    return 0;
}

/* parameters that belong to another kind are refused; cutoffs of power
 * and thermal */
static int parse_foreign(bkp_args *a, tension_params *tp, int kind)
{
    if (kind != 0 && (bkp_arg_present(a, "beta") || bkp_arg_present(a, "Lambda")))
        return bkp_arg_fail(a, bkp_arg_present(a, "beta") ? "beta" : "Lambda",
                            "beta and Lambda belong to spectrum=power");
    if (kind != 1 && (bkp_arg_present(a, "lp") || bkp_arg_present(a, "dims")))
        return bkp_arg_fail(a, bkp_arg_present(a, "lp") ? "lp" : "dims",
                            "lp and dims belong to spectrum=thermal");
    if (kind != 2 && (bkp_arg_present(a, "q") || bkp_arg_present(a, "eps")))
        return bkp_arg_fail(a, bkp_arg_present(a, "q") ? "q" : "eps",
                            "q and eps belong to spectrum=table");
    if (kind != 2)
        return bkp_arg_double(a, "qmin", 0.0, &tp->sp.qmin) ||
                       bkp_arg_double(a, "qmax", 0.0, &tp->sp.qmax)
                   ? -1
                   : 0;
    if (bkp_arg_present(a, "qmin") || bkp_arg_present(a, "qmax"))
        return bkp_arg_fail(a, bkp_arg_present(a, "qmin") ? "qmin" : "qmax",
                            "a table spectrum is cut off at its first and last point");
    return 0;
}

/* modes, zeta_hat, nk, L, tau, tol */
static int parse_rod(bkp_args *a, tension_params *tp)
{
    static const enum bk_eps0_modes mode_of[] = {BK_EPS0_CONTINUUM, BK_EPS0_DISCRETE,
                                                 BK_EPS0_FREE, BK_EPS0_DISCRETE};
    int md;
    long nk;
    if (bkp_arg_enum(a, "modes", tension_modes, 0, &md))
        return -1;
    tp->sp.modes = mode_of[md];
    if (bkp_arg_double(a, "zeta_hat", BK_ZETA_HAT, &tp->sp.zeta_hat) ||
        bkp_arg_long(a, "nk", 41, 2, TENSION_NK_MAX, &nk))
        return -1;
    tp->nk = (size_t)nk;
    if (!(tp->sp.zeta_hat > 0.0 && tp->sp.zeta_hat <= 1.0))
        return bkp_arg_fail(a, "zeta_hat", "zeta_hat = zeta_par/zeta_perp must be in (0, 1]");
    if (bkp_arg_double_req(a, "L", &tp->L) || bkp_arg_double_req(a, "tau", &tp->tau) ||
        bkp_arg_tol(a, &tp->tol))
        return -1;
    if (!(tp->L > 0.0))
        return bkp_arg_fail(a, "L", "L must be > 0");
    if (!(tp->tau > 0.0))
        return bkp_arg_fail(a, "tau", "tau must be > 0");
    return 0;
}

/* s=a,b,c, or n points uniform on [0, L] */
static int parse_grid(bkp_args *a, tension_params *tp)
{
    double *list;
    int r = bkp_arg_list(a, "s", &list, &tp->n);
    if (r < 0)
        return -1;
    if (r == 0) {
        if (bkp_arg_present(a, "n"))
            return bkp_arg_fail(a, "s", "give either s=a,b,c or n=, not both");
        for (size_t i = 0; i < tp->n; i++)
            if (list[i] < 0.0 || list[i] > tp->L)
                return bkp_arg_fail(a, "s", "s must lie in [0, L] (item %zu is %g)", i + 1,
                                    list[i]);
        tp->s = list;
        return 0;
    }
    long n;
    if (bkp_arg_long(a, "n", 201, 2, BKP_MAX_GRID, &n))
        return -1;
    double *g = bkp_args_alloc(a, (size_t)n * sizeof *g);
    if (g == NULL)
        return bkp_arg_fail(a, "n", "out of memory for n = %ld points", n);
    for (long i = 0; i < n; i++)
        g[i] = tp->L * (double)i / (double)(n - 1);
    g[n - 1] = tp->L;
    tp->s = g;
    tp->n = (size_t)n;
    return 0;
}

static int tension_parse(bkp_args *a, void *p)
{
    tension_params *tp = p;
    int kind;
    if (parse_kind(a, tp, &kind) || parse_foreign(a, tp, kind) || parse_rod(a, tp) ||
        parse_grid(a, tp))
        return -1;
    return 0;
}

static void put_spectrum(bkp_out *o, const bk_eps0 *sp)
{
    static const char *const names[] = {"power", "thermal", "table"};
    json_t *j = json_object();
    bkp_set_str(o, j, "kind", names[sp->kind]);
    if (sp->kind == BK_EPS0_TABLE) {
        bkp_set_array(o, j, "q", sp->q, sp->n);
        bkp_set_array(o, j, "eps", sp->eps, sp->n);
    } else {
        bkp_set_real(o, j, "beta", sp->beta);
        bkp_set_real(o, j, "Lambda", sp->Lambda);
        if (sp->kind == BK_EPS0_THERMAL) {
            int dims = sp->dims == 2 ? 2 : 3;
            bkp_set_real(o, j, "lp", bk_thermal_lp(sp->Lambda, dims));
            json_object_set_new(j, "dims", json_integer(dims));
        }
        bkp_set_real_or_null(o, j, "qmin", sp->qmin); /* 0: no cutoff */
        bkp_set_real_or_null(o, j, "qmax", sp->qmax);
    }
    bkp_set_str(o, j, "modes",
                sp->modes == BK_EPS0_DISCRETE
                    ? "hinged"
                    : (sp->modes == BK_EPS0_FREE ? "free" : "continuum"));
    json_object_set_new(o->body, "spectrum", j);
}

static double rel(double err, double val)
{
    return val != 0.0 ? err / fabs(val) : err;
}

/* everything /tension computes, with the statuses of the optional parts */
typedef struct {
    double *buf; /* Phi, phi, Phi_err, phi_err, release, release_err (n each),
                                k, eps, eps_err, eps0 (nk each) */
    bk_adiabatic_result r;
    bk_value rg, tf;
    bk_adiabatic_energetics en;
    enum bk_status tfst, enst, msst;
    bk_error tferr, enerr, mserr;
} tension_out;

static enum bk_status tension_solve(const tension_params *tp, bk_adiabatic *a, tension_out *t,
                                    bk_error *err)
{
    size_t n = tp->n, nk = tp->nk;
    double *b = t->buf, *kb = b + 6 * n;
    enum bk_status st = bk_adiabatic_solve(a, &tp->sp, tp->L, tp->tau, tp->tol, err);
    if (st == BK_OK)
        st = bk_adiabatic_profile(a, tp->s, n, b, b + n, b + 2 * n, b + 3 * n, err);
    if (st == BK_OK)
        st = bk_adiabatic_release(a, tp->s, n, b + 4 * n, b + 5 * n, err);
    if (st == BK_OK)
        st = bk_adiabatic_get(a, &t->r, err);
    if (st == BK_OK)
        st = bk_adiabatic_delta_RG(a, &t->rg, err);
    if (st == BK_OK)
        t->enst = bk_adiabatic_energetics_get(a, &t->en, &t->enerr);
    if (st == BK_OK) {
        bk_adiabatic_spectrum_grid(&tp->sp, tp->L, tp->tau, kb, nk);
        t->msst = bk_adiabatic_spectrum(a, 0.5 * tp->L, kb, nk, kb + nk, kb + 2 * nk, &t->mserr);
        for (size_t j = 0; t->msst == BK_OK && j < nk; j++) {
            kb[3 * nk + j] = bk_eps0_eval(&tp->sp, kb[j]);
            if (!isfinite(kb[3 * nk + j]))
                t->msst = bk_error_set(&t->mserr, BK_ERANGE, "k",
                                       "eps0(k) is not representable at k = %g", kb[j]);
        }
    }
    if (st == BK_OK)
        t->tfst = bk_adiabatic_tau_f(&tp->sp, tp->L, fmax(tp->tol, 1e-12), &t->tf, &t->tferr);
    return st;
}

/* w2, bending_energy, dissipation as {value, error}: null, with
 * energetics_detail, when they could not be had to tol */
static void put_energetics(bkp_out *o, json_t *j, const tension_out *t)
{
    static const char *const keys[3] = {"w2", "bending_energy", "dissipation"};
    const bk_value *v[3] = {&t->en.w2, &t->en.energy, &t->en.dissipation};
    for (int i = 0; i < 3; i++) {
        if (t->enst != BK_OK)
            json_object_set_new(j, keys[i], json_null());
        else
            bkp_set_value(o, j, keys[i], *v[i]);
    }
    if (t->enst != BK_OK)
        bkp_set_str(o, j, "energetics_detail", t->enerr.msg);
}

/* the scalars: {value, error} where there is an estimate (docs/API.md
 * "Names": phi is "tension", no name differs from another by case only) */
static void put_scalars(bkp_out *o, const tension_params *tp, const tension_out *t)
{
    json_t *b = o->body;
    const bk_adiabatic_result *r = &t->r;
    bkp_set_value(o, b, "Phi_bulk", r->Phi_bulk);
    bkp_set_value(o, b, "tension_bulk", r->phi_bulk);
    bkp_set_value(o, b, "Phi_mid", r->Phi_mid);
    bkp_set_value(o, b, "tension_mid", r->phi_mid);
    bkp_set_real(o, b, "alpha_bulk", r->alpha_bulk);
    bkp_set_real(o, b, "Q_bulk", r->Q_bulk);
    bkp_set_value(o, b, "lambda", r->lambda);
    bkp_set_str(o, b, "lambda_def", bk_lambda_def_name(r->lambda_def));
    bkp_set_real(o, b, "lambda_over_L", r->lambda_over_L);
    if (t->tfst == BK_OK) {
        bkp_set_value(o, b, "tau_f", t->tf);
    } else {
        json_object_set_new(b, "tau_f", json_null());
        bkp_set_str(o, b, "tau_f_detail", t->tferr.msg);
    }
    bkp_set_value(o, b, "delta_R", r->delta_R);
    bkp_set_value(o, b, "delta_RG", t->rg);
    bkp_set_value(o, b, "Phi_prime_0", r->Phi_prime_0);
    put_energetics(o, b, t);
    json_object_set_new(b, "ends_independent", json_boolean(r->ends_independent));
    bkp_set_real(o, b, "mid_deficit", r->mid_deficit);
    if (tp->sp.kind == BK_EPS0_TABLE)
        json_object_set_new(b, "regime", json_null());
    else
        bkp_set_str(o, b, "regime",
                    bk_regime_name(tp->sp.beta <= 1.0  ? BK_REGIME_I
                                   : tp->sp.beta < 3.0 ? BK_REGIME_II
                                                       : BK_REGIME_GROUND));
}

/* the largest relative error estimate over the profile and the scalars */
static double worst_error(const tension_params *tp, const tension_out *t)
{
    const bk_adiabatic_result *r = &t->r;
    const double *b = t->buf;
    size_t n = tp->n;
    double worst = 0.0, rel0 = 0.0;
    for (size_t i = 0; i < n; i++) {
        worst = fmax(worst, rel(b[2 * n + i], r->Phi_mid.val));
        worst = fmax(worst, rel(b[3 * n + i], r->phi_mid.val));
        rel0 = fmax(rel0, fabs(b[4 * n + i]));
    }
    for (size_t i = 0; i < n; i++)
        worst = fmax(worst, rel(b[5 * n + i], rel0));
    const bk_value *v[] = {&r->Phi_bulk, &r->phi_bulk, &r->delta_R,   &t->rg,
                           &r->lambda,   &t->en.w2,    &t->en.energy, &t->en.dissipation};
    size_t nv = sizeof v / sizeof v[0] - (t->enst == BK_OK ? 0 : 3);
    for (size_t i = 0; i < nv; i++)
        worst = fmax(worst, rel(v[i]->err, v[i]->val));
    return worst;
}

static void tension_compute(const void *p, bkp_out *o)
{
    const tension_params *tp = p;
    size_t n = tp->n, nk = tp->nk;
    bk_error err;
    tension_out t;
    memset(&t, 0, sizeof t);
    bk_adiabatic *a = bk_adiabatic_alloc();
    t.buf = malloc((6 * n + 4 * nk) * sizeof *t.buf);
    if (a == NULL || t.buf == NULL) {
        bk_adiabatic_free(a);
        free(t.buf);
        bkp_out_fail(o, BK_ENOMEM, NULL);
        return;
    }
    double t0 = bkp_now();
    enum bk_status st = tension_solve(tp, a, &t, &err);
    o->compute_seconds += bkp_now() - t0;
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
    } else {
        json_t *b = o->body;
        double *v = t.buf, *kb = v + 6 * n;
        put_spectrum(o, &tp->sp);
        bkp_set_real(o, b, "L", tp->L);
        bkp_set_real(o, b, "tau", tp->tau);
        bkp_set_real(o, b, "zeta_hat", bk_eps0_zeta(&tp->sp));
        bkp_set_array(o, b, "s", tp->s, n);
        bkp_set_value_array(o, b, "Phi", v, v + 2 * n, n);
        bkp_set_value_array(o, b, "tension", v + n, v + 3 * n, n);
        bkp_set_value_array(o, b, "release", v + 4 * n, v + 5 * n, n);
        put_scalars(o, tp, &t);
        if (t.msst == BK_OK) {
            json_t *ms = json_object();
            bkp_set_array(o, ms, "k", kb, nk);
            bkp_set_value_array(o, ms, "eps", kb + nk, kb + 2 * nk, nk);
            bkp_set_array(o, ms, "eps0", kb + 3 * nk, nk);
            json_object_set_new(b, "mode_spectrum", ms);
        } else {
            /* the spectrum over- or underflows (e.g. L ~ 1e300): the rest stands */
            json_object_set_new(b, "mode_spectrum", json_null());
            bkp_set_str(o, b, "mode_spectrum_detail", t.mserr.msg);
        }
        bkp_set_accuracy(o, tp->tol, worst_error(tp, &t));
    }
    bk_adiabatic_free(a);
    free(t.buf);
}

BKP_COLUMNS(tension_cols, {"s", "arc length s along the rod, 0..L [reduced length]"},
            {"Phi", "time-integrated tension Phi(s, tau) = int_0^tau phi dtau [L^2]"},
            {"tension", "tension phi(s, tau) = f/kappa [1/L^2]"},
            {"release", "released stored length Delta eps(s) = Phi''/zeta_hat [1]"});
static const bkp_param tension_params_t[] = {
    {"spectrum", BKP_ENUM, 1, NULL, 0, 0, 0, tension_kinds, "kind of initial spectrum eps0(q)"},
    {"beta", BKP_NUMBER, 0, NULL, 0, 0, 0, NULL,
     "exponent beta of spectrum=power (required there, refused otherwise)"},
    {"Lambda", BKP_NUMBER, 0, "1", BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "length Lambda of spectrum=power (refused otherwise)"},
    {"lp", BKP_NUMBER, 0, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "persistence length of spectrum=thermal (required there, refused otherwise)"},
    {"dims", BKP_INTEGER, 0, "3", 0, 0, 0, tension_dims,
     "transverse components of a thermal contour: 3 (rod in space) or 2 (in a plane)"},
    {"q", BKP_LIST, 0, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "wave numbers of spectrum=table, increasing, > 0 (with eps, at least 2)"},
    {"eps", BKP_LIST, 0, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "stored length eps0 > 0 at each q of spectrum=table"},
    {"qmin", BKP_NUMBER, 0, "0", BKP_LO, 0.0, 0, NULL,
     "lower cutoff of power or thermal (0: none); refused for table"},
    {"qmax", BKP_NUMBER, 0, "0", BKP_LO, 0.0, 0, NULL,
     "upper cutoff of power or thermal (0: none; else > qmin); refused for table"},
    {"modes", BKP_ENUM, 0, "continuum", 0, 0, 0, tension_modes,
     "the integral over q, or the sum over the free rod's modes (free) or q_n = n pi/L (hinged)"},
    {"zeta_hat", BKP_NUMBER, 0, "0.5", BKP_LO | BKP_XLO | BKP_HI, 0.0, 1.0, NULL,
     "friction anisotropy zeta_par/zeta_perp in (0, 1]"},
    {"nk", BKP_INTEGER, 0, "41", BKP_LO | BKP_HI, 2, TENSION_NK_MAX, NULL,
     "wave numbers of the mode spectrum at L/2"},
    {"L", BKP_NUMBER, 1, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL, "rod length > 0 (reduced units)"},
    {"tau", BKP_NUMBER, 1, NULL, BKP_LO | BKP_XLO, 0.0, 0, NULL,
     "reduced time tau = kappa t/zeta_perp > 0"},
    {"s", BKP_LIST, 0, NULL, BKP_LO, 0.0, 0, NULL,
     "arc lengths in [0, L] (1 to 10000 values); instead of n"},
    {"n", BKP_INTEGER, 0, "201", BKP_LO | BKP_HI, 2, BKP_MAX_GRID, NULL,
     "points of the uniform grid on [0, L] (without s)"},
    BKP_P_TOL_CSV_END};
const bkp_endpoint bkp_ep_tension = {
    BKP_ENDPOINT_CSV("tension", tension),
    .summary =
        "whole-rod tension profile of a free rod at time tau (adiabatic solver, reduced units)",
    .example = "spectrum=thermal lp=1 L=10 tau=1 n=5"};
