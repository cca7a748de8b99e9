/* SPDX-License-Identifier: GPL-3.0-or-later */
/* confined.c — the confined rod (buckle/confined.h): workspace, bracket,
 * per-tau plan (window + method per range), Newton's method on the
 * residual of Eq. force-cond-mode-space, observables and error estimates. */
#include "buckle/confined.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>

#include "confined_private.h"
#include "tolerance.h"

#define EPS DBL_EPSILON
#define BETA_MAX 1e4

struct bk_confined {
    bk_spectrum spec;
    bkp_spec s;
    double *cache;  /* ell(n), n = 1..ncache */
    double *wcache; /* e^ell(n) */
    double ncache;
    double J; /* upper bound of <q^4>/<q^2> of eps0 (may be +inf) */
    gsl_root_fsolver *brent;
    gsl_root_fdfsolver *newton;
    bkp_cont cont;
    struct solved *sv; /* the solver's state at one tau (plan, root, moments) */
    unsigned allowed;
    size_t iters, exps;
};

static struct solved *solved_alloc(void);

const char *bk_spectrum_name(enum bk_spectrum_kind kind)
{
    switch (kind) {
    case BK_SPECTRUM_FLAT: return "flat";
    case BK_SPECTRUM_POWER: return "power";
    case BK_SPECTRUM_PEAKED: return "peaked";
    }
    return "?";
}

void bk_confined_free(bk_confined *c)
{
    if (c == NULL)
        return;
    free(c->cache);
    free(c->wcache);
    if (c->brent)
        gsl_root_fsolver_free(c->brent);
    if (c->newton)
        gsl_root_fdfsolver_free(c->newton);
    if (c->cont.gl)
        gsl_integration_glfixed_table_free(c->cont.gl);
    if (c->cont.gl_half)
        gsl_integration_glfixed_table_free(c->cont.gl_half);
    free(c->sv);
    free(c);
}

static double ell_at(const bk_confined *c, double n)
{
    if (n <= c->ncache)
        return c->cache[(size_t)n - 1];
    return bkp_ellx(&c->s, n);
}

/* The spectrum's domain (N >= 1, |beta| <= 1e4, w > 0, and a peak beyond
 * 2^53 wide enough to resolve), before any work. */
static enum bk_status check_spectrum(const bk_spectrum *spec, bk_error *err)
{
    if (spec == NULL)
        return bk_error_set(err, BK_EINVAL, "spectrum", "no spectrum given");
    if (spec->kind != BK_SPECTRUM_FLAT && spec->kind != BK_SPECTRUM_POWER &&
        spec->kind != BK_SPECTRUM_PEAKED)
        return bk_error_set(err, BK_EINVAL, "spectrum", "spectrum must be flat, power or peaked");
    if (!isfinite(spec->N) || !(spec->N >= 1.0))
        return bk_error_set(err, BK_EINVAL, "N",
                            "N must be a finite number >= 1 (modes n = 1..floor(N)), got %.17g",
                            spec->N);
    if (spec->N > BK_CONFINED_N_MAX)
        return bk_error_set(err, BK_EDOM, "N", "N = %.6g is above the supported 1e300 modes",
                            spec->N);
    if (spec->kind == BK_SPECTRUM_POWER) {
        if (!isfinite(spec->beta))
            return bk_error_set(err, BK_EINVAL, "beta", "beta must be a finite number");
        if (fabs(spec->beta) > BETA_MAX)
            return bk_error_set(err, BK_EDOM, "beta",
                                "|beta| = %.6g > 1e4: the spectrum is a single mode (mode 1 or "
                                "mode floor(N)) to double precision; ask |beta| <= 1e4",
                                fabs(spec->beta));
    }
    if (spec->kind == BK_SPECTRUM_PEAKED) {
        if (!isfinite(spec->n0))
            return bk_error_set(err, BK_EINVAL, "n0", "n0 must be a finite number");
        if (!isfinite(spec->w) || !(spec->w > 0.0))
            return bk_error_set(err, BK_EINVAL, "w", "w must be a finite number > 0");
        /* a peak beyond 2^53 must be wide enough for the spacing of doubles */
        double lo = spec->n0 - 40.0 * spec->w;
        if (lo > BK_CONFINED_EXACT_INDEX && lo <= spec->N && !(spec->w >= 1e3 * EPS * spec->n0))
            return bk_error_set(err, BK_EDOM, "w",
                                "the peak at n0 = %.6g lies beyond 2^53, where consecutive "
                                "modes are not distinct doubles, and is narrower (w = %.3g) "
                                "than 1000 times their spacing: it cannot be resolved; ask "
                                "w >= %.3g or n0 below 2^53",
                                spec->n0, spec->w, 1e3 * EPS * spec->n0);
    }
    return BK_OK;
}

/* Jensen bound: an upper estimate of <q^4>/<q^2> over eps0 (may be +inf). */
static double jensen_bound(const bk_confined *c)
{
    const bk_spectrum *spec = &c->spec;
    double M = c->s.M;
    if (spec->kind == BK_SPECTRUM_FLAT) {
        return M > 1e150 ? INFINITY
                         : BKP_PI2 * (3.0 * M * M + 3.0 * M - 1.0) / 5.0 * (1.0 + 8.0 * EPS);
    } else if (spec->kind == BK_SPECTRUM_POWER) {
        double l4, e4, l2, e2;
        bkp_log_power_sum(4.0 - c->s.beta, 1.0, M, &l4, &e4);
        bkp_log_power_sum(2.0 - c->s.beta, 1.0, M, &l2, &e2);
        double lJ = log(BKP_PI2) + l4 - l2 + e4 + e2 + 8.0 * EPS * (1.0 + fabs(l4) + fabs(l2));
        return lJ < BKP_EXP_CAP ? exp(lJ) : INFINITY;
    } else {
        double nc = fmin(fmax(floor(spec->n0 + 0.5), 1.0), M), d = nc - spec->n0;
        double xh = fmin(M, fmax(1.0, spec->n0 + sqrt(d * d + 1600.0 * spec->w * spec->w)));
        return xh > 1e150 ? INFINITY : BKP_PI2 * xh * xh * (1.0 + 1e-10);
    }
}

bk_confined *bk_confined_alloc(const bk_spectrum *spec, bk_error *err)
{
    if (check_spectrum(spec, err) != BK_OK)
        return NULL;
    bk_confined *c = calloc(1, sizeof *c);
    if (c == NULL) {
        bk_error_set(err, BK_ENOMEM, "", "out of memory");
        return NULL;
    }
    c->spec = *spec;
    c->s.kind = spec->kind;
    c->s.M = floor(spec->N);
    c->s.beta = spec->kind == BK_SPECTRUM_POWER ? spec->beta : 0.0;
    c->s.n0 = spec->n0;
    c->s.w = spec->kind == BK_SPECTRUM_PEAKED ? spec->w : 1.0;
    c->allowed = BK_CONFINED_DIRECT | BK_CONFINED_CONTINUUM;
    if (bkp_log_partial_sum(&c->s, 1.0, c->s.M, &c->s.log_s0, &c->s.log_s0_err) != BK_OK) {
        bk_confined_free(c);
        bk_error_set(err, BK_EINVAL, "spectrum", "unknown spectrum");
        return NULL;
    }
    /* flat: one common weight, nothing to cache */
    if (spec->kind == BK_SPECTRUM_PEAKED) {
        c->s.nref = fmin(fmax(floor(spec->n0 + 0.5), 1.0), c->s.M);
        c->s.log_s0_rel = c->s.log_s0 - bkp_logw(&c->s, c->s.nref);
        /* what enters is ln S0 relative to the reference mode */
        c->s.log_s0_err = 8.0 * EPS * (1.0 + fabs(c->s.log_s0_rel));
    }
    c->ncache = spec->kind == BK_SPECTRUM_FLAT ? 0.0 : fmin(c->s.M, (double)BKP_CACHE);
    c->cache = malloc(((size_t)c->ncache + 1) * sizeof *c->cache);
    c->wcache = malloc(((size_t)c->ncache + 1) * sizeof *c->wcache);
    c->cont.gl = gsl_integration_glfixed_table_alloc(BKP_GL_N);
    c->cont.gl_half = gsl_integration_glfixed_table_alloc(BKP_GL_N / 2);
    c->brent = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    c->newton = gsl_root_fdfsolver_alloc(gsl_root_fdfsolver_newton);
    c->sv = solved_alloc();
    if (!c->cache || !c->wcache || !c->cont.gl || !c->cont.gl_half || !c->brent || !c->newton ||
        !c->sv) {
        bk_confined_free(c);
        bk_error_set(err, BK_ENOMEM, "", "out of memory");
        return NULL;
    }
    for (size_t i = 0; i < (size_t)c->ncache; i++) {
        c->cache[i] = bkp_ellx(&c->s, (double)(i + 1));
        c->wcache[i] = exp(c->cache[i]);
    }
    c->J = jensen_bound(c);
    return c;
}

const bk_spectrum *bk_confined_spectrum(const bk_confined *c)
{
    return &c->spec;
}

double bk_confined_mode_count(const bk_confined *c)
{
    return c->s.M;
}

double bk_confined_log_total(const bk_confined *c)
{
    return c->s.log_s0;
}

void bk_confined_set_methods(bk_confined *c, unsigned allowed)
{
    allowed &= BK_CONFINED_DIRECT | BK_CONFINED_CONTINUUM;
    c->allowed = allowed ? allowed : (BK_CONFINED_DIRECT | BK_CONFINED_CONTINUUM);
}

void bk_confined_counters(const bk_confined *c, size_t *iterations, size_t *exps)
{
    if (iterations)
        *iterations = c->iters;
    if (exps)
        *exps = c->exps;
}

/* ---- plan ---------------------------------------------------------------- */
typedef struct plan_range {
    double a, b; /* modes a..b */
    int em;      /* continuum for [em_r.a, em_r.b], direct head [a, em_r.a - 1] */
    bkp_em_range em_r;
} plan_range;

typedef struct plan {
    bkp_expo e;
    bkp_window W4; /* the window of the n^4 moment (phi's numerator), if has_w4 */
    int has_w4;
    bkp_window W0, W, W2; /* the window at the upper bracket, the union with
                           * that of the r^-1 moment, and the latter */
    int nr;
    plan_range r[BKP_MAX_RANGES];
    double W_out, W_out_err; /* linear form: -(sum over the dropped modes), its error */
    int nsub;                /* dropped ranges, cut where a = -1 and -40, and their weights */
    double sub_lo[5 * (BKP_MAX_RANGES + 2)], sub_hi[5 * (BKP_MAX_RANGES + 2)];
    double dw[5 * (BKP_MAX_RANGES + 2)], dw_err[5 * (BKP_MAX_RANGES + 2)];
    int sub_mom[5 * (BKP_MAX_RANGES + 2)];
    double sub_lm[5 * (BKP_MAX_RANGES + 2)][4], sub_lerr[5 * (BKP_MAX_RANGES + 2)];
    double count; /* modes in the window */
    unsigned method;
    int ncref; /* critical points at the reference point (peaked) */
    double cref[4];
} plan;

static double g_int(const bk_confined *c, const bkp_expo *e, double n)
{
    return ell_at(c, n) + bkp_a(e, n);
}

/* Upper bracket of D = Phi - pi^2 tau: a single mode carrying the total,
 * min over a set of candidate modes, and the Jensen bound. */
static double upper_bracket(const bk_confined *c, double tau, int jensen)
{
    double M = c->s.M, best = INFINITY;
    double cand[40];
    int nc = 0;
    cand[nc++] = 1.0;
    cand[nc++] = M;
    double x = 1.0;
    for (int it = 0; it < 5; it++) {
        double L = fmax(0.0, -ell_at(c, fmin(fmax(floor(x), 1.0), M)));
        x = sqrt(sqrt(L / (2.0 * BKP_PI4 * tau)));
        x = fmin(fmax(x, 1.0), M);
        cand[nc++] = x;
    }
    if (c->s.kind == BK_SPECTRUM_PEAKED)
        cand[nc++] = fmin(fmax(c->s.n0, 1.0), M);
    /* a flat spectrum has one L: the formula is the minimum; else a grid */
    for (int i = 0; i < 24 && nc < 38 && c->s.kind != BK_SPECTRUM_FLAT; i++)
        cand[nc++] = exp(log(M) * (double)i / 23.0);
    for (int i = 0; i < nc; i++) {
        for (int k = 0; k < 2; k++) {
            double n = fmin(fmax(floor(cand[i]) + (double)k, 1.0), M);
            double L = fmax(0.0, -ell_at(c, n));
            double n2 = n * n;
            double h = L / (2.0 * BKP_PI2 * n2) + tau * BKP_PI2 * (n2 - 1.0);
            if (h < best)
                best = h;
        }
    }
    if (jensen && isfinite(c->J)) {
        double dj = tau * (c->J - BKP_PI2);
        if (dj >= 0.0 && dj < best)
            best = dj;
    }
    return fmax(best, 0.0);
}

/* Tries the continuum limit for the upper part [max(a, K), b] of range r:
 * sets r->em if its design meets the tolerance and costs less than the
 * direct sum it replaces (or there is no direct sum to fall back on). */
static void try_continuum(bk_confined *c, plan *P, plan_range *r, double eta, double K,
                          int can_direct)
{
    double A = fmax(r->a, K), cnt = r->b - r->a + 1.0;
    if (!(A < r->b && A - r->a < BK_CONFINED_EXACT_INDEX))
        return;
    bkp_em_range *q = &r->em_r;
    q->a = A;
    q->b = r->b;
    double brk[4];
    int nb = bkp_critical_points(&P->e, A, r->b, brk);
    /* the quadrature is designed for at least BKP_ETA_QUAD: more panels and
     * Euler-Maclaurin orders cost little against the direct sum they
     * replace, and an error estimate far below tol is then also close to
     * the true error (a loose design leaves estimates orders of magnitude
     * above it) */
    double eq = fmin(eta, BKP_ETA_QUAD);
    double rel = INFINITY;
    int save = c->cont.npan;
    size_t ex = 0;
    int ok = bkp_em_design(&c->cont, &P->e, q, brk, nb, eq, &rel, &ex) == 0;
    if (!(ok && rel <= 0.3 * eq) && !can_direct && eq < BKP_ETA_QUAD) {
        /* below what the continuum reaches, with no direct sum to fall back
         * on: the best design; the final estimate then exceeds tol and the
         * point is BK_ETOL with its value */
        c->cont.npan = save;
        eq = BKP_ETA_QUAD;
        ok = bkp_em_design(&c->cont, &P->e, q, brk, nb, eq, &rel, &ex) == 0;
    }
    c->exps += ex;
    double cost = (double)q->np * BKP_GL_N + (A - r->a);
    if (ok && rel <= 0.3 * eq && (!can_direct || cost < 0.8 * cnt))
        r->em = 1;
    else
        c->cont.npan = save; /* panels not used */
}

/* Why range r can be neither summed directly nor by the continuum limit. */
static enum bk_status no_method(const bk_confined *c, const plan_range *r, bk_error *err)
{
    if (r->b >= BK_CONFINED_EXACT_INDEX)
        return bk_error_set(err, BK_EDOM, "N",
                            "modes %.6g..%.6g are alive and the continuum limit cannot "
                            "meet the tolerance there; modes above 2^53 cannot be "
                            "summed one by one in double precision",
                            r->a, r->b);
    if (!(c->allowed & BK_CONFINED_DIRECT))
        return bk_error_set(err, BK_ETOL, "tol",
                            "the continuum limit does not meet the tolerance for modes "
                            "%.6g..%.6g and direct summation is switched off",
                            r->a, r->b);
    return bk_error_set(err, BK_EDOM, "tau",
                        "%.6g modes are alive and the continuum limit cannot meet "
                        "the tolerance: more than 2^22 terms for the direct sum; ask "
                        "a larger tol",
                        r->b - r->a + 1.0);
}

/* Decide per kept range: direct sum or continuum limit. */
static enum bk_status make_plan(bk_confined *c, plan *P, double eta, bk_error *err)
{
    c->cont.npan = 0;
    P->nr = P->W.nr;
    P->count = 0.0;
    P->method = 0;
    double K = c->s.kind == BK_SPECTRUM_POWER ? ceil(4.0 * (fabs(c->s.beta) + 6.0) + 20.0) : 44.0;
    for (int i = 0; i < P->nr; i++) {
        plan_range *r = &P->r[i];
        r->a = P->W.a[i];
        r->b = P->W.b[i];
        double cnt = r->b - r->a + 1.0;
        P->count += cnt;
        int can_direct = (c->allowed & BK_CONFINED_DIRECT) && r->b < BK_CONFINED_EXACT_INDEX &&
                         cnt <= BKP_DIRECT_MAX;
        int want_em = (c->allowed & BK_CONFINED_CONTINUUM) && cnt > 4.0 * BKP_GL_N + 2.0 * K;
        if (!(c->allowed & BK_CONFINED_DIRECT) && (c->allowed & BK_CONFINED_CONTINUUM))
            want_em = r->b > fmax(r->a, K);
        r->em = 0;
        if (want_em)
            try_continuum(c, P, r, eta, K, can_direct);
        if (!r->em && !can_direct)
            return no_method(c, r, err);
        if (r->em) {
            P->method |= BK_CONFINED_CONTINUUM;
            if (r->em_r.a > r->a)
                P->method |= BK_CONFINED_DIRECT;
        } else {
            P->method |= BK_CONFINED_DIRECT;
        }
    }
    return BK_OK;
}

static void update_wout(const bk_confined *c, plan *P);

/* The shift m at the current D (log-sum-exp form): the largest g over the
 * window -- range ends, integers next to the critical points, and the
 * critical points themselves inside continuum ranges -- so that no term
 * overflows and the largest does not underflow, wherever Newton's method
 * or Brent's goes.  The critical points are exact (closed forms) for flat
 * and power-law spectra; for the peaked one those of the plan's reference
 * point are used, and exact ones if a sum overflowed. */
static double shift_at(const bk_confined *c, const plan *P, int exact)
{
    const bkp_expo *e = &P->e;
    double m = -INFINITY;
    for (int i = 0; i < P->nr; i++) {
        const plan_range *r = &P->r[i];
        double xc[4], pts[12];
        int k, np = 0;
        if (c->s.kind != BK_SPECTRUM_PEAKED || exact) {
            k = bkp_critical_points(e, r->a, r->b, xc);
        } else {
            k = 0;
            for (int j = 0; j < P->ncref && k < 4; j++)
                if (P->cref[j] > r->a && P->cref[j] < r->b)
                    xc[k++] = P->cref[j];
        }
        pts[np++] = r->a;
        pts[np++] = r->b;
        for (int j = 0; j < k; j++) {
            if (r->em)
                pts[np++] = xc[j];
            pts[np++] = fmax(r->a, floor(xc[j]));
            pts[np++] = fmin(r->b, floor(xc[j]) + 1.0);
        }
        for (int j = 0; j < np; j++)
            m = fmax(m, bkp_ellx(&c->s, pts[j]) + bkp_a(e, pts[j]));
    }
    return isfinite(m) ? m : 0.0;
}

static void evaluate(bk_confined *c, plan *P, double D, int full, bkp_sums *S)
{
    P->e.C = 2.0 * BKP_PI2 * D;
    if (P->e.linear)
        update_wout(c, P);
    else
        P->e.m = shift_at(c, P, 0);
    int again = 1;
redo:
    bkp_sums_zero(S);
    for (int i = 0; i < P->nr; i++) {
        plan_range *r = &P->r[i];
        if (r->em) {
            if (r->em_r.a > r->a)
                bkp_direct_sum(&P->e, r->a, r->em_r.a - 1.0, full, S);
            bkp_em_sum(&c->cont, &P->e, &r->em_r, full, S);
        } else {
            bkp_direct_sum(&P->e, r->a, r->b, full, S);
        }
    }
    c->exps += S->exps;
    if (!P->e.linear && !(bkp_sums_get(S, BKP_M(0)) < INFINITY) && again) {
        /* the approximate critical points missed the peak: exact ones */
        P->e.m = shift_at(c, P, 1);
        again = 0;
        goto redo;
    }
}

/* residual F(D) and dF/dD */
static double residual(const plan *P, const bkp_sums *S, double *dF)
{
    double U0 = bkp_sums_get(S, BKP_M(0)), U1 = bkp_sums_get(S, BKP_M(1));
    double F;
    if (!(U0 > 0.0)) {
        *dF = 1.0;
        return -1e300;
    }
    if (P->e.linear) {
        double V = S->V + S->Vc - P->W_out;
        F = V > -0.5 ? log1p(V) : log(U0);
    } else {
        F = P->e.m + log(U0);
    }
    *dF = 2.0 * BKP_PI2 * P->e.xs * P->e.xs * U1 / U0;
    if (!(*dF > 0.0) || !isfinite(*dF))
        *dF = DBL_MIN;
    return F;
}

typedef struct root_ctx {
    bk_confined *c;
    plan *P;
    bkp_sums S;
    double F, dF, D;
} root_ctx;

static void root_fdf(double D, void *v, double *f, double *df)
{
    root_ctx *r = v;
    evaluate(r->c, r->P, D, 0, &r->S);
    r->F = residual(r->P, &r->S, &r->dF);
    r->D = D;
    *f = r->F;
    *df = r->dF;
    r->c->iters++;
}

static double root_f(double D, void *v)
{
    double f, df;
    root_fdf(D, v, &f, &df);
    return f;
}

static double root_df(double D, void *v)
{
    double f, df;
    root_fdf(D, v, &f, &df);
    return df;
}

/* Newton from the right (the residual is convex and increasing in D), with
 * Brent on the bracket as fallback.  Converged when |F| is at its rounding
 * noise -- Fnoise in the log-sum-exp form, noise_rel sum |w expm1(a)| in the
 * linear one -- or the step is below steptol D. */
static double noise_of(const root_ctx *rc, double Fnoise, double noise_rel)
{
    if (!rc->P->e.linear)
        return Fnoise;
    /* F = log1p(V): dF = dV / (1 + V), 1 + V = U_0 */
    double U0 = bkp_sums_get(&rc->S, BKP_M(0));
    return noise_rel * rc->S.absU0 / fmax(U0, DBL_MIN) + DBL_MIN;
}

static enum bk_status find_root(bk_confined *c, plan *P, double Dhi, double Fnoise,
                                double noise_rel, double steptol, double *Droot, bk_error *err)
{
    root_ctx rc;
    memset(&rc, 0, sizeof rc);
    rc.c = c;
    rc.P = P;
    gsl_function_fdf fdf = {root_f, root_df, root_fdf, &rc};
    gsl_root_fdfsolver_set(c->newton, &fdf, Dhi); /* evaluates at Dhi */
    double f = rc.F, nz = noise_of(&rc, Fnoise, noise_rel);
    if (fabs(f) <= 2.0 * nz || Dhi == 0.0) {
        *Droot = Dhi;
        return BK_OK;
    }
    if (f < 0.0) {
        /* the upper bound is one by construction; below it only by rounding */
        if (f > -100.0 * nz) {
            *Droot = Dhi;
            return BK_OK;
        }
        return bk_error_set(err, BK_ERANGE, "tau",
                            "the upper bracket of Phi failed (residual %.3g): internal error", f);
    }
    double lo = 0.0, hi = Dhi, D = Dhi;
    int done = 0, polish = 0;
    for (int it = 0; it < 100 && !done; it++) {
        double Dprev = D;
        if (gsl_root_fdfsolver_iterate(c->newton) != GSL_SUCCESS)
            break;
        D = gsl_root_fdfsolver_root(c->newton);
        f = rc.F; /* at D */
        nz = noise_of(&rc, Fnoise, noise_rel);
        if (!(D >= lo && D <= hi) || !isfinite(D))
            break; /* leave to Brent */
        if (f < -nz) {
            lo = D; /* overshoot by noise or non-convex rounding: bracket */
            D = Dprev;
            break;
        }
        hi = D;
        /* at the noise floor take one more (quadratic) step, then stop */
        if (fabs(D - Dprev) <= fmax(steptol, 4.0 * EPS) * D ||
            (fabs(f) <= 2.0 * nz && polish++)) {
            done = 1;
            break;
        }
    }
    if (done) {
        *Droot = D;
        return BK_OK;
    }
    /* Brent on [lo, hi] */
    gsl_function F = {root_f, &rc};
    double flo = root_f(lo, &rc), fhi = root_f(hi, &rc);
    if (flo >= 0.0) {
        *Droot = lo;
        return BK_OK;
    }
    if (fhi <= 0.0) {
        *Droot = hi;
        return BK_OK;
    }
    if (gsl_root_fsolver_set(c->brent, &F, lo, hi) != GSL_SUCCESS)
        return bk_error_set(err, BK_EMAXITER, "tau", "no bracket for Phi");
    for (int it = 0; it < 200; it++) {
        if (gsl_root_fsolver_iterate(c->brent) != GSL_SUCCESS)
            break;
        lo = gsl_root_fsolver_x_lower(c->brent);
        hi = gsl_root_fsolver_x_upper(c->brent);
        if (gsl_root_test_interval(lo, hi, 0.0, fmax(steptol, 4.0 * EPS)) == GSL_SUCCESS ||
            fabs(rc.F) <= 2.0 * noise_of(&rc, Fnoise, noise_rel)) {
            *Droot = gsl_root_fsolver_root(c->brent);
            return BK_OK;
        }
    }
    return bk_error_set(err, BK_EMAXITER, "tau", "the root in Phi did not converge");
}

/* max |a| over the kept ranges (ends and the maximum of a) */
static double amax_ranges(const plan *P)
{
    const bkp_expo *e = &P->e;
    double am = 0.0, xa = sqrt(0.5 * (e->C + e->A4) / e->A4);
    for (int i = 0; i < P->nr; i++) {
        am = fmax(am, fabs(bkp_a(e, P->r[i].a)));
        am = fmax(am, fabs(bkp_a(e, P->r[i].b)));
        if (xa > P->r[i].a && xa < P->r[i].b)
            am = fmax(am, fabs(bkp_a(e, xa)));
    }
    return am;
}

/* Linear form: the dropped modes contribute sum_O eps0_n expm1(a_n) / S0.
 * On each dropped range a is unimodal (its maximum at x_a), so that sum lies
 * in W_range [expm1(a_min), expm1(a_max)]: -W_range for decayed modes, ~0
 * for the tiny-weight modes of tau << tau_N.  W_out is minus its midpoint,
 * W_out_err the half width plus the error of the closed-form weights. */
/* Linear form, per dropped sub-range (weight W = sum eps0_n / S0, closed
 * form): the better of
 *   A  sum W_n e^a_n - W in [-W, -W + B], B = count * max e^ell * max e^a
 *      (the decayed tail: each mode contributes -eps0_n),
 *   B  W [expm1(a_min), expm1(a_max)] (a is unimodal on the range),
 *   C  c1 W_2 - c2 W_4 + O(a^2) with the closed-form moments W_2k (flat
 *      and power laws below the cut a = -1: tau << tau_N). */
static void update_wout(const bk_confined *c, plan *P)
{
    const bkp_expo *e = &P->e;
    double xa = sqrt(0.5 * (e->C + e->A4) / e->A4);
    P->W_out = 0.0;
    P->W_out_err = 0.0;
    for (int i = 0; i < P->nsub; i++) {
        double lo = P->sub_lo[i], hi = P->sub_hi[i], w = P->dw[i];
        double alo = bkp_a(e, lo), ahi = bkp_a(e, hi);
        double amin = fmin(alo, ahi), amx = fmax(alo, ahi);
        if (xa > lo && xa < hi)
            amx = fmax(amx, bkp_a(e, xa));
        /* B */
        double e1 = expm1(amin), e2 = expm1(amx);
        double mid = w * 0.5 * (e1 + e2), er = w * 0.5 * (e2 - e1);
        /* A */
        double lmax = fmax(bkp_logw(&c->s, lo), bkp_logw(&c->s, hi));
        if (c->s.kind == BK_SPECTRUM_PEAKED && c->s.n0 > lo && c->s.n0 < hi)
            lmax = 0.0;
        double Bb = exp(log(hi - lo + 1.0) + lmax - c->s.log_s0 + amx);
        if (0.5 * Bb < er) {
            mid = -w + 0.5 * Bb;
            er = 0.5 * Bb;
        }
        /* C */
        if (P->sub_mom[i] && amin >= -1.5 && amx <= 1.5) {
            const double *lm = P->sub_lm[i];
            double c1 = e->C + e->A4, c2 = e->A4;
            double t2 = c1 > 0.0 ? exp(log(c1) + lm[0]) : 0.0, t4 = exp(log(c2) + lm[1]);
            double q4 = c1 > 0.0 ? exp(2.0 * log(c1) + lm[1]) : 0.0;
            double q6 = c1 > 0.0 ? exp(log(2.0 * c1 * c2) + lm[2]) : 0.0;
            double q8 = exp(2.0 * log(c2) + lm[3]);
            /* |expm1(a) - a| <= a^2 e^|a| / 2, a^2 <= (c1 n^2 + c2 n^4)^2 */
            double ec = 2.25 * (q4 + q6 + q8) + (t2 + t4) * (P->sub_lerr[i] + 4.0 * EPS);
            if (ec < er) {
                mid = t2 - t4;
                er = ec;
            }
        }
        P->W_out -= mid;
        P->W_out_err += er + P->dw_err[i] * fabs(mid) / fmax(w, DBL_MIN);
    }
}

/* x > x_a with a(x) = L < 0 (a decreases there) */
static double a_level(const bkp_expo *e, double L)
{
    double sC = e->C + e->A4;
    double y = sC / (2.0 * e->A4) * (1.0 + sqrt(1.0 - 4.0 * (e->A4 / sC) * (L / sC)));
    return sqrt(y);
}

static void set_linear(bk_confined *c, plan *P, int on)
{
    P->e.linear = on;
    P->W_out = 0.0;
    P->W_out_err = 0.0;
    P->nsub = 0;
    if (!on)
        return;
    P->e.m = 0.0;
    /* cut each dropped range where a = -1 and a = -40: the modes between
     * are neither unchanged nor decayed, and are weighed on their own */
    double cut[4] = {floor(a_level(&P->e, -1.0)), floor(a_level(&P->e, -40.0)), 0.0, 0.0};
    for (int i = 0; i < P->W.nd; i++) {
        double lo = P->W.da[i], hi = P->W.db[i];
        /* a Gaussian's tail is negligible 60 w beyond the edge nearest n0:
         * cut there too, so that the interval of a is taken where the
         * weight is */
        int nc = 2;
        if (c->s.kind == BK_SPECTRUM_PEAKED) {
            if (lo > c->s.n0)
                cut[nc++] = floor(lo + 60.0 * c->s.w);
            if (hi < c->s.n0)
                cut[nc++] = ceil(hi - 60.0 * c->s.w) - 1.0;
        }
        /* sorted cut points inside [lo, hi) */
        double pts[6];
        int np = 0;
        pts[np++] = lo - 1.0;
        double cs[4];
        for (int j = 0; j < nc; j++)
            cs[j] = cut[j];
        for (int j = 1; j < nc; j++)
            for (int k = j; k > 0 && cs[k - 1] > cs[k]; k--) {
                double t = cs[k];
                cs[k] = cs[k - 1];
                cs[k - 1] = t;
            }
        for (int j = 0; j < nc; j++)
            if (cs[j] >= lo && cs[j] < hi && cs[j] > pts[np - 1])
                pts[np++] = cs[j];
        pts[np++] = hi;
        for (int j = 0; j + 1 < np && P->nsub < 5 * (BKP_MAX_RANGES + 2); j++) {
            double a = pts[j] + 1.0, b = pts[j + 1], v, er;
            bkp_log_partial_sum(&c->s, a, b, &v, &er);
            int k = P->nsub++;
            P->sub_lo[k] = a;
            P->sub_hi[k] = b;
            P->dw[k] = exp(v - c->s.log_s0);
            P->dw_err[k] = P->dw[k] * (er + c->s.log_s0_err + 4.0 * EPS);
            /* below the cut at a = -1: moments n^2 .. n^8 of the weights
             * (closed forms; flat and power laws) */
            P->sub_mom[k] = 0;
            if (c->s.kind != BK_SPECTRUM_PEAKED && b <= cut[0]) {
                double p0 = c->s.kind == BK_SPECTRUM_POWER ? -c->s.beta : 0.0, emax = 0.0;
                for (int m = 0; m < 4; m++) {
                    double lv, le;
                    bkp_log_power_sum(p0 + 2.0 * (m + 1), a, b, &lv, &le);
                    P->sub_lm[k][m] = lv - c->s.log_s0;
                    emax = fmax(emax, le);
                }
                P->sub_lerr[k] = emax + c->s.log_s0_err;
                P->sub_mom[k] = 1;
            }
        }
    }
    update_wout(c, P);
}

typedef struct solved {
    plan P;
    double D, dD, F, U[BKP_NMOM];
} solved;

/* The workspace's solver state, allocated once by bk_confined_alloc. */
static struct solved *solved_alloc(void)
{
    return malloc(sizeof(solved));
}

static enum bk_status attempt_at(bk_confined *c, double tau, double tol, double eta, double T,
                                 double Dhi, double Dref, bk_confined_point *out, solved *sv,
                                 bk_error *err);

static enum bk_status solve_bracketed(bk_confined *c, double tau, double tol, double eta,
                                      double T, double Dhi, bk_confined_point *out, solved *sv,
                                      bk_error *err);

static enum bk_status solve_point(bk_confined *c, double tau, double tol, bk_confined_point *out,
                                  solved *sv, bk_error *err)
{
    enum bk_status st;
    if (bk_interrupted())
        return bk_error_set(err, BK_ECANCELED, "", "interrupted before tau = %g", tau);
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if (!isfinite(tau) || !(tau > 0.0))
        return bk_error_set(err, BK_EINVAL, "tau", "tau must be a finite number > 0, got %.17g",
                            tau);
    if (tau < BK_CONFINED_TAU_MIN || tau > BK_CONFINED_TAU_MAX)
        return bk_error_set(err, BK_EDOM, "tau",
                            "tau = %.6g is outside the supported range [1e-300, 1e300]", tau);
    memset(out, 0, sizeof *out);
    out->tau = tau;
    double eta = fmax(0.02 * tol, 4.0 * EPS);
    double T = -log(0.05 * eta) + log(8.0);

    /* the Jensen bound is an estimate for peaked spectra: if it fails, the
     * single-mode bound (always valid) is used */
    for (int pass = 0;; pass++) {
        st = solve_bracketed(c, tau, tol, eta, T, upper_bracket(c, tau, pass == 0), out, sv, err);
        if (st != BK_ERANGE || pass == 1 || upper_bracket(c, tau, 0) == upper_bracket(c, tau, 1))
            return st;
    }
}

static enum bk_status solve_bracketed(bk_confined *c, double tau, double tol, double eta,
                                      double T, double Dhi, bk_confined_point *out, solved *sv,
                                      bk_error *err)
{
    enum bk_status st;
    plan *P = &sv->P;
    memset(P, 0, sizeof *P);
    bkp_expo *e = &P->e;
    e->s = &c->s;
    e->cache = c->cache;
    e->wcache = c->wcache;
    e->ncache = c->ncache;
    e->A4 = 2.0 * BKP_PI4 * tau;
    e->brent = c->brent;
    e->xs = 1.0;
    e->inv_xs2 = 1.0;
    e->C = 2.0 * BKP_PI2 * Dhi;
    e->m = 0.0;
    bkp_window_find(e, T, &P->W0);
    /* a second attempt, with the moment scale, the shift and the panels laid
     * out at the root, when the first (laid out at the upper bracket) does
     * not meet the tolerance and the root lies far from the bracket */
    double Dref = Dhi;
    sv->D = Dhi; /* an attempt may fail before it solves: then no second one */
    sv->dD = 0.0;
    for (int attempt = 0;; attempt++) {
        st = attempt_at(c, tau, tol, eta, T, Dhi, Dref, out, sv, err);
        if (st != BK_ETOL || attempt == 1 || !(fabs(sv->D - Dhi) > 1e-3 * Dhi))
            return st;
        Dref = fmin(Dhi, sv->D + fmin(fmax(8.0 * sv->dD, 1e-9 * sv->D), 1e-3 * sv->D));
    }
}

/* The state one attempt carries from step to step. */
typedef struct attempt {
    double tau, tol, eta, T, Dhi, Dref;
    plan *P;
    double xs, gscale;                 /* moment scale; size of the exponents there */
    double Fnoise, noise_rel, steptol; /* Newton's convergence floors */
    int lin_safe;                      /* the linear residual form cannot overflow */
    double D, dD;                      /* the root and its error */
    bkp_sums S;                        /* full sums at the root */
    double F, dF, Verr;                /* residual, its slope, linear-form error */
    double U[BKP_NMOM], merr[BKP_NMOM], rel[BKP_NMOM], comp[BKP_NMOM];
    double dg; /* rounding of the exponents in F */
} attempt;

/* The moment scale xs: the largest g over the modes of the window -- at
 * integers next to the critical points and at the range ends; inside ranges
 * wide enough for the continuum limit, the continuous maximum (a peak
 * narrower than a mode would otherwise make every integer term underflow).
 * *gbest is that largest g. */
static double moment_scale(const bk_confined *c, const plan *P, double *gbest)
{
    const bkp_expo *e = &P->e;
    double xs = P->W.a[0], gb = -INFINITY;
    double Kc = 4.0 * BKP_GL_N + 100.0;
    for (int i = 0; i < P->W.nr; i++) {
        double pts[12];
        int np = 0;
        pts[np++] = P->W.a[i];
        pts[np++] = P->W.b[i];
        for (int j = 0; j < P->W.ncrit; j++) {
            double x = P->W.crit[j];
            if (x < P->W.a[i] || x > P->W.b[i])
                continue;
            if (P->W.b[i] - P->W.a[i] > Kc)
                pts[np++] = x;
            pts[np++] = fmax(P->W.a[i], floor(x));
            pts[np++] = fmin(P->W.b[i], floor(x) + 1.0);
        }
        for (int j = 0; j < np; j++) {
            double gv = bkp_ellx(&c->s, pts[j]) + bkp_a(e, pts[j]);
            if (gv > gb) {
                gb = gv;
                xs = pts[j];
            }
        }
    }
    *gbest = gb;
    /* moments r^k for k = -1..3 stay in range for windows up to 1e150 */
    return fmin(fmax(xs, P->W.b[P->W.nr - 1] * 1e-45), P->W.a[0] * 1e145);
}

/* The window W grows by that of w^2's weight 1/q^2, where the low modes
 * count more, and by that of phi's numerator, weight q^4, for power laws
 * 1 < beta <= 5: their stored length sits in the low modes, phi's
 * numerator in the upper ones (beyond beta = 5 the window has the
 * closed-form tail instead; flat spectra and Gaussians have steep, concave
 * upper tails, whose q^4 moment the tangent bound covers). */
static void widen_window(const bk_confined *c, plan *P, double T)
{
    bkp_expo *e = &P->e;
    e->sm = -2.0;
    bkp_window_find(e, T, &P->W2);
    bkp_window_union(e, &P->W, &P->W2);
    P->has_w4 = c->s.kind == BK_SPECTRUM_POWER && c->s.beta > 1.0 && c->s.beta <= 5.0;
    if (P->has_w4) {
        e->sm = 4.0;
        bkp_window_find(e, T, &P->W4);
        bkp_window_union(e, &P->W, &P->W4);
    }
    e->sm = 0.0;
}

/* Lay out at Dref: moment scale, windows, shift and the plan. */
static enum bk_status lay_out(bk_confined *c, attempt *A, bk_error *err)
{
    plan *P = A->P;
    bkp_expo *e = &P->e;
    P->W = P->W0;
    e->C = 2.0 * BKP_PI2 * A->Dref;
    e->linear = 0;
    double gbest;
    double xs = moment_scale(c, P, &gbest);
    A->xs = xs;
    e->xs = xs;
    e->inv_xs2 = 1.0 / (xs * xs);
    widen_window(c, P, A->T);
    /* the shift: the largest g at integers of the window (the added low
     * modes of the union lie below the peak found above, but check) */
    for (int i = 0; i < P->W.nr; i++)
        for (int j = 0; j < 2; j++) {
            double x = j ? P->W.b[i] : P->W.a[i];
            gbest = fmax(gbest, bkp_ellx(&c->s, x) + bkp_a(e, x));
        }
    e->m = gbest;
    P->ncref = bkp_critical_points(e, 1.0, fmax(1.0, P->W.xcap), P->cref);
    return make_plan(c, P, A->eta, err);
}

/* Residual form and Newton's noise floors.  The log-sum-exp form loses
 * Phi - pi^2 tau when the exponents a_n are tiny (its error ~ eps (1 + |m|)
 * in F, i.e. ~ eps / (2 q^2) in D); the linear form keeps it, and is safe
 * when no e^a overflows and no weight e^ell underflows in the window.  The
 * noise of F is the absolute rounding error of the exponents where the
 * stored length is (around xs; refined by the moments at the end). */
static void choose_form(bk_confined *c, attempt *A)
{
    plan *P = A->P;
    const bkp_expo *e = &P->e;
    double xs = A->xs;
    double lmin = 0.0;
    for (int i = 0; i < P->W.nr; i++)
        lmin = fmin(lmin, fmin(bkp_ellx(&c->s, P->W.a[i]), bkp_ellx(&c->s, P->W.b[i])));
    A->lin_safe = P->W.amax <= 600.0 && lmin >= -600.0;
    double Phi_hi = BKP_PI2 * A->tau + A->Dref;
    double lse_phi = 8.0 * EPS * (1.0 + fabs(e->m)) / (2.0 * BKP_PI2 * xs * xs * Phi_hi);
    set_linear(c, P, A->lin_safe && (P->W.amax <= 1.0 || lse_phi > 0.02 * A->tol));

    double xs2 = xs * xs;
    A->gscale = fabs(e->m) + fabs(bkp_ellx(&c->s, xs)) +
                4.0 * (fabs(e->C) * xs2 + e->A4 * xs2 * fabs(xs2 - 1.0));
    double dg = 4.0 * EPS * A->gscale;
    A->Fnoise = dg + 8.0 * EPS;
    A->noise_rel = dg + 8.0 * EPS;
    A->steptol = 1e-3 * A->eta;
}

/* Newton from Dref, first widened towards Dhi until it is right of the root. */
static enum bk_status first_root(bk_confined *c, attempt *A, bk_error *err)
{
    plan *P = A->P;
    A->D = 0.0;
    if (!(c->s.M > 1.0 && A->Dhi > 0.0))
        return BK_OK;
    if (A->Dref < A->Dhi) {
        bkp_sums S;
        double dF;
        for (int k = 0; k < 60; k++) {
            evaluate(c, P, A->Dref, 0, &S);
            if (residual(P, &S, &dF) >= 0.0 || A->Dref >= A->Dhi)
                break;
            A->Dref = fmin(A->Dhi, 2.0 * A->Dref);
        }
    }
    return find_root(c, P, A->Dref, A->Fnoise, A->noise_rel, A->steptol, &A->D, err);
}

/* Tiny tau after all (the exponents at the root are small, or the
 * log-sum-exp form's error there exceeds the tolerance): solve again in the
 * linear form, from a start right of the root. */
static enum bk_status linear_root(bk_confined *c, attempt *A, bk_error *err)
{
    plan *P = A->P;
    bkp_expo *e = &P->e;
    if (P->e.linear || !(c->s.M > 1.0 && A->Dhi > 0.0))
        return BK_OK;
    double D = A->D;
    e->C = 2.0 * BKP_PI2 * D;
    double am = amax_ranges(P);
    bkp_sums S0_;
    double dF0;
    evaluate(c, P, D, 0, &S0_);
    (void)residual(P, &S0_, &dF0);
    double lse_err = 8.0 * EPS * (1.0 + fabs(e->m)) / (dF0 * (BKP_PI2 * A->tau + D));
    if (!(A->lin_safe && (am <= 0.5 || lse_err > 0.02 * A->tol)))
        return BK_OK;
    bkp_sums S;
    double dF;
    double Dst = fmin(A->Dref, D + 16.0 * A->Fnoise / dF0 + 4.0 * EPS * D);
    set_linear(c, P, 1);
    /* the start must be right of the root: widen if needed */
    for (int k = 0; k < 60; k++) {
        evaluate(c, P, Dst, 0, &S);
        if (residual(P, &S, &dF) >= 0.0 || Dst >= A->Dref)
            break;
        Dst = fmin(A->Dref, Dst + (Dst - D) * 2.0 + DBL_MIN);
    }
    return find_root(c, P, Dst, A->Fnoise, A->noise_rel, A->steptol, &A->D, err);
}

/* Final, full evaluation at the root: F, dF, the moments U and the
 * continuum's error estimates merr, Verr.  The continuum panels were laid
 * out at the upper bracket: if the peak has moved too far for them (large
 * alpha), lay them out again at the root and solve once more. */
static enum bk_status final_evaluation(bk_confined *c, attempt *A, bk_error *err)
{
    enum bk_status st;
    plan *P = A->P;
    bkp_expo *e = &P->e;
    for (int redo = 0;; redo++) {
        evaluate(c, P, A->D, 1, &A->S);
        A->F = residual(P, &A->S, &A->dF);
        for (int k = 0; k < BKP_NMOM; k++) {
            A->U[k] = bkp_sums_get(&A->S, k);
            A->merr[k] = 0.0;
        }
        A->Verr = 0.0;
        for (int i = 0; i < P->nr; i++) {
            if (!P->r[i].em)
                continue;
            double ae[BKP_NMOM], av;
            size_t ex = 0;
            bkp_em_check(&c->cont, e, &P->r[i].em_r, ae, &av, &ex);
            c->exps += ex;
            for (int k = 0; k < BKP_NMOM; k++)
                A->merr[k] += ae[k];
            A->Verr += av;
        }
        double emrel = 0.0;
        for (int k = BKP_M(-1); k <= BKP_M(2); k++)
            emrel = fmax(emrel, A->merr[k] / A->U[k]);
        if (P->e.linear)
            emrel = fmax(emrel,
                         A->Verr / (1.0 + A->S.V + A->S.Vc - P->W_out) / fmax(P->W.amax, 1e-300));
        if (redo == 1 || !(P->method & BK_CONFINED_CONTINUUM) || emrel <= 0.3 * A->eta)
            return BK_OK;
        e->C = 2.0 * BKP_PI2 * A->D;
        if ((st = make_plan(c, P, A->eta, err)) != BK_OK)
            return st;
        if ((st = find_root(c, P, A->Dref, A->Fnoise, A->noise_rel, A->steptol, &A->D, err)) !=
            BK_OK)
            return st;
    }
}

/* Bound of the r^k moment (units of e^-m) of the modes lo..hi of dropped
 * piece i of window Wk, which carries moment weight kk. */
static double dropped_piece(const bk_confined *c, const attempt *A, int k, const bkp_window *Wk,
                            double kk, int i, double lo, double hi)
{
    const plan *P = A->P;
    const bkp_expo *e = &P->e;
    double lxs = log(A->xs);
    double lw = Wk->ds_g[i] - e->m;
    double sl = Wk->ds_slope[i], lb;
    if (sl < 0.0) {
        /* a concave, decreasing upper tail at the bracket stays one at the
         * root (a smaller C lowers g' and g''), with its largest term at lo:
         * take that term at the root, not at the bracket where the window
         * was laid out */
        double smk = k < 0 ? -2.0 : (k == 2 && P->has_w4 ? 4.0 : 0.0);
        double gr = bkp_ellx(&c->s, Wk->ds_lo[i]) + bkp_a(e, Wk->ds_lo[i]) +
                    smk * (log(Wk->ds_lo[i]) - lxs);
        if (gr - e->m < lw)
            lw = gr - e->m;
    }
    double rho = sl < 0.0 ? exp(sl) * pow(1.0 + 1.0 / lo, 2.0 * kk) : 2.0;
    /* count times the largest term, or -- on a concave upper tail, below
     * the tangent there -- the geometric series, if smaller */
    lb = lw + log(hi - lo + 1.0) + 2.0 * kk * (log(hi) - lxs);
    if (rho < 1.0)
        lb = fmin(lb, lw + 2.0 * kk * (log(lo) - lxs) - log1p(-rho));
    double bk = exp(lb);
    if (k == 1 && P->has_w4) {
        /* r <= r^2 (xs/lo)^2: the r^2 window's pieces bound the r^1 moment too */
        for (int j = 0; j < P->W4.nds; j++)
            if (P->W4.ds_lo[j] <= lo && P->W4.ds_hi[j] >= hi)
                bk = fmin(bk,
                          exp(P->W4.ds_g[j] - e->m + log(P->W4.ds_hi[j] - P->W4.ds_lo[j] + 1.0) +
                              2.0 * (lxs - log(P->W4.ds_lo[j]))));
    }
    if (!(bk <= EPS * A->U[BKP_M(k)]) && c->s.kind != BK_SPECTRUM_PEAKED) {
        /* max_n e^a_n times the closed-form moment of the weights, at the
         * root (the bounds above hold at the bracket, where the window was
         * laid out, and can lie far above the truth) */
        double xa_ = sqrt(0.5 * (e->C + e->A4) / e->A4);
        double amx = fmax(bkp_a(e, lo), bkp_a(e, hi)), lv;
        if (xa_ > lo && xa_ < hi)
            amx = fmax(amx, bkp_a(e, xa_));
        double p0 = c->s.kind == BK_SPECTRUM_POWER ? -c->s.beta : 0.0;
        lv = bkp_log_power_sum_bound(p0 + 2.0 * k, lo, hi);
        double lc = amx + lv - c->s.log_s0 - 2.0 * k * lxs - e->m;
        bk = fmin(bk, exp(lc));
    }
    return bk;
}

/* The dropped modes, per moment r^k (in units of e^-m), added to merr. */
static void dropped_bounds(const bk_confined *c, attempt *A)
{
    const plan *P = A->P;
    const bkp_expo *e = &P->e;
    double lxs = log(A->xs);
    for (int k = -1; k <= 3; k++) {
        double b = 0.0;
        /* k = -1 (and 2): the dropped pieces of the r^-1 (r^2) window, whose
         * values e^(g + 2k ln(x/xs)) already carry the weight */
        const bkp_window *Wk = k < 0 ? &P->W2 : (k == 2 && P->has_w4 ? &P->W4 : &P->W);
        double kk = k < 0 || (k == 2 && P->has_w4) ? 0.0 : (double)k;
        /* only what the union still drops: the pieces of Wk's dropped range
         * outside the kept ranges (each mode's bound stays valid) */
        for (int i = 0; i < Wk->nds; i++)
            for (int jd = 0; jd < P->W.nd; jd++) {
                double lo = fmax(Wk->ds_lo[i], P->W.da[jd]), hi = fmin(Wk->ds_hi[i], P->W.db[jd]);
                if (lo > hi)
                    continue;
                b += dropped_piece(c, A, k, Wk, kk, i, lo, hi);
            }
        if (P->W.beyond > 0.0)
            b += exp(log(P->W.beyond) - e->m + log(4.0) + 2.0 * k * (log(P->W.xcap) - lxs));
        A->merr[BKP_M(k)] += b;
    }
}

/* The largest share of one term (a mode summed directly, or a quadrature
 * panel) in the sum U_0. */
static double largest_share(const bk_confined *c, const attempt *A)
{
    const plan *P = A->P;
    const bkp_expo *e = &P->e;
    double share = 0.0, gd = -INFINITY;
    for (int i = 0; i < P->nr; i++) {
        double top = P->r[i].em ? P->r[i].em_r.a - 1.0 : P->r[i].b;
        if (top >= P->r[i].a) {
            /* largest term of a direct part: at its ends or a critical point */
            double xc[4];
            int k = bkp_critical_points(e, P->r[i].a, top, xc);
            double pts[6] = {P->r[i].a, top};
            for (int j = 0; j < k; j++)
                pts[2 + j] = xc[j];
            for (int j = 0; j < 2 + k; j++)
                gd = fmax(gd, bkp_ellx(&c->s, pts[j]) + bkp_a(e, pts[j]));
        }
        if (P->r[i].em)
            for (int j = P->r[i].em_r.p0; j < P->r[i].em_r.p0 + P->r[i].em_r.np; j++)
                share = fmax(share, c->cont.I0[j] / A->U[BKP_M(0)]);
    }
    if (gd > -INFINITY)
        share = fmax(share, exp(gd - e->m) / A->U[BKP_M(0)]);
    return fmin(1.0, share);
}

/* Relative errors rel of the moments (method, dropped modes, compensated
 * sum) and comp (rounding of the exponents, averaged with each moment's own
 * weights: |a_n| components C n^2 + A4 n^2 (n^2 - 1), and |ell_n| unless
 * flat -- a flat spectrum has one common ell, which only shifts F). */
static void moment_errors(const bk_confined *c, attempt *A)
{
    const bkp_expo *e = &A->P->e;
    const double *U = A->U;
    double xs = A->xs, xs2 = xs * xs;
    for (int k = 0; k < BKP_NMOM; k++)
        A->rel[k] = (U[k] > 0.0 ? A->merr[k] / U[k] : 1.0) + 2.0 * EPS; /* + compensated sum */
    double Ux[BKP_NMOM + 2];
    for (int k = 0; k < BKP_NMOM; k++)
        Ux[k] = U[k];
    Ux[BKP_NMOM] = U[BKP_M(3)] * U[BKP_M(3)] / U[BKP_M(2)];
    Ux[BKP_NMOM + 1] = Ux[BKP_NMOM] * U[BKP_M(3)] / U[BKP_M(2)];
    for (int k = 0; k < BKP_NMOM; k++) {
        double R1 = Ux[k + 1] / Ux[k], R2 = Ux[k + 2] / Ux[k];
        double cm = fabs(e->C) * xs2 * R1 + e->A4 * fabs(xs2 * xs2 * R2 - xs2 * R1);
        /* |ell_n| averaged: |ln S0| + |beta| ln <n> (ln is concave) */
        double lv = 0.0;
        if (c->s.kind == BK_SPECTRUM_POWER)
            lv = fabs(c->s.log_s0) + fabs(c->s.beta) * log(fmax(1.0, xs * sqrt(R1)));
        else if (c->s.kind == BK_SPECTRUM_PEAKED)
            lv = fabs(bkp_ellx(&c->s, xs)) + fabs(c->s.log_s0_rel);
        A->comp[k] = 2.0 * EPS * (cm + lv);
        if (!isfinite(A->comp[k]))
            A->comp[k] = 4.0 * EPS * A->gscale;
    }
    /* Those rounding errors are independent from term to term (the common
     * part, the rounding of C = 2 pi^2 D, is the root's own error, counted
     * in Phi): their sum grows like the square root of the sum of squares,
     * at most sqrt(largest share of one term) of the sum. */
    double sq = sqrt(largest_share(c, A));
    for (int k = 0; k < BKP_NMOM; k++)
        A->comp[k] *= sq;
}

/* The residual's error and from it the root's position error dD. */
static void root_error(const bk_confined *c, attempt *A)
{
    const plan *P = A->P;
    A->dg = c->s.log_s0_err + 2.0 * EPS * fabs(P->e.m) + A->comp[BKP_M(0)];
    double Ferr;
    if (P->e.linear) {
        double Vx = A->S.V + A->S.Vc - P->W_out;
        /* the dropped modes are in W_out and its error */
        Ferr = (A->Verr + P->W_out_err + (8.0 * EPS + A->dg) * A->S.absU0) / (1.0 + Vx);
    } else {
        /* F = m + ln U_0: the sum, the log, the shift, the exponents */
        Ferr = A->rel[BKP_M(0)] + EPS * (1.0 + fabs(P->e.m)) + A->dg;
    }
    A->dD = (fabs(A->F) + Ferr) / A->dF;
    if (c->s.M == 1.0 || A->Dhi == 0.0) {
        A->D = 0.0;
        A->dD = 0.0;
    }
}

/* The observables Phi, phi, Q, alpha, w2 with their errors; the largest
 * relative error is returned. */
static double observables(const attempt *A, bk_confined_point *out)
{
    const plan *P = A->P;
    const double *U = A->U, *rel = A->rel, *comp = A->comp;
    double xs = A->xs, D = A->D, dD = A->dD, tau = A->tau;
    double pi2xs2 = BKP_PI2 * xs * xs;
    double Phi = BKP_PI2 * tau + D;
    out->Phi.val = Phi;
    out->Phi.err = dD + 2.0 * EPS * Phi;
    int single = P->count == 1.0 && P->W.out_bound * 1e3 < EPS;
    double phi, phirel;
    double U0 = U[BKP_M(0)], U1 = U[BKP_M(1)], U2 = U[BKP_M(2)], U3 = U[BKP_M(3)],
           Um = U[BKP_M(-1)];
    if (single) {
        double n = P->r[0].a;
        phi = BKP_PI2 * n * n;
        phirel = 2.0 * EPS;
    } else {
        phi = pi2xs2 * U2 / U1;
        double dphidD = 2.0 * pi2xs2 * pi2xs2 * fabs(U3 / U1 - (U2 / U1) * (U2 / U1));
        double disp = fabs(U2 / U1 - U1 / U0) / (U2 / U1);
        phirel = rel[BKP_M(2)] + rel[BKP_M(1)] + 4.0 * EPS + dphidD * dD / phi +
                 (comp[BKP_M(2)] + comp[BKP_M(1)]) * fmin(1.0, 4.0 * disp);
    }
    out->phi.val = phi;
    out->phi.err = phirel * phi;
    out->phi_over_phi1.val = phi / BKP_PI2;
    out->phi_over_phi1.err = out->phi.err / BKP_PI2 + EPS * out->phi_over_phi1.val;
    double Q2 = Phi / (2.0 * tau);
    double phirelP = out->Phi.err / Phi;
    out->Q.val = sqrt(Q2);
    out->Q.err = out->Q.val * (0.5 * phirelP + 2.0 * EPS);
    out->alpha.val = 0.5 * Q2 * Phi;
    out->alpha.err = out->alpha.val * (2.0 * phirelP + 3.0 * EPS);
    double w2, w2rel;
    if (single) {
        double n = P->r[0].a;
        w2 = 2.0 / (BKP_PI2 * n * n);
        w2rel = 4.0 * EPS;
    } else {
        w2 = 2.0 * Um / (pi2xs2 * U0);
        double dwdD = 4.0 * fabs(1.0 - Um * U1 / (U0 * U0));
        double disp = fabs(1.0 - Um * U1 / (U0 * U0));
        w2rel = rel[BKP_M(-1)] + rel[BKP_M(0)] + 4.0 * EPS + dwdD * dD / w2 +
                (comp[BKP_M(-1)] + comp[BKP_M(0)]) * fmin(1.0, 4.0 * disp);
    }
    out->w2.val = w2;
    out->w2.err = w2rel * w2;
    double r = phirelP;
    r = fmax(r, phirel);
    r = fmax(r, out->Q.err / out->Q.val);
    r = fmax(r, out->alpha.err / out->alpha.val);
    r = fmax(r, w2rel);
    return r;
}

/* The dominant mode at the root, and how far a tie or the root's error
 * leaves it uncertain. */
static void dominant_mode(const bk_confined *c, attempt *A, bk_confined_point *out)
{
    plan *P = A->P;
    bkp_expo *e = &P->e;
    double M = c->s.M, D = A->D, dD = A->dD;
    e->C = 2.0 * BKP_PI2 * D;
    double cand[2 * BKP_MAX_RANGES + 8];
    int nc = 0;
    double xc[4];
    int k = bkp_critical_points(e, 1.0, fmin(M, fmax(P->W.xcap, 1.0)), xc);
    for (int i = 0; i < k; i++)
        cand[nc++] = xc[i];
    for (int i = 0; i < P->nr; i++) {
        cand[nc++] = P->r[i].a;
        cand[nc++] = P->r[i].b;
    }
    /* compare ln eps0_n + a_n (unnormalised: exact ties of a flat spectrum
     * are decided by a alone) */
    double n1 = 1.0, g1 = -INFINITY, n2 = 1.0, g2 = -INFINITY;
    for (int i = 0; i < nc; i++) {
        for (int j = 0; j < 2; j++) {
            double n = fmin(fmax(floor(cand[i]) + (double)j, 1.0), M);
            double gv = bkp_logw(&c->s, n) + bkp_a(e, n);
            if (gv > g1 || (gv == g1 && n < n1)) {
                if (n != n1) {
                    n2 = n1;
                    g2 = g1;
                }
                n1 = n;
                g1 = gv;
            } else if (n != n1 && gv > g2) {
                n2 = n;
                g2 = gv;
            }
        }
    }
    out->dominant_mode = n1;
    double tie = 4.0 * EPS * (fabs(g1) + fabs(g2)) + 2.0 * BKP_PI2 * fabs(n1 * n1 - n2 * n2) * dD;
    out->dominant_err = (g2 > -INFINITY && g1 - g2 <= tie) ? fabs(n1 - n2) : 0.0;
    /* a maximum between critical points moves with C = 2 pi^2 D: x*^2 ~
     * C / A4, so by x* (dD/D + 2 eps)/2; that exceeds one mode only for
     * very large n (and there n is a double anyway) */
    double dx = 0.5 * n1 * ((D > 0.0 ? dD / D : 0.0) + 2.0 * EPS);
    if (n1 >= BK_CONFINED_EXACT_INDEX)
        dx = fmax(dx, n1 * EPS);
    if (dx >= 0.5)
        out->dominant_err = fmax(out->dominant_err, ceil(dx));
}

/* One attempt: with the window W0 found at the upper bracket Dhi, lay out
 * the moment scale, the shift, the r^-1 window and the plan at Dref, then
 * Newton from Dref (a point right of the root); then the errors, the
 * observables and the dominant mode at the root. */
static enum bk_status attempt_at(bk_confined *c, double tau, double tol, double eta, double T,
                                 double Dhi, double Dref, bk_confined_point *out, solved *sv,
                                 bk_error *err)
{
    enum bk_status st;
    attempt A = {
        .tau = tau, .tol = tol, .eta = eta, .T = T, .Dhi = Dhi, .Dref = Dref, .P = &sv->P};
    if ((st = lay_out(c, &A, err)) != BK_OK)
        return st;
    choose_form(c, &A);
    if ((st = first_root(c, &A, err)) != BK_OK || (st = linear_root(c, &A, err)) != BK_OK ||
        (st = final_evaluation(c, &A, err)) != BK_OK)
        return st;
    dropped_bounds(c, &A);
    moment_errors(c, &A);
    root_error(c, &A);
    double r = observables(&A, out);
    dominant_mode(c, &A, out);
    const plan *P = A.P;
    out->live_lo = P->r[0].a;
    out->live_hi = P->r[P->nr - 1].b;
    out->live_modes = P->count;
    out->method = P->method | (P->e.linear ? BK_CONFINED_LINEAR : 0u);
    out->rel_err = r;
    sv->D = A.D;
    sv->dD = A.dD;
    sv->F = A.F;
    for (int k = 0; k < BKP_NMOM; k++)
        sv->U[k] = A.U[k];
    /* no NaN or Inf leaves */
    const double *vals[] = {&out->Phi.val,
                            &out->Phi.err,
                            &out->phi.val,
                            &out->phi.err,
                            &out->phi_over_phi1.val,
                            &out->phi_over_phi1.err,
                            &out->Q.val,
                            &out->Q.err,
                            &out->alpha.val,
                            &out->alpha.err,
                            &out->w2.val,
                            &out->w2.err,
                            &out->rel_err};
    for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++)
        if (!isfinite(*vals[i]))
            return bk_error_set(err, BK_ERANGE, "tau",
                                "a result at tau = %.6g is not representable in double", tau);
    if (r > tol)
        return bk_error_set(err, BK_ETOL, "tol",
                            "at tau = %.6g the error estimate is %.3g relative; ask tol >= %.3g",
                            tau, r, r);
    return BK_OK;
}

enum bk_status bk_confined_solve(bk_confined *c, double tau, double tol, bk_confined_point *out,
                                 bk_error *err)
{
    return solve_point(c, tau, tol, out, c->sv, err);
}

enum bk_status bk_confined_history(bk_confined *c, const double *tau, size_t n, double tol,
                                   bk_confined_point *out, bk_error *err)
{
    enum bk_status st = BK_OK;
    for (size_t i = 0; i < n && st == BK_OK; i++)
        st = solve_point(c, tau[i], tol, &out[i], c->sv, err);
    return st;
}

enum bk_status bk_confined_modes(bk_confined *c, double tau, double tol, double rel_min,
                                 size_t max_rows, double *n, double *q, double *eps, double *eps0,
                                 double *log_A, bk_confined_modes_info *info, bk_error *err)
{
    if (!isfinite(rel_min) || !(rel_min >= 1e-300 && rel_min <= 1.0))
        return bk_error_set(err, BK_EINVAL, "rel_min", "rel_min must be in [1e-300, 1]");
    if (max_rows < 1)
        return bk_error_set(err, BK_EINVAL, "max_rows", "max_rows must be >= 1");
    solved *sv = c->sv;
    bk_confined_modes_info inf;
    memset(&inf, 0, sizeof inf);
    enum bk_status st = solve_point(c, tau, tol, &inf.point, sv, err);
    if (st != BK_OK)
        return st;
    bkp_expo *e = &sv->P.e;
    e->C = 2.0 * BKP_PI2 * sv->D;
    double gd = g_int(c, e, inf.point.dominant_mode);
    double ra[BKP_MAX_RANGES], rb[BKP_MAX_RANGES];
    int nr = bkp_superlevel(e, gd + log(rel_min), ra, rb, BKP_MAX_RANGES);
    if (nr == 0) {
        ra[0] = rb[0] = inf.point.dominant_mode;
        nr = 1;
    }
    double tot = 0.0;
    for (int i = 0; i < nr; i++)
        tot += rb[i] - ra[i] + 1.0;
    inf.carrying = tot;
    inf.stride = 1.0;
    /* ln of the total: sum e^g over all modes = e^F */
    double lnorm = sv->F;
    size_t row = 0;
    for (int i = 0; i < nr && row < max_rows; i++) {
        double cnt = rb[i] - ra[i] + 1.0;
        size_t rows;
        if (tot <= (double)max_rows) {
            rows = (size_t)cnt;
        } else {
            double share = floor((double)max_rows * cnt / tot);
            rows = (size_t)fmax(fmin(share, cnt), cnt >= 2.0 ? 2.0 : 1.0);
            if (rows > max_rows - row)
                rows = max_rows - row;
        }
        if (rows == 0)
            continue;
        double step = rows > 1 ? (rb[i] - ra[i]) / (double)(rows - 1) : 0.0;
        if (step > inf.stride)
            inf.stride = step;
        for (size_t j = 0; j < rows && row < max_rows; j++) {
            double nn = rows > 1 ? floor(ra[i] + step * (double)j + 0.5) : ra[i];
            if (j + 1 == rows)
                nn = rb[i];
            double l = ell_at(c, nn), a = bkp_a(e, nn);
            if (n)
                n[row] = nn;
            if (q)
                q[row] = BKP_PI * nn;
            if (eps)
                eps[row] = exp(l + a - lnorm);
            if (eps0)
                eps0[row] = exp(l);
            if (log_A)
                log_A[row] = a;
            row++;
        }
    }
    inf.rows = row;
    if (info)
        *info = inf;
    return BK_OK;
}
