/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim.c — buckle/sim.h: parameters, validation, the ensemble driver and the
 * results (ensemble means with standard errors, Welford's update in
 * realisation order, so a run is a pure function of its parameters). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_rng.h>

#include "sim_private.h"

#define EPS0_MAX 0.1  /* stored length per length above which r'^2 << 1 fails */
#define TOL_MIN 1e-12 /* below, rounding in the extrapolation tableau dominates */
#define REAL_MAX 1000000
#define SAMPLES_MAX 50000000 /* realisations x times x scalars kept */
/* noise_lp >= this x L: the equilibrium stored length L/(6 lp) per length (two
 * components) at most 1/6, a rod still weakly bent (lp >> L is the theory's case) */
#define NOISE_LP_MIN 1.0

struct bk_sim {
    bk_sim_params p;
    double *contour;
    bkp_sim_model m;
    bkp_sim_stepper st;
    bkp_sim_noise nz; /* noise_lp > 0 */
    double *eps_init, *eps_now;
    double *mode_eps; /* stored length of each grid mode k = 1..M-1 */
    /* results */
    size_t nt, nreal;
    double *tau;
    double *pmean, *pm2; /* [field][it][e] */
    double *samples;     /* [real][it][scalar] */
    bk_sim_stats stats;
};

/* the names of the API's v1 vocabulary (docs/API.md "Names"): the tension phi
 * is "tension", its time integral Phi keeps "Phi" */
static const char *scalar_names[BK_SIM_NSCALAR] = {
    "tension_mean", "tension_mid", "Phi_mid", "width", "delta_R", "delta_RG", "w2", "stored"};

const char *bk_sim_scalar_name(enum bk_sim_scalar k)
{
    return (unsigned)k < BK_SIM_NSCALAR ? scalar_names[k] : "?";
}

bk_sim_params bk_sim_params_default(void)
{
    bk_sim_params p;
    memset(&p, 0, sizeof p);
    p.L = 1.0;
    p.M = 256;
    p.components = 1;
    p.ends = BK_SIM_FREE;
    p.zeta = BK_ZETA_HAT;
    p.init = BK_SIM_INIT_MODES;
    p.modes.kind = BK_SPECTRUM_FLAT;
    p.modes.N = 8;
    p.eps0 = 1e-3;
    p.seed = 1;
    p.tol = 1e-6;
    return p;
}

static enum bk_status check_modes(const bk_sim_params *p, bk_error *err)
{
    const bk_spectrum *sp = &p->modes;
    if (!(sp->N >= 1.0) || !isfinite(sp->N))
        return bk_error_set(err, BK_EINVAL, "modes.N", "modes.N must be a number >= 1");
    if (floor(sp->N) >= (double)p->M)
        return bk_error_set(err, BK_EDOM, "modes.N",
                            "modes.N = %g needs more than M = %zu grid intervals: ask M > N "
                            "(8 N or more for accuracy)",
                            sp->N, p->M);
    if (sp->kind == BK_SPECTRUM_POWER && !(isfinite(sp->beta) && fabs(sp->beta) <= 1e4))
        return bk_error_set(err, BK_EINVAL, "modes.beta", "modes.beta must be in [-1e4, 1e4]");
    if (sp->kind == BK_SPECTRUM_PEAKED && !(isfinite(sp->n0) && sp->w > 0 && isfinite(sp->w)))
        return bk_error_set(err, BK_EINVAL, "modes.w", "peaked modes need a finite n0, w > 0");
    if ((unsigned)sp->kind > BK_SPECTRUM_PEAKED)
        return bk_error_set(err, BK_EINVAL, "modes.kind", "unknown spectrum kind");
    if (!(p->eps0 > 0.0 && p->eps0 < EPS0_MAX))
        return bk_error_set(err, p->eps0 >= EPS0_MAX ? BK_EDOM : BK_EINVAL, "eps0",
                            "eps0 must be in (0, %g): the model is weakly bending (r'^2 << 1)",
                            EPS0_MAX);
    if (p->random != 0 && p->random != 1)
        return bk_error_set(err, BK_EINVAL, "random", "random must be 0 or 1");
    return BK_OK;
}

static enum bk_status check_grid(const bk_sim_params *p, bk_error *err)
{
    if (!(p->L > 0.0) || !isfinite(p->L) || p->L > 1e12)
        return bk_error_set(err, BK_EINVAL, "L", "L must be a number in (0, 1e12]");
    if (p->M < BK_SIM_M_MIN || p->M > BK_SIM_M_MAX)
        return bk_error_set(err, BK_EINVAL, "M", "M (grid intervals) must be in [%d, %d]",
                            BK_SIM_M_MIN, BK_SIM_M_MAX);
    if (p->components != 1 && p->components != 2)
        return bk_error_set(err, BK_EINVAL, "components", "components must be 1 or 2");
    if (p->ends != BK_SIM_FREE && p->ends != BK_SIM_HINGED)
        return bk_error_set(err, BK_EINVAL, "ends", "ends must be free or hinged");
    if (!(p->zeta > 0.0 && p->zeta <= 1.0))
        return bk_error_set(err, BK_EINVAL, "zeta",
                            "zeta = zeta_par/zeta_perp must be in (0, 1]");
    if (p->effects & ~(BK_SIM_ANISOTROPY | BK_SIM_LONG_BENDING))
        return bk_error_set(err, BK_EINVAL, "effects", "unknown effect bits 0x%x",
                            p->effects & ~(BK_SIM_ANISOTROPY | BK_SIM_LONG_BENDING));
    if (!isfinite(p->tol) || !(p->tol >= TOL_MIN && p->tol <= BK_TOL_MAX))
        return bk_error_set(err, BK_EINVAL, "tol", "tol must be in [%g, %g]", TOL_MIN,
                            BK_TOL_MAX);
    if (p->method != BK_SIM_EXTRAPOLATION && p->method != BK_SIM_ARK && p->method != BK_SIM_ARK5)
        return bk_error_set(err, BK_EINVAL, "method",
                            "method must be extrapolation, ark or ark5");
    if (p->free_field != BK_SIM_UNIFORM_FIELD && p->free_field != BK_SIM_BENDING_MODES)
        return bk_error_set(err, BK_EINVAL, "free_field",
                            "free_field must be the uniform field or the bending modes");
    if (!(p->h_fixed >= 0.0) || !isfinite(p->h_fixed))
        return bk_error_set(err, BK_EINVAL, "h_fixed", "h_fixed must be 0 (adaptive) or > 0");
    if (!(p->noise_lp == 0.0 || (p->noise_lp > 0.0 && p->noise_lp <= 1e300)))
        return bk_error_set(err, BK_EINVAL, "noise_lp",
                            "noise_lp must be 0 (no thermal noise) or a persistence length in "
                            "(0, 1e300]");
    if (p->noise_lp > 0.0 && p->noise_lp < NOISE_LP_MIN * p->L)
        return bk_error_set(err, BK_EDOM, "noise_lp",
                            "noise_lp = %g is shorter than the rod (L = %g): at equilibrium it "
                            "would store L/(6 lp) per length, not weakly bent; ask lp >= L",
                            p->noise_lp, p->L);
    if (p->noise_lp > 0.0 && (p->effects & BK_SIM_LONG_BENDING))
        return bk_error_set(err, BK_EDOM, "effects",
                            "the longitudinal bending terms are not simulated with thermal "
                            "noise: on a thermally rough contour r_par'''' = eps''' is set by "
                            "the grid scale and the noise step does not converge "
                            "(docs/SIMULATION.md); leave out longitudinal_bending (O(eps))");
    return BK_OK;
}

/* the stored length the initial state carries must be weakly bending */
static enum bk_status check_init(const bk_sim_params *p, const bkp_sim_model *m, double *eps,
                                 bk_error *err)
{
    size_t n = (p->M + 1) * (size_t)p->components;
    if (p->init == BK_SIM_INIT_CONTOUR) {
        if (p->contour == NULL)
            return bk_error_set(err, BK_EINVAL, "contour", "no contour given");
        for (size_t i = 0; i < n; i++)
            if (!isfinite(p->contour[i]))
                return bk_error_set(err, BK_EINVAL, "contour", "contour value %zu is not finite",
                                    i);
        return BK_OK;
    }
    if (p->init == BK_SIM_INIT_MODES) {
        enum bk_status st = check_modes(p, err);
        if (st == BK_OK)
            bkp_sim_mode_eps(m, p, eps);
        return st;
    }
    if (p->init != BK_SIM_INIT_EPS0)
        return bk_error_set(err, BK_EINVAL, "init", "unknown initial state kind");
    bk_error e2;
    enum bk_status st = bk_eps0_check(&p->spectrum, p->L, &e2);
    if (st == BK_EINVAL) { /* the grid's modes are cutoffs: BK_EDOM does not apply */
        if (err)
            *err = e2;
        return st;
    }
    double tot = 0.0;
    bkp_sim_mode_eps(m, p, eps);
    for (size_t k = 0; k < p->M; k++)
        tot += eps[k];
    if (!(tot > 0.0) || !(tot < EPS0_MAX))
        return bk_error_set(err, tot > 0.0 ? BK_EDOM : BK_EINVAL, "spectrum",
                            "the spectrum stores %g per unit length on the grid's modes: "
                            "it must be in (0, %g) (weakly bending)",
                            tot, EPS0_MAX);
    return BK_OK;
}

void bk_sim_free(bk_sim *s)
{
    if (s == NULL)
        return;
    bkp_sim_stepper_free(&s->st);
    bkp_sim_noise_free(&s->nz);
    bkp_sim_model_free(&s->m);
    free(s->contour);
    free(s->eps_init);
    free(s->eps_now);
    free(s->mode_eps);
    free(s->tau);
    free(s->pmean);
    free(s->pm2);
    free(s->samples);
    free(s);
}

bk_sim *bk_sim_alloc(const bk_sim_params *p, bk_error *err)
{
    if (p == NULL) {
        bk_error_set(err, BK_EINVAL, "", "no parameters");
        return NULL;
    }
    if (check_grid(p, err) != BK_OK)
        return NULL;
    bk_sim *s = calloc(1, sizeof *s);
    if (s == NULL) {
        bk_error_set(err, BK_ENOMEM, "", "out of memory");
        return NULL;
    }
    s->p = *p;
    if (p->max_steps == 0)
        s->p.max_steps = BK_SIM_STEPS_DEFAULT;
    if (bkp_sim_model_init(&s->m, &s->p) != BK_OK ||
        bkp_sim_stepper_init(&s->st, &s->m, (int)p->method) != BK_OK ||
        !(s->eps_init = calloc(p->M, sizeof(double))) ||
        !(s->eps_now = calloc(p->M, sizeof(double))) ||
        !(s->mode_eps = calloc(p->M, sizeof(double))) ||
        (p->noise_lp > 0.0 && bkp_sim_noise_init(&s->nz, &s->m, &s->p) != BK_OK)) {
        bk_sim_free(s);
        bk_error_set(err, BK_ENOMEM, "", "out of memory for M = %zu", p->M);
        return NULL;
    }
    if (check_init(&s->p, &s->m, s->mode_eps, err) != BK_OK) {
        bk_sim_free(s);
        return NULL;
    }
    if (p->init == BK_SIM_INIT_CONTOUR) {
        size_t n = (p->M + 1) * (size_t)p->components;
        if (!(s->contour = malloc(n * sizeof(double)))) {
            bk_sim_free(s);
            bk_error_set(err, BK_ENOMEM, "", "out of memory");
            return NULL;
        }
        memcpy(s->contour, p->contour, n * sizeof(double));
        s->p.contour = s->contour;
    }
    s->p.spectrum.q = s->p.spectrum.eps = NULL; /* tables are borrowed only during alloc */
    return s;
}

static enum bk_status check_times(const double *tau, size_t n, size_t R, bk_error *err)
{
    if (tau == NULL || n < 1)
        return bk_error_set(err, BK_EINVAL, "tau", "at least one time is needed");
    for (size_t i = 0; i < n; i++)
        if (!(tau[i] > 0.0 && tau[i] <= BK_SIM_TAU_MAX) || (i > 0 && !(tau[i] > tau[i - 1])))
            return bk_error_set(err, BK_EINVAL, "tau",
                                "times must increase strictly within (0, %g] (time %zu)",
                                BK_SIM_TAU_MAX, i);
    if (R < 1 || R > REAL_MAX)
        return bk_error_set(err, BK_EINVAL, "realisations", "realisations must be in [1, %d]",
                            REAL_MAX);
    if ((double)R * (double)n * BK_SIM_NSCALAR > SAMPLES_MAX)
        return bk_error_set(err, BK_EINVAL, "realisations",
                            "realisations x times = %zu x %zu is too many to keep (at most %g)",
                            R, n, SAMPLES_MAX / (double)BK_SIM_NSCALAR);
    return BK_OK;
}

static enum bk_status alloc_results(bk_sim *s, const double *tau, size_t n, size_t R)
{
    size_t M = s->p.M, np = (size_t)BK_SIM_NFIELD * n * M;
    free(s->tau);
    free(s->pmean);
    free(s->pm2);
    free(s->samples);
    s->tau = malloc(n * sizeof *s->tau);
    s->pmean = calloc(np, sizeof *s->pmean);
    s->pm2 = calloc(np, sizeof *s->pm2);
    s->samples = calloc(R * n * BK_SIM_NSCALAR, sizeof *s->samples);
    s->nt = s->nreal = 0;
    if (!s->tau || !s->pmean || !s->pm2 || !s->samples)
        return BK_ENOMEM;
    memcpy(s->tau, tau, n * sizeof *tau);
    return BK_OK;
}

/* Welford's update of the profiles at time it with realisation number k (1-based) */
static void accumulate(bk_sim *s, size_t it, size_t k, const double *const f[BK_SIM_NFIELD])
{
    size_t M = s->p.M;
    for (int fi = 0; fi < BK_SIM_NFIELD; fi++) {
        double *mean = s->pmean + ((size_t)fi * s->nt + it) * M;
        double *m2 = s->pm2 + ((size_t)fi * s->nt + it) * M;
        for (size_t e = 0; e < M; e++) {
            double dlt = f[fi][e] - mean[e];
            mean[e] += dlt / (double)k;
            m2[e] += dlt * (f[fi][e] - mean[e]);
        }
    }
}

/* seed of realisation i: splitmix64 of (seed, i), so realisations are independent streams */
static unsigned long real_seed(unsigned long seed, size_t i)
{
    unsigned long long z =
        (unsigned long long)seed * 0x9E3779B97F4A7C15ull + (unsigned long long)i + 1;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (unsigned long)(z ^ (z >> 31));
}

static enum bk_status one_realisation(bk_sim *s, size_t i, gsl_rng *rng, size_t R, bk_error *err)
{
    bkp_sim_model *m = &s->m;
    bkp_sim_stepper *st = &s->st;
    size_t M = m->M, nr = (M + 1) * m->d;
    gsl_rng_set(rng, real_seed(s->p.seed, i));
    memset(st->y, 0, st->ny * sizeof *st->y);
    enum bk_status rc = bkp_sim_initial(m, &s->p, s->mode_eps, rng, st->y, err);
    if (rc != BK_OK)
        return rc;
    double sc[BK_SIM_NSCALAR];
    bkp_sim_observe(m, st->y, st->y + nr, st->y + nr, s->eps_now, sc, s->eps_init);
    if (bkp_sim_tension(m, st->y, st->phi0) != BK_OK)
        return bk_error_set(err, BK_ETOL, "", "the initial state's tension is not finite");
    st->evals++;
    st->rate_ok = 0;
    double tau = 0.0, tmax = s->tau[s->nt - 1];
    st->h = bkp_sim_first_step(m->ds, s->tau[0]);
    if (st->ark && s->p.noise_lp <= 0.0 && s->p.h_fixed <= 0.0)
        st->h = bkp_sim_ark_first_step(st, s->p.tol, st->h, s->tau[0]);
    size_t left = s->p.max_steps;
    double done = (double)i / (double)R, share = 1.0 / (double)R;
    for (size_t it = 0; it < s->nt; it++) {
        if (s->p.noise_lp > 0.0) /* the realisation's stream goes on into the noise */
            rc = bkp_sim_noise_advance(&s->nz, st, rng, &tau, s->tau[it], tmax, &left, &s->p,
                                       done, share, err);
        else
            rc = bkp_sim_advance(st, &tau, s->tau[it], tmax, s->p.tol, &left, &s->p, done, share,
                                 err);
        if (rc != BK_OK)
            return rc;
        double *out = s->samples + (i * s->nt + it) * BK_SIM_NSCALAR;
        bkp_sim_observe(m, st->y, st->y + nr, st->phi0, s->eps_init, out, s->eps_now);
        const double *f[BK_SIM_NFIELD] = {st->phi0, st->y + nr, s->eps_now, m->spec};
        accumulate(s, it, i + 1, f);
    }
    return BK_OK;
}

enum bk_status bk_sim_run(bk_sim *s, const double *tau, size_t n, size_t R, bk_error *err)
{
    if (s == NULL)
        return bk_error_set(err, BK_EINVAL, "", "no simulation");
    enum bk_status rc = check_times(tau, n, R, err);
    if (rc != BK_OK)
        return rc;
    if (alloc_results(s, tau, n, R) != BK_OK)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory for the results");
    s->nt = n;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (rng == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    bkp_sim_stepper *st = &s->st;
    st->steps = st->rejected = st->evals = 0;
    st->h_min = INFINITY;
    st->h_max = 0.0;
    for (size_t i = 0; i < R && rc == BK_OK; i++) {
        if (bk_interrupted()) {
            rc = bk_error_set(err, BK_ECANCELED, "", "interrupted before realisation %zu", i);
            break;
        }
        rc = one_realisation(s, i, rng, R, err);
        if (rc == BK_OK)
            s->nreal = i + 1;
    }
    gsl_rng_free(rng);
    if (rc != BK_OK)
        s->nreal = 0;
    return rc;
}

/* a step's cost against the extrapolation's (sim_private.h) */
static double noise_cost(const bk_sim_params *p)
{
    if (!(p->noise_lp > 0.0))
        return 1.0;
    return p->ends == BK_SIM_HINGED ? BKP_SIM_NOISE_COST_HINGED : BKP_SIM_NOISE_COST_FREE;
}

/* seconds of R realisations on grid M */
static double cost_seconds(const bk_sim_params *p, size_t M, const double *tau, size_t n,
                           size_t R, double *steps, double *points)
{
    double ds = p->L / (double)M;
    *steps = p->noise_lp > 0.0 ? bkp_sim_noise_steps(p, ds, tau[n - 1]) + (double)n
                               : bkp_sim_steps_estimate(p, ds, tau, n);
    *points = *steps * (double)(M + 1) * (double)p->components * (double)R;
    return *points * BKP_SIM_SEC_PER_POINT_STEP * noise_cost(p);
}

enum bk_status bk_sim_cost_estimate(const bk_sim_params *p, const double *tau, size_t n, size_t R,
                                    double budget_s, bk_sim_cost *out, bk_error *err)
{
    if (p == NULL || out == NULL)
        return bk_error_set(err, BK_EINVAL, "", "no parameters or no output");
    memset(out, 0, sizeof *out);
    enum bk_status rc = check_grid(p, err);
    if (rc == BK_OK)
        rc = check_times(tau, n, R, err);
    if (rc == BK_OK && !(budget_s >= 0.0 && budget_s <= 1e12))
        rc = bk_error_set(err, BK_EINVAL, "budget_s", "budget_s must be in [0, 1e12] seconds");
    if (rc != BK_OK)
        return rc;
    double st, pts;
    out->seconds = cost_seconds(p, p->M, tau, n, R, &out->steps, &out->point_steps);
    if (budget_s <= 0.0)
        return BK_OK;
    double one = cost_seconds(p, p->M, tau, n, 1, &st, &pts);
    double fit = floor(budget_s / one);
    out->realisations_fit = fit >= (double)REAL_MAX ? REAL_MAX : (size_t)fit;
    size_t lo = BK_SIM_M_MIN, hi = p->M; /* the cost grows with M: bisect */
    if (cost_seconds(p, lo, tau, n, R, &st, &pts) > budget_s)
        return BK_OK;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (cost_seconds(p, mid, tau, n, R, &st, &pts) <= budget_s)
            lo = mid;
        else
            hi = mid;
    }
    out->M_fit = cost_seconds(p, hi, tau, n, R, &st, &pts) <= budget_s ? hi : lo;
    return BK_OK;
}

size_t bk_sim_edges(const bk_sim *s)
{
    return s ? s->p.M : 0;
}

double bk_sim_edge_s(const bk_sim *s, size_t e)
{
    return s && e < s->p.M ? ((double)e + 0.5) * s->m.ds : NAN;
}

size_t bk_sim_modes(const bk_sim *s)
{
    return s ? s->m.modes->nspec : 0;
}

double bk_sim_mode_k(const bk_sim *s, size_t i)
{
    return s && i < s->m.modes->nspec ? s->m.modes->k[i] : NAN;
}

enum bk_status bk_sim_profile(const bk_sim *s, size_t it, enum bk_sim_field f, double *mean,
                              double *sem, bk_error *err)
{
    if (s == NULL || s->nreal == 0 || it >= s->nt || (unsigned)f >= BK_SIM_NFIELD || !mean)
        return bk_error_set(err, BK_EINVAL, "", "no such profile (no run, or a bad index)");
    size_t M = s->p.M, off = ((size_t)f * s->nt + it) * M;
    double R = (double)s->nreal;
    for (size_t e = 0; e < M; e++) {
        mean[e] = s->pmean[off + e];
        if (sem)
            sem[e] = s->nreal > 1 ? sqrt(s->pm2[off + e] / (R - 1.0) / R) : 0.0;
    }
    return BK_OK;
}

enum bk_status bk_sim_scalar(const bk_sim *s, size_t it, enum bk_sim_scalar k, bk_value *out,
                             bk_error *err)
{
    if (s == NULL || s->nreal == 0 || it >= s->nt || (unsigned)k >= BK_SIM_NSCALAR || !out)
        return bk_error_set(err, BK_EINVAL, "", "no such scalar (no run, or a bad index)");
    double mean = 0.0, m2 = 0.0;
    for (size_t i = 0; i < s->nreal; i++) {
        double x = s->samples[(i * s->nt + it) * BK_SIM_NSCALAR + k], dlt = x - mean;
        mean += dlt / (double)(i + 1);
        m2 += dlt * (x - mean);
    }
    double R = (double)s->nreal;
    out->val = mean;
    out->err = s->nreal > 1 ? sqrt(m2 / (R - 1.0) / R) : 0.0;
    return BK_OK;
}

double bk_sim_sample(const bk_sim *s, size_t i, size_t it, enum bk_sim_scalar k)
{
    if (s == NULL || i >= s->nreal || it >= s->nt || (unsigned)k >= BK_SIM_NSCALAR)
        return NAN;
    return s->samples[(i * s->nt + it) * BK_SIM_NSCALAR + k];
}

void bk_sim_stats_get(const bk_sim *s, bk_sim_stats *o)
{
    memset(o, 0, sizeof *o);
    if (s == NULL)
        return;
    o->realisations = s->nreal;
    o->times = s->nt;
    o->steps = s->st.steps;
    o->rejected = s->st.rejected;
    o->evals = s->st.evals;
    o->h_min = isfinite(s->st.h_min) ? s->st.h_min : 0.0;
    o->h_max = s->st.h_max;
    o->ds = s->m.ds;
    o->M = s->p.M;
}
