/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_regimes.c — a scene's labels follow the paper's criteria, not tol
 * (issue 10, buckle/scene.h):
 *   - every label (regime, type, modes) and every validity check is the same
 *     at tol = 1e-2 ... 1e-8 over scenes that cross every regime;
 *   - each boundary is tested on both sides, 10 % away: lambda/L at 1/20,
 *     1/4 and tau_f; q_max tau^(1/4) = 1 (Eq. cut-off-condition) for type I and
 *     type II spectra; alpha_bulk against alpha_c for beta < 1; three live
 *     modes; the time and length of the validity checks;
 *   - the cases the issue found: the docs' actin scene, a beta = 0.5 spectrum
 *     before its cutoff relaxes, a thermal rod with a near cutoff, the
 *     length-scale check in the terminal regime, tau_f = null. */
#include <float.h>
#include <math.h>

#include "bk_test.h"
#include "buckle/boundary.h"
#include "buckle/scene.h"

#define PI 3.14159265358979323846
#define ALPHA2 0.1462874573800864

static double times[64];

static bk_scene scene(double L, double lp, double d, bk_eps0 initial, size_t nt, double tol)
{
    bk_scene sc;
    memset(&sc, 0, sizeof sc);
    sc.rod.L = L;
    sc.rod.lp = lp;
    sc.rod.d = d;
    sc.solvent.eta = 1.0e-3;
    sc.solvent.T = 293.15;
    sc.initial = initial;
    sc.t = times;
    sc.nt = nt;
    sc.observables = BK_OBS_TENSION_MID | BK_OBS_LAMBDA;
    sc.n_profile = 5;
    sc.tol = tol;
    return sc;
}

static bk_eps0 thermal(void)
{
    bk_eps0 sp = bk_eps0_thermal(0.0);
    sp.Lambda = 0.0; /* the rod's own lp */
    return sp;
}

static bk_scene_result *run(const bk_scene *sc, const char *what)
{
    bk_scene_result *r = NULL;
    bk_error err;
    enum bk_status st = bk_scene_run(sc, &r, &err);
    bkt_ok(st == BK_OK, "%s: runs (%d %s)", what, st, st == BK_OK ? "" : err.msg);
    return st == BK_OK ? r : NULL;
}

static const bk_scene_time *at(const bk_scene_result *r, size_t i)
{
    return r && i < r->nt && r->times[i].status == BK_OK ? &r->times[i] : NULL;
}

static const bk_scene_check *check(const bk_scene_time *T, enum bk_scene_check_id id)
{
    for (int i = 0; T && i < T->nchecks; i++)
        if (T->checks[i].id == id)
            return &T->checks[i];
    return NULL;
}

/* ---- tol does not move a label ---------------------------------------------- */

static int same_labels(const bk_scene_time *a, const bk_scene_time *b)
{
    if (a->regime != b->regime || a->type != b->type || a->modes != b->modes ||
        a->nchecks != b->nchecks)
        return 0;
    for (int i = 0; i < a->nchecks; i++)
        if (a->checks[i].holds != b->checks[i].holds)
            return 0;
    return 1;
}

static void test_tol_invariance(void)
{
    static const double tols[4] = {1e-2, 1e-4, 1e-6, 1e-8};
    struct {
        const char *name;
        double L, lp, d;
        bk_eps0 sp;
        double t0, t1;
    } rows[] = {
        {"actin", 10e-6, 17e-6, 7e-9, thermal(), 1e-12, 10.0},
        {"microtubule", 20e-6, 5e-3, 25e-9, thermal(), 1e-15, 1.0},
        {"beta = 0.5, q_N", 1e-4, 1e-4, 0.0, bk_eps0_power(0.5, 1e-2), 1e-8, 1e2},
        {"thermal, q_max", 1e-3, 1e-4, 0.0, thermal(), 1e-9, 1e3},
    };
    rows[2].sp.qmax = 1e7;
    rows[3].sp.qmax = 2e6;
    int compared = 0, differ = 0;
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
        size_t nt = 25;
        for (size_t i = 0; i < nt; i++)
            times[i] = rows[k].t0 * pow(rows[k].t1 / rows[k].t0, (double)i / (double)(nt - 1));
        bk_scene base = scene(rows[k].L, rows[k].lp, rows[k].d, rows[k].sp, nt, tols[0]);
        bk_scene_result *r0 = run(&base, rows[k].name);
        for (int j = 1; j < 4 && r0; j++) {
            bk_scene sc = base;
            sc.tol = tols[j];
            bk_scene_result *r = run(&sc, rows[k].name);
            for (size_t i = 0; r && i < nt; i++) {
                const bk_scene_time *a = at(r0, i), *b = at(r, i);
                if (!a || !b)
                    continue;
                compared++;
                if (!same_labels(a, b)) {
                    differ++;
                    printf("  %s t = %g s: %s/%s/%s at tol 1e-2, %s/%s/%s at %g\n", rows[k].name,
                           a->t, bk_scene_regime_name(a->regime), bk_scene_type_name(a->type),
                           bk_scene_modes_name(a->modes), bk_scene_regime_name(b->regime),
                           bk_scene_type_name(b->type), bk_scene_modes_name(b->modes), tols[j]);
                }
            }
            bk_scene_result_free(r);
        }
        bk_scene_result_free(r0);
    }
    bkt_ok(compared >= 280 && differ == 0,
           "labels and checks at tol 1e-2 .. 1e-8: %d time pairs compared (>= 280), %d differ",
           compared, differ);
}

/* ---- both sides of each boundary ------------------------------------------------ */

/* a thermal rod without a diameter (zeta_perp = 4 pi eta, zeta = 1/2):
 * lambda = zeta^-1/2 Lambda^1/2 tau^(1/8) with Lambda = pi lp, so lambda/L = x at
 * tau = (x L sqrt(zeta/Lambda))^8 */
static double t_of_lambda(double x, double L, double lp)
{
    double kappa = lp * BK_BOLTZMANN * 293.15, zp = 4.0 * PI * 1e-3;
    double tau = pow(x * L * sqrt(0.5 / (PI * lp)), 8.0);
    return tau * zp / kappa;
}

static void test_lambda_boundaries(void)
{
    double L = 10e-6, lp = 17e-6;
    struct {
        double x;
        enum bk_scene_regime below, above;
    } b[3] = {
        {BK_SCENE_BULK_LAMBDA_L, BK_SCENE_BULK, BK_SCENE_LAYERS},
        {BK_SCENE_LAYERS_LAMBDA_L, BK_SCENE_LAYERS, BK_SCENE_OVERLAP},
        {1.0, BK_SCENE_OVERLAP, BK_SCENE_TERMINAL},
    };
    for (int i = 0; i < 3; i++) {
        times[0] = t_of_lambda(0.9 * b[i].x, L, lp);
        times[1] = t_of_lambda(1.1 * b[i].x, L, lp);
        for (int k = 0; k < 2; k++) {
            double tol = k ? 1e-8 : 1e-2;
            bk_scene sc = scene(L, lp, 0.0, thermal(), 2, tol);
            bk_scene_result *r = run(&sc, "lambda boundary");
            const bk_scene_time *lo = at(r, 0), *hi = at(r, 1);
            bkt_ok(lo && hi && lo->regime == b[i].below && hi->regime == b[i].above &&
                       fabs(lo->lambda_over_L / (0.9 * b[i].x) - 1.0) < 1e-9,
                   "lambda/L = %.3g: %s below, %s above (tol %g; lambda/L %.4g, %.4g)", b[i].x,
                   lo ? bk_scene_regime_name(lo->regime) : "-",
                   hi ? bk_scene_regime_name(hi->regime) : "-", tol, lo ? lo->lambda_over_L : 0.0,
                   hi ? hi->lambda_over_L : 0.0);
            bk_scene_result_free(r);
        }
    }
}

/* Eq. cut-off-condition: q_max tau^(1/4) = 1, for beta = 0.5 and thermal */
static void test_cutoff_boundary(void)
{
    double L = 1e-4, lp = 1e-4, qmax = 1e7;
    double kappa = lp * BK_BOLTZMANN * 293.15, zp = 4.0 * PI * 1e-3;
    for (int k = 0; k < 2; k++) {
        bk_eps0 sp = k ? thermal() : bk_eps0_power(0.5, 1e-2);
        sp.qmax = qmax;
        for (int side = 0; side < 2; side++) {
            double c = side ? 1.1 : 0.9, tau = pow(c / qmax, 4.0);
            times[0] = tau * zp / kappa;
            bk_scene sc = scene(L, lp, 0.0, sp, 1, 1e-6);
            bk_scene_result *r = run(&sc, "cutoff boundary");
            const bk_scene_time *T = at(r, 0);
            int want_cut = side == 0;
            int is_cut = T && T->type == BK_SCENE_TYPE_CUTOFF;
            bkt_ok(T && is_cut == want_cut && (!want_cut || strstr(T->type_criterion, "q_max")),
                   "%s, q_max tau^(1/4) = %.1f: type %s (%s)", k ? "thermal" : "beta = 0.5", c,
                   T ? bk_scene_type_name(T->type) : "-", T ? T->type_criterion : "-");
            if (T && !want_cut)
                bkt_ok(T->type == (k                             ? BK_SCENE_TYPE_II
                                   : T->alpha_bulk >= T->alpha_c ? BK_SCENE_TYPE_I
                                                                 : BK_SCENE_TYPE_TRANSIENT),
                       "beyond the cutoff condition: %s", bk_scene_type_name(T->type));
            bk_scene_result_free(r);
        }
    }
}

/* beta < 1: type I exactly when alpha_bulk >= alpha_c(beta) (the profile exists) */
static void test_alpha_c_boundary(void)
{
    double L = 1e-4, lp = 1e-4, qmax = 1e7;
    bk_eps0 sp = bk_eps0_power(0.5, 1e-2);
    sp.qmax = qmax;
    size_t nt = 40;
    for (size_t i = 0; i < nt; i++)
        times[i] = 1e-6 * pow(1e6, (double)i / (double)(nt - 1));
    bk_scene sc = scene(L, lp, 0.0, sp, nt, 1e-6);
    bk_scene_result *r = run(&sc, "alpha_c sweep");
    bk_value ac;
    BKT_OK(bk_boundary_type1_bound(0.5, 1e-12, &ac, NULL));
    int n1 = 0, ntr = 0, agree = 0, n = 0;
    for (size_t i = 0; i < nt; i++) {
        const bk_scene_time *T = at(r, i);
        if (!T || T->type == BK_SCENE_TYPE_CUTOFF)
            continue;
        n++;
        int is1 = T->type == BK_SCENE_TYPE_I;
        n1 += is1;
        ntr += T->type == BK_SCENE_TYPE_TRANSIENT;
        agree += is1 == (T->alpha_bulk >= ac.val) && fabs(T->alpha_c - ac.val) < 1e-9;
    }
    bkt_ok(n >= 10 && agree == n && n1 > 0 && ntr > 0,
           "beta = 0.5: type I iff alpha_bulk >= alpha_c = %.6f: %d of %d agree (%d I, %d "
           "transient)",
           ac.val, agree, n, n1, ntr);
    bk_scene_result_free(r);
}

/* three live modes: the discrete label (free-rod modes below sqrt(2) Q, with
 * Q = alpha_2^(1/4) tau^(-1/4) for a thermal rod) */
static void test_live_modes_boundary(void)
{
    double L = 10e-6, lp = 17e-6;
    double kappa = lp * BK_BOLTZMANN * 293.15, zp = 4.0 * PI * 1e-3;
    for (int side = 0; side < 2; side++) {
        double live = side ? 3.3 : 2.7;
        double Q = (live + 0.5) * PI / (sqrt(2.0) * L), tau = ALPHA2 / pow(Q, 4.0);
        times[0] = tau * zp / kappa;
        bk_scene sc = scene(L, lp, 0.0, thermal(), 1, 1e-6);
        bk_scene_result *r = run(&sc, "live modes");
        const bk_scene_time *T = at(r, 0);
        bkt_ok(T && fabs(T->live_modes - live) < 1e-6 &&
                   T->modes == (side ? BK_SCENE_MODES_CONTINUUM : BK_SCENE_MODES_DISCRETE),
               "%.3g live modes: %s", T ? T->live_modes : 0.0,
               T ? bk_scene_modes_name(T->modes) : "-");
        bk_scene_result_free(r);
    }
}

/* the validity checks: overdamped at t = 10 rho d^2/eta, continuum at 1/(Q d) = 10 */
static void test_check_boundaries(void)
{
    double L = 20e-6, lp = 5e-3, d = 25e-9, tv = BK_WATER_DENSITY * d * d / 1e-3;
    times[0] = 9.0 * tv;
    times[1] = 11.0 * tv;
    bk_scene sc = scene(L, lp, d, thermal(), 2, 1e-6);
    bk_scene_result *r = run(&sc, "overdamped");
    const bk_scene_check *a = check(at(r, 0), BK_SCENE_CHECK_OVERDAMPED),
                         *b = check(at(r, 1), BK_SCENE_CHECK_OVERDAMPED);
    bkt_ok(a && b && a->holds == 0 && b->holds == 1 && fabs(a->value - 9.0) < 1e-9,
           "overdamped: t = 9 and 11 rho d^2/eta (%.3g s): fails, holds", tv);
    bk_scene_result_free(r);
    /* 1/(Q d) = 10 with Q = alpha^(1/4) tau^(-1/4) (the thermal bulk) */
    double kappa = lp * BK_BOLTZMANN * 293.15;
    bk_units u;
    bk_rod rod = {.L = L, .lp = lp, .d = d};
    bk_solvent sol = {.eta = 1e-3, .T = 293.15};
    BKT_OK(bk_units_init(&u, &rod, &sol, NULL));
    for (int side = 0; side < 2; side++) {
        double c = side ? 11.0 : 9.0, Q = 1.0 / (c * d), tau = ALPHA2 / pow(Q, 4.0);
        times[0] = tau / u.tau_per_s;
        (void)kappa;
        bk_scene s2 = scene(L, lp, d, thermal(), 1, 1e-6);
        r = run(&s2, "continuum");
        const bk_scene_check *cc = check(at(r, 0), BK_SCENE_CHECK_CONTINUUM);
        /* (the cutoff pi/d moves Q by a few per cent from the cutoff-free bulk) */
        bkt_ok(cc && cc->holds == side && fabs(cc->value - c) < 0.05 * c,
               "continuum: 1/(Q d) = %.4g: holds %d", cc ? cc->value : 0.0, cc ? cc->holds : -2);
        bk_scene_result_free(r);
    }
}

/* ---- the cases the issue found --------------------------------------------------- */
static void test_issue_cases(void)
{
    /* the docs' actin scene with its diameter at 10 ns: lambda/L ~ 0.16 (where the
     * old classifier said "overlapping"), tau/tau_f ~ 1e-7: independent layers */
    times[0] = 1e-8;
    bk_scene sc = scene(10e-6, 17e-6, 7e-9, thermal(), 1, 1e-6);
    bk_scene_result *r = run(&sc, "actin 1 us");
    const bk_scene_time *T = at(r, 0);
    bkt_ok(T && T->regime == BK_SCENE_LAYERS && T->tau_over_tau_f < 1e-5 &&
               T->lambda_over_L > 0.12 && T->lambda_over_L < 0.2,
           "actin, 10 ns: %s at lambda/L = %.3g, tau/tau_f = %.2g",
           T ? bk_scene_regime_name(T->regime) : "-", T ? T->lambda_over_L : 0.0,
           T ? T->tau_over_tau_f : 0.0);
    bk_scene_result_free(r);
    /* beta = 0.5 before its cutoff relaxes: not type I */
    bk_eps0 sp = bk_eps0_power(0.5, 1e-2);
    sp.qmax = 1e7;
    double kappa = 1e-4 * BK_BOLTZMANN * 293.15;
    times[0] = pow(0.5 / 1e7, 4.0) * 4.0 * PI * 1e-3 / kappa;
    sc = scene(1e-4, 1e-4, 0.0, sp, 1, 1e-6);
    r = run(&sc, "beta 0.5 early");
    T = at(r, 0);
    const bk_scene_check *ls = check(T, BK_SCENE_CHECK_SEPARATION);
    bkt_ok(T && T->type == BK_SCENE_TYPE_CUTOFF && T->alpha_bulk < 0.01 && ls && ls->holds == 0,
           "beta = 0.5 at q_N tau^(1/4) = 0.5: type %s, alpha_bulk %.2g, Q lambda %.2g fails",
           T ? bk_scene_type_name(T->type) : "-", T ? T->alpha_bulk : 0.0, ls ? ls->value : 0.0);
    bk_scene_result_free(r);
    /* the microtubule at 1 s has fewer than one live mode: the length-scale
     * check uses min(lambda, L) and fails */
    times[0] = 1.0;
    sc = scene(20e-6, 5e-3, 25e-9, thermal(), 1, 1e-6);
    r = run(&sc, "microtubule 1 s");
    T = at(r, 0);
    ls = check(T, BK_SCENE_CHECK_SEPARATION);
    bkt_ok(T && T->regime == BK_SCENE_TERMINAL && T->live_modes < 1.0 && ls && ls->holds == 0 &&
               T->modes == BK_SCENE_MODES_DISCRETE,
           "microtubule, 1 s: %s, %.2g live modes, Q min(lambda, L) = %.2g fails",
           T ? bk_scene_regime_name(T->regime) : "-", T ? T->live_modes : 0.0,
           ls ? ls->value : 0.0);
    /* and its early times are not overdamped, nor continuum */
    bk_scene_result_free(r);
    times[0] = 1e-10;
    r = run(&sc, "microtubule 0.1 ns");
    T = at(r, 0);
    bkt_ok(T && check(T, BK_SCENE_CHECK_OVERDAMPED)->holds == 0 &&
               check(T, BK_SCENE_CHECK_CONTINUUM)->holds == 0,
           "microtubule, 0.1 ns: outside the overdamped continuum model (%s | %s)",
           T ? check(T, BK_SCENE_CHECK_OVERDAMPED)->criterion : "-",
           T ? check(T, BK_SCENE_CHECK_CONTINUUM)->criterion : "-");
    bk_scene_result_free(r);
    /* no tau_f when lambda > L at every tau: null with a detail, labels by lambda/L */
    sp = bk_eps0_power(3.5, 1.0);
    sp.qmin = PI / 1e-6;
    times[0] = 1e-3;
    sc = scene(1e-6, 1e-4, 0.0, sp, 1, 1e-6);
    r = run(&sc, "no tau_f");
    T = at(r, 0);
    bkt_ok(r && !r->tau_f_found && strstr(r->tau_f_detail, "no crossover") && T &&
               T->tau_over_tau_f == 0.0 && T->regime == BK_SCENE_TERMINAL,
           "no crossover: tau_f null (%s), regime %s", r ? r->tau_f_detail : "-",
           T ? bk_scene_regime_name(T->regime) : "-");
    bk_scene_result_free(r);
}

/* the quench and friction checks */
static void test_quench_friction(void)
{
    times[0] = 1e-3;
    bk_scene sc = scene(10e-6, 17e-6, 0.0, thermal(), 1, 1e-6);
    bk_scene_result *r = run(&sc, "own lp");
    const bk_scene_time *T = at(r, 0);
    const bk_scene_check *q = check(T, BK_SCENE_CHECK_QUENCH),
                         *f = check(T, BK_SCENE_CHECK_FRICTION);
    const bk_scene_check *o = check(T, BK_SCENE_CHECK_OVERDAMPED);
    bkt_ok(q && q->holds == 0 && fabs(q->value - 1.0) < 1e-9 && f && f->holds == 0 && o &&
               o->holds == -1,
           "rod's own lp: the solvent's noise is as strong (%.3g), free-draining friction "
           "flagged, no diameter: overdamped unchecked",
           q ? q->value : 0.0);
    bk_scene_result_free(r);
    sc.initial = bk_eps0_thermal(17e-8); /* 100 times the temperature */
    sc.rod.d = 7e-9;
    r = run(&sc, "hot start");
    T = at(r, 0);
    q = check(T, BK_SCENE_CHECK_QUENCH);
    f = check(T, BK_SCENE_CHECK_FRICTION);
    bkt_ok(q && q->holds == 1 && fabs(q->value - 0.01) < 1e-9 && f && f->holds == 1,
           "initial lp = lp/100: quench holds (%.3g), slender-body friction (%s)",
           q ? q->value : 0.0, f ? f->criterion : "-");
    bk_scene_result_free(r);
}

int main(void)
{
    bk_library_init();
    test_tol_invariance();
    test_lambda_boundaries();
    test_cutoff_boundary();
    test_alpha_c_boundary();
    test_live_modes_boundary();
    test_check_boundaries();
    test_issue_cases();
    test_quench_friction();
    return bkt_done("test_regimes");
}
