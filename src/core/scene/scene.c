/* SPDX-License-Identifier: GPL-3.0-or-later */
/* scene.c — classify each time of a relaxing rod and compute only what the
 * requested observables need, by the cheapest valid method (scene.h).
 *
 * Estimates (relative sizes, before the safety factor 10 of scene.h):
 *   end interaction  2 Y e^(-k Xh) (1 + k Xh) / psi_b, Xh = L/(2 ell), from
 *                    the semi-infinite profile's tail psi_b - psi ~ Y e^(-k x),
 *                    k^2 = F'(psi_b) (the (1 + k Xh) covers the x e^(-kx) term
 *                    of the tension);
 *   free ends        2 ell D / (L psi_b), D = int_0^inf (psi_b - psi) dx, the
 *                    layers' share of int Phi ds (delta R_G and the mean);
 *   discreteness     the zeta-regularised Euler-Maclaurin difference between
 *                    the sum over the free rod's modes, sum_n D g((n + 1/2) D),
 *                    and int_0^inf g for g = q^-beta (A - 1), A - 1 = 2 q^2 psi +
 *                    (2 psi^2 - 2) q^4 + ..., D = pi tau^(1/4)/L, with the Hurwitz
 *                    zeta(s, 3/2) = (2^s - 1) zeta(s) - 2^s:
 *                    dF = 2 psi zeta(beta-2, 3/2) D^(3-beta) + (2 psi^2 - 2) zeta(beta-4, 3/2) D^(5-beta),
 *                    relative effect dF / (F'(psi_b) psi_b);
 *   upper cutoff     dF = (qmax tau^(1/4))^(1-beta)/(beta-1) (the released length
 *                    of the modes above it);
 *   lower cutoff     dF = 2 psi (qmin tau^(1/4))^(3-beta)/(3-beta).
 */
#include "buckle/scene.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_zeta.h>

#include "buckle/adiabatic.h"
#include "buckle/boundary.h"
#include "buckle/similarity.h"
#include "buckle/units.h"
#include "constants.h"
#include "regime.h"

#define SAFETY 10.0

static const struct {
    unsigned bit;
    const char *name;
} obs_tab[] = {
    {BK_OBS_TENSION_MID, "tension_mid"}, {BK_OBS_TENSION_PROFILE, "tension_profile"},
    {BK_OBS_LAMBDA, "lambda"},           {BK_OBS_DELTA_R, "delta_R"},
    {BK_OBS_DELTA_RG, "delta_RG"},       {BK_OBS_RELEASE, "release_profile"},
    {BK_OBS_SPECTRUM, "mode_spectrum"},  {BK_OBS_W2, "w2"},
    {BK_OBS_ENERGY, "bending_energy"},   {BK_OBS_DISSIPATION, "dissipation"},
};

const char *bk_observable_name(enum bk_observable o)
{
    for (size_t i = 0; i < sizeof obs_tab / sizeof obs_tab[0]; i++)
        if (obs_tab[i].bit == (unsigned)o)
            return obs_tab[i].name;
    return "?";
}

unsigned bk_observable_from_name(const char *name)
{
    for (size_t i = 0; i < sizeof obs_tab / sizeof obs_tab[0]; i++)
        if (strcmp(obs_tab[i].name, name) == 0)
            return obs_tab[i].bit;
    return 0;
}

const char *bk_scene_regime_name(enum bk_scene_regime r)
{
    switch (r) {
    case BK_SCENE_BULK: return "bulk power law";
    case BK_SCENE_LAYERS: return "boundary layers";
    case BK_SCENE_OVERLAP: return "overlapping layers";
    case BK_SCENE_TERMINAL: return "terminal relaxation";
    }
    return "?";
}

/* The wire's words for the labels of a time: one row per enum, in the
 * enum's order (test_scene checks every entry, and "?" past the last). */
enum { LABEL_TYPE, LABEL_MODES, LABEL_METHOD, LABEL_EFFECT, LABEL_CHECK };
static const char *const label_names[][BK_SCENE_EFFECT_LONGITUDINAL_BENDING + 1] = {
    [LABEL_TYPE] = {"II", "I", "transient", "ground", "cutoff"},
    [LABEL_MODES] = {"continuum", "discrete"},
    [LABEL_METHOD] = {"similarity solutions (alpha_beta, type II boundary layer)",
                      "bulk root of the continuum constraint",
                      "general adiabatic solver (energy integral)",
                      "general adiabatic solver (energy integral) over the free rod's modes"},
    [LABEL_EFFECT] = {"free ends", "end interaction", "discreteness", "upper cutoff",
                      "lower cutoff", "anisotropy", "two components", "thermal noise",
                      "longitudinal bending"},
    [LABEL_CHECK] = {"weakly bending", "length-scale separation", "overdamped", "continuum",
                     "quench", "friction"}};

static const char *label(int row, int i)
{
    const size_t n = sizeof label_names[0] / sizeof label_names[0][0];
    return i >= 0 && (size_t)i < n && label_names[row][i] ? label_names[row][i] : "?";
}

const char *bk_scene_type_name(enum bk_scene_type t)
{
    return label(LABEL_TYPE, (int)t);
}

const char *bk_scene_modes_name(enum bk_scene_modes m)
{
    return label(LABEL_MODES, (int)m);
}

const char *bk_scene_method_name(enum bk_scene_method m)
{
    return label(LABEL_METHOD, (int)m);
}

const char *bk_scene_effect_name(enum bk_scene_effect_id e)
{
    return label(LABEL_EFFECT, (int)e);
}

const char *bk_scene_check_name(enum bk_scene_check_id c)
{
    return label(LABEL_CHECK, (int)c);
}

void bk_scene_result_free(bk_scene_result *r)
{
    if (r == NULL)
        return;
    for (size_t i = 0; i < r->nt; i++) {
        bk_scene_time *T = &r->times[i];
        double *owned[] = {T->s, T->f,  T->f_err,  T->deps, T->deps_err,
                           T->q, T->eq, T->eq_err, T->e0q};
        for (size_t k = 0; k < sizeof owned / sizeof owned[0]; k++)
            free(owned[k]);
    }
    free(r->times);
    free(r);
}

/* One row of an effect or check list: its flag and number (DBL_MAX when
 * not finite) and the criterion text, printf-style. */
typedef struct {
    int *flag;
    double *num;
    char *text;
    size_t ntext;
} row_t;

__attribute__((format(printf, 4, 0))) static void fill_row(row_t r, int flag, double num,
                                                           const char *fmt, va_list ap)
{
    *r.flag = flag;
    *r.num = isfinite(num) ? num : DBL_MAX;
    vsnprintf(r.text, r.ntext, fmt, ap);
}

BK_PRINTF(5, 6)
static void add_effect(bk_scene_time *T, enum bk_scene_effect_id id, int included, double size,
                       const char *fmt, ...)
{
    if (T->neff >= BK_SCENE_MAX_EFFECTS)
        return;
    bk_scene_effect *e = &T->effects[T->neff++];
    e->id = id;
    va_list ap;
    va_start(ap, fmt);
    fill_row((row_t){&e->included, &e->size, e->criterion, sizeof e->criterion}, included, size,
             fmt, ap);
    va_end(ap);
}

BK_PRINTF(5, 6)
static void add_check(bk_scene_time *T, enum bk_scene_check_id id, int holds, double value,
                      const char *fmt, ...)
{
    if (T->nchecks < BK_SCENE_MAX_CHECKS) {
        bk_scene_check *c = &T->checks[T->nchecks++];
        c->id = id;
        va_list ap;
        va_start(ap, fmt);
        fill_row((row_t){&c->holds, &c->value, c->criterion, sizeof c->criterion}, holds, value,
                 fmt, ap);
        va_end(ap);
    }
}

/* zeta(s) for real s != 1 (GSL), 0 on failure */
static double zeta(double s)
{
    gsl_sf_result r;
    if (gsl_sf_zeta_e(s, &r) != GSL_SUCCESS || !isfinite(r.val))
        return 0.0;
    return r.val;
}

/* Hurwitz zeta(s, 3/2) = sum_{n>=1} (n + 1/2)^-s, continued to s < 1:
 * zeta(s, 1/2) = (2^s - 1) zeta(s), minus the n = 0 term 2^s */
static double zeta_32(double s)
{
    return (exp2(s) - 1.0) * zeta(s) - exp2(s);
}

/* local exponent -dln eps0/dln q of a spectrum at q */
static double local_beta(const bk_eps0 *sp, double q)
{
    if (sp->kind != BK_EPS0_TABLE)
        return sp->beta;
    double lo = sp->q[0] * 1.0001, hi = sp->q[sp->n - 1] / 1.0001;
    q = fmin(fmax(q, lo * 1.01), hi / 1.01);
    double a = bk_eps0_eval(sp, q / 1.01), b = bk_eps0_eval(sp, q * 1.01);
    if (!(a > 0.0 && b > 0.0))
        return 2.0;
    return -(log(b) - log(a)) / (2.0 * log(1.01));
}

typedef struct {
    const bk_scene *sc;
    bk_units u;
    bk_eps0 sp; /* SI, continuum, defaults filled in          */
    double tol;
    bk_adiabatic *e; /* scratch: one end of the semi-infinite rod  */
    bk_adiabatic *a; /* the general solver                         */
    int simclass;    /* type II power law without cutoffs          */
    int sim_ready;
    bk_adiabatic_end sim; /* its tau-independent scaled data            */
    bk_value alpha;       /* alpha_beta (bk_similarity_alpha)           */
    bk_value tau_f;
    int tau_f_found;
    double eps_wb;      /* stored length int_{pi/L} eps0 dq (0: infinite) */
    double ac_beta, ac; /* the last type I bound alpha_c(ac_beta)     */
} ctx_t;

/* Everything one time needs between its steps. */
typedef struct {
    bk_adiabatic_end sm;
    double ell, st4, Q, Dt, lam;
    double e_far, e_bl, e_disc, e_up, e_lo, nlive;
    int sim, sim_ok, ends_far, bulk_rg, can_disc, inc_disc, inc_up, inc_lo, disc_fallback;
    int need_gen;
    bk_eps0 se; /* the spectrum the computation uses          */
    bk_value phib, Pbse;
    bk_adiabatic_result ar;
} step_t;

static double lambda_beta(const bk_eps0 *sp, double tau)
{
    return exp(-0.5 * log(bk_eps0_zeta(sp)) + 0.5 * (sp->beta - 1.0) * log(sp->Lambda) +
               0.125 * (3.0 - sp->beta) * log(tau));
}

static enum bk_status prepare_sim(ctx_t *c, bk_error *err)
{
    if (c->sim_ready)
        return BK_OK;
    enum bk_status st;
    /* the scaled problem psi'' = F_beta(psi) does not depend on tau, Lambda or zeta */
    bk_eps0 s1 = bk_eps0_power(c->sp.beta, 1.0);
    if ((st = bk_adiabatic_end_solve(c->e, &s1, 1.0, 1.0, c->tol, 1, &c->sim, err)) != BK_OK)
        return st;
    if ((st = bk_similarity_alpha(c->sp.beta, c->tol, &c->alpha, err)) != BK_OK)
        return st;
    c->sim_ready = 1;
    return BK_OK;
}

static int has(unsigned obs, unsigned bit)
{
    return (obs & bit) != 0;
}

/* observables only the general solver gives */
#define OBS_GENERAL                                                                              \
    (BK_OBS_RELEASE | BK_OBS_SPECTRUM | BK_OBS_W2 | BK_OBS_ENERGY | BK_OBS_DISSIPATION)

/* Step 1: the bulk and the scaled tail by the cheapest route; lambda, Q and
 * the live modes of the free rod (k_n L ~ (n + 1/2) pi below sqrt(2) Q L). */
static enum bk_status time_bulk(ctx_t *c, bk_scene_time *T, step_t *P, bk_error *err)
{
    const double L = c->u.L, tau = T->tau;
    enum bk_status st;
    P->sim = c->simclass;
    if (P->sim) {
        if ((st = prepare_sim(c, err)) != BK_OK)
            return st;
        P->sm = c->sim;
        P->ell = lambda_beta(&c->sp, tau);
        P->lam = P->ell;
        T->lambda.val = P->lam;
        T->lambda.err = 8.0 * DBL_EPSILON * P->lam;
    } else {
        /* lambda alone needs the bulk only: no ends, no tail */
        int with_end = (c->sc->observables & ~(unsigned)BK_OBS_LAMBDA) != 0;
        if ((st = bk_adiabatic_end_solve(c->e, &c->sp, L, tau, c->tol, with_end, &P->sm, err)) !=
            BK_OK)
            return st;
        P->ell = P->sm.ell;
        P->lam = P->sm.lambda.val;
        T->lambda = P->sm.lambda;
    }
    double psi_b = P->sm.psi_b;
    T->lambda_over_L = P->lam / L;
    T->alpha_bulk = 0.25 * psi_b * psi_b;
    P->Q = sqrt(0.5 * psi_b) / P->st4; /* sqrt(Phi_b/(2 tau)) */
    T->live_modes = fmax(0.0, sqrt(2.0) * P->Q * L / BKP_PI - 0.5);
    T->tau_over_tau_f = c->tau_f_found ? tau / c->tau_f.val : 0.0;
    return BK_OK;
}

/* Step 2: the effects' relative sizes (skipped when SAFETY x size < tol) */
static void time_estimates(const ctx_t *c, const bk_scene_time *T, step_t *P)
{
    const bk_eps0 *sp = &c->sp;
    const bk_adiabatic_end *sm = &P->sm;
    double L = c->u.L, st4 = P->st4, psi_b = sm->psi_b, Fp = sm->dF_b;
    double Xh = 0.5 * L / P->ell;
    double lfar = sm->lnY - sm->k * Xh + log(2.0 * (1.0 + sm->k * Xh) / psi_b);
    P->e_far = lfar < -700.0 ? 0.0 : exp(fmin(lfar, BKP_EXP_CAP));
    P->e_bl = 2.0 * P->ell * sm->D.val / (L * psi_b);
    P->Dt = BKP_PI * st4 / L; /* scaled mode spacing */
    double be = T->beta_eff, Dt = P->Dt, e;
    if (sp->qmin > 0.0) {
        double qa = sp->qmin * st4;
        e = Dt * psi_b * pow(qa, 2.0 - be) +
            2.0 * psi_b * fabs(zeta_32(be - 2.0)) * pow(Dt, 3.0 - be);
    } else {
        e = 2.0 * psi_b * fabs(zeta_32(be - 2.0)) * pow(Dt, 3.0 - be) +
            fabs(2.0 * psi_b * psi_b - 2.0) * fabs(zeta_32(be - 4.0)) * pow(Dt, 5.0 - be);
    }
    e /= Fp * psi_b;
    /* the estimate is asymptotic in the mode spacing: with a few live modes
     * (spacing >~ 0.3 tau^-1/4) the effect is O(1) whatever it says */
    if (Dt > 0.3)
        e = fmax(e, 1.0);
    if (bkp_regime_of(be) == BK_REGIME_GROUND || !isfinite(e))
        e = 1.0; /* beta >= 3: the lowest modes dominate, O(1) */
    P->e_disc = e;
    P->e_up = P->e_lo = 0.0;
    if (sp->kind != BK_EPS0_TABLE && sp->qmax > 0.0)
        P->e_up = bkp_regime_of(sp->beta) != BK_REGIME_I
                      ? pow(sp->qmax * st4, 1.0 - sp->beta) / (sp->beta - 1.0) / (Fp * psi_b)
                      : 1.0;
    if (sp->kind != BK_EPS0_TABLE && sp->qmin > 0.0)
        P->e_lo = bkp_regime_of(sp->beta) != BK_REGIME_GROUND
                      ? 2.0 * pow(sp->qmin * st4, 3.0 - sp->beta) / (3.0 - sp->beta) / Fp
                      : 1.0;
}

/* Step 3: which effects the computation includes, with what method */
static enum bk_status time_plan(ctx_t *c, bk_scene_time *T, step_t *P, bk_error *err)
{
    const bk_eps0 *sp = &c->sp;
    const double thr = c->tol / SAFETY, L = c->u.L;
    unsigned obs = c->sc->observables;
    P->ends_far = P->e_far < thr;
    P->bulk_rg = P->e_bl < thr;
    P->can_disc = sp->kind != BK_EPS0_TABLE;
    P->inc_disc = P->e_disc >= thr && P->can_disc;
    P->inc_up = sp->kind != BK_EPS0_TABLE && sp->qmax > 0.0 && P->e_up >= thr;
    P->inc_lo = sp->kind != BK_EPS0_TABLE && sp->qmin > 0.0 && P->e_lo >= thr;
    P->se = *sp;
    if (sp->kind != BK_EPS0_TABLE) {
        if (!P->inc_up)
            P->se.qmax = 0.0;
        if (!P->inc_lo)
            P->se.qmin = 0.0;
    }
    P->nlive = BKP_QT_MAX / P->Dt;
    P->disc_fallback = 0;
    if (P->inc_disc) {
        if (P->nlive <= BK_ADIABATIC_MODES_MAX) {
            P->se.modes = BK_EPS0_FREE;
        } else {
            /* too many live modes to sum: the lowest mode as a cutoff */
            P->se.qmin = fmax(P->se.qmin, bk_free_mode_x(1.0) / L);
            P->disc_fallback = 1;
        }
    }
    /* the similarity solutions hold when what is left is a cutoff-free type II
     * power law */
    P->sim_ok = sp->kind != BK_EPS0_TABLE && bkp_regime_of(sp->beta) == BK_REGIME_II &&
                !P->inc_disc && !P->inc_up && !P->inc_lo;
    if (P->sim_ok && !P->sim) {
        enum bk_status st = prepare_sim(c, err);
        if (st != BK_OK)
            return st;
        /* the values come from the cutoff-free problem: so do their tail data */
        P->sm = c->sim;
        P->ell = lambda_beta(sp, T->tau);
    }
    int sim_far = P->sim_ok && P->ends_far;
    P->need_gen = (has(obs, BK_OBS_TENSION_MID) && !P->ends_far) ||
                  (has(obs, BK_OBS_TENSION_PROFILE) && !sim_far) ||
                  (has(obs, BK_OBS_DELTA_R) && !sim_far) ||
                  (has(obs, BK_OBS_DELTA_RG) && !P->bulk_rg && !sim_far) ||
                  (obs & OBS_GENERAL) != 0;
    return BK_OK;
}

/* Step 4: the general solver where needed, and the bulk tension */
static enum bk_status time_solve(ctx_t *c, bk_scene_time *T, step_t *P, bk_error *err)
{
    enum bk_status st;
    double tau = T->tau, L = c->u.L;
    T->method = P->sim_ok ? BK_SCENE_METHOD_SIMILARITY : BK_SCENE_METHOD_BULK_ROOT;
    memset(&P->ar, 0, sizeof P->ar);
    if (P->need_gen) {
        if ((st = bk_adiabatic_solve(c->a, &P->se, L, tau, c->tol, err)) != BK_OK)
            return st;
        if ((st = bk_adiabatic_get(c->a, &P->ar, err)) != BK_OK)
            return st;
        T->method = P->se.modes == BK_EPS0_FREE ? BK_SCENE_METHOD_GENERAL_FREE_MODES
                                                : BK_SCENE_METHOD_GENERAL;
    }
    P->Pbse.val = P->Pbse.err = 0.0;
    if (P->sim_ok) {
        double sa = sqrt(c->alpha.val);
        P->phib.val = sa / sqrt(tau);
        P->phib.err = 0.5 * c->alpha.err / sa / sqrt(tau);
    } else if (P->need_gen) {
        P->phib = P->ar.phi_bulk;
    } else {
        if ((st = bk_adiabatic_bulk(&P->se, L, tau, c->tol, &P->Pbse, &P->phib, NULL, err)) !=
            BK_OK)
            return st;
    }
    T->tension_bulk.val = c->u.kappa * P->phib.val;
    T->tension_bulk.err = c->u.kappa * P->phib.err;
    return BK_OK;
}

static double *alloc_n(size_t n)
{
    return malloc((n ? n : 1) * sizeof(double));
}

/* Step 5a: mid-rod tension and the profile */
static enum bk_status obs_tension(ctx_t *c, bk_scene_time *T, step_t *P, bk_error *err)
{
    const bk_scene *sc = c->sc;
    double kappa = c->u.kappa, L = c->u.L;
    unsigned obs = sc->observables;
    if (has(obs, BK_OBS_LAMBDA))
        T->computed |= BK_OBS_LAMBDA;
    if (has(obs, BK_OBS_TENSION_MID)) {
        if (P->ends_far) {
            T->tension_mid = T->tension_bulk;
        } else {
            T->tension_mid.val = kappa * P->ar.phi_mid.val;
            T->tension_mid.err = kappa * P->ar.phi_mid.err;
        }
        T->computed |= BK_OBS_TENSION_MID;
    }
    if (!has(obs, BK_OBS_TENSION_PROFILE | BK_OBS_RELEASE))
        return BK_OK;
    size_t n = sc->n_profile;
    if ((T->s = alloc_n(n)) == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    for (size_t j = 0; j < n; j++)
        T->s[j] = j + 1 == n ? L : L * (double)j / (double)(n - 1);
    if (!has(obs, BK_OBS_TENSION_PROFILE))
        return BK_OK;
    T->f = alloc_n(n);
    T->f_err = alloc_n(n);
    double *xi = alloc_n(n), *chi = alloc_n(n);
    enum bk_status st = BK_ENOMEM;
    if (!T->f || !T->f_err || !xi || !chi) {
        st = bk_error_set(err, BK_ENOMEM, "", "out of memory");
    } else if (P->sim_ok && P->ends_far) {
        for (size_t j = 0; j < n; j++)
            xi[j] = fmin(T->s[j], L - T->s[j]) / P->ell;
        bk_profile_info info;
        st = bk_boundary_type2(c->sp.beta, xi, n, c->tol, NULL, NULL, chi, &info, err);
        if (st == BK_OK)
            for (size_t j = 0; j < n; j++) {
                T->f[j] = kappa * P->phib.val * chi[j];
                T->f_err[j] = kappa * (P->phib.err * fabs(chi[j]) + P->phib.val * info.err_chi);
            }
    } else {
        st = bk_adiabatic_profile(c->a, T->s, n, NULL, T->f, NULL, T->f_err, err);
        for (size_t j = 0; j < n; j++) {
            T->f[j] *= kappa;
            T->f_err[j] *= kappa;
        }
    }
    free(xi);
    free(chi);
    if (st == BK_OK)
        T->computed |= BK_OBS_TENSION_PROFILE;
    return st;
}

/* Step 5b: delta R_par (Eq. del-r-exact, corrected) and delta R_G_par (Eq. dtrg2) */
static enum bk_status obs_ends(ctx_t *c, bk_scene_time *T, step_t *P, bk_error *err)
{
    const bk_eps0 *sp = &c->sp;
    unsigned obs = c->sc->observables;
    double tau = T->tau, L = c->u.L;
    int sim_far = P->sim_ok && P->ends_far;
    enum bk_status st;
    if (has(obs, BK_OBS_DELTA_R)) {
        if (sim_far) {
            /* 2 eps_s lambda psi'(0), psi'(0) of the similarity profile */
            bk_profile_info info;
            double x0 = 0.0, ch;
            if ((st = bk_boundary_type2(sp->beta, &x0, 1, c->tol, NULL, NULL, &ch, &info, err)) !=
                BK_OK)
                return st;
            double es_ln =
                (1.0 - sp->beta) * log(sp->Lambda) + 0.25 * (sp->beta - 1.0) * log(tau);
            double pre = 2.0 * exp(es_ln) * P->ell;
            T->delta_R.val = pre * info.psi_prime_0;
            T->delta_R.err = pre * info.psi_prime_0_err + 8.0 * DBL_EPSILON * T->delta_R.val;
        } else {
            T->delta_R = P->ar.delta_R;
        }
        T->computed |= BK_OBS_DELTA_R;
    }
    if (has(obs, BK_OBS_DELTA_RG)) {
        double pre = 2.0 * sqrt(3.0) * sqrt(tau) / (bk_eps0_zeta(sp) * L);
        if (P->bulk_rg && !P->need_gen) {
            /* R_G dR_G/dtau = phi_b/zeta, i.e. 2 sqrt3 Phi_b/(zeta L) */
            double Pb = P->sim_ok ? 2.0 * sqrt(c->alpha.val) : P->Pbse.val / sqrt(tau);
            T->delta_RG.val = pre * Pb;
            T->delta_RG.err =
                pre * (P->sim_ok ? c->alpha.err / sqrt(c->alpha.val) : P->Pbse.err / sqrt(tau));
        } else if (sim_far) {
            const bk_adiabatic_end *sm = &P->sm;
            T->delta_RG.val = pre * (sm->psi_b - 2.0 * P->ell * sm->D.val / L);
            T->delta_RG.err =
                pre * (2.0 * P->ell * sm->D.err / L + 4.0 * DBL_EPSILON * sm->psi_b +
                       c->alpha.err / sqrt(c->alpha.val));
        } else {
            if ((st = bk_adiabatic_delta_RG(c->a, &T->delta_RG, err)) != BK_OK)
                return st;
        }
        T->computed |= BK_OBS_DELTA_RG;
    }
    return BK_OK;
}

/* Step 5c: release, mode spectrum, w^2, bending energy, dissipation (SI) */
static enum bk_status obs_general(ctx_t *c, bk_scene_time *T, bk_error *err)
{
    unsigned obs = c->sc->observables;
    size_t n = c->sc->n_profile;
    double L = c->u.L, kappa = c->u.kappa;
    enum bk_status st;
    if (!(obs & OBS_GENERAL))
        return BK_OK;
    if (has(obs, BK_OBS_RELEASE)) {
        if ((T->deps = alloc_n(n)) == NULL || (T->deps_err = alloc_n(n)) == NULL)
            return bk_error_set(err, BK_ENOMEM, "", "out of memory");
        if ((st = bk_adiabatic_release(c->a, T->s, n, T->deps, T->deps_err, err)) != BK_OK)
            return st;
        T->computed |= BK_OBS_RELEASE;
    }
    if (has(obs, BK_OBS_SPECTRUM)) {
        T->q = alloc_n(n);
        T->eq = alloc_n(n);
        T->eq_err = alloc_n(n);
        T->e0q = alloc_n(n);
        if (!T->q || !T->eq || !T->eq_err || !T->e0q)
            return bk_error_set(err, BK_ENOMEM, "", "out of memory");
        bk_adiabatic_spectrum_grid(&c->sp, c->u.L, T->tau, T->q, n);
        if ((st = bk_adiabatic_spectrum(c->a, 0.5 * L, T->q, n, T->eq, T->eq_err, err)) != BK_OK)
            return st;
        for (size_t j = 0; j < n; j++)
            T->e0q[j] = bk_eps0_eval(&c->sp, T->q[j]);
        T->computed |= BK_OBS_SPECTRUM;
    }
    if (obs & (BK_OBS_W2 | BK_OBS_ENERGY | BK_OBS_DISSIPATION)) {
        bk_adiabatic_energetics en;
        if ((st = bk_adiabatic_energetics_get(c->a, &en, err)) != BK_OK)
            return st;
        double pw = kappa * c->u.tau_per_s; /* kappa^2/zeta_perp */
        T->w2 = en.w2;
        T->energy.val = kappa * en.energy.val;
        T->energy.err = kappa * en.energy.err;
        T->dissipation.val = pw * en.dissipation.val;
        T->dissipation.err = pw * en.dissipation.err;
        T->computed |= obs & (BK_OBS_W2 | BK_OBS_ENERGY | BK_OBS_DISSIPATION);
    }
    return BK_OK;
}

/* alpha_c(beta) of the type I profile, cached (0 for beta <= -1, -1 if it
 * could not be computed) */
static double alpha_c_of(ctx_t *c, double beta)
{
    if (beta == c->ac_beta)
        return c->ac;
    bk_value v;
    c->ac = bk_boundary_type1_bound(beta, 1e-10, &v, NULL) == BK_OK ? v.val : -1.0;
    c->ac_beta = beta;
    return c->ac;
}

/* Step 6: regime, type and modes by the paper's criteria (scene.h), never by tol */
static void classify(ctx_t *c, bk_scene_time *T, const step_t *P)
{
    const bk_eps0 *sp = &c->sp;
    double lL = T->lambda_over_L, beta = T->beta_eff, st4 = P->st4;
    if (c->tau_f_found ? T->tau > c->tau_f.val : lL > 1.0)
        T->regime = BK_SCENE_TERMINAL;
    else if (lL <= BK_SCENE_BULK_LAMBDA_L)
        T->regime = BK_SCENE_BULK;
    else if (lL <= BK_SCENE_LAYERS_LAMBDA_L)
        T->regime = BK_SCENE_LAYERS;
    else
        T->regime = BK_SCENE_OVERLAP;
    T->modes = T->live_modes < BK_SCENE_DISCRETE_LIVE ? BK_SCENE_MODES_DISCRETE
                                                      : BK_SCENE_MODES_CONTINUUM;
    double qhi = sp->kind == BK_EPS0_TABLE ? sp->q[sp->n - 1] : sp->qmax;
    double qlo = sp->kind == BK_EPS0_TABLE ? sp->q[0] : sp->qmin;
    char *why = T->type_criterion;
    size_t nw = sizeof T->type_criterion;
    T->alpha_c = 0.0;
    if (qhi > 0.0 && qhi * st4 < 1.0) {
        T->type = BK_SCENE_TYPE_CUTOFF;
        snprintf(why, nw,
                 "q_max tau^(1/4) = %.3g < 1: the modes at the cutoff have not relaxed yet (Eq. "
                 "cut-off-condition q_N >> Q ~ tau^(-1/4) fails)",
                 qhi * st4);
    } else if (bkp_regime_of(beta) == BK_REGIME_GROUND || (qlo > 0.0 && qlo * st4 > 1.0)) {
        T->type = BK_SCENE_TYPE_GROUND;
        if (bkp_regime_of(beta) == BK_REGIME_GROUND)
            snprintf(why, nw, "beta = %.3g >= 3: the lowest modes dominate (ground state)", beta);
        else
            snprintf(why, nw,
                     "q_min tau^(1/4) = %.3g > 1: the modes down to the lower cutoff have "
                     "relaxed; the lowest modes carry the tension",
                     qlo * st4);
    } else if (bkp_regime_of(beta) == BK_REGIME_I) {
        double ac = alpha_c_of(c, beta);
        T->alpha_c = fmax(ac, 0.0);
        int peaked = ac >= 0.0 && T->alpha_bulk >= ac;
        T->type = peaked ? BK_SCENE_TYPE_I : BK_SCENE_TYPE_TRANSIENT;
        snprintf(why, nw,
                 "beta = %.3g <= 1, q_max tau^(1/4) = %.3g >= 1 and alpha_bulk = %.3g %s "
                 "alpha_c = %.3g: %s",
                 beta, qhi * st4, T->alpha_bulk, peaked ? ">=" : "<", T->alpha_c,
                 peaked ? "the type I cascade (Sec. ass; its boundary layer exists)"
                        : "no type I boundary layer exists yet (between the cutoff regime "
                          "and type I)");
    } else {
        T->type = BK_SCENE_TYPE_II;
        snprintf(why, nw,
                 "1 < beta = %.3g < 3%s: the self-affine type II relaxation (Sec. "
                 "similarity_solutions)",
                 beta, qhi > 0.0 ? " and q_max tau^(1/4) >= 1" : " without an upper cutoff");
    }
}

/* Step 7a: the effects of the ends and of the finite length */
static void report_ends(const ctx_t *c, bk_scene_time *T, const step_t *P)
{
    unsigned obs = c->sc->observables;
    double lL = T->lambda_over_L, tol = c->tol;
    int ends_used = has(obs, BK_OBS_TENSION_PROFILE) || has(obs, BK_OBS_DELTA_R) ||
                    (has(obs, BK_OBS_DELTA_RG) && !P->bulk_rg) ||
                    (has(obs, BK_OBS_TENSION_MID) && !P->ends_far) || (obs & OBS_GENERAL);
    if (ends_used)
        add_effect(T, BK_SCENE_EFFECT_FREE_ENDS, 1, P->e_bl,
                   "lambda/L = %.3g: the boundary layers hold a share 2 ell D/(L psi_b) = %.2g "
                   "of int Phi ds%s",
                   lL, P->e_bl,
                   has(obs, BK_OBS_TENSION_PROFILE) || has(obs, BK_OBS_DELTA_R)
                       ? "; the profile and delta_R are end effects"
                       : "");
    else
        add_effect(T, BK_SCENE_EFFECT_FREE_ENDS, 0,
                   has(obs, BK_OBS_DELTA_RG) ? P->e_bl : P->e_far,
                   "lambda/L = %.3g: the ends change the requested mid-rod values by ~%.1e "
                   "(x10 < tol %.1e)",
                   lL, has(obs, BK_OBS_DELTA_RG) ? P->e_bl : P->e_far, tol);
    if (!P->ends_far)
        add_effect(T, BK_SCENE_EFFECT_END_INTERACTION, 1, P->e_far,
                   "lambda/L = %.3g: the two boundary layers overlap (influence of the far end "
                   "at L/2 ~ %.1e); general solver on the finite rod",
                   lL, P->e_far);
    else if (P->need_gen)
        add_effect(T, BK_SCENE_EFFECT_END_INTERACTION, 1, P->e_far,
                   "lambda/L = %.3g: ends independent (influence at L/2 ~ %.1e), finite L "
                   "included at no extra cost by the general solver",
                   lL, P->e_far);
    else
        add_effect(T, BK_SCENE_EFFECT_END_INTERACTION, 0, P->e_far,
                   "lambda/L = %.3g: ends independent (influence of the far end at L/2 ~ %.1e, "
                   "x10 < tol %.1e)",
                   lL, P->e_far, tol);
}

/* Step 7b: discreteness and the cutoffs */
static void report_spectrum(const ctx_t *c, bk_scene_time *T, const step_t *P)
{
    const bk_eps0 *sp = &c->sp;
    const double thr = c->tol / SAFETY, st4 = P->st4;
    if (!P->can_disc)
        add_effect(T, BK_SCENE_EFFECT_DISCRETENESS, 0, P->e_disc,
                   "pi tau^(1/4)/L = %.3g: discreteness ~ %.1e%s", P->Dt, P->e_disc,
                   P->e_disc >= thr ? " EXCEEDS tol/10: mode sums need a power or thermal "
                                      "spectrum"
                                    : " (x10 < tol)");
    else if (P->inc_disc && !P->disc_fallback)
        add_effect(T, BK_SCENE_EFFECT_DISCRETENESS, 1, P->e_disc,
                   "pi tau^(1/4)/L = %.3g, %.3g live modes: discreteness ~ %.1e (x10 >= tol); "
                   "summed over the free rod's modes k_n L = 4.730, 7.853, ...%s",
                   P->Dt, T->live_modes, P->e_disc,
                   T->live_modes < BK_SCENE_DISCRETE_LIVE
                       ? " (discrete staircase: a few lowest modes carry the tension)"
                       : "");
    else if (P->inc_disc)
        add_effect(T, BK_SCENE_EFFECT_DISCRETENESS, 1, P->e_disc,
                   "pi tau^(1/4)/L = %.3g: discreteness ~ %.1e; %.3g modes are too many to sum, "
                   "included as the lower cutoff k_1 = 4.730/L only",
                   P->Dt, P->e_disc, P->nlive);
    else
        add_effect(T, BK_SCENE_EFFECT_DISCRETENESS, 0, P->e_disc,
                   "pi tau^(1/4)/L = %.3g, %.3g live modes: continuum (discreteness ~ %.1e, x10 "
                   "< tol)",
                   P->Dt, T->live_modes, P->e_disc);
    if (sp->kind != BK_EPS0_TABLE && sp->qmax > 0.0) {
        if (bkp_regime_of(sp->beta) == BK_REGIME_I)
            add_effect(T, BK_SCENE_EFFECT_UPPER_CUTOFF, 1, 1.0,
                       "beta = %.3g <= 1: the stored length sits at the cutoff", sp->beta);
        else
            add_effect(T, BK_SCENE_EFFECT_UPPER_CUTOFF, P->inc_up, P->e_up,
                       "qmax tau^(1/4) = %.3g: released length above qmax ~ %.1e (x10 %s tol)",
                       sp->qmax * st4, P->e_up, P->inc_up ? ">=" : "<");
    }
    if (sp->kind != BK_EPS0_TABLE && sp->qmin > 0.0) {
        if (bkp_regime_of(sp->beta) == BK_REGIME_GROUND)
            add_effect(T, BK_SCENE_EFFECT_LOWER_CUTOFF, 1, 1.0,
                       "beta = %.3g >= 3: the lowest modes dominate", sp->beta);
        else
            add_effect(T, BK_SCENE_EFFECT_LOWER_CUTOFF, P->inc_lo, P->e_lo,
                       "qmin tau^(1/4) = %.3g: modes missing below qmin ~ %.1e (x10 %s tol)",
                       sp->qmin * st4, P->e_lo, P->inc_lo ? ">=" : "<");
    }
}

/* Step 8a: the theory's own assumptions: weak bending, scale separation */
static void check_theory(const ctx_t *c, bk_scene_time *T, const step_t *P)
{
    double eps0 = c->eps_wb, much = BK_SCENE_MUCH;
    add_check(T, BK_SCENE_CHECK_WEAKLY_BENDING, eps0 > 0.0 && eps0 * much <= 1.0, eps0,
              "stored length int_{pi/L} eps0 dq = %.3g %s 1/%g (Eq. wbLambda: eps0 << 1)", eps0,
              eps0 > 0.0 && eps0 * much <= 1.0 ? "<=" : ">", much);
    double len = fmin(P->lam, c->u.L), ql = P->Q * len;
    add_check(T, BK_SCENE_CHECK_SEPARATION, ql >= much, ql,
              "Q min(lambda, L) = %.3g %s %g (Eq. selfconsistency2: the dominant wavelength is "
              "short against the tension's variation)",
              ql, ql >= much ? ">=" : "<", much);
}

/* Step 8b: the model's scope for a real filament: overdamped, continuum,
 * quench, friction */
static void check_scope(const ctx_t *c, bk_scene_time *T, const step_t *P)
{
    const bk_units *u = &c->u;
    double much = BK_SCENE_MUCH;
    if (u->d > 0.0) {
        double tv = bk_units_viscous_time(u), r = T->t / tv;
        add_check(T, BK_SCENE_CHECK_OVERDAMPED, r >= much, r,
                  "t / (rho d^2/eta) = %.3g %s %g: %s (viscous time %.3g s)", r,
                  r >= much ? ">=" : "<", much,
                  r >= much ? "the solvent's inertia has relaxed" : "inertia still matters", tv);
        double cq = 1.0 / (P->Q * u->d);
        add_check(T, BK_SCENE_CHECK_CONTINUUM, cq >= much, cq,
                  "1/(Q d) = %.3g %s %g: the dominant wavelength %s the diameter", cq,
                  cq >= much ? ">=" : "<", much, cq >= much ? "is long against" : "approaches");
    } else {
        add_check(T, BK_SCENE_CHECK_OVERDAMPED, -1, 0.0,
                  "not checked: no rod diameter d (t >> rho d^2/eta is needed)");
        add_check(T, BK_SCENE_CHECK_CONTINUUM, -1, 0.0,
                  "not checked: no rod diameter d (1/Q >> d is needed)");
    }
    /* the noise-free quench: the solvent's thermal stored length at Q against
     * the initial one */
    const bk_eps0 *sp = &c->sp;
    double lo = sp->kind == BK_EPS0_TABLE ? sp->q[0] : sp->qmin;
    double hi = sp->kind == BK_EPS0_TABLE ? sp->q[sp->n - 1] : sp->qmax;
    double q = fmax(P->Q, lo * (1.0 + 1e-12));
    if (hi > 0.0)
        q = fmin(q, hi * (1.0 - 1e-12));
    double e0 = bk_eps0_eval(sp, q);
    double Leq = bk_thermal_Lambda(u->lp, sp->dims == 2 ? 2 : 3);
    double r = e0 > 0.0 ? 1.0 / (Leq * q * q * e0) : INFINITY;
    add_check(T, BK_SCENE_CHECK_QUENCH, r * much <= 1.0, r,
              "eps_thermal(Q)/eps0(Q) = %.3g %s 1/%g: the theory relaxes without noise (a quench "
              "to zero temperature); the solvent's own noise at T = %.4g K %s",
              r, r * much <= 1.0 ? "<=" : ">", much, u->T,
              r * much <= 1.0 ? "is small against the initial undulations"
                              : "is not small: the amplitudes (not the exponents) change");
    if (u->friction == BK_FRICTION_FREE_DRAINING)
        add_check(T, BK_SCENE_CHECK_FRICTION, 0, 1.0,
                  "no rod diameter d: zeta_perp = 4 pi eta leaves out slender-body theory's "
                  "1/(ln(L/d) + 0.84) (a factor ~8 for actin); give rod.d");
    else
        add_check(T, BK_SCENE_CHECK_FRICTION, 1, u->zeta_hat,
                  "%s: zeta_perp = %.4g Pa s, zeta_hat = %.4g%s",
                  bk_friction_rule_name(u->friction), u->zeta_perp, u->zeta_hat,
                  u->d > 0.0 ? " (L/d from the diameter)" : "");
}

static enum bk_status one_time(ctx_t *c, size_t i, bk_scene_time *T, bk_error *err)
{
    step_t P;
    memset(&P, 0, sizeof P);
    enum bk_status st;
    T->t = c->sc->t[i];
    T->tau = bk_units_tau(&c->u, T->t);
    P.st4 = pow(T->tau, 0.25);
    T->beta_eff = local_beta(&c->sp, 1.0 / P.st4);
    if ((st = time_bulk(c, T, &P, err)) != BK_OK)
        return st;
    time_estimates(c, T, &P);
    if ((st = time_plan(c, T, &P, err)) != BK_OK || (st = time_solve(c, T, &P, err)) != BK_OK ||
        (st = obs_tension(c, T, &P, err)) != BK_OK || (st = obs_ends(c, T, &P, err)) != BK_OK ||
        (st = obs_general(c, T, err)) != BK_OK)
        return st;
    classify(c, T, &P);
    report_ends(c, T, &P);
    report_spectrum(c, T, &P);
    check_theory(c, T, &P);
    check_scope(c, T, &P);
    return BK_OK;
}

static enum bk_status check_scene(const bk_scene *sc, bk_error *err)
{
    if (!isfinite(sc->tol) || !(sc->tol >= BK_TOL_MIN && sc->tol <= BK_TOL_MAX))
        return bk_error_set(err, BK_EINVAL, "tol", "tol must be a number in [%g, %g]", BK_TOL_MIN,
                            BK_TOL_MAX);
    if (sc->nt == 0 || sc->t == NULL)
        return bk_error_set(err, BK_EINVAL, "times", "at least one time is needed");
    for (size_t i = 0; i < sc->nt; i++)
        if (!isfinite(sc->t[i]) || !(sc->t[i] > 0.0))
            return bk_error_set(err, BK_EINVAL, "times",
                                "times must be finite and > 0 s (times[%zu] = %g)", i, sc->t[i]);
    if (sc->observables == 0 || (sc->observables & ~BK_OBS_ALL))
        return bk_error_set(err, BK_EINVAL, "observables", "no known observable requested");
    if ((sc->observables & (BK_OBS_TENSION_PROFILE | BK_OBS_RELEASE | BK_OBS_SPECTRUM)) &&
        sc->n_profile < 2)
        return bk_error_set(err, BK_EINVAL, "n", "a profile needs at least 2 points");
    if (sc->initial.modes != BK_EPS0_CONTINUUM)
        return bk_error_set(err, BK_EINVAL, "modes",
                            "the scene decides on discreteness itself; give a continuum "
                            "spectrum");
    return BK_OK;
}

/* the spectrum as the scene uses it: the thermal Lambda of the rod, the UV
 * cutoff pi/d, the friction anisotropy of the rod in its solvent */
static void fill_spectrum(ctx_t *c)
{
    c->sp = c->sc->initial;
    if (c->sp.kind == BK_EPS0_THERMAL && c->sp.Lambda == 0.0)
        c->sp.Lambda = bk_thermal_Lambda(c->u.lp, c->sp.dims == 2 ? 2 : 3);
    if (c->sp.kind == BK_EPS0_THERMAL && c->sp.qmax == 0.0 && c->u.d > 0.0)
        c->sp.qmax = BKP_PI / c->u.d;
    c->sp.zeta_hat = c->u.zeta_hat;
}

/* stored length within the rod's modes (from pi/L), 0 if infinite */
static double rod_stored_length(const bk_eps0 *sp, double L)
{
    bk_eps0 sr = *sp;
    int fin = 0;
    double e = 0.0;
    if (sr.kind != BK_EPS0_TABLE && sr.qmin < BKP_PI / L)
        sr.qmin = BKP_PI / L;
    if (bk_eps0_stored_length(&sr, L, &e, &fin, NULL) != BK_OK || !fin)
        e = 0.0;
    return e;
}

static void ctx_free(ctx_t *c)
{
    bk_adiabatic_free(c->e);
    bk_adiabatic_free(c->a);
}

/* the run-wide values: tau_f (or why there is none), the stored length */
static void run_setup(ctx_t *c, bk_scene_result *r)
{
    bk_error e2;
    bk_error_clear(&e2);
    if (bk_adiabatic_tau_f(&c->sp, c->u.L, fmax(c->tol, 1e-12), &c->tau_f, &e2) == BK_OK) {
        c->tau_f_found = 1;
        r->tau_f = c->tau_f;
        r->t_f.val = bk_units_seconds(&c->u, c->tau_f.val);
        r->t_f.err = bk_units_seconds(&c->u, c->tau_f.err);
        r->tau_f_found = 1;
    } else {
        snprintf(r->tau_f_detail, sizeof r->tau_f_detail, "%s", e2.msg);
    }
    c->eps_wb = rod_stored_length(&c->sp, c->u.L);
    r->eps_total = c->eps_wb;
    /* lambda-beta for the similarity class; else run_times asks the first
     * time solved, or it stays general */
    r->lambda_def = c->simclass ? BK_LAMBDA_BETA : BK_LAMBDA_GENERAL;
}

/* every time; the run fails only if none can be solved (or memory runs out) */
static enum bk_status run_times(ctx_t *c, bk_scene_result *r, bk_error *err)
{
    size_t ok = 0;
    int lambda_decided = c->simclass;
    enum bk_status first = BK_OK, st;
    bk_error firsterr;
    bk_error_clear(&firsterr);
    for (size_t i = 0; i < c->sc->nt; i++) {
        bk_scene_time *T = &r->times[i];
        bk_error e;
        bk_error_clear(&e);
        st = bk_interrupted()
                 ? bk_error_set(&e, BK_ECANCELED, "times", "interrupted before times[%zu]", i)
                 : one_time(c, i, T, &e);
        T->status = st;
        if (st == BK_OK) {
            ok++;
            if (!lambda_decided) {
                bk_value lv;
                enum bk_lambda_def d;
                if (bk_adiabatic_lambda(&c->sp, c->u.L, T->tau, c->tol, &lv, &d, NULL) == BK_OK) {
                    r->lambda_def = d;
                    lambda_decided = 1;
                }
            }
            continue;
        }
        snprintf(T->message, sizeof T->message, "%s", e.msg);
        T->computed = 0;
        int fatal = st == BK_ENOMEM || st == BK_ECANCELED; /* the whole run fails */
        if (first == BK_OK || fatal) {
            first = st;
            firsterr = e;
        }
        if (fatal)
            break;
    }
    if (ok == 0 || first == BK_ENOMEM || first == BK_ECANCELED)
        return bk_error_set(err, first, firsterr.param, "no time could be solved: %s",
                            firsterr.msg);
    return BK_OK;
}

enum bk_status bk_scene_run(const bk_scene *sc, bk_scene_result **out, bk_error *err)
{
    *out = NULL;
    if (sc == NULL)
        return bk_error_set(err, BK_EINVAL, "", "no scene");
    enum bk_status st;
    ctx_t c;
    memset(&c, 0, sizeof c);
    c.sc = sc;
    c.ac_beta = NAN;
    if ((st = bk_units_init(&c.u, &sc->rod, &sc->solvent, err)) != BK_OK ||
        (st = check_scene(sc, err)) != BK_OK)
        return st;
    c.tol = sc->tol;
    fill_spectrum(&c);
    if ((st = bk_eps0_check(&c.sp, c.u.L, err)) != BK_OK)
        return st;
    c.simclass = c.sp.kind != BK_EPS0_TABLE && bkp_regime_of(c.sp.beta) == BK_REGIME_II &&
                 c.sp.qmin == 0.0 && c.sp.qmax == 0.0;
    bk_scene_result *r = calloc(1, sizeof *r);
    c.e = bk_adiabatic_alloc();
    c.a = bk_adiabatic_alloc();
    if (r == NULL || c.e == NULL || c.a == NULL ||
        (r->times = calloc(sc->nt, sizeof *r->times)) == NULL) {
        free(r);
        ctx_free(&c);
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    }
    r->nt = sc->nt;
    r->units = c.u;
    r->spectrum = c.sp;
    r->tol = c.tol;
    run_setup(&c, r);
    st = run_times(&c, r, err);
    ctx_free(&c);
    if (st != BK_OK) {
        bk_scene_result_free(r);
        return st;
    }
    *out = r;
    return BK_OK;
}
