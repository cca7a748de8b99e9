/* SPDX-License-Identifier: GPL-3.0-or-later */
/* confined_continuum.c — a wide range of live modes in the continuum limit
 * (Eq. continuumlimit) with Euler-Maclaurin corrections:
 *
 *   sum_{n=a}^{b} f(n) = int_a^b f dx + [f(a) + f(b)]/2
 *                        + sum_{k=1}^{p} B_2k/(2k)! [f^(2k-1)(b) - f^(2k-1)(a)] + R_p,
 *   |R_p| <= 2 zeta(2p) / (2 pi)^(2p) int_a^b |f^(2p)(x)| dx
 *
 * for f = e^(g - m) r^k (the moments) and, in the linear form,
 * h = e^ell expm1(a).
 *
 * Integral: Gauss-Legendre, BKP_GL_N nodes per panel (GSL
 * gsl_integration_glfixed_table / _point).  Panels start at the critical
 * points of g and at geometric steps of at most 4 (so that power laws and
 * x^-2 are resolved at any scale), and are bisected until the
 * estimate |I| min(1, (200 |I_N - I_N/2| / |I|)^1.5) (the QUADPACK form of
 * an embedded-rule estimate) of every panel fits its share of the
 * tolerance.
 *
 * Derivatives at the ends: exact, from the derivatives of the exponent
 * (ell, the quartic a and the moment factor 2k ln x) through complete Bell
 * polynomials, Y_0 = 1, Y_(j+1) = sum_i C(j,i) gamma^(i+1) Y_(j-i), so
 * f^(j) = f Y_j; for h by Leibniz' rule on e^ell and expm1(a), without
 * cancellation.
 *
 * Remainder: on each panel |gamma^(k)| <= G_k (the quartic's derivatives at
 * the ends and at the turning point of a', the weight's and the moment's
 * at the left end), hence |f^(2p)| <= f Y_2p(G_1, ..., G_2p) and
 * |R_p| <= sum_panels 2 zeta(2p)/(2 pi)^(2p) Y_2p(G) int_panel f.
 * p (1..BKP_EM_PMAX) minimises this bound.  The bound is what decides, per
 * tau, whether the continuum may replace the direct sum. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "confined_private.h"

#define JMAX (2 * BKP_EM_PMAX)

/* binom[j][i] = C(j, i), 0 <= i <= j <= JMAX (exact in double), a constant
 * table so that concurrent solvers share no mutable state (issue 11, item 9);
 * rows printed by python3 -c 'from math import comb; ...comb(j, i)...'. */
static const double binom[JMAX + 1][JMAX + 1] = {
    {1},
    {1, 1},
    {1, 2, 1},
    {1, 3, 3, 1},
    {1, 4, 6, 4, 1},
    {1, 5, 10, 10, 5, 1},
    {1, 6, 15, 20, 15, 6, 1},
    {1, 7, 21, 35, 35, 21, 7, 1},
    {1, 8, 28, 56, 70, 56, 28, 8, 1},
    {1, 9, 36, 84, 126, 126, 84, 36, 9, 1},
    {1, 10, 45, 120, 210, 252, 210, 120, 45, 10, 1},
    {1, 11, 55, 165, 330, 462, 462, 330, 165, 55, 11, 1},
    {1, 12, 66, 220, 495, 792, 924, 792, 495, 220, 66, 12, 1},
    {1, 13, 78, 286, 715, 1287, 1716, 1716, 1287, 715, 286, 78, 13, 1},
    {1, 14, 91, 364, 1001, 2002, 3003, 3432, 3003, 2002, 1001, 364, 91, 14, 1},
    {1, 15, 105, 455, 1365, 3003, 5005, 6435, 6435, 5005, 3003, 1365, 455, 105, 15, 1},
    {1, 16, 120, 560, 1820, 4368, 8008, 11440, 12870, 11440, 8008, 4368, 1820, 560, 120, 16, 1},
    {1, 17, 136, 680, 2380, 6188, 12376, 19448, 24310, 24310, 19448, 12376, 6188, 2380, 680, 136,
     17, 1},
    {1, 18, 153, 816, 3060, 8568, 18564, 31824, 43758, 48620, 43758, 31824, 18564, 8568, 3060,
     816, 153, 18, 1},
    {1,     19,    171,   969,   3876,  11628, 27132, 50388, 75582, 92378,
     92378, 75582, 50388, 27132, 11628, 3876,  969,   171,   19,    1},
    {1,      20,     190,   1140,  4845,  15504, 38760, 77520, 125970, 167960, 184756,
     167960, 125970, 77520, 38760, 15504, 4845,  1140,  190,   20,     1},
};
_Static_assert(JMAX == 20, "binom[][] is written out for JMAX = 20");

/* complete Bell polynomials Y_0..Y_J of d[1..J] */
static void bell(const double *d, int J, double *Y)
{
    Y[0] = 1.0;
    for (int j = 0; j < J; j++) {
        double s = 0.0;
        for (int i = 0; i <= j; i++)
            s += binom[j][i] * d[i + 1] * Y[j - i];
        Y[j + 1] = s;
    }
}

/* derivatives 1..J of a(x) */
static void a_derivs(const bkp_expo *e, double x, int J, double *d)
{
    for (int k = 1; k <= J; k++)
        d[k] = 0.0;
    double C = e->C, A4 = e->A4;
    if (J >= 1)
        d[1] = 2.0 * x * (C - A4 * (2.0 * x * x - 1.0));
    if (J >= 2)
        d[2] = 2.0 * (C + A4) - 12.0 * A4 * x * x;
    if (J >= 3)
        d[3] = -24.0 * A4 * x;
    if (J >= 4)
        d[4] = -24.0 * A4;
}

/* derivatives 1..J of s ln x */
static void log_derivs(double s, double x, int J, double *d)
{
    double t = s / x;
    for (int k = 1; k <= J; k++) {
        d[k] = t;
        t *= -(double)k / x;
    }
}

static double g_at(const bkp_expo *e, double x)
{
    return bkp_ellx(e->s, x) + bkp_a(e, x);
}

/* Gauss-Legendre on one panel of e^(g - m) r^k for k = -1, 0, 2 (the
 * weights of w^2, of the residual and of phi's numerator) */
#define NDES 3
/* Gauss-Legendre node i of the panel [l, r] */
static void panel_point(double l, double r, size_t i, double *x, double *w,
                        const gsl_integration_glfixed_table *t)
{
    gsl_integration_glfixed_point(l, r, i, x, w, t);
}

/* Wide ranges are first cut into panels of ratio r/l <= GEOSTEP: x^-beta,
 * x^-2 and x^6 are then within reach of the rule on every panel (the nearest
 * singularity, x = 0, lies outside the Bernstein ellipse rho = 3). */
#define GEOSTEP 4.0

static void gl_panel(const bkp_expo *e, const gsl_integration_glfixed_table *t, double l,
                     double r, double *I, size_t *exps)
{
    I[0] = I[1] = I[2] = 0.0;
    for (size_t i = 0; i < t->n; i++) {
        double xi, wi;
        panel_point(l, r, i, &xi, &wi, t);
        double f = wi * exp(g_at(e, xi) - e->m), rr = xi * xi * e->inv_xs2;
        I[0] += f / rr;
        I[1] += f;
        I[2] += f * rr * rr;
    }
    *exps += t->n;
}

/* Error estimate of the BKP_GL_N-point rule on [l, r] from its difference d
 * to the half rule.  Before convergence, the QUADPACK form
 * |I| min(1, (200 d/|I|)^1.5).  Once d/|I| <= 1e-6 the rules converge
 * geometrically: the error shrinks by rho^-N from the half rule to the full
 * one, rho = c + sqrt(c^2 - 1), c = (r + l)/(r - l), for the only
 * singularity of the integrands -- the pole or branch point of the weights
 * x^-beta and of r^-1 at x = 0 -- and by at least d/|I| again for entire
 * ones; the larger of the two, times 10. */
static double gl_est(double I, double Ih, double l, double r)
{
    double d = fabs(I - Ih), a = fabs(I);
    if (a == 0.0)
        return d;
    double q = d / a;
    double e = a * fmin(1.0, 200.0 * q * sqrt(200.0 * q));
    if (q <= 1e-6) {
        double c = (r + l) / (r - l), rho = c + sqrt(c * c - 1.0);
        double e2 = 10.0 * d * fmax(pow(rho, -(double)BKP_GL_N), q);
        e = fmin(e, e2);
    }
    return e + 2.0 * DBL_EPSILON * a;
}

/* bounds of |a^(k)| on [l, r], k = 1..J, and of |a| (ga[0]) */
static void gbounds_a(const bkp_expo *e, double l, double r, int J, double *G)
{
    double C = e->C, A4 = e->A4, sC = C + A4;
    for (int k = 0; k <= J; k++)
        G[k] = 0.0;
    /* |a|: ends and its maximum */
    double xa = sqrt(0.5 * sC / A4);
    G[0] = fmax(fabs(bkp_a(e, l)), fabs(bkp_a(e, r)));
    if (xa > l && xa < r)
        G[0] = fmax(G[0], fabs(bkp_a(e, xa)));
    /* a' at the ends and at its turning point */
    double a1l = fabs(2.0 * l * (C - A4 * (2.0 * l * l - 1.0)));
    double a1r = fabs(2.0 * r * (C - A4 * (2.0 * r * r - 1.0)));
    double a1 = fmax(a1l, a1r), xi = sqrt(sC / (6.0 * A4));
    if (xi > l && xi < r)
        a1 = fmax(a1, fabs(2.0 * xi * (C - A4 * (2.0 * xi * xi - 1.0))));
    G[1] = a1;
    if (J >= 2)
        G[2] = fmax(fabs(2.0 * sC - 12.0 * A4 * l * l), fabs(2.0 * sC - 12.0 * A4 * r * r));
    if (J >= 3)
        G[3] = 24.0 * A4 * r;
    if (J >= 4)
        G[4] = 24.0 * A4;
}

/* bounds of |d^k/dx^k (ell + s ln x)| on [l, r], |s| <= 6 (the moments) */
static void gbounds_w(const bkp_expo *e, double l, double r, int J, double *G)
{
    const bkp_spec *s = e->s;
    for (int k = 0; k <= J; k++)
        G[k] = 0.0;
    if (s->kind == BK_SPECTRUM_POWER) {
        double t = fabs(s->beta) / l;
        for (int k = 1; k <= J; k++) {
            G[k] += t;
            t *= (double)k / l;
        }
    } else if (s->kind == BK_SPECTRUM_PEAKED) {
        double w2 = s->w * s->w;
        G[1] += fmax(fabs(l - s->n0), fabs(r - s->n0)) / w2;
        if (J >= 2)
            G[2] += 1.0 / w2;
    }
    double t = 6.0 / l;
    for (int k = 1; k <= J; k++) {
        G[k] += t;
        t *= (double)k / l;
    }
}

static void gbounds(const bkp_expo *e, double l, double r, int J, double *G)
{
    double Ga[JMAX + 1], Gw[JMAX + 1];
    gbounds_a(e, l, r, J, Ga);
    gbounds_w(e, l, r, J, Gw);
    G[0] = 0.0;
    for (int k = 1; k <= J; k++)
        G[k] = Ga[k] + Gw[k];
}

/* Remainder factor of h = e^ell expm1(a) on [l, r] relative to int e^ell:
 * |h^(2p)| <= e^ell [max|expm1 a| Yw_2p + e^(max a) sum_{i>=1} C(2p,i) Yw_(2p-i) Ya_i]
 * (a is unimodal: its extremes are at the ends and at its maximum). */
static double panel_fac_h(const bkp_expo *e, double l, double r, int p)
{
    double Ga[JMAX + 1], Gw[JMAX + 1], Ya[JMAX + 1], Yw[JMAX + 1];
    int J = 2 * p;
    gbounds_a(e, l, r, J, Ga);
    gbounds_w(e, l, r, J, Gw);
    bell(Ga, J, Ya);
    bell(Gw, J, Yw);
    double al = bkp_a(e, l), ar = bkp_a(e, r), amin = fmin(al, ar), amx = fmax(al, ar);
    double xa = sqrt(0.5 * (e->C + e->A4) / e->A4);
    if (xa > l && xa < r)
        amx = fmax(amx, bkp_a(e, xa));
    double s = fmax(fabs(expm1(amin)), fabs(expm1(amx))) * Yw[J], t = 0.0;
    for (int i = 1; i <= J; i++)
        t += binom[J][i] * Yw[J - i] * Ya[i];
    double f = fabs(bkp_em_coef[p]) * (s + exp(fmin(amx, BKP_EXP_CAP)) * t);
    return isfinite(f) ? f : DBL_MAX;
}

/* Remainder factor of e^ell alone (relative to int e^ell). */
static double panel_fac_w(const bkp_expo *e, double l, double r, int p)
{
    double Gw[JMAX + 1], Yw[JMAX + 1];
    gbounds_w(e, l, r, 2 * p, Gw);
    bell(Gw, 2 * p, Yw);
    double f = fabs(bkp_em_coef[p]) * Yw[2 * p];
    return isfinite(f) ? f : DBL_MAX;
}

/* Complete Bell polynomials extended from order j0 to j1 (Y[0..j0] known). */
static void bell_extend(const double *d, int j0, int j1, double *Y)
{
    for (int j = j0; j < j1; j++) {
        double s = 0.0;
        for (int i = 0; i <= j; i++)
            s += binom[j][i] * d[i + 1] * Y[j - i];
        Y[j + 1] = s;
    }
}

/* The panels of one design, their moments Im and error estimates Em. */
typedef struct design {
    int np;
    double pl[BKP_MAX_PANELS], pr[BKP_MAX_PANELS], I[BKP_MAX_PANELS], est[BKP_MAX_PANELS];
    double Im[BKP_MAX_PANELS][NDES], Em[BKP_MAX_PANELS][NDES];
    double fac[BKP_MAX_PANELS][BKP_EM_PMAX + 1]; /* Euler-Maclaurin bound factors */
} design;

/* First panels on [a, b]: ends, critical points, geometric steps <= 2.5;
 * -1 if more than room. */
static int first_panels(const bkp_em_range *r, const double *brk, int nbrk, int room, design *d)
{
    double pts[BKP_MAX_PANELS + 1];
    int npts = 0, np = 0;
    pts[npts++] = r->a;
    for (int i = 0; i < nbrk; i++)
        if (brk[i] > pts[npts - 1] && brk[i] < r->b && npts < BKP_MAX_PANELS)
            pts[npts++] = brk[i];
    pts[npts++] = r->b;
    for (int i = 0; i + 1 < npts; i++) {
        double l = pts[i], rr = pts[i + 1];
        int k = rr > GEOSTEP * l ? (int)ceil(log(rr / l) / log(GEOSTEP)) : 1;
        if (np + k > room)
            return -1;
        for (int j = 0; j < k; j++) {
            d->pl[np] = j ? d->pr[np - 1] : l;
            d->pr[np] = j + 1 == k ? rr : l * pow(rr / l, (double)(j + 1) / k);
            np++;
        }
    }
    d->np = np;
    return 0;
}

/* Moments of every panel, and the check rule's estimates, except on panels
 * that hold almost nothing of any moment (their error is at most their
 * value). */
static void first_estimates(const bkp_cont *C, const bkp_expo *e, double eta, design *d,
                            size_t *exps)
{
    int np = d->np;
    for (int i = 0; i < np; i++)
        gl_panel(e, C->gl, d->pl[i], d->pr[i], d->Im[i], exps);
    double tot0[NDES] = {0};
    for (int i = 0; i < np; i++)
        for (int k = 0; k < NDES; k++)
            tot0[k] += d->Im[i][k];
    for (int i = 0; i < np; i++) {
        int small = 1;
        for (int k = 0; k < NDES; k++)
            small &= d->Im[i][k] <= 1e-3 * eta * tot0[k] / np;
        double h[NDES];
        if (!small)
            gl_panel(e, C->gl_half, d->pl[i], d->pr[i], h, exps);
        for (int k = 0; k < NDES; k++)
            d->Em[i][k] = small ? d->Im[i][k] : gl_est(d->Im[i][k], h[k], d->pl[i], d->pr[i]);
    }
}

/* Bisects every panel above its share of the error (of any moment) until
 * the estimates are below eta / 10; -1 if room or 40 rounds run out. */
static int refine_panels(const bkp_cont *C, const bkp_expo *e, double eta, int room, design *d,
                         size_t *exps)
{
    for (int iter = 0;; iter++) {
        int np = d->np;
        double tot[NDES] = {0}, etot[NDES] = {0}, worst = 0.0;
        for (int i = 0; i < np; i++)
            for (int k = 0; k < NDES; k++) {
                tot[k] += d->Im[i][k];
                etot[k] += d->Em[i][k];
            }
        if (!(tot[1] > 0.0))
            return -1;
        for (int k = 0; k < NDES; k++)
            if (tot[k] > 0.0)
                worst = fmax(worst, etot[k] / tot[k]);
        if (worst <= 0.1 * eta)
            return 0;
        int nnew = np;
        for (int i = 0; i < np; i++) {
            int over = 0;
            for (int k = 0; k < NDES; k++)
                over |= tot[k] > 0.0 && d->Em[i][k] > 0.1 * eta * tot[k] / np;
            if (!over)
                continue;
            if (nnew >= room)
                return -1;
            double mid = d->pr[i] > 2.0 * d->pl[i] ? sqrt(d->pl[i] * d->pr[i])
                                                   : 0.5 * (d->pl[i] + d->pr[i]);
            d->pl[nnew] = mid;
            d->pr[nnew] = d->pr[i];
            d->pr[i] = mid;
            for (int j = 0; j < 2; j++) {
                int q = j ? nnew : i;
                double h[NDES];
                gl_panel(e, C->gl, d->pl[q], d->pr[q], d->Im[q], exps);
                gl_panel(e, C->gl_half, d->pl[q], d->pr[q], h, exps);
                for (int k = 0; k < NDES; k++)
                    d->Em[q][k] = gl_est(d->Im[q][k], h[k], d->pl[q], d->pr[q]);
            }
            nnew++;
        }
        d->np = nnew;
        if (iter > 40)
            return -1;
    }
}

static void swap(double *a, double *b)
{
    double t = *a;
    *a = *b;
    *b = t;
}

/* Panels sorted by position (insertion sort; they are nearly sorted). */
static void sort_panels(design *d)
{
    for (int i = 1; i < d->np; i++)
        for (int j = i; j > 0 && d->pl[j - 1] > d->pl[j]; j--) {
            swap(&d->pl[j], &d->pl[j - 1]);
            swap(&d->pr[j], &d->pr[j - 1]);
            swap(&d->I[j], &d->I[j - 1]);
            swap(&d->est[j], &d->est[j - 1]);
            for (int k = 0; k < NDES; k++) {
                swap(&d->Im[j][k], &d->Im[j - 1][k]);
                swap(&d->Em[j][k], &d->Em[j - 1][k]);
            }
        }
}

/* Euler-Maclaurin order: the lowest whose bound is far below the tolerance
 * (each order costs two more derivatives at both ends), else the best; the
 * per-panel factors 2 zeta(2p)/(2 pi)^2p Y_2p(G) = |B_2p|/(2p)! Y_2p(G),
 * with the Bell polynomials extended as needed.  Sets *pbest and returns
 * the design's relative error (quadrature and Euler-Maclaurin). */
static double em_order(const bkp_expo *e, double eta, design *d, int *pbest_out)
{
    int np = d->np;
    double G[BKP_MAX_PANELS][JMAX + 1], Y[BKP_MAX_PANELS][JMAX + 1]; /* 54 KB stack */
    double tot = 0.0, etot = 0.0;
    for (int i = 0; i < np; i++) {
        gbounds(e, d->pl[i], d->pr[i], JMAX, G[i]);
        Y[i][0] = 1.0;
        tot += d->I[i];
        etot += d->est[i];
    }
    /* per moment (r^-1, r^0, r^2 of w^2, the residual and phi), relative */
    double totk[NDES] = {0};
    for (int i = 0; i < np; i++)
        for (int k = 0; k < NDES; k++)
            totk[k] += d->Im[i][k];
    int pbest = 1;
    double bbest = DBL_MAX;
    for (int p = 1; p <= BKP_EM_PMAX; p++) {
        double bk[NDES] = {0}, b = 0.0;
        for (int i = 0; i < np; i++) {
            bell_extend(G[i], 2 * p - 2, 2 * p, Y[i]);
            double f = fabs(bkp_em_coef[p]) * Y[i][2 * p];
            d->fac[i][p] = isfinite(f) ? f : DBL_MAX;
            for (int k = 0; k < NDES; k++)
                bk[k] += d->fac[i][p] * d->Im[i][k];
        }
        for (int k = 0; k < NDES; k++)
            if (totk[k] > 0.0)
                b = fmax(b, bk[k] / totk[k]);
        if (b < bbest) {
            bbest = b;
            pbest = p;
        }
        if (b <= 1e-3 * eta)
            break;
    }
    bbest *= tot; /* as an absolute bound on the residual's sum */
    *pbest_out = pbest;
    return (etot + bbest) / tot;
}

/* The design's panels and Gauss-Legendre nodes into the workspace C. */
static void commit_design(bkp_cont *C, const bkp_expo *e, bkp_em_range *r, const design *d,
                          int pbest)
{
    r->p0 = C->npan;
    r->np = d->np;
    r->p = pbest;
    for (int i = 0; i < d->np; i++) {
        int k = C->npan + i;
        C->pl[k] = d->pl[i];
        C->pr[k] = d->pr[i];
        r->bound_fac[i] = d->fac[i][pbest];
        for (int j = 0; j < BKP_GL_N; j++) {
            double xi, wi;
            panel_point(d->pl[i], d->pr[i], (size_t)j, &xi, &wi, C->gl);
            C->x[k * BKP_GL_N + j] = xi;
            C->wq[k * BKP_GL_N + j] = wi;
            C->ell[k * BKP_GL_N + j] = bkp_ellx(e->s, xi);
            C->wl[k * BKP_GL_N + j] = exp(C->ell[k * BKP_GL_N + j]);
        }
    }
    C->npan += d->np;
}

int bkp_em_design(bkp_cont *C, const bkp_expo *e, bkp_em_range *r, const double *brk, int nbrk,
                  double eta, double *rel, size_t *exps)
{
    design d;
    int room = BKP_MAX_PANELS - C->npan;
    if (room < 1)
        return -1;
    if (first_panels(r, brk, nbrk, room, &d) != 0)
        return -1;
    first_estimates(C, e, eta, &d, exps);
    if (refine_panels(C, e, eta, room, &d, exps) != 0)
        return -1;
    for (int i = 0; i < d.np; i++) {
        d.I[i] = d.Im[i][1];
        d.est[i] = d.Em[i][1];
    }
    sort_panels(&d);
    int pbest;
    *rel = em_order(e, eta, &d, &pbest);
    commit_design(C, e, r, &d, pbest);
    return 0;
}

/* End terms of sum_{n=a}^{b}: [f(a) + f(b)]/2 + sum_j c_j [f^(2j-1)(b) - f^(2j-1)(a)]
 * for the moments kmin..kmax (index BKP_M), and h if linear. */
static void em_ends(const bkp_expo *e, const bkp_em_range *r, int full, double *endU,
                    double *endV)
{
    int J = 2 * r->p - 1;
    for (int k = 0; k < BKP_NMOM; k++)
        endU[k] = 0.0;
    *endV = 0.0;
    for (int side = 0; side < 2; side++) {
        double x = side ? r->b : r->a, sg = side ? 1.0 : -1.0;
        double dl[JMAX + 1], da[JMAX + 1], dm[JMAX + 1], d[JMAX + 1], Y[JMAX + 1];
        bkp_logw_derivs(e->s, x, J, dl);
        a_derivs(e, x, J, da);
        double l = bkp_ellx(e->s, x), av = bkp_a(e, x);
        double g = l + av - e->m;
        double lr = log(x * x * e->inv_xs2);
        for (int k = -1; k <= 3; k++) {
            if (!full && k != 0 && k != 1)
                continue;
            double lf = g + (double)k * lr;
            if (lf < -BKP_EXP_UNDERFLOW)
                continue;
            double f = exp(lf);
            log_derivs(2.0 * k, x, J, dm);
            for (int i = 1; i <= J; i++)
                d[i] = dl[i] + da[i] + dm[i];
            bell(d, J, Y);
            double s = 0.5 * f;
            for (int j = 1; j <= r->p; j++)
                s += sg * bkp_em_coef[j] * f * Y[2 * j - 1];
            endU[BKP_M(k)] += s;
        }
        if (e->linear) {
            /* h = e^ell expm1(a):  h^(j) = sum_i C(j,i) w^(j-i) E_i */
            double Yl[JMAX + 1], Ya[JMAX + 1], E[JMAX + 1];
            bell(dl, J, Yl);
            bell(da, J, Ya);
            double w = exp(l), ea = exp(av);
            E[0] = expm1(av);
            for (int i = 1; i <= J; i++)
                E[i] = ea * Ya[i];
            double s = 0.5 * w * E[0];
            for (int j = 1; j <= r->p; j++) {
                int o = 2 * j - 1;
                double hj = 0.0;
                for (int i = 0; i <= o; i++)
                    hj += binom[o][i] * Yl[o - i] * E[i];
                s += sg * bkp_em_coef[j] * w * hj;
            }
            *endV += s;
        }
    }
}

void bkp_em_sum(bkp_cont *C, const bkp_expo *e, bkp_em_range *r, int full, bkp_sums *S)
{
    const double Cc = e->C, A4 = e->A4, m = e->m, ix2 = e->inv_xs2;
    double tot[BKP_NMOM] = {0}, totV = 0.0;
    for (int i = r->p0; i < r->p0 + r->np; i++) {
        double u0 = 0.0, u1 = 0.0, um = 0.0, u2 = 0.0, u3 = 0.0, v = 0.0, vabs = 0.0;
        const double *xs = C->x + i * BKP_GL_N, *wq = C->wq + i * BKP_GL_N,
                     *el = C->ell + i * BKP_GL_N, *wl = C->wl + i * BKP_GL_N;
        for (int j = 0; j < BKP_GL_N; j++) {
            double x2 = xs[j] * xs[j];
            double av = x2 * (Cc - A4 * (x2 - 1.0));
            double t;
            if (e->linear) {
                double h = wq[j] * wl[j] * expm1(av);
                t = wq[j] * wl[j] + h;
                v += h;
                vabs += fabs(h);
            } else {
                t = wq[j] * exp(el[j] + av - m);
            }
            double rr = x2 * ix2;
            u0 += t;
            u1 += t * rr;
            if (full) {
                um += t / rr;
                double t2 = t * rr * rr;
                u2 += t2;
                u3 += t2 * rr;
            }
        }
        C->I0[i] = u0;
        C->Ik[i][BKP_M(0)] = u0;
        C->Ik[i][BKP_M(1)] = u1;
        C->Ik[i][BKP_M(-1)] = um;
        C->Ik[i][BKP_M(2)] = u2;
        C->Ik[i][BKP_M(3)] = u3;
        C->IV[i] = v;
        S->absU0 += vabs;
        tot[BKP_M(0)] += u0;
        tot[BKP_M(1)] += u1;
        tot[BKP_M(-1)] += um;
        tot[BKP_M(2)] += u2;
        tot[BKP_M(3)] += u3;
        totV += v;
    }
    S->exps += (size_t)(r->np * BKP_GL_N);
    double endU[BKP_NMOM], endV;
    em_ends(e, r, full, endU, &endV);
    for (int k = 0; k < BKP_NMOM; k++) {
        if (!full && k != BKP_M(0) && k != BKP_M(1))
            continue;
        bkp_neu(&S->U[k], &S->Uc[k], tot[k]);
        bkp_neu(&S->U[k], &S->Uc[k], endU[k]);
    }
    if (e->linear) {
        bkp_neu(&S->V, &S->Vc, totV);
        bkp_neu(&S->V, &S->Vc, endV);
    }
}

void bkp_em_check(bkp_cont *C, const bkp_expo *e, const bkp_em_range *r, double *abs_err,
                  double *absV, size_t *exps)
{
    const double Cc = e->C, A4 = e->A4, m = e->m, ix2 = e->inv_xs2;
    const gsl_integration_glfixed_table *t = C->gl_half;
    for (int k = 0; k < BKP_NMOM; k++)
        abs_err[k] = 0.0;
    *absV = 0.0;
    for (int i = r->p0; i < r->p0 + r->np; i++) {
        double h[BKP_NMOM] = {0}, hv = 0.0, hw = 0.0, hvabs = 0.0;
        for (size_t j = 0; j < t->n; j++) {
            double xi, wi;
            panel_point(C->pl[i], C->pr[i], j, &xi, &wi, t);
            double x2 = xi * xi;
            double l = bkp_ellx(e->s, xi);
            double av = x2 * (Cc - A4 * (x2 - 1.0));
            double tt = wi * exp(l + av - m);
            double rr = x2 * ix2;
            h[BKP_M(0)] += tt;
            h[BKP_M(1)] += tt * rr;
            h[BKP_M(-1)] += tt / rr;
            h[BKP_M(2)] += tt * rr * rr;
            h[BKP_M(3)] += tt * rr * rr * rr;
            if (e->linear) {
                double w = wi * exp(l), hh = w * expm1(av);
                hv += hh;
                hvabs += fabs(hh);
                hw += w;
            }
        }
        *exps += t->n;
        double fac = r->bound_fac[i - r->p0];
        for (int k = 0; k < BKP_NMOM; k++)
            abs_err[k] += gl_est(C->Ik[i][k], h[k], C->pl[i], C->pr[i]) + fac * C->Ik[i][k];
        if (e->linear) {
            /* h = e^ell expm1(a) = e^g - e^ell: the better of two bounds */
            double b1 = panel_fac_h(e, C->pl[i], C->pr[i], r->p) * hw;
            double b2 = fac * C->I0[i] + panel_fac_w(e, C->pl[i], C->pr[i], r->p) * hw;
            *absV += gl_est(C->IV[i], hv, C->pl[i], C->pr[i]) + fmin(b1, b2) +
                     8.0 * DBL_EPSILON * hvabs;
        }
    }
}
