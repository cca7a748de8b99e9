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
 *                    sum_n D g(nD) and int_0^inf g for g = q^-beta (A - 1),
 *                    A - 1 = 2 q^2 psi + (2 psi^2 - 2) q^4 + ..., D = pi tau^(1/4)/L:
 *                    dF = 2 psi zeta(beta-2) D^(3-beta) + (2 psi^2 - 2) zeta(beta-4) D^(5-beta),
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

#include "adiabatic_private.h"
#include "buckle/boundary.h"
#include "buckle/similarity.h"

#define SAFETY 10.0

static const struct {
    unsigned bit;
    const char *name;
} obs_tab[] = {
    {BK_OBS_TENSION_MID, "tension_mid"}, {BK_OBS_TENSION_PROFILE, "tension_profile"},
    {BK_OBS_LAMBDA, "lambda"},           {BK_OBS_DELTA_R, "delta_R"},
    {BK_OBS_DELTA_RG, "delta_RG"},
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

void bk_scene_result_free(bk_scene_result *r)
{
    if (r == NULL)
        return;
    for (size_t i = 0; i < r->nt; i++) {
        free(r->times[i].s);
        free(r->times[i].f);
        free(r->times[i].f_err);
    }
    free(r->times);
    free(r);
}

/* Semi-infinite data of a built model: tail y ~ Y e^(-k x), slope, area. */
typedef struct {
    double psi_b, v_b, dF_b, k, lnY, psi_x0, D, D_err;
} semi_t;

static enum bk_status semi_solve(const bkp_adia_model *m, bkp_adia_half *h, int want_area,
                                 semi_t *out, bk_error *err)
{
    enum bk_status st = bkp_adia_half_solve(h, m, DBL_MAX, m->tol, err);
    if (st != BK_OK)
        return st;
    out->psi_b = m->psi_b;
    out->v_b = m->v_b;
    out->dF_b = m->dF_b;
    out->k = sqrt(m->dF_b);
    out->lnY = log(h->y) + out->k * h->A0;
    out->psi_x0 = h->T * h->ST;
    out->D = out->D_err = 0.0;
    if (want_area) {
        if ((st = bkp_adia_half_area(h, err)) != BK_OK)
            return st;
        out->D = h->Dtot;
        out->D_err = h->PD.err + 4.0 * DBL_EPSILON * h->Dtot;
    }
    return BK_OK;
}

static void add_effect(bk_scene_time *T, const char *name, int included, double size,
                       const char *fmt, ...) BK_PRINTF(5, 6);

static void add_effect(bk_scene_time *T, const char *name, int included, double size,
                       const char *fmt, ...)
{
    if (T->neff >= BK_SCENE_MAX_EFFECTS)
        return;
    bk_scene_effect *e = &T->effects[T->neff++];
    e->name = name;
    e->included = included;
    e->size = isfinite(size) ? size : DBL_MAX;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->criterion, sizeof e->criterion, fmt, ap);
    va_end(ap);
}

static void add_check(bk_scene_time *T, const char *name, int holds, const char *fmt, ...)
    BK_PRINTF(4, 5);
static void add_check(bk_scene_time *T, const char *name, int holds, const char *fmt, ...)
{
    if (T->nchecks >= 4)
        return;
    bk_scene_check *c = &T->checks[T->nchecks++];
    c->name = name;
    c->holds = holds;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->criterion, sizeof c->criterion, fmt, ap);
    va_end(ap);
}

/* zeta(s) for real s != 1 (GSL), 0 on failure */
static double zeta(double s)
{
    gsl_sf_result r;
    if (gsl_sf_zeta_e(s, &r) != GSL_SUCCESS || !isfinite(r.val))
        return 0.0;
    return r.val;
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

static const char *type_of(double beta)
{
    return beta <= 1.0 ? "I" : (beta < 3.0 ? "II" : "ground");
}

typedef struct {
    const bk_scene *sc;
    bk_units u;
    bk_eps0 sp;          /* SI, continuum as given                     */
    double tol;
    bkp_adia_model *m;       /* scratch                                    */
    bkp_adia_half *h;        /* scratch                                    */
    bk_adiabatic *a;         /* the general solver                         */
    int simclass;            /* type II power law without cutoffs          */
    int sim_ready;
    semi_t sim;              /* its tau-independent scaled data            */
    bk_value alpha;          /* alpha_beta (bk_similarity_alpha)           */
    bk_value tau_f;
    int tau_f_found;
} ctx_t;

static double lambda_beta(const bk_eps0 *sp, double tau)
{
    return exp(-0.5 * log(BK_ZETA_HAT) + 0.5 * (sp->beta - 1.0) * log(sp->Lambda) +
               0.125 * (3.0 - sp->beta) * log(tau));
}

static enum bk_status prepare_sim(ctx_t *c, bk_error *err)
{
    if (c->sim_ready)
        return BK_OK;
    enum bk_status st;
    /* the scaled problem psi'' = F_beta(psi) does not depend on tau or Lambda */
    bk_eps0 s1 = bk_eps0_power(c->sp.beta, 1.0);
    if ((st = bkp_adia_model_build(c->m, &s1, 1.0, 1.0, c->tol, err)) != BK_OK)
        return st;
    if ((st = semi_solve(c->m, c->h, 1, &c->sim, err)) != BK_OK)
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

static enum bk_status one_time(ctx_t *c, size_t i, bk_scene_time *T, bk_error *err)
{
    const bk_scene *sc = c->sc;
    const bk_units *u = &c->u;
    double L = u->L, tol = c->tol, kappa = u->kappa;
    unsigned obs = sc->observables;
    enum bk_status st;
    T->t = sc->t[i];
    T->tau = bk_units_tau(u, T->t);
    double tau = T->tau, st4 = pow(tau, 0.25);
    bk_eps0 sp = c->sp;
    T->beta_eff = local_beta(&sp, 1.0 / st4);
    T->type = sp.kind == BK_EPS0_TABLE ? type_of(T->beta_eff) : type_of(sp.beta);
    T->modes = "continuum";

    /* ---- the bulk and the scaled tail, by the cheapest route ---- */
    semi_t sm;
    double ell;
    int sim = c->simclass;
    if (sim) {
        if ((st = prepare_sim(c, err)) != BK_OK)
            return st;
        sm = c->sim;
        ell = lambda_beta(&sp, tau);
    } else {
        if ((st = bkp_adia_model_build(c->m, &sp, L, tau, tol, err)) != BK_OK)
            return st;
        if (obs & ~(unsigned)BK_OBS_LAMBDA) {
            if ((st = semi_solve(c->m, c->h, 1, &sm, err)) != BK_OK)
                return st;
        } else {
            /* lambda alone needs the bulk only: no ends, no tail */
            memset(&sm, 0, sizeof sm);
            sm.psi_b = c->m->psi_b;
            sm.v_b = c->m->v_b;
            sm.dF_b = c->m->dF_b;
            sm.k = sqrt(c->m->dF_b);
            sm.lnY = -INFINITY;
        }
        ell = c->m->ell;
    }
    double psi_b = sm.psi_b, Fp = sm.dF_b;
    double Xh = 0.5 * L / ell;
    double lam;
    enum bk_lambda_def ldef;
    {
        bk_value lv;
        if (sim) {
            lam = ell;
            ldef = BK_LAMBDA_BETA;
            lv.val = lam;
            lv.err = 8.0 * DBL_EPSILON * lam;
        } else {
            double rel;
            bkp_adia_lambda(c->m, &lv.val, &rel, &ldef);
            lv.err = rel * lv.val;
        }
        lam = lv.val;
        T->lambda = lv;
    }
    T->lambda_over_L = lam / L;
    T->alpha_bulk = 0.25 * psi_b * psi_b;
    double Q = sqrt(0.5 * psi_b) / sqrt(sqrt(tau)); /* sqrt(Phi_b/(2 tau)) */
    T->live_modes = sqrt(2.0) * Q * L / BKP_PI;
    T->tau_over_tau_f = c->tau_f_found ? tau / c->tau_f.val : 0.0;

    /* ---- effect sizes (relative; skipped when SAFETY x size < tol) ---- */
    double lfar = sm.lnY - sm.k * Xh + log(2.0 * (1.0 + sm.k * Xh) / psi_b);
    double e_far = lfar < -700.0 ? 0.0 : exp(fmin(lfar, 700.0));
    double e_bl = 2.0 * ell * sm.D / (L * psi_b);
    double Dt = BKP_PI * st4 / L; /* scaled mode spacing */
    double be = T->beta_eff;
    double e_disc;
    if (sp.qmin > 0.0) {
        double qa = sp.qmin * st4;
        e_disc = Dt * psi_b * pow(qa, 2.0 - be) + 2.0 * psi_b * fabs(zeta(be - 2.0)) * pow(Dt, 3.0 - be);
    } else {
        e_disc = 2.0 * psi_b * fabs(zeta(be - 2.0)) * pow(Dt, 3.0 - be) +
                 fabs(2.0 * psi_b * psi_b - 2.0) * fabs(zeta(be - 4.0)) * pow(Dt, 5.0 - be);
    }
    e_disc /= Fp * psi_b;
    /* the estimate is asymptotic in the mode spacing: with a few live modes
     * (spacing >~ 0.3 tau^-1/4) the effect is O(1) whatever it says */
    if (Dt > 0.3)
        e_disc = fmax(e_disc, 1.0);
    if (!(be < 3.0) || !isfinite(e_disc))
        e_disc = 1.0; /* beta >= 3: the lowest modes dominate, O(1) */
    double e_up = 0.0, e_lo = 0.0;
    if (sp.kind != BK_EPS0_TABLE && sp.qmax > 0.0)
        e_up = sp.beta > 1.0 ? pow(sp.qmax * st4, 1.0 - sp.beta) / (sp.beta - 1.0) / (Fp * psi_b)
                             : 1.0;
    if (sp.kind != BK_EPS0_TABLE && sp.qmin > 0.0)
        e_lo = sp.beta < 3.0 ? 2.0 * pow(sp.qmin * st4, 3.0 - sp.beta) / (3.0 - sp.beta) / Fp
                             : 1.0;
    const double thr = tol / SAFETY;
    int ends_far = e_far < thr;
    int bulk_rg = e_bl < thr;
    int can_disc = sp.kind != BK_EPS0_TABLE;
    int inc_disc = e_disc >= thr && can_disc;
    int inc_up = sp.kind != BK_EPS0_TABLE && sp.qmax > 0.0 && e_up >= thr;
    int inc_lo = sp.kind != BK_EPS0_TABLE && sp.qmin > 0.0 && e_lo >= thr;
    /* the spectrum the computation uses */
    bk_eps0 se = sp;
    if (sp.kind != BK_EPS0_TABLE) {
        if (!inc_up)
            se.qmax = 0.0;
        if (!inc_lo)
            se.qmin = 0.0;
    }
    double nlive = 4.3936 / Dt;
    int disc_fallback = 0;
    if (inc_disc) {
        if (nlive <= BKP_ADIA_MODES_MAX) {
            se.modes = BK_EPS0_DISCRETE;
            T->modes = "discrete";
        } else {
            /* too many live modes to sum: the lowest mode as a cutoff */
            se.qmin = fmax(se.qmin, BKP_PI / L);
            disc_fallback = 1;
        }
    }
    /* the similarity solutions hold when what is left is a cutoff-free type II
     * power law */
    int sim_ok = sp.kind != BK_EPS0_TABLE && sp.beta > 1.0 && sp.beta < 3.0 && !inc_disc &&
                 !inc_up && !inc_lo;
    if (sim_ok && !sim) {
        if ((st = prepare_sim(c, err)) != BK_OK)
            return st;
        /* the values come from the cutoff-free problem: so do their tail data */
        sm = c->sim;
        ell = lambda_beta(&sp, tau);
    }

    /* ---- what needs the general solver ---- */
    int need_gen = (has(obs, BK_OBS_TENSION_MID) && !ends_far) ||
                   (has(obs, BK_OBS_TENSION_PROFILE) && !(sim_ok && ends_far)) ||
                   (has(obs, BK_OBS_DELTA_R) && !(sim_ok && ends_far)) ||
                   (has(obs, BK_OBS_DELTA_RG) && !bulk_rg && !(sim_ok && ends_far));
    int need_bulk = has(obs, BK_OBS_TENSION_MID) && ends_far && !sim_ok;
    T->method = sim_ok ? "similarity solutions (alpha_beta, type II boundary layer)"
                       : "bulk root of the continuum constraint";
    bk_adiabatic_result ar;
    memset(&ar, 0, sizeof ar);
    if (need_gen) {
        if ((st = bk_adiabatic_solve(c->a, &se, L, tau, tol, err)) != BK_OK)
            return st;
        bk_adiabatic_get(c->a, &ar, NULL);
        T->method = "general adiabatic solver (energy integral)";
    }
    /* bulk tension of the spectrum used */
    bk_value phib, Pbse = {0.0, 0.0};
    if (sim_ok) {
        double sa = sqrt(c->alpha.val);
        phib.val = sa / sqrt(tau);
        phib.err = 0.5 * c->alpha.err / sa / sqrt(tau);
    } else if (need_gen) {
        phib = ar.phi_bulk;
    } else {
        if ((st = bk_adiabatic_bulk(&se, L, tau, tol, &Pbse, &phib, NULL, err)) != BK_OK)
            return st;
    }
    T->tension_bulk.val = kappa * phib.val;
    T->tension_bulk.err = kappa * phib.err;

    /* ---- observables ---- */
    if (has(obs, BK_OBS_LAMBDA))
        T->computed |= BK_OBS_LAMBDA;
    if (has(obs, BK_OBS_TENSION_MID)) {
        if (ends_far) {
            T->tension_mid = T->tension_bulk;
            if (need_bulk && !need_gen)
                T->method = "bulk root of the continuum constraint";
        } else {
            T->tension_mid.val = kappa * ar.phi_mid.val;
            T->tension_mid.err = kappa * ar.phi_mid.err;
        }
        T->computed |= BK_OBS_TENSION_MID;
    }
    if (has(obs, BK_OBS_TENSION_PROFILE)) {
        size_t n = sc->n_profile;
        T->s = malloc(n * sizeof *T->s);
        T->f = malloc(n * sizeof *T->f);
        T->f_err = malloc(n * sizeof *T->f_err);
        double *xi = malloc(n * sizeof *xi);
        double *chi = malloc(n * sizeof *chi);
        if (!T->s || !T->f || !T->f_err || !xi || !chi) {
            free(xi);
            free(chi);
            return bk_error_set(err, BK_ENOMEM, "", "out of memory");
        }
        for (size_t j = 0; j < n; j++)
            T->s[j] = L * (double)j / (double)(n - 1);
        if (sim_ok && ends_far) {
            for (size_t j = 0; j < n; j++)
                xi[j] = fmin(T->s[j], L - T->s[j]) / ell;
            bk_profile_info info;
            st = bk_boundary_type2(sp.beta, xi, n, tol, NULL, NULL, chi, &info, err);
            if (st == BK_OK)
                for (size_t j = 0; j < n; j++) {
                    T->f[j] = kappa * phib.val * chi[j];
                    T->f_err[j] = kappa * (phib.err * fabs(chi[j]) + phib.val * info.err_chi);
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
        if (st != BK_OK)
            return st;
        T->computed |= BK_OBS_TENSION_PROFILE;
    }
    double es_ln = (1.0 - sp.beta) * log(sp.kind == BK_EPS0_TABLE ? 1.0 : sp.Lambda) +
                   0.25 * (sp.beta - 1.0) * log(tau);
    if (has(obs, BK_OBS_DELTA_R)) {
        if (sim_ok && ends_far) {
            /* Eq. del-r-exact: 2 eps_s lambda psi'(0), psi'(0) of the similarity profile */
            bk_profile_info info;
            double x0 = 0.0, ch;
            if ((st = bk_boundary_type2(sp.beta, &x0, 1, tol, NULL, NULL, &ch, &info, err)) !=
                BK_OK)
                return st;
            double pre = 2.0 * exp(es_ln) * ell;
            T->delta_R.val = pre * info.psi_prime_0;
            T->delta_R.err = pre * info.psi_prime_0_err + 8.0 * DBL_EPSILON * T->delta_R.val;
        } else {
            T->delta_R = ar.delta_R;
        }
        T->computed |= BK_OBS_DELTA_R;
    }
    if (has(obs, BK_OBS_DELTA_RG)) {
        double pre = 2.0 * sqrt(3.0) * sqrt(tau) / (BK_ZETA_HAT * L);
        if (bulk_rg && !need_gen) {
            /* Eq. dtrg2: R_G dR_G/dtau = phi_b/zeta, i.e. 2 sqrt3 Phi_b/(zeta L) */
            double Pb = sim_ok ? 2.0 * sqrt(c->alpha.val) : Pbse.val / sqrt(tau);
            T->delta_RG.val = pre * Pb;
            T->delta_RG.err = pre * (sim_ok ? c->alpha.err / sqrt(c->alpha.val)
                                            : Pbse.err / sqrt(tau));
        } else if (sim_ok && ends_far) {
            T->delta_RG.val = pre * (sm.psi_b - 2.0 * ell * sm.D / L);
            T->delta_RG.err = pre * (2.0 * ell * sm.D_err / L + 4.0 * DBL_EPSILON * sm.psi_b +
                                     c->alpha.err / sqrt(c->alpha.val));
        } else {
            if ((st = bk_adiabatic_delta_RG(c->a, &T->delta_RG, err)) != BK_OK)
                return st;
        }
        T->computed |= BK_OBS_DELTA_RG;
    }

    /* ---- classification ---- */
    if (c->tau_f_found ? tau > c->tau_f.val : lam > L)
        T->regime = BK_SCENE_TERMINAL;
    else if (!ends_far)
        T->regime = BK_SCENE_OVERLAP;
    else if (bulk_rg)
        T->regime = BK_SCENE_BULK;
    else
        T->regime = BK_SCENE_LAYERS;

    /* ---- the effects, with the numbers that decided them ---- */
    int ends_used = has(obs, BK_OBS_TENSION_PROFILE) || has(obs, BK_OBS_DELTA_R) ||
                    (has(obs, BK_OBS_DELTA_RG) && !bulk_rg) ||
                    (has(obs, BK_OBS_TENSION_MID) && !ends_far);
    double lL = lam / L;
    if (ends_used)
        add_effect(T, "free ends", 1, e_bl,
                   "lambda/L = %.3g: the boundary layers hold a share 2 ell D/(L psi_b) = %.2g "
                   "of int Phi ds%s",
                   lL, e_bl,
                   has(obs, BK_OBS_TENSION_PROFILE) || has(obs, BK_OBS_DELTA_R)
                       ? "; the profile and delta_R are end effects"
                       : "");
    else
        add_effect(T, "free ends", 0, has(obs, BK_OBS_DELTA_RG) ? e_bl : e_far,
                   "lambda/L = %.3g: the ends change the requested mid-rod values by ~%.1e "
                   "(x10 < tol %.1e)",
                   lL, has(obs, BK_OBS_DELTA_RG) ? e_bl : e_far, tol);
    if (!ends_far)
        add_effect(T, "end interaction", 1, e_far,
                   "lambda/L = %.3g: the two boundary layers overlap (influence of the far end "
                   "at L/2 ~ %.1e); general solver on the finite rod",
                   lL, e_far);
    else if (need_gen)
        add_effect(T, "end interaction", 1, e_far,
                   "lambda/L = %.3g: ends independent (influence at L/2 ~ %.1e), finite L "
                   "included at no extra cost by the general solver",
                   lL, e_far);
    else
        add_effect(T, "end interaction", 0, e_far,
                   "lambda/L = %.3g: ends independent (influence of the far end at L/2 ~ %.1e, "
                   "x10 < tol %.1e)",
                   lL, e_far, tol);
    if (!can_disc)
        add_effect(T, "discreteness", 0, e_disc,
                   "pi tau^(1/4)/L = %.3g: discreteness ~ %.1e%s", Dt, e_disc,
                   e_disc >= thr ? " EXCEEDS tol/10: mode sums need spectrum=power or thermal"
                                 : " (x10 < tol)");
    else if (inc_disc && !disc_fallback)
        add_effect(T, "discreteness", 1, e_disc,
                   "pi tau^(1/4)/L = %.3g, %.3g live modes: discreteness ~ %.1e (x10 >= tol); "
                   "summed over the modes q_n = n pi/L%s",
                   Dt, T->live_modes, e_disc,
                   T->live_modes < 3.0 ? " (discrete staircase: a few lowest modes carry the "
                                         "tension)"
                                       : "");
    else if (inc_disc)
        add_effect(T, "discreteness", 1, e_disc,
                   "pi tau^(1/4)/L = %.3g: discreteness ~ %.1e; %.3g modes are too many to sum, "
                   "included as the lower cutoff pi/L only",
                   Dt, e_disc, nlive);
    else
        add_effect(T, "discreteness", 0, e_disc,
                   "pi tau^(1/4)/L = %.3g, %.3g live modes: continuum (discreteness ~ %.1e, x10 "
                   "< tol)",
                   Dt, T->live_modes, e_disc);
    if (sp.kind != BK_EPS0_TABLE && sp.qmax > 0.0) {
        if (sp.beta <= 1.0)
            add_effect(T, "upper cutoff", 1, 1.0,
                       "type I (beta = %.3g <= 1): the stored length sits at the cutoff", sp.beta);
        else
            add_effect(T, "upper cutoff", inc_up, e_up,
                       "qmax tau^(1/4) = %.3g: released length above qmax ~ %.1e (x10 %s tol)",
                       sp.qmax * st4, e_up, inc_up ? ">=" : "<");
    }
    if (sp.kind != BK_EPS0_TABLE && sp.qmin > 0.0) {
        if (sp.beta >= 3.0)
            add_effect(T, "lower cutoff", 1, 1.0,
                       "beta = %.3g >= 3: the lowest modes dominate", sp.beta);
        else
            add_effect(T, "lower cutoff", inc_lo, e_lo,
                       "qmin tau^(1/4) = %.3g: modes missing below qmin ~ %.1e (x10 %s tol)",
                       sp.qmin * st4, e_lo, inc_lo ? ">=" : "<");
    }

    /* ---- the theory's assumptions ---- */
    double eps0 = 0.0;
    {
        bk_eps0 sr = sp;
        int fin = 0;
        if (sr.kind != BK_EPS0_TABLE && sr.qmin < BKP_PI / L)
            sr.qmin = BKP_PI / L;
        if (bk_eps0_stored_length(&sr, L, &eps0, &fin, NULL) != BK_OK || !fin)
            eps0 = 0.0;
    }
    add_check(T, "weakly bending", eps0 < 0.1,
              "stored length int_{pi/L} eps0 dq = %.3g %s 0.1 (Eq. wbLambda)", eps0,
              eps0 < 0.1 ? "<" : ">=");
    double ql = Q * lam;
    add_check(T, "length-scale separation", ql > 3.0,
              "Q lambda = %.3g %s 3 (Eq. selfconsistency2: the adiabatic approximation)", ql,
              ql > 3.0 ? ">" : "<=");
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
    if ((st = bk_units_init(&c.u, &sc->rod, &sc->solvent, err)) != BK_OK)
        return st;
    if (!isfinite(sc->tol) || !(sc->tol >= BK_TOL_MIN && sc->tol <= BK_TOL_MAX))
        return bk_error_set(err, BK_EINVAL, "tol", "tol must be a number in [%g, %g]",
                            BK_TOL_MIN, BK_TOL_MAX);
    if (sc->nt == 0 || sc->t == NULL)
        return bk_error_set(err, BK_EINVAL, "times", "at least one time is needed");
    for (size_t i = 0; i < sc->nt; i++)
        if (!isfinite(sc->t[i]) || !(sc->t[i] > 0.0))
            return bk_error_set(err, BK_EINVAL, "times",
                                "times must be finite and > 0 s (times[%zu] = %g)", i, sc->t[i]);
    if (sc->observables == 0 || (sc->observables & ~31u))
        return bk_error_set(err, BK_EINVAL, "observables", "no known observable requested");
    if ((sc->observables & BK_OBS_TENSION_PROFILE) && sc->n_profile < 2)
        return bk_error_set(err, BK_EINVAL, "n", "a profile needs at least 2 points");
    c.tol = sc->tol;
    c.sp = sc->initial;
    if (c.sp.kind == BK_EPS0_THERMAL && c.sp.Lambda == 0.0)
        c.sp.Lambda = 0.5 * BKP_PI * c.u.lp;
    if (c.sp.modes != BK_EPS0_CONTINUUM)
        return bk_error_set(err, BK_EINVAL, "modes",
                            "the scene decides on discreteness itself; give a continuum "
                            "spectrum");
    if ((st = bk_eps0_check(&c.sp, c.u.L, err)) != BK_OK)
        return st;
    c.simclass = c.sp.kind != BK_EPS0_TABLE && c.sp.beta > 1.0 && c.sp.beta < 3.0 &&
                 c.sp.qmin == 0.0 && c.sp.qmax == 0.0;
    bk_scene_result *r = calloc(1, sizeof *r);
    c.m = calloc(1, sizeof *c.m);
    c.h = calloc(1, sizeof *c.h);
    c.a = bk_adiabatic_alloc();
    if (r == NULL || c.m == NULL || c.h == NULL || c.a == NULL ||
        (r->times = calloc(sc->nt, sizeof *r->times)) == NULL) {
        free(r);
        free(c.m);
        free(c.h);
        bk_adiabatic_free(c.a);
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    }
    r->nt = sc->nt;
    r->units = c.u;
    r->tol = c.tol;
    /* tau_f with the spectrum as given */
    bk_error e2;
    if (bk_adiabatic_tau_f(&c.sp, c.u.L, fmax(c.tol, 1e-12), &c.tau_f, &e2) == BK_OK) {
        c.tau_f_found = 1;
        r->tau_f = c.tau_f;
        r->t_f.val = bk_units_seconds(&c.u, c.tau_f.val);
        r->t_f.err = bk_units_seconds(&c.u, c.tau_f.err);
        r->tau_f_found = 1;
    }
    {
        bk_eps0 sr = c.sp;
        int fin = 0;
        if (sr.kind != BK_EPS0_TABLE && sr.qmin < BKP_PI / c.u.L)
            sr.qmin = BKP_PI / c.u.L;
        if (bk_eps0_stored_length(&sr, c.u.L, &r->eps_total, &fin, NULL) != BK_OK || !fin)
            r->eps_total = 0.0;
    }
    r->lambda_def = c.simclass ? "lambda-beta" : NULL;
    size_t ok = 0;
    enum bk_status first = BK_OK;
    bk_error firsterr;
    bk_error_clear(&firsterr);
    for (size_t i = 0; i < sc->nt; i++) {
        bk_scene_time *T = &r->times[i];
        bk_error e;
        bk_error_clear(&e);
        st = one_time(&c, i, T, &e);
        T->status = st;
        if (st == BK_OK) {
            ok++;
            if (r->lambda_def == NULL) {
                bk_value lv;
                enum bk_lambda_def d;
                if (bk_adiabatic_lambda(&c.sp, c.u.L, T->tau, c.tol, &lv, &d, NULL) == BK_OK)
                    r->lambda_def = bk_lambda_def_name(d);
            }
        } else {
            snprintf(T->message, sizeof T->message, "%s", e.msg);
            T->computed = 0;
            if (st == BK_ENOMEM) {
                first = st;
                firsterr = e;
                break;
            }
            if (first == BK_OK) {
                first = st;
                firsterr = e;
            }
        }
    }
    bkp_adia_half_free(c.h);
    bkp_adia_model_free(c.m);
    free(c.h);
    free(c.m);
    bk_adiabatic_free(c.a);
    if (r->lambda_def == NULL)
        r->lambda_def = "general";
    if (ok == 0 || first == BK_ENOMEM) {
        bk_scene_result_free(r);
        return bk_error_set(err, first, firsterr.param, "no time could be solved: %s",
                            firsterr.msg);
    }
    *out = r;
    return BK_OK;
}
