/* SPDX-License-Identifier: GPL-3.0-or-later */
/* confined_private.h — internal: what the confined-rod files share.
 *
 *   confined.c            driver: workspace, bracket, Newton, observables
 *   confined_window.c     live window: critical points, discarded tails, bound
 *   confined_sum.c        direct sums over a range of modes, log space
 *   confined_continuum.c  continuum limit: Gauss-Legendre panels, Euler-
 *                         Maclaurin corrections and remainder bound
 *   confined_tail.c       closed forms: ln sum of eps0_n over a range
 *
 * Notation (mode units: x = n, q = pi x).  At one tau and one D = Phi - pi^2 tau
 *   ell(x) = ln eps0(x) - ln S0          (normalised log weight, <= 0)
 *   a(x)   = ln A = x^2 (C - A4 (x^2 - 1)),   C = 2 pi^2 D,  A4 = 2 pi^4 tau
 *   g(x)   = ell(x) + a(x)               (ln of the fraction eps_n / eps0)
 * and the moments, with r = (x / xs)^2 and a shift m (no overflow),
 *   U_k = sum_n e^(g(n) - m) r^k,  k = -1 .. 3,
 * so that phi = pi^2 xs^2 U_2 / U_1 and w2 = 2 U_-1 / (pi^2 xs^2 U_0).
 * The residual of (1) is F(D) = m + ln U_0 (log-sum-exp form) or
 * F(D) = log1p(V), V = sum_W e^ell expm1(a) - W_out (linear form);
 * dF/dD = 2 pi^2 xs^2 U_1 / U_0 in both. */
#ifndef BUCKLE_CONFINED_PRIVATE_H
#define BUCKLE_CONFINED_PRIVATE_H

#include <math.h>
#include <stddef.h>

#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>

#include "buckle/confined.h"
#include "constants.h"
#include "sums.h"

#define BKP_NMOM 5         /* moments r^-1 .. r^3                          */
#define BKP_M(k) ((k) + 1) /* index of r^k in U[]                          */
#define BKP_MAX_RANGES 8   /* kept ranges of the window                    */
#define BKP_MAX_PANELS 160 /* Gauss-Legendre panels per tau                */
#define BKP_GL_N 20        /* nodes per panel (check rule: BKP_GL_N / 2)   */
#define BKP_ETA_QUAD 2e-14 /* the continuum limit is designed for at least this */

#define BKP_DIRECT_MAX 4194304.0 /* 2^22 direct terms at most per tau         */
#define BKP_CACHE 65536          /* cached log weights of modes 1..BKP_CACHE     */

/* ---- spectrum -------------------------------------------------------- */
typedef struct bkp_spec {
    enum bk_spectrum_kind kind;
    double M; /* floor(N) */
    double beta, n0, w;
    double log_s0; /* ln sum_{n=1}^M eps0_n */
    double log_s0_err;
    double nref, log_s0_rel; /* peaked: the mode nearest n0, ln S0 - ln eps0(nref) */
} bkp_spec;

/* ln eps0(x), not normalised. */
static inline double bkp_logw(const bkp_spec *s, double x)
{
    switch (s->kind) {
    case BK_SPECTRUM_POWER: return x == 1.0 ? 0.0 : -s->beta * log(x);
    case BK_SPECTRUM_PEAKED: {
        double d = (x - s->n0) / s->w;
        return -0.5 * d * d;
    }
    default: return 0.0;
    }
}

/* ell(x) = ln(eps0(x) / S0), computed without cancellation: a Gaussian far
 * from the modes has ln eps0 and ln S0 both large; relative to the mode
 * nearest n0 the difference is exact to a few ulp. */
static inline double bkp_ellx(const bkp_spec *s, double x)
{
    switch (s->kind) {
    case BK_SPECTRUM_POWER: return (x == 1.0 ? 0.0 : -s->beta * log(x)) - s->log_s0;
    case BK_SPECTRUM_PEAKED:
        return -((x - s->nref) * (x + s->nref - 2.0 * s->n0)) / (2.0 * s->w * s->w) -
               s->log_s0_rel;
    default: return -s->log_s0;
    }
}

/* d^k/dx^k ln eps0(x) for k = 1..kmax into d[1..kmax]. */
void bkp_logw_derivs(const bkp_spec *s, double x, int kmax, double *d);

/* ln sum_{n=a}^{b} eps0_n for integers 1 <= a <= b <= M (closed forms,
 * confined_tail.c), with an absolute error estimate of the logarithm. */
enum bk_status bkp_log_partial_sum(const bkp_spec *s, double a, double b, double *val,
                                   double *err);
/* ln sum_{n=a}^{b} n^p (p any real), used for S0 and the Jensen moments. */
void bkp_log_power_sum(double p, double a, double b, double *val, double *err);
/* An upper bound of ln sum_{n=a}^{b} n^p in O(1) (integral bounds). */
double bkp_log_power_sum_bound(double p, double a, double b);

/* ---- one evaluation point ------------------------------------------------ */
typedef struct bkp_expo {
    const bkp_spec *s;
    const double *cache;  /* ell(n) for n = 1..ncache (cache[n-1]) */
    const double *wcache; /* e^ell(n), same range */
    double ncache;
    double C, A4; /* a(x) = x^2 (C - A4 (x^2 - 1)) */
    double m;     /* shift of g */
    double xs, inv_xs2;
    int linear;              /* residual in expm1 form */
    double sm;               /* window and critical points of g + sm ln(x/xs) (moment weight) */
    gsl_root_fsolver *brent; /* workspace for window and critical points */
} bkp_expo;

static inline double bkp_a(const bkp_expo *e, double x)
{
    double x2 = x * x;
    return x2 * (e->C - e->A4 * (x2 - 1.0));
}

static inline double bkp_ell(const bkp_expo *e, double x)
{
    if (x <= e->ncache)
        return e->cache[(size_t)x - 1];
    return bkp_ellx(e->s, x);
}

/* Sums over part of the window, accumulated (Neumaier) into U[] and V. */
typedef struct bkp_sums {
    double U[BKP_NMOM], Uc[BKP_NMOM]; /* sums and their compensations */
    double V, Vc;                     /* linear form                  */
    double absU0;                     /* sum of |terms| of V and U0 (rounding) */
    double err;                       /* absolute error bound on U_0 (method) */
    double err_rel_mom;               /* extra relative error of the moments */
    size_t exps;
} bkp_sums;

void bkp_sums_zero(bkp_sums *S);
double bkp_sums_get(const bkp_sums *S, int k);

/* Direct sum over integers n = a..b (confined_sum.c).  full = 0: U_0, U_1
 * (and V) only. */
void bkp_direct_sum(const bkp_expo *e, double a, double b, int full, bkp_sums *S);

/* ---- continuum limit ------------------------------------------------------ */
typedef struct bkp_em_range {
    double a, b;                      /* integer endpoints, sum over n = a..b */
    int p0, np;                       /* panels [p0, p0 + np) */
    int p;                            /* Euler-Maclaurin order: B_2 .. B_2p */
    double bound_fac[BKP_MAX_PANELS]; /* per panel: 2 zeta(2p)/(2pi)^2p Y_2p(G) */
} bkp_em_range;

typedef struct bkp_cont {
    gsl_integration_glfixed_table *gl, *gl_half;
    int npan;
    double pl[BKP_MAX_PANELS], pr[BKP_MAX_PANELS];
    double x[BKP_MAX_PANELS * BKP_GL_N], wq[BKP_MAX_PANELS * BKP_GL_N];
    double ell[BKP_MAX_PANELS * BKP_GL_N];
    double wl[BKP_MAX_PANELS * BKP_GL_N]; /* e^ell at the nodes */
    double I0[BKP_MAX_PANELS];            /* panel integrals of e^(g-m) at the last evaluation */
    double Ik[BKP_MAX_PANELS][BKP_NMOM];  /* ... of the moments (full evaluations) */
    double IV[BKP_MAX_PANELS];            /* ... of e^ell expm1(a) (linear form) */
} bkp_cont;

/* Design panels on [a, b] for the exponent at *e (breakpoints brk[] inside),
 * choose p, and return the estimated relative error (quadrature + EM
 * remainder) in *rel; npan_used panels are appended to C.  Returns 0, or -1
 * if BKP_MAX_PANELS does not suffice. */
int bkp_em_design(bkp_cont *C, const bkp_expo *e, bkp_em_range *r, const double *brk, int nbrk,
                  double eta, double *rel, size_t *exps);
/* Add sum_{n=a}^{b} of the moments by the continuum limit. */
void bkp_em_sum(bkp_cont *C, const bkp_expo *e, bkp_em_range *r, int full, bkp_sums *S);
/* A posteriori error estimate at *e after a full bkp_em_sum at the same
 * point: per moment, the absolute error (Gauss-Legendre half-rule
 * comparison plus the Euler-Maclaurin bound), and that of the linear-form
 * residual V. */
void bkp_em_check(bkp_cont *C, const bkp_expo *e, const bkp_em_range *r, double *abs_err,
                  double *absV, size_t *exps);

/* ---- window ---------------------------------------------------------------- */
typedef struct bkp_window {
    int nr;
    double a[BKP_MAX_RANGES], b[BKP_MAX_RANGES]; /* kept integer ranges, sorted */
    int nd;
    double da[BKP_MAX_RANGES + 2], db[BKP_MAX_RANGES + 2]; /* discarded ranges */
    double out_bound; /* bound on sum over discarded modes of e^g */
    int nds;          /* dropped pieces: modes ds_lo..ds_hi, each <= e^ds_g */
    double ds_lo[6], ds_hi[6], ds_g[6];
    double ds_slope[6]; /* < 0: g concave beyond ds_lo with this slope there (upper tails) */
    double beyond;      /* bound on sum_{n > xcap} e^g */
    double crit[4];     /* critical points of g (real) */
    int ncrit;
    double amax; /* max |a| over the kept ranges */
    double gmax; /* max g over breakpoints and critical points */
    double xcap;
} bkp_window;

/* Critical points of g (roots of g') in (lo, hi), sorted; returns count. */
int bkp_critical_points(const bkp_expo *e, double lo, double hi, double *xc);

/* The live window at e (its D should be the upper bracket): kept ranges,
 * discarded ranges and the bound on what they carry, threshold e^-T, for
 * the exponent g + e->sm ln(x / e->xs) (sm = 0: the stored length itself;
 * sm = -2: the weight 1/q^2 of w^2, for which the low modes matter). */
void bkp_window_find(const bkp_expo *e, double T, bkp_window *W);
/* W's kept ranges become the union with W2's (W keeps its own bounds: its
 * dropped set only shrinks). */
void bkp_window_union(const bkp_expo *e, bkp_window *W, const bkp_window *W2);

/* Superlevel set {n : g(n) >= level} as integer ranges (for /modes). */
int bkp_superlevel(const bkp_expo *e, double level, double *a, double *b, int maxr);

#endif
