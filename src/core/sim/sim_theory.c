/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_theory.c — buckle/sim.h, "the theory side by side": the asymptotic
 * theory's prediction for a simulated rod (the adiabatic solver, the
 * confined-rod solver or the discrete bulk root, through their public
 * functions only) and the simulation's difference from it in standard
 * errors.  Which solver answers which case, and why some scalars have no
 * prediction: sim.h. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "buckle/adiabatic.h"
#include "buckle/confined.h"
#include "buckle/sim.h"
#include "constants.h"

#define MID_LO 0.375 /* the middle quarter of the rod, as BK_SIM_PHI_MID */
#define MID_HI 0.625

static const char WHY_W2[] =
    "the theory's w2 (Eq. golubo1) sums sines without their mean, the simulated w2 takes the "
    "contour's mean out: no like-for-like prediction between walls";
static const char WHY_W2_UNIFORM[] =
    "the theory's w2 sums the free rod's bending modes (Eq. golubo1); the uniform field's "
    "contour is built from other modes, and w2 is dominated by the lowest ones, where they "
    "differ (free_field = bending modes has a prediction)";
static const char WHY_W2_FREE[] =
    "the adiabatic solver's w2 (Eq. golubo1, a sum over the free rod's modes) is not "
    "available to the tolerance asked";
static const char WHY_RG_HINGED[] =
    "the confined-rod theory has no longitudinal profile, so no delta_RG between walls";
static const char WHY_NONE[] = "no theory for this initial state (see the solver's why)";

/* a prediction for scalar k */
static void predict(bk_sim_theory *o, enum bk_sim_scalar k, double val, double err)
{
    o->scalar[k].available = 1;
    o->scalar[k].theory.val = val;
    o->scalar[k].theory.err = fabs(err);
    o->scalar[k].why = NULL;
}

static void no_prediction(bk_sim_theory *o, enum bk_sim_scalar k, const char *why)
{
    o->scalar[k].available = 0;
    o->scalar[k].theory.val = o->scalar[k].theory.err = 0.0;
    o->scalar[k].why = why;
}

/* the free rod's bending modes (sim.h, BK_SIM_BENDING_MODES) */
static int bending(const bk_sim_params *p)
{
    return p->ends == BK_SIM_FREE && p->free_field == BK_SIM_BENDING_MODES;
}

/* the modes the simulation draws: the bending modes n = 1 .. M-2 (sim_modes.c),
 * else k pi/L, k = 1 .. M-1 */
static size_t grid_modes(const bk_sim_params *p)
{
    return bending(p) ? p->M - 2 : p->M - 1;
}

static double grid_k(const bk_sim_params *p, size_t n)
{
    double x = bending(p) ? bk_free_mode_x((double)n) : BKP_PI * (double)n;
    return x / p->L;
}

/* the expected stored length per length of the grid's initial modes:
 * the sum the simulation draws from (sim_init.c) */
static double grid_stored(const bk_sim_params *p)
{
    double dq = BKP_PI / p->L, tot = 0.0;
    for (size_t n = 1; n <= grid_modes(p); n++)
        tot += bk_eps0_eval(&p->spectrum, grid_k(p, n)) * dq;
    return tot;
}

/* the spectrum restricted to the modes the grid holds (sim.h): modes
 * summed as `modes` says (BK_EPS0_FREE: the free rod's k_n, n <= M-2, below
 * (M-1) pi/L), or the continuum over the modes' midpoint cells:
 * [pi/(2L), (M - 1/2) pi/L] for k pi/L, [pi/L, (M - 1) pi/L] for the
 * bending modes */
static bk_eps0 grid_spectrum(const bk_sim_params *p, enum bk_eps0_modes modes)
{
    bk_eps0 sp = p->spectrum;
    int b = bending(p);
    double lo = (b ? 1.0 : 0.5) * BKP_PI / p->L;
    double hi = ((double)p->M - (b ? 1.0 : 0.5)) * BKP_PI / p->L;
    sp.qmin = fmax(sp.qmin, lo);
    sp.qmax = sp.qmax > 0.0 ? fmin(sp.qmax, hi) : hi;
    sp.modes = modes;
    sp.zeta_hat = p->zeta;
    return sp;
}

typedef struct {
    size_t n;
    double *s, *Phi, *phi, *Pe, *pe;
} profile;

static void profile_free(profile *g)
{
    free(g->s);
    free(g->Phi);
    free(g->phi);
    free(g->Pe);
    free(g->pe);
}

/* the simulation's averages and width (sim_observe.c) of the adiabatic
 * profile on n midpoints */
static void adiabatic_scalars(bk_sim_theory *o, const profile *g, double L)
{
    double pm = 0, pe = 0, mid = 0, mide = 0, Pm = 0, Pme = 0;
    size_t nmid = 0;
    for (size_t i = 0; i < g->n; i++) {
        pm += g->phi[i];
        pe += g->pe[i];
        double x = ((double)i + 0.5) / (double)g->n;
        if (x >= MID_LO && x <= MID_HI) {
            mid += g->phi[i];
            mide += g->pe[i];
            Pm += g->Phi[i];
            Pme += g->Pe[i];
            nmid++;
        }
    }
    double n = (double)g->n, k = nmid ? (double)nmid : 1.0;
    predict(o, BK_SIM_PHI_MEAN, pm / n, pe / n);
    predict(o, BK_SIM_PHI_MID, mid / k, mide / k);
    Pm /= k;
    Pme /= k;
    double w = 0.0, we = 0.0, ds = L / n;
    for (size_t i = 0; Pm != 0.0 && i < g->n; i++) {
        w += (1.0 - g->Phi[i] / Pm) * ds;
        we += (g->Pe[i] + fabs(g->Phi[i]) * Pme / fabs(Pm)) / fabs(Pm) * ds;
    }
    predict(o, BK_SIM_PHI_INT_MID, Pm, Pme);
    predict(o, BK_SIM_WIDTH, 0.5 * w, 0.5 * we);
}

static enum bk_status profile_alloc(profile *g, const bk_sim *s, const bk_sim_params *p)
{
    size_t M = p->M;
    g->n = M <= BK_SIM_THEORY_GRID ? M : BK_SIM_THEORY_GRID;
    g->s = malloc(g->n * sizeof(double));
    g->Phi = malloc(g->n * sizeof(double));
    g->phi = malloc(g->n * sizeof(double));
    g->Pe = malloc(g->n * sizeof(double));
    g->pe = malloc(g->n * sizeof(double));
    if (!g->s || !g->Phi || !g->phi || !g->Pe || !g->pe)
        return BK_ENOMEM;
    for (size_t i = 0; i < g->n; i++)
        g->s[i] = g->n == M ? bk_sim_edge_s(s, i) : ((double)i + 0.5) * p->L / (double)g->n;
    return BK_OK;
}

/* free ends: the general adiabatic solver; BK_OK also when it has no
 * solution (solver "none", why) */
/* the adiabatic solver over the free rod's modes, as the simulation holds
 * them; the continuum where the sum over modes is not available (tables,
 * more than BK_ADIABATIC_MODES_MAX modes) */
static enum bk_status free_solve(bk_adiabatic *a, const bk_sim_params *p, double tau, double tol,
                                 bk_sim_theory *o, bk_error *e)
{
    enum bk_status st = BK_EDOM;
    if (bending(p) && p->spectrum.kind != BK_EPS0_TABLE &&
        grid_modes(p) <= BK_ADIABATIC_MODES_MAX) {
        bk_eps0 sp = grid_spectrum(p, BK_EPS0_FREE);
        st = bk_adiabatic_solve(a, &sp, p->L, tau, tol, e);
        o->solver = "adiabatic (free modes)";
    }
    if (st == BK_EDOM || st == BK_EINVAL) {
        bk_eps0 sp = grid_spectrum(p, BK_EPS0_CONTINUUM);
        st = bk_adiabatic_solve(a, &sp, p->L, tau, tol, e);
        o->solver = "adiabatic";
    }
    return st;
}

static enum bk_status free_rod(const bk_sim *s, const bk_sim_params *p, double tau, double tol,
                               bk_sim_theory *o, bk_error *err)
{
    bk_adiabatic *a = bk_adiabatic_alloc();
    profile g = {0};
    enum bk_status st = a ? profile_alloc(&g, s, p) : BK_ENOMEM;
    bk_error e;
    bk_error_clear(&e);
    if (st == BK_OK)
        st = free_solve(a, p, tau, tol, o, &e);
    if (st == BK_OK)
        st = bk_adiabatic_profile(a, g.s, g.n, g.Phi, g.phi, g.Pe, g.pe, &e);
    bk_adiabatic_result r;
    bk_value rg = {0.0, 0.0};
    if (st == BK_OK)
        st = bk_adiabatic_get(a, &r, &e);
    if (st == BK_OK)
        st = bk_adiabatic_delta_RG(a, &rg, &e);
    bk_adiabatic_energetics en;
    int have_w2 = st == BK_OK && bending(p) && bk_adiabatic_energetics_get(a, &en, NULL) == BK_OK;
    if (st == BK_OK) {
        adiabatic_scalars(o, &g, p->L);
        if (have_w2)
            predict(o, BK_SIM_W2, en.w2.val, en.w2.err);
        else
            no_prediction(o, BK_SIM_W2, bending(p) ? WHY_W2_FREE : WHY_W2_UNIFORM);
        predict(o, BK_SIM_DELTA_R, r.delta_R.val, r.delta_R.err);
        predict(o, BK_SIM_DELTA_RG, rg.val, rg.err);
        predict(o, BK_SIM_STORED, o->dropped - r.delta_R.val / p->L, r.delta_R.err / p->L);
    } else if (st != BK_ENOMEM && st != BK_ECANCELED) {
        o->solver = "none";
        snprintf(o->why, sizeof o->why, "the adiabatic solver: %.280s", e.msg);
        st = BK_OK;
    }
    profile_free(&g);
    bk_adiabatic_free(a);
    if (st == BK_ENOMEM)
        return bk_error_set(err, st, "", "out of memory for the theory");
    if (st == BK_ECANCELED)
        return bk_error_set(err, st, "", "interrupted in the theory at tau = %g", tau);
    return BK_OK;
}

/* hinged ends: a uniform tension phi, Phi; no release, stored length kept */
static void uniform(bk_sim_theory *o, bk_value Phi, bk_value phi, double stored)
{
    predict(o, BK_SIM_PHI_MEAN, phi.val, phi.err);
    predict(o, BK_SIM_PHI_MID, phi.val, phi.err);
    predict(o, BK_SIM_PHI_INT_MID, Phi.val, Phi.err);
    predict(o, BK_SIM_WIDTH, 0.0, 0.0);
    predict(o, BK_SIM_DELTA_R, 0.0, 0.0);
    predict(o, BK_SIM_STORED, stored, 0.0);
}

static enum bk_status hinged_rod(const bk_sim_params *p, double tau, double tol, bk_sim_theory *o,
                                 bk_error *err)
{
    bk_error e;
    bk_error_clear(&e);
    enum bk_status st;
    bk_value Phi = {0, 0}, phi = {0, 0};
    double L2 = p->L * p->L;
    if (p->init == BK_SIM_INIT_MODES) {
        bk_confined *c = bk_confined_alloc(&p->modes, &e);
        bk_confined_point pt;
        st = c ? bk_confined_solve(c, tau / (L2 * L2), tol, &pt, &e)
               : (e.status != BK_OK ? e.status : BK_ENOMEM);
        bk_confined_free(c);
        if (st == BK_OK) {
            o->solver = "confined";
            Phi = (bk_value){pt.Phi.val * L2, pt.Phi.err * L2};
            phi = (bk_value){pt.phi.val / L2, pt.phi.err / L2};
        }
    } else {
        bk_eps0 sp = grid_spectrum(p, BK_EPS0_DISCRETE);
        double alpha;
        st = bk_adiabatic_bulk(&sp, p->L, tau, tol, &Phi, &phi, &alpha, &e);
        o->solver = "discrete bulk";
        if (st == BK_EDOM || st == BK_EINVAL) { /* tables, or too many modes: the continuum */
            sp.modes = BK_EPS0_CONTINUUM;
            st = bk_adiabatic_bulk(&sp, p->L, tau, tol, &Phi, &phi, &alpha, &e);
            o->solver = "bulk";
        }
    }
    if (st == BK_OK) {
        uniform(o, Phi, phi, o->dropped);
    } else if (st == BK_ENOMEM || st == BK_ECANCELED) {
        return bk_error_set(err, st, "", "%s in the theory at tau = %g",
                            st == BK_ENOMEM ? "out of memory" : "interrupted", tau);
    } else {
        o->solver = "none";
        snprintf(o->why, sizeof o->why, "the %s solver: %.280s",
                 p->init == BK_SIM_INIT_MODES ? "confined-rod" : "bulk", e.msg);
    }
    no_prediction(o, BK_SIM_DELTA_RG, WHY_RG_HINGED);
    return BK_OK;
}

/* z and rel of every predicted scalar */
static void differences(const bk_sim *s, size_t it, bk_sim_theory *o)
{
    for (int k = 0; k < BK_SIM_NSCALAR; k++) {
        bk_sim_versus *v = &o->scalar[k];
        if (bk_sim_scalar(s, it, (enum bk_sim_scalar)k, &v->sim, NULL) != BK_OK)
            v->sim.val = v->sim.err = 0.0; /* cannot happen: the run and it are checked */
        v->z = v->rel = 0.0;
        if (!v->available)
            continue;
        double d = v->sim.val - v->theory.val;
        double big = fmax(fabs(v->sim.val), fabs(v->theory.val)) * DBL_EPSILON;
        double den = sqrt(v->sim.err * v->sim.err + v->theory.err * v->theory.err + big * big);
        v->z = den > 0.0 ? d / den : 0.0;
        v->rel = v->theory.val != 0.0 ? d / fabs(v->theory.val) : 0.0;
    }
}

/* A noise run (bk_sim_params.noise_lp > 0) against the noise-free theory:
 * say so in why, after what is there (the theory stays: it is what the
 * quench assumption predicts, and the difference is the noise's effect). */
static void noise_note(const bk_sim_params *p, char *why, size_t n)
{
    if (!(p->noise_lp > 0.0))
        return;
    size_t len = strlen(why);
    if (len + 2 < n)
        snprintf(why + len, n - len,
                 "%sthe theory relaxes without noise (a quench to zero "
                 "temperature); this run has thermal noise at lp = %g, which drives it toward "
                 "the thermal state: a difference is expected where eps_thermal(q) = "
                 "1/(pi lp q^2) is not small against eps(q, tau)",
                 len ? "; " : "", p->noise_lp);
}

enum bk_status bk_sim_theory_get(const bk_sim *s, const bk_sim_params *p, const double *tau,
                                 size_t it, double tol, bk_sim_theory *out, bk_error *err)
{
    bk_value probe;
    if (s == NULL || p == NULL || tau == NULL || out == NULL ||
        bk_sim_scalar(s, it, BK_SIM_PHI_MEAN, &probe, NULL) != BK_OK)
        return bk_error_set(err, BK_EINVAL, "", "no such run or time index");
    if (bk_sim_edges(s) != p->M)
        return bk_error_set(err, BK_EINVAL, "M", "the parameters are not the simulation's");
    memset(out, 0, sizeof *out);
    out->tau = tau[it];
    out->solver = "none";
    for (int k = 0; k < BK_SIM_NSCALAR; k++)
        no_prediction(out, (enum bk_sim_scalar)k, WHY_NONE);
    enum bk_status st = BK_OK;
    int hinged = p->ends == BK_SIM_HINGED;
    if (p->init == BK_SIM_INIT_CONTOUR) {
        snprintf(out->why, sizeof out->why,
                 "an explicit contour has no spectrum for the theory to take");
    } else if (!hinged && p->init == BK_SIM_INIT_MODES) {
        snprintf(out->why, sizeof out->why,
                 "the confined rod's mode spectra are the theory's for hinged ends; for a free "
                 "rod give the initial spectrum as eps0(q)");
    } else {
        out->dropped = p->init == BK_SIM_INIT_MODES ? p->eps0 : grid_stored(p);
        st = hinged ? hinged_rod(p, out->tau, tol, out, err)
                    : free_rod(s, p, out->tau, tol, out, err);
    }
    if (hinged) {
        no_prediction(out, BK_SIM_W2, WHY_W2);
        no_prediction(out, BK_SIM_DELTA_RG, WHY_RG_HINGED);
    }
    differences(s, it, out);
    noise_note(p, out->why, sizeof out->why);
    return st;
}

/* ---- the theory beside the mode spectrum (sim.h, bk_sim_theory_modes) ----- */

/* why a mode has no prediction (bit i of mode_out.why_bits: WHY_MODE[i]) */
static const char *const WHY_MODE[] = {
    "k_n w < 1: a mode longer than the boundary layer w does not project on the rod average of A",
    "the uniform field within 2 pi/L of a cutoff: eps_n(0) is not eps0(k_n) pi/L there",
    ("predicted below the projection's floor (BK_SIM_THEORY_MODE_FLOOR, or 1e3 tol^2, of the "
     "largest mode)")};
#define WHY_MODE_N 3

typedef struct {
    const bk_sim_params *p;
    size_t nm; /* modes of the spectrum */
    double tau, ds;
    double *value, *error;
    int *avail;
    unsigned why_bits; /* the reasons that applied */
} mode_out;

/* the grid's wave number of a mode of wave number k (sim.h, BK_SIM_MODES) */
static double grid_q(double k, double ds)
{
    return 2.0 / ds * sin(0.5 * k * ds);
}

/* the initial stored length per length of mode k: eps0(k) pi/L, as the
 * simulation draws it (sim_init.c; the uniform field's projection to
 * leading order) */
static double mode_eps0(const bk_sim_params *p, double k)
{
    return bk_eps0_eval(&p->spectrum, k) * BKP_PI / p->L;
}

/* k within 2 pi/L of one of the spectrum's cutoffs */
static int near_cutoff(const bk_eps0 *sp, double k, double L)
{
    double band = 2.0 * BKP_PI / L;
    return (sp->qmin > 0.0 && k - sp->qmin < band) || (sp->qmax > 0.0 && sp->qmax - k < band);
}

/* eps_n(0) times the rod average of A(q~, tau; Phi(s)) over the profile
 * points, and the error that Phi's error gives, 2 q~^2 A dPhi (log-sum-exp:
 * A may be e^(2 alpha)) */
static void averaged_A(const profile *g, double e0, double q, double tau, double *val,
                       double *err)
{
    double top = -INFINITY;
    for (size_t i = 0; i < g->n; i++)
        top = fmax(top, 2.0 * q * q * (g->Phi[i] - q * q * tau));
    *val = *err = 0.0;
    if (!(e0 * exp(top) > 0.0)) /* no stored length, or below the smallest double */
        return;
    double sum = 0.0, esum = 0.0;
    for (size_t i = 0; i < g->n; i++) {
        double a = exp(2.0 * q * q * (g->Phi[i] - q * q * tau) - top);
        sum += a;
        esum += 2.0 * q * q * a * g->Pe[i];
    }
    double scale = e0 * exp(top) / (double)g->n;
    *val = scale * sum;
    *err = scale * esum;
}

/* free ends, eps0(q): the adiabatic profile's Phi(s) (sim.h) */
static enum bk_status free_modes(const bk_sim *s, mode_out *o, double tol,
                                 bk_sim_theory_modes_info *info, bk_error *e)
{
    bk_adiabatic *a = bk_adiabatic_alloc();
    profile g = {0};
    bk_sim_theory th;
    memset(&th, 0, sizeof th);
    enum bk_status st = a ? profile_alloc(&g, s, o->p) : BK_ENOMEM;
    if (st == BK_OK)
        st = free_solve(a, o->p, o->tau, tol, &th, e);
    if (st == BK_OK)
        st = bk_adiabatic_profile(a, g.s, g.n, g.Phi, g.phi, g.Pe, g.pe, e);
    if (st == BK_OK) {
        adiabatic_scalars(&th, &g, o->p->L);
        double w = th.scalar[BK_SIM_WIDTH].theory.val;
        info->solver = th.solver;
        info->width = w;
        bk_eps0 sp_grid = grid_spectrum(o->p, BK_EPS0_CONTINUUM);
        for (size_t i = 0; i < o->nm; i++) {
            if ((i & 63u) == 0 && bk_interrupted()) { /* O(M) per mode: the deadline */
                st = BK_ECANCELED;
                break;
            }
            double k = bk_sim_mode_k(s, i);
            averaged_A(&g, mode_eps0(o->p, k), grid_q(k, o->ds), o->tau, &o->value[i],
                       &o->error[i]);
            unsigned bad = k * w < 1.0 ? 1u : 0u;
            if (!bending(o->p) && near_cutoff(&sp_grid, k, o->p->L))
                bad |= 2u;
            o->avail[i] = bad == 0u;
            o->why_bits |= bad;
        }
    }
    profile_free(&g);
    bk_adiabatic_free(a);
    return st;
}

/* hinged ends, the confined rod's N modes: its own eps_n(tau) (confined.h),
 * modes n > N 0 */
static enum bk_status confined_modes(mode_out *o, double tol, bk_sim_theory_modes_info *info,
                                     bk_error *e)
{
    const bk_sim_params *p = o->p;
    size_t N = (size_t)floor(p->modes.N), rows = N < o->nm ? N : o->nm;
    if (rows == 0) /* cannot happen: 1 <= N < M, bk_sim_alloc checked */
        return bk_error_set(e, BK_EDOM, "", "no modes");
    double L2 = p->L * p->L, *n = malloc(rows * sizeof *n), *eps = malloc(rows * sizeof *eps);
    bk_confined *c = n && eps ? bk_confined_alloc(&p->modes, e) : NULL;
    bk_confined_modes_info mi;
    enum bk_status st = c ? BK_OK : (e->status != BK_OK ? e->status : BK_ENOMEM);
    if (st == BK_OK)
        st = bk_confined_modes(c, o->tau / (L2 * L2), tol, 1e-300, rows, n, NULL, eps, NULL, NULL,
                               &mi, e);
    if (st == BK_OK) {
        info->solver = "confined";
        for (size_t r = 0; r < mi.rows; r++) {
            size_t i = (size_t)n[r] - 1;
            double q = BKP_PI * n[r]; /* the confined rod's q_n, l = 1 */
            if (i >= o->nm)
                continue;
            o->value[i] = p->eps0 * eps[r];
            o->error[i] = o->value[i] * 2.0 * q * q * mi.point.Phi.err;
        }
    }
    bk_confined_free(c);
    free(n);
    free(eps);
    return st;
}

/* hinged ends, eps0(q): the bulk root's uniform Phi on the sines */
static enum bk_status bulk_modes(const bk_sim *s, mode_out *o, double tol,
                                 bk_sim_theory_modes_info *info, bk_error *e)
{
    bk_sim_theory th;
    memset(&th, 0, sizeof th);
    enum bk_status st = hinged_rod(o->p, o->tau, tol, &th, e);
    if (st != BK_OK)
        return st;
    if (strcmp(th.solver, "none") == 0)
        return bk_error_set(e, BK_EDOM, "", "%s", th.why);
    info->solver = th.solver;
    profile g = {1,
                 NULL,
                 &th.scalar[BK_SIM_PHI_INT_MID].theory.val,
                 NULL,
                 &th.scalar[BK_SIM_PHI_INT_MID].theory.err,
                 NULL};
    for (size_t i = 0; i < o->nm; i++) {
        double k = bk_sim_mode_k(s, i);
        averaged_A(&g, mode_eps0(o->p, k), grid_q(k, o->ds), o->tau, &o->value[i], &o->error[i]);
    }
    return BK_OK;
}

/* modes predicted below the simulation's resolution: no prediction */
static void mode_floor(mode_out *o)
{
    const bk_sim_params *p = o->p;
    double top = 0.0;
    for (size_t i = 0; i < o->nm; i++)
        top = fmax(top, o->value[i]);
    double rel = 1e3 * p->tol * p->tol; /* 100 x the floor measured, 10 tol^2 */
    if (p->ends == BK_SIM_FREE)
        rel = fmax(rel, BK_SIM_THEORY_MODE_FLOOR);
    for (size_t i = 0; i < o->nm; i++)
        if (o->avail[i] && o->value[i] < rel * top) {
            o->avail[i] = 0;
            o->why_bits |= 4u;
        }
}

/* z of each available mode against the simulated spectrum; counts (with a
 * standard error only: more than one realisation) */
static enum bk_status mode_z(const bk_sim *s, size_t it, mode_out *o, double *z,
                             bk_sim_theory_modes_info *info)
{
    size_t M = o->p->M;
    double *mean = malloc(2 * M * sizeof *mean);
    if (mean == NULL)
        return BK_ENOMEM;
    double *sem = mean + M;
    if (bk_sim_profile(s, it, BK_SIM_MODES, mean, sem, NULL) != BK_OK)
        memset(mean, 0, 2 * M * sizeof *mean); /* cannot happen: the run and it are checked */
    bk_sim_stats stats;
    bk_sim_stats_get(s, &stats);
    for (size_t i = 0; i < o->nm; i++) {
        double d = mean[i] - o->value[i];
        double big = fmax(fabs(mean[i]), fabs(o->value[i])) * DBL_EPSILON;
        double den = sqrt(sem[i] * sem[i] + o->error[i] * o->error[i] + big * big);
        z[i] = o->avail[i] && den > 0.0 ? d / den : 0.0;
        if (!o->avail[i])
            continue;
        info->available++;
        if (stats.realisations < 2)
            continue;
        info->beyond3 += fabs(z[i]) > 3.0;
        info->max_abs_z = fmax(info->max_abs_z, fabs(z[i]));
    }
    free(mean);
    return BK_OK;
}

/* info->why: the reasons that applied, joined */
static void mode_why(const mode_out *o, bk_sim_theory_modes_info *info)
{
    size_t len = 0;
    info->why[0] = '\0';
    for (int b = 0; b < WHY_MODE_N; b++)
        if ((o->why_bits >> b) & 1u && len < sizeof info->why)
            len += (size_t)snprintf(info->why + len, sizeof info->why - len, "%s%s",
                                    len ? "; " : "", WHY_MODE[b]);
}

/* which theory answers: BK_OK with solver "none" and why when none does */
static enum bk_status modes_dispatch(const bk_sim *s, mode_out *o, double tol,
                                     bk_sim_theory_modes_info *info, bk_error *e)
{
    const bk_sim_params *p = o->p;
    if (p->init == BK_SIM_INIT_CONTOUR)
        return bk_error_set(e, BK_EDOM, "", "an explicit contour has no spectrum for the theory");
    if (p->ends == BK_SIM_FREE && p->init == BK_SIM_INIT_MODES)
        return bk_error_set(e, BK_EDOM, "",
                            "the confined rod's mode spectra are the theory's for hinged ends");
    for (size_t i = 0; i < o->nm; i++)
        o->avail[i] = 1;
    if (p->ends == BK_SIM_HINGED)
        return p->init == BK_SIM_INIT_MODES ? confined_modes(o, tol, info, e)
                                            : bulk_modes(s, o, tol, info, e);
    return free_modes(s, o, tol, info, e);
}

enum bk_status bk_sim_theory_modes(const bk_sim *s, const bk_sim_params *p, const double *tau,
                                   size_t it, double tol, double *value, double *error, double *z,
                                   int *available, bk_sim_theory_modes_info *info, bk_error *err)
{
    bk_value probe;
    if (s == NULL || p == NULL || tau == NULL || value == NULL || error == NULL || z == NULL ||
        available == NULL || info == NULL ||
        bk_sim_scalar(s, it, BK_SIM_PHI_MEAN, &probe, NULL) != BK_OK)
        return bk_error_set(err, BK_EINVAL, "", "no such run or time index, or no output");
    if (bk_sim_edges(s) != p->M)
        return bk_error_set(err, BK_EINVAL, "M", "the parameters are not the simulation's");
    memset(info, 0, sizeof *info);
    info->solver = "none";
    info->n = bk_sim_modes(s);
    mode_out o = {p, info->n, tau[it], p->L / (double)p->M, value, error, available, 0u};
    for (size_t i = 0; i < o.nm; i++) {
        value[i] = error[i] = z[i] = 0.0;
        available[i] = 0;
    }
    bk_error e;
    bk_error_clear(&e);
    enum bk_status st = modes_dispatch(s, &o, tol, info, &e);
    if (st == BK_ENOMEM || st == BK_ECANCELED)
        return bk_error_set(err, st, "", "%s in the mode theory at tau = %g",
                            st == BK_ENOMEM ? "out of memory" : "interrupted", tau[it]);
    if (st != BK_OK) {
        for (size_t i = 0; i < o.nm; i++) {
            value[i] = error[i] = 0.0;
            available[i] = 0;
        }
        info->solver = "none";
        snprintf(info->why, sizeof info->why, "%.300s", e.msg);
        return BK_OK;
    }
    info->dropped = p->init == BK_SIM_INIT_MODES ? p->eps0 : grid_stored(p);
    mode_floor(&o);
    if (mode_z(s, it, &o, z, info) != BK_OK)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory in the mode theory");
    mode_why(&o, info);
    noise_note(p, info->why, sizeof info->why);
    return BK_OK;
}
