/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_scene.c — the scene classifier (buckle/scene.h) and its JSON / query
 * front ends (POST /scene via bk_api_handle_json, GET /tension).
 *
 * One scene per classification branch.  Each asserts which effects were
 * included and which skipped, and proves every skip: the skipped effect is
 * computed here with the general solver (finite L, discrete modes, cutoffs,
 * in SI units as the scene would) and must change the scene's answer by
 * less than the scene's tolerance. */
#include <float.h>
#include <math.h>

#include <jansson.h>

#include "api.h"
#include "bk_test.h"
#include "buckle/adiabatic.h"
#include "buckle/scene.h"

#define PI 3.14159265358979323846

static const bk_scene_effect *effect(const bk_scene_time *T, enum bk_scene_effect_id id)
{
    for (int i = 0; i < T->neff; i++)
        if (T->effects[i].id == id)
            return &T->effects[i];
    return NULL;
}

static int included(const bk_scene_time *T, enum bk_scene_effect_id id)
{
    const bk_scene_effect *e = effect(T, id);
    return e ? e->included : -1;
}

static bk_scene make(double L, double lp, double t, unsigned obs, double tol)
{
    static double tt[1];
    bk_scene sc;
    memset(&sc, 0, sizeof sc);
    sc.rod.L = L;
    sc.rod.lp = lp;
    sc.solvent.eta = 1.0e-3;
    sc.solvent.T = 293.15;
    sc.initial = bk_eps0_thermal(0.0);
    sc.initial.Lambda = 0.0;
    tt[0] = t;
    sc.t = tt;
    sc.nt = 1;
    sc.observables = obs;
    sc.n_profile = 11;
    sc.tol = tol;
    return sc;
}

/* The "everything" answer: finite L, discrete modes (power and thermal),
 * the cutoffs as given; the values the scene returns must agree within tol. */
typedef struct {
    double f_mid, dR, dRG, f[11];
} full_t;

static int full_answer(const bk_scene *sc, const bk_units *u, double tau, int discrete,
                       int keep_cutoffs, full_t *out)
{
    bk_eps0 sp = sc->initial;
    if (sp.kind == BK_EPS0_THERMAL && sp.Lambda == 0.0)
        sp.Lambda = bk_thermal_Lambda(u->lp, 3);
    sp.zeta_hat = u->zeta_hat;
    if (!keep_cutoffs)
        sp.qmin = sp.qmax = 0.0;
    if (discrete)
        sp.modes = BK_EPS0_FREE;
    bk_adiabatic *a = bk_adiabatic_alloc();
    bk_error err;
    enum bk_status st = bk_adiabatic_solve(a, &sp, u->L, tau, fmin(sc->tol * 1e-3, 1e-8), &err);
    if (st == BK_OK) {
        bk_adiabatic_result r;
        bk_value g;
        BKT_OK(bk_adiabatic_get(a, &r, &err));
        st = bk_adiabatic_delta_RG(a, &g, &err);
        out->f_mid = u->kappa * r.phi_mid.val;
        out->dR = r.delta_R.val;
        out->dRG = g.val;
        double s[11];
        for (int i = 0; i < 11; i++)
            s[i] = u->L * i / 10.0;
        double phi[11];
        if (st == BK_OK)
            st = bk_adiabatic_profile(a, s, 11, NULL, phi, NULL, NULL, &err);
        for (int i = 0; i < 11; i++)
            out->f[i] = u->kappa * phi[i];
    }
    if (st != BK_OK)
        printf("full answer: %d %s\n", st, err.msg);
    bk_adiabatic_free(a);
    return st == BK_OK;
}

/* compare the scene's values with a full answer, relative to tol */
static void prove(const char *what, const bk_scene *sc, const bk_scene_time *T, const full_t *F)
{
    double tol = sc->tol;
    if (T->computed & BK_OBS_TENSION_MID) {
        double d = fabs(T->tension_mid.val - F->f_mid) / fabs(F->f_mid);
        bkt_ok(d < tol, "%s: skipping changed f_mid by %.2g < tol %.0e (%.6g vs %.6g N)", what, d,
               tol, T->tension_mid.val, F->f_mid);
    }
    if (T->computed & BK_OBS_DELTA_R) {
        double d = fabs(T->delta_R.val - F->dR) / fabs(F->dR);
        bkt_ok(d < tol, "%s: skipping changed delta_R by %.2g < tol %.0e", what, d, tol);
    }
    if (T->computed & BK_OBS_DELTA_RG) {
        double d = fabs(T->delta_RG.val - F->dRG) / fabs(F->dRG);
        bkt_ok(d < tol, "%s: skipping changed delta_RG by %.2g < tol %.0e", what, d, tol);
    }
    if (T->computed & BK_OBS_TENSION_PROFILE) {
        double w = 0.0, mx = 0.0;
        for (int i = 0; i < 11; i++)
            mx = fmax(mx, fabs(F->f[i]));
        for (int i = 0; i < 11; i++)
            w = fmax(w, fabs(T->f[i] - F->f[i]) / mx);
        bkt_ok(w < tol, "%s: skipping changed the profile by %.2g < tol %.0e", what, w, tol);
    }
}

static bk_scene_result *run(const bk_scene *sc)
{
    bk_scene_result *r = NULL;
    bk_error err;
    enum bk_status st = bk_scene_run(sc, &r, &err);
    bkt_ok(st == BK_OK && r && r->times[0].status == BK_OK, "scene runs: %d %s %s", st, err.msg,
           r ? r->times[0].message : "");
    return st == BK_OK ? r : NULL;
}

/* ---- branch 1: bulk power law ---------------------------------------------- */
static void test_bulk(void)
{
    /* a long rod (1 m, lp = 0.1 mm: not weakly bending, reported so) at 100 s,
     * with some 1e5 live modes (few enough for the test to sum them) */
    bk_scene sc = make(1.0, 1e-4, 1e2, BK_OBS_TENSION_MID | BK_OBS_DELTA_RG, 1e-3);
    bk_scene_result *r = run(&sc);
    if (!r)
        return;
    const bk_scene_time *T = &r->times[0];
    bkt_ok(T->regime == BK_SCENE_BULK, "bulk: regime %s", bk_scene_regime_name(T->regime));
    bkt_ok(T->method == BK_SCENE_METHOD_SIMILARITY, "bulk: method %s",
           bk_scene_method_name(T->method));
    bkt_ok(included(T, BK_SCENE_EFFECT_FREE_ENDS) == 0 &&
               included(T, BK_SCENE_EFFECT_END_INTERACTION) == 0 &&
               included(T, BK_SCENE_EFFECT_DISCRETENESS) == 0,
           "bulk: ends, their interaction and discreteness skipped");
    bkt_ok(T->type == BK_SCENE_TYPE_II && T->modes == BK_SCENE_MODES_CONTINUUM, "bulk: type II");
    /* f_mid = kappa sqrt(alpha_2/tau) */
    double want = r->units.kappa * sqrt(0.1462874573800864 / T->tau);
    bkt_ok(fabs(T->tension_mid.val - want) <= 1e-13 * want,
           "bulk: f_mid = kappa sqrt(alpha_2/tau) = %.6g N", want);
    full_t F;
    if (full_answer(&sc, &r->units, T->tau, 1, 1, &F))
        prove("bulk (finite L + discrete modes)", &sc, T, &F);
    bkt_ok(T->nchecks == 6 && T->checks[0].id == BK_SCENE_CHECK_WEAKLY_BENDING &&
               T->checks[0].holds == 0,
           "bulk: weakly bending reported as violated (%d checks)", T->nchecks);
    bk_scene_result_free(r);
}

/* ---- branch 2: independent boundary layers --------------------------------- */
static void test_layers(void)
{
    bk_scene sc = make(
        1.0, 1e-4, 1e4,
        BK_OBS_TENSION_PROFILE | BK_OBS_DELTA_R | BK_OBS_DELTA_RG | BK_OBS_TENSION_MID, 1e-3);
    bk_scene_result *r = run(&sc);
    if (!r)
        return;
    const bk_scene_time *T = &r->times[0];
    /* the ends matter to these observables although they are a thin layer */
    bkt_ok(T->regime == BK_SCENE_BULK && T->lambda_over_L <= BK_SCENE_BULK_LAMBDA_L,
           "layers: regime %s at lambda/L = %.3g", bk_scene_regime_name(T->regime),
           T->lambda_over_L);
    bkt_ok(T->method == BK_SCENE_METHOD_SIMILARITY, "layers: method %s",
           bk_scene_method_name(T->method));
    bkt_ok(included(T, BK_SCENE_EFFECT_FREE_ENDS) == 1 &&
               included(T, BK_SCENE_EFFECT_END_INTERACTION) == 0 &&
               included(T, BK_SCENE_EFFECT_DISCRETENESS) == 0,
           "layers: ends included, interaction and discreteness skipped");
    const bk_scene_effect *e = effect(T, BK_SCENE_EFFECT_END_INTERACTION);
    bkt_ok(e && strstr(e->criterion, "ends independent") && strstr(e->criterion, "lambda/L = "),
           "layers: criterion names lambda/L: %s", e ? e->criterion : "-");
    full_t F;
    if (full_answer(&sc, &r->units, T->tau, 1, 1, &F))
        prove("layers (finite L + discrete modes)", &sc, T, &F);
    bk_scene_result_free(r);
}

/* ---- branch 3: overlapping layers, continuum ------------------------------ */
static void test_overlap(void)
{
    /* microtubule-like: L = 20 um, lp = 5 mm, very early */
    bk_scene sc = make(
        20e-6, 5e-3, 1e-12,
        BK_OBS_TENSION_MID | BK_OBS_TENSION_PROFILE | BK_OBS_DELTA_R | BK_OBS_DELTA_RG, 1e-2);
    bk_scene_result *r = run(&sc);
    if (!r)
        return;
    const bk_scene_time *T = &r->times[0];
    bkt_ok(T->regime == BK_SCENE_OVERLAP, "overlap: regime %s", bk_scene_regime_name(T->regime));
    bkt_ok(T->method == BK_SCENE_METHOD_GENERAL, "overlap: method %s",
           bk_scene_method_name(T->method));
    bkt_ok(included(T, BK_SCENE_EFFECT_END_INTERACTION) == 1 &&
               included(T, BK_SCENE_EFFECT_DISCRETENESS) == 0,
           "overlap: interaction included, discreteness skipped (continuum)");
    full_t F;
    if (full_answer(&sc, &r->units, T->tau, 1, 1, &F))
        prove("overlap (discrete modes)", &sc, T, &F);
    /* the interaction mattered: the semi-infinite bulk differs by more than tol */
    bkt_ok(fabs(T->tension_mid.val - T->tension_bulk.val) > sc.tol * T->tension_mid.val,
           "overlap: f_mid %.6g differs from the bulk %.6g by more than tol", T->tension_mid.val,
           T->tension_bulk.val);
    bk_scene_result_free(r);
}

/* ---- branch 4: terminal relaxation, discrete modes ------------------------- */
static void test_terminal(void)
{
    bk_scene sc = make(20e-6, 5e-3, 1e-6, BK_OBS_TENSION_MID | BK_OBS_DELTA_R, 1e-2);
    bk_scene_result *r = run(&sc);
    if (!r)
        return;
    const bk_scene_time *T = &r->times[0];
    bkt_ok(T->regime == BK_SCENE_TERMINAL && T->tau_over_tau_f > 1.0,
           "terminal: regime %s at tau/tau_f = %.3g", bk_scene_regime_name(T->regime),
           T->tau_over_tau_f);
    bkt_ok(included(T, BK_SCENE_EFFECT_DISCRETENESS) == 1 &&
               T->modes == (T->live_modes < BK_SCENE_DISCRETE_LIVE ? BK_SCENE_MODES_DISCRETE
                                                                   : BK_SCENE_MODES_CONTINUUM),
           "terminal: discreteness included, modes %s (%.3g live)", bk_scene_modes_name(T->modes),
           T->live_modes);
    /* the scene's value is the discrete finite-rod solution ... */
    full_t Fd, Fc;
    if (full_answer(&sc, &r->units, T->tau, 1, 1, &Fd) &&
        full_answer(&sc, &r->units, T->tau, 0, 1, &Fc)) {
        bkt_ok(fabs(T->tension_mid.val - Fd.f_mid) <= 1e-6 * Fd.f_mid,
               "terminal: f_mid is the discrete finite-rod value");
        /* ... and the estimate that included it is conservative: the true
         * effect is below 10 x the estimated size (the safety factor) */
        double eff = fabs(Fc.f_mid - Fd.f_mid) / Fd.f_mid;
        const bk_scene_effect *d = effect(T, BK_SCENE_EFFECT_DISCRETENESS);
        bkt_ok(d && eff <= 10.0 * d->size,
               "terminal: discreteness changes f_mid by %.2g, within 10 x its estimate %.2g", eff,
               d ? d->size : 0.0);
    }
    bk_scene_result_free(r);
}

/* ---- branch 5: type I (power law beta < 1 with q_N) ------------------------ */
static void test_type1(void)
{
    bk_scene sc = make(0.01, 1e-4, 1e-3, BK_OBS_TENSION_MID | BK_OBS_LAMBDA, 1e-3);
    sc.initial = bk_eps0_power(0.0, 1e-4);
    sc.initial.qmax = 1e7;
    bk_scene_result *r = run(&sc);
    if (!r)
        return;
    const bk_scene_time *T = &r->times[0];
    bkt_ok(T->type == BK_SCENE_TYPE_I, "type I: type %s", bk_scene_type_name(T->type));
    bkt_ok(included(T, BK_SCENE_EFFECT_UPPER_CUTOFF) == 1, "type I: the cutoff is included");
    bkt_ok(included(T, BK_SCENE_EFFECT_FREE_ENDS) == 0 && T->method == BK_SCENE_METHOD_BULK_ROOT,
           "type I: mid-rod tension from the bulk root (%s)", bk_scene_method_name(T->method));
    full_t F;
    if (full_answer(&sc, &r->units, T->tau, 1, 1, &F))
        prove("type I (finite L + discrete modes)", &sc, T, &F);
    bkt_ok(r->lambda_def == BK_LAMBDA_B_OF_T, "type I: lambda from Eq. b-of-t (%s)",
           bk_lambda_def_name(r->lambda_def));
    bk_scene_result_free(r);
}

/* ---- branch 6: cutoffs skipped and included -------------------------------- */
static void test_cutoffs(void)
{
    /* type II with a far upper cutoff and a tiny lower one: both skipped */
    bk_scene sc = make(1.0, 1e-4, 1e2, BK_OBS_TENSION_MID, 1e-3);
    sc.initial = bk_eps0_power(2.0, PI * 1e-4);
    sc.initial.qmax = 1e14;
    sc.initial.qmin = 1e-3;
    bk_scene_result *r = run(&sc);
    if (!r)
        return;
    const bk_scene_time *T = &r->times[0];
    bkt_ok(included(T, BK_SCENE_EFFECT_UPPER_CUTOFF) == 0 &&
               included(T, BK_SCENE_EFFECT_LOWER_CUTOFF) == 0,
           "far cutoffs skipped: upper %s | lower %s",
           effect(T, BK_SCENE_EFFECT_UPPER_CUTOFF)
               ? effect(T, BK_SCENE_EFFECT_UPPER_CUTOFF)->criterion
               : "-",
           effect(T, BK_SCENE_EFFECT_LOWER_CUTOFF)
               ? effect(T, BK_SCENE_EFFECT_LOWER_CUTOFF)->criterion
               : "-");
    bkt_ok(T->method == BK_SCENE_METHOD_SIMILARITY, "far cutoffs: similarity (%s)",
           bk_scene_method_name(T->method));
    full_t F;
    if (full_answer(&sc, &r->units, T->tau, 1, 1, &F))
        prove("cutoffs skipped (with qmin, qmax, finite L, discrete)", &sc, T, &F);
    bk_scene_result_free(r);
    /* a near upper cutoff is included */
    sc.initial.qmax = 1e7;
    sc.initial.qmin = 0.0;
    r = run(&sc);
    if (!r)
        return;
    T = &r->times[0];
    bkt_ok(included(T, BK_SCENE_EFFECT_UPPER_CUTOFF) == 1, "near qmax included: %s",
           effect(T, BK_SCENE_EFFECT_UPPER_CUTOFF)
               ? effect(T, BK_SCENE_EFFECT_UPPER_CUTOFF)->criterion
               : "-");
    full_t F2, F0;
    if (full_answer(&sc, &r->units, T->tau, 1, 1, &F2) &&
        full_answer(&sc, &r->units, T->tau, 1, 0, &F0)) {
        prove("upper cutoff included", &sc, T, &F2);
        bkt_ok(fabs(F0.f_mid - F2.f_mid) > sc.tol * F2.f_mid,
               "near qmax: dropping it would change f_mid by %.2g > tol",
               fabs(F0.f_mid - F2.f_mid) / F2.f_mid);
    }
    bk_scene_result_free(r);
}

/* ---- branch 7: a table (discreteness not available) ------------------------ */
static void test_table(void)
{
    double q[4] = {1e2, 1e4, 1e6, 1e8}, e[4];
    for (int i = 0; i < 4; i++)
        e[i] = 1.0 / (PI * 1e-4 * q[i] * q[i]);
    bk_scene sc = make(1.0, 1e-4, 1e-6, BK_OBS_TENSION_MID | BK_OBS_DELTA_R, 1e-3);
    sc.initial = bk_eps0_table(q, e, 4);
    bk_scene_result *r = run(&sc);
    if (!r)
        return;
    const bk_scene_time *T = &r->times[0];
    const bk_scene_effect *d = effect(T, BK_SCENE_EFFECT_DISCRETENESS);
    bkt_ok(d && !d->included && strstr(d->criterion, "pi tau^(1/4)/L"),
           "table: discreteness not summed (%s)", d ? d->criterion : "-");
    bkt_ok(fabs(T->beta_eff - 2.0) < 1e-6 && T->type == BK_SCENE_TYPE_II,
           "table: local exponent %.6f, type %s", T->beta_eff, bk_scene_type_name(T->type));
    bkt_ok(T->method == BK_SCENE_METHOD_GENERAL, "table: %s", bk_scene_method_name(T->method));
    bk_scene_result_free(r);
}

/* ---- several times, and the cost -------------------------------------------- */
static void test_many(void)
{
    double t[20];
    for (int i = 0; i < 20; i++)
        t[i] = 1e-9 * pow(10.0, 0.6 * i);
    bk_scene sc = make(10e-6, 17e-6, 1.0, 31, 1e-6);
    sc.t = t;
    sc.nt = 20;
    bk_scene_result *r = NULL;
    bk_error err;
    enum bk_status st = bk_scene_run(&sc, &r, &err);
    bkt_ok(st == BK_OK && r->nt == 20, "actin, 20 times: %d %s", st, err.msg);
    int ok = 0, overlap = 0, term = 0;
    for (size_t i = 0; r && i < r->nt; i++) {
        ok += r->times[i].status == BK_OK;
        overlap += r->times[i].regime == BK_SCENE_OVERLAP;
        term += r->times[i].regime == BK_SCENE_TERMINAL;
    }
    bkt_ok(ok >= 19 && overlap > 0 && term > 0, "actin: %d solved, %d overlapping, %d terminal",
           ok, overlap, term);
    /* Eq. lambda-2: tau_f = (L zeta^1/2 Lambda^-1/2)^8... with Lambda = pi lp: the
     * free-draining zeta_perp = 4 pi eta of this scene (no diameter) */
    double kap = 17e-6 * BK_BOLTZMANN * 293.15, Lam = PI * 17e-6;
    double tf = pow(10e-6 * sqrt(0.5) / sqrt(Lam), 8.0) * 4.0 * PI * 1e-3 / kap;
    bkt_ok(r && r->tau_f_found && fabs(r->t_f.val - tf) < 1e-12 * tf,
           "actin: t_f = %.5g s (lambda_2(tau_f) = L: %.5g s)", r ? r->t_f.val : 0.0, tf);
    bk_scene_result_free(r);
}

/* The classifier's end-interaction estimate against the true finite-L effect
 * on the mid-rod tension, over L/lambda from 2 to 60 (continuum): the truth
 * must stay below 10 x the estimate (the safety factor of the decisions). */
static void test_estimates(void)
{
    double worst = 0.0;
    int n = 0;
    for (double L = 4e-5; L < 2e-3; L *= 1.5) {
        bk_scene sc = make(L, 1e-4, 1e2, BK_OBS_TENSION_MID, 1e-3);
        bk_scene_result *r = NULL;
        bk_error err;
        if (bk_scene_run(&sc, &r, &err) != BK_OK || r->times[0].status != BK_OK) {
            bkt_ok(0, "estimate scan L = %g: %s", L, err.msg);
            bk_scene_result_free(r);
            continue;
        }
        const bk_scene_time *T = &r->times[0];
        const bk_scene_effect *e = effect(T, BK_SCENE_EFFECT_END_INTERACTION);
        bk_eps0 sp = bk_eps0_thermal(1e-4);
        bk_adiabatic *a = bk_adiabatic_alloc();
        bk_value Pb, pb;
        BKT_OK(bk_adiabatic_bulk(&sp, L, T->tau, 1e-12, &Pb, &pb, NULL, &err));
        if (bk_adiabatic_solve(a, &sp, L, T->tau, 1e-10, &err) == BK_OK) {
            bk_adiabatic_result res;
            BKT_OK(bk_adiabatic_get(a, &res, &err));
            double truth = fabs(res.phi_mid.val - pb.val) / pb.val;
            if (truth > 1e-13) {
                double ratio = truth / e->size;
                worst = fmax(worst, ratio);
                bkt_ok(ratio <= 10.0,
                       "L/lambda = %.3g: end interaction %.2g, estimated %.2g (ratio %.2g)",
                       1.0 / T->lambda_over_L, truth, e->size, ratio);
                n++;
            }
        }
        bk_adiabatic_free(a);
        bk_scene_result_free(r);
    }
    bkt_ok(n >= 5, "end-interaction estimate checked at %d lengths (worst truth/estimate %.2g)",
           n, worst);
    printf("end-interaction estimate: worst truth/estimate %.3g over %d lengths (must be < 10)\n",
           worst, n);
}

/* The discreteness estimate against the true effect (discrete minus
 * continuum bulk tension) for 1 < beta < 3 over pi tau^(1/4)/L = 1e-3 .. 0.3. */
static void test_disc_estimates(void)
{
    double betas[3] = {1.5, 2.0, 2.5}, worst = 0.0;
    int n = 0;
    for (int ib = 0; ib < 3; ib++) {
        for (double L = 1e-5; L < 3e-3; L *= 3.0) {
            bk_scene sc = make(L, 1e-4, 1e2, BK_OBS_TENSION_MID, 1e-3);
            sc.initial = bk_eps0_power(betas[ib], 1e-3);
            bk_scene_result *r = NULL;
            bk_error err;
            if (bk_scene_run(&sc, &r, &err) != BK_OK || r->times[0].status != BK_OK) {
                bkt_ok(0, "disc scan: %s", err.msg);
                bk_scene_result_free(r);
                continue;
            }
            const bk_scene_time *T = &r->times[0];
            const bk_scene_effect *e = effect(T, BK_SCENE_EFFECT_DISCRETENESS);
            bk_eps0 c = sc.initial, d = c;
            d.modes = BK_EPS0_DISCRETE;
            bk_value Pc, pc, Pd, pd;
            if (bk_adiabatic_bulk(&c, L, T->tau, 1e-12, &Pc, &pc, NULL, &err) == BK_OK &&
                bk_adiabatic_bulk(&d, L, T->tau, 1e-12, &Pd, &pd, NULL, &err) == BK_OK) {
                double truth = fabs(pd.val - pc.val) / pc.val, ratio = truth / e->size;
                /* the asymptotic estimate decides where 10 x size ~ tol <= 0.1;
                 * where it is O(1) (a few live modes) inclusion is right anyway */
                if (e->size <= 0.1) {
                    worst = fmax(worst, ratio);
                    bkt_ok(ratio <= 10.0,
                           "beta %.1f, pi tau^1/4/L = %.2g: discreteness %.2g, estimated %.2g",
                           betas[ib], 3.14159265 * pow(T->tau, 0.25) / L, truth, e->size);
                    n++;
                } else {
                    bkt_ok(truth > 0.01 && e->included,
                           "beta %.1f: few live modes: discreteness %.2g and included", betas[ib],
                           truth);
                }
            }
            bk_scene_result_free(r);
        }
    }
    printf("discreteness estimate: worst truth/estimate %.3g over %d cases (must be < 10)\n",
           worst, n);
}

static void test_invalid(void)
{
    bk_scene sc = make(1.0, 1e-4, 1e-6, BK_OBS_TENSION_MID, 1e-3);
    bk_scene_result *r;
    bk_error err;
    bk_scene s2 = sc;
    s2.rod.L = -1.0;
    bkt_ok(bk_scene_run(&s2, &r, &err) == BK_EINVAL && strcmp(err.param, "L") == 0 && r == NULL,
           "negative L: BK_EINVAL");
    s2 = sc;
    s2.tol = 0.0;
    bkt_ok(bk_scene_run(&s2, &r, &err) == BK_EINVAL, "tol 0: BK_EINVAL");
    s2 = sc;
    s2.observables = 0;
    bkt_ok(bk_scene_run(&s2, &r, &err) == BK_EINVAL, "no observable: BK_EINVAL");
    s2 = sc;
    s2.initial = bk_eps0_power(3.5, 1.0);
    bkt_ok(bk_scene_run(&s2, &r, &err) == BK_EDOM, "beta 3.5 without qmin: BK_EDOM");
    double tn[1] = {-1.0};
    s2 = sc;
    s2.t = tn;
    bkt_ok(bk_scene_run(&s2, &r, &err) == BK_EINVAL, "negative time: BK_EINVAL");
    bk_scene_result_free(NULL);
}

/* ---- JSON front end ------------------------------------------------------ */
static int post(const char *body, bk_response *resp)
{
    bk_api_handle_json("scene", body, strlen(body), resp);
    return resp->status;
}

static const char *good =
    "{\"rod\": {\"L\": 10e-6, \"lp\": 17e-6}, \"solvent\": {\"eta\": 1.0e-3, \"T\": 293.15},"
    " \"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1e-3, 1e-2],"
    " \"observables\": [\"tension_mid\", \"tension_profile\", \"delta_R\"], \"n\": 5,"
    " \"tol\": 1e-6}";

static void test_json(void)
{
    bk_response a, b;
    int s = post(good, &a);
    bkt_ok(s == 200 && strcmp(a.content_type, "application/json") == 0, "POST /scene: 200 (%d)",
           s);
    json_t *j = json_loads(a.body, 0, NULL);
    json_t *t0 = json_array_get(json_object_get(j, "times"), 0);
    bkt_ok(
        json_is_object(json_object_get(t0, "tension_mid")) &&
            json_is_object(json_object_get(t0, "effects")) &&
            json_is_array(json_object_get(json_object_get(t0, "effects"), "included")) &&
            json_is_array(json_object_get(
                json_object_get(json_object_get(t0, "tension_profile"), "tension"), "value")) &&
            json_is_object(json_object_get(j, "units")) &&
            json_is_object(json_object_get(j, "tau_f")),
        "scene body: units, tau_f, times[].tension_mid, profile, effects");
    bkt_ok(json_object_get(t0, "delta_RG") == NULL && json_object_get(t0, "lambda") == NULL,
           "only the requested observables are in the body");
    json_decref(j);
    post(good, &b);
    bkt_ok(a.body_len == b.body_len && memcmp(a.body, b.body, a.body_len) == 0,
           "the same body twice gives the same bytes");
    bk_response_clear(&a);
    bk_response_clear(&b);
    struct {
        const char *body;
        int status;
        const char *param;
    } rows[] = {
        {"{", 400, NULL},
        {"[1,2]", 400, NULL},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5, \"color\": 1}, \"solvent\": {\"eta\": 1e-3, "
         "\"T\": 300}, \"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], "
         "\"observables\": [\"lambda\"]}",
         400, "rod.color"},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], \"observables\": "
         "[\"lambda\"], \"extra\": 1}",
         400, "extra"},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"thermal\"}, \"observables\": [\"lambda\"]}",
         400, "times"},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], \"observables\": "
         "[\"color\"]}",
         400, "observables"},
        {"{\"rod\": {\"L\": \"long\", \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], \"observables\": "
         "[\"lambda\"]}",
         400, "rod.L"},
        {"{\"rod\": {\"L\": -1, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], \"observables\": "
         "[\"lambda\"]}",
         400, "rod.L"},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"power\", \"beta\": 3.5, \"Lambda\": 1}, \"times\": [1], "
         "\"observables\": [\"lambda\"]}",
         422, "initial.qmin"},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"cubic\"}, \"times\": [1], \"observables\": "
         "[\"lambda\"]}",
         400, "initial.spectrum"},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": -3}, "
         "\"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], \"observables\": "
         "[\"lambda\"]}",
         400, "solvent.T"},
        {"{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, \"T\": 300}, "
         "\"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], \"observables\": "
         "[\"lambda\"], \"n\": 21.5}",
         400, "n"},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        bk_response r;
        int st = post(rows[i].body, &r);
        json_t *p = json_loads(r.body, 0, NULL);
        const char *param = json_string_value(json_object_get(p, "param"));
        bkt_ok(st == rows[i].status && strcmp(r.content_type, "application/problem+json") == 0 &&
                   (rows[i].param == NULL || (param && strcmp(param, rows[i].param) == 0)),
               "scene row %zu: %d (want %d), param %s (want %s): %s", i, st, rows[i].status,
               param ? param : "null", rows[i].param ? rows[i].param : "any",
               json_string_value(json_object_get(p, "detail")));
        json_decref(p);
        bk_response_clear(&r);
    }
    bk_response r;
    /* n = 21.0 is the integer 21: JSON does not tell them apart */
    {
        const char *body21 =
            "{\"rod\": {\"L\": 1e-5, \"lp\": 1e-5}, \"solvent\": {\"eta\": 1e-3, "
            "\"T\": 300}, \"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1], "
            "\"observables\": [\"tension_profile\"], \"n\": 21.0}";
        int st = post(body21, &r);
        json_t *p = st == 200 ? json_loads(r.body, 0, NULL) : NULL;
        json_t *sv = json_object_get(
            json_object_get(json_array_get(json_object_get(p, "times"), 0), "tension_profile"),
            "s");
        bkt_ok(st == 200 && json_array_size(sv) == 21, "n = 21.0 is taken as 21 (%d, %zu points)",
               st, json_array_size(sv));
        json_decref(p);
        bk_response_clear(&r);
    }
    bk_api_handle_json("tension", "{}", 2, &r);
    bkt_ok(r.status == 404, "JSON to another endpoint: 404");
    bk_response_clear(&r);
}

/* ---- GET /tension ---------------------------------------------------------- */
static void get(const char *const *words, bk_response *resp)
{
    bk_query *q = bk_query_new();
    for (; *words; words++)
        bk_query_add_word(q, *words);
    bk_api_handle("tension", q, resp);
    bk_query_free(q);
}

static void test_tension_endpoint(void)
{
    bk_response r;
    get((const char *[]){"spectrum=power", "beta=2", "L=10", "tau=1", "n=5", NULL}, &r);
    bkt_ok(r.status == 200, "/tension power: 200");
    json_t *j = json_loads(r.body, 0, NULL);
    const char *keys[] = {"s",     "Phi",     "tension",  "tension_bulk", "lambda",
                          "tau_f", "delta_R", "delta_RG", "accuracy",     NULL};
    int all = 1;
    for (int i = 0; keys[i]; i++)
        all &= json_object_get(j, keys[i]) != NULL;
    bkt_ok(all && json_array_size(json_object_get(json_object_get(j, "tension"), "value")) == 5,
           "/tension keys present");
    double pb = json_real_value(json_object_get(json_object_get(j, "tension_bulk"), "value"));
    bkt_ok(fabs(pb - sqrt(0.1462874573800864)) < 1e-14, "/tension phi_bulk = sqrt(alpha_2)");
    json_decref(j);
    bk_response_clear(&r);
    get((const char *[]){"spectrum=thermal", "lp=2", "L=10", "tau=1", "s=0,5", "format=csv",
                         NULL},
        &r);
    bkt_ok(r.status == 200 && strncmp(r.body, "# buckle ", 9) == 0 &&
               strstr(r.body, "\ns,Phi,Phi_err,tension,tension_err,release,release_err\n"),
           "/tension CSV: %.20s", r.body);
    bk_response_clear(&r);
    get((const char *[]){"spectrum=table", "q=0.5,1,2", "eps=1,0.5,0.1", "L=3", "tau=0.5", "n=3",
                         NULL},
        &r);
    bkt_ok(r.status == 200, "/tension table: %d", r.status);
    bk_response_clear(&r);
    get((const char *[]){"spectrum=power", "beta=0.5", "L=10", "tau=1", NULL}, &r);
    bkt_ok(r.status == 422, "/tension type I without qmax: 422 (%d)", r.status);
    bk_response_clear(&r);
    get((const char *[]){"spectrum=power", "beta=2", "tau=1", NULL}, &r);
    bkt_ok(r.status == 400, "/tension without L: 400");
    bk_response_clear(&r);
    get((const char *[]){"spectrum=power", "beta=2", "L=1", "tau=1", "lp=3", NULL}, &r);
    bkt_ok(r.status == 400, "/tension lp with spectrum=power: 400");
    bk_response_clear(&r);
    get((const char *[]){"spectrum=power", "beta=2", "L=1", "tau=1", "s=2", NULL}, &r);
    bkt_ok(r.status == 400, "/tension s beyond L: 400");
    bk_response_clear(&r);
}

/* ---- the labels' names: what the wire prints ------------------------------- */
static const char *type_of(int i)
{
    return bk_scene_type_name((enum bk_scene_type)i);
}
static const char *modes_of(int i)
{
    return bk_scene_modes_name((enum bk_scene_modes)i);
}
static const char *method_of(int i)
{
    return bk_scene_method_name((enum bk_scene_method)i);
}
static const char *effect_of(int i)
{
    return bk_scene_effect_name((enum bk_scene_effect_id)i);
}
static const char *check_of(int i)
{
    return bk_scene_check_name((enum bk_scene_check_id)i);
}
static void test_names(void)
{
    /* every enumerator has its own name, and one past the last is "?" */
    static const struct {
        const char *(*name)(int);
        int n;
        const char *want[9];
    } tabs[] = {
        {.name = type_of, .n = 5, .want = {"II", "I", "transient", "ground", "cutoff"}},
        {.name = modes_of, .n = 2, .want = {"continuum", "discrete"}},
        {.name = method_of,
         .n = 4,
         .want = {"similarity solutions (alpha_beta, type II boundary layer)",
                  "bulk root of the continuum constraint",
                  "general adiabatic solver (energy integral)",
                  "general adiabatic solver (energy integral) over the free rod's modes"}},
        {.name = effect_of,
         .n = 9,
         .want = {"free ends", "end interaction", "discreteness", "upper cutoff", "lower cutoff",
                  "anisotropy", "two components", "thermal noise", "longitudinal bending"}},
        {.name = check_of,
         .n = 6,
         .want = {"weakly bending", "length-scale separation", "overdamped", "continuum",
                  "quench", "friction"}},
    };
    int named = 0, total = 0;
    for (size_t t = 0; t < sizeof tabs / sizeof tabs[0]; t++) {
        for (int i = 0; i <= tabs[t].n; i++, total++) {
            const char *got = tabs[t].name(i), *want = i < tabs[t].n ? tabs[t].want[i] : "?";
            named += strcmp(got, want) == 0;
            bkt_ok(strcmp(got, want) == 0, "names %zu: %d is \"%s\" (want \"%s\")", t, i, got,
                   want);
        }
    }
    bkt_ok(named == 31 && total == 31, "names: %d of %d as the wire prints them", named, total);
}

int main(void)
{
    bk_library_init();
    json_object_seed(1);
    test_bulk();
    test_layers();
    test_overlap();
    test_terminal();
    test_type1();
    test_cutoffs();
    test_table();
    test_many();
    test_estimates();
    test_disc_estimates();
    test_invalid();
    test_json();
    test_tension_endpoint();
    test_names();
    return bkt_done("test_scene");
}
