/* SPDX-License-Identifier: GPL-3.0-or-later */
/* chebpanel.c — adaptive piecewise-Chebyshev approximation (chebpanel.h). */
#include "chebpanel.h"

#include <float.h>
#include <math.h>
#include <string.h>

typedef struct {
    bkp_panel_fn f;
    void *ctx;
    size_t evals;
    int bad;
    double *noise;     /* f's report channel, or NULL     */
    double nsum, nmax; /* noise over the current panel    */
} call_ctx;

static double call(double x, void *p)
{
    call_ctx *c = p;
    c->evals++;
    if (c->noise)
        *c->noise = 0.0;
    double v = c->f(x, c->ctx);
    if (c->noise) {
        c->nsum += *c->noise;
        c->nmax = fmax(c->nmax, *c->noise);
    }
    if (!isfinite(v)) {
        c->bad = 1;
        return 0.0;
    }
    return v;
}

/* Fit f on [lo, hi]; returns the tail |c_n| + |c_{n-1}| (an estimate of the
 * maximum error of the fit). */
static double fit(gsl_cheb_series *cs, call_ctx *cc, double lo, double hi)
{
    gsl_function gf = {call, cc};
    gsl_cheb_init(cs, &gf, lo, hi);
    const double *c = gsl_cheb_coeffs(cs);
    size_t n = gsl_cheb_order(cs);
    return fabs(c[n]) + fabs(c[n - 1]);
}

void bkp_panels_free(bkp_panels *P)
{
    for (int i = 0; i < P->n; i++) {
        gsl_cheb_free(P->f[i]);
        gsl_cheb_free(P->F[i]);
        P->f[i] = P->F[i] = NULL;
    }
    P->n = 0;
}

/* The work list of pending intervals: [a, b] cut at the breakpoints, as a
 * stack whose top is the leftmost interval (so that accepted panels come
 * out sorted).  Returns its height. */
static int first_intervals(double a, double b, const double *brk, int nbrk, double *stk_lo,
                           double *stk_hi)
{
    int top = 0;
    double edges[66];
    int ne = 0;
    edges[ne++] = a;
    for (int i = 0; i < nbrk && ne < 64; i++)
        if (brk[i] > edges[ne - 1] && brk[i] < b)
            edges[ne++] = brk[i];
    edges[ne++] = b;
    for (int i = ne - 1; i >= 1; i--) {
        stk_lo[top] = edges[i - 1];
        stk_hi[top] = edges[i];
        top++;
    }
    return top;
}

/* Accepts the fitted series cs on [lo, hi] as panel P->n (with its
 * integral, tail, noise and error share); P owns cs afterwards. */
static enum bk_status keep_panel(bkp_panels *P, gsl_cheb_series *cs, double lo, double hi,
                                 double tail, double nz, double ie, double nmean)
{
    int i = P->n;
    P->f[i] = cs;
    P->F[i] = gsl_cheb_alloc(BKP_CHEB_ORDER); /* GSL: same order */
    if (P->F[i] == NULL) {
        P->n++;
        return BK_ENOMEM;
    }
    gsl_cheb_calc_integ(P->F[i], P->f[i]);
    P->x[i] = lo;
    P->x[i + 1] = hi;
    P->ftail[i] = tail;
    P->fnoise[i] = nz;
    /* independent rounding errors at the n+1 nodes average out in the
     * integral: w <noise> / sqrt(n+1) */
    P->err += (hi - lo) * (ie + nmean / sqrt(BKP_CHEB_ORDER + 1.0));
    P->n++;
    return BK_OK;
}

enum bk_status bkp_panels_build(bkp_panels *P, bkp_panel_fn f, void *ctx, double a, double b,
                                const double *brk, int nbrk, double abstol, double *noise)
{
    call_ctx cc = {f, ctx, 0, 0, noise, 0.0, 0.0};
    P->n = 0;
    P->err = 0.0;
    P->evals = 0;
    double stk_lo[BKP_CHEB_MAXPAN + 64], stk_hi[BKP_CHEB_MAXPAN + 64];
    int top = first_intervals(a, b, brk, nbrk, stk_lo, stk_hi);

    enum bk_status st = BK_OK;
    gsl_cheb_series *cs = NULL;
    while (top > 0) {
        top--;
        double lo = stk_lo[top], hi = stk_hi[top];
        if (cs == NULL && (cs = gsl_cheb_alloc(BKP_CHEB_ORDER)) == NULL) {
            st = BK_ENOMEM;
            break;
        }
        cc.nsum = cc.nmax = 0.0;
        double tail = fit(cs, &cc, lo, hi);
        if (cc.bad) {
            st = BK_ERANGE;
            break;
        }
        /* rounding in the sum of the series itself */
        double round = 4.0 * DBL_EPSILON * fabs(gsl_cheb_coeffs(cs)[0]);
        double w = hi - lo, nz = cc.nmax + round;
        double nmean = cc.nsum / (BKP_CHEB_ORDER + 1.0) + round;
        double ie = tail / (BKP_CHEB_ORDER - 2.0);
        /* the panel may use its share of abstol, tiny panels a floor, and a
         * panel whose tail is noise cannot be improved by bisection */
        int accept = ie * (b - a) <= abstol || ie * w <= 1e-3 * abstol || tail <= 8.0 * nz ||
                     w <= 64.0 * DBL_EPSILON * fmax(fabs(lo), fabs(hi));
        int room = P->n + top + 2 <= BKP_CHEB_MAXPAN;
        if (!accept && room) {
            double mid = 0.5 * (lo + hi);
            stk_lo[top] = mid; /* right half below, processed second */
            stk_hi[top] = hi;
            top++;
            stk_lo[top] = lo;
            stk_hi[top] = mid;
            top++;
            continue;
        }
        if (!accept)
            st = BK_ETOL;
        if (P->n >= BKP_CHEB_MAXPAN) {
            st = BK_ETOL;
            break;
        }
        enum bk_status sk = keep_panel(P, cs, lo, hi, tail, nz, ie, nmean);
        cs = NULL;
        if (sk != BK_OK) {
            st = sk;
            break;
        }
    }
    if (cs)
        gsl_cheb_free(cs);
    P->evals = cc.evals;
    if (P->n > 0) {
        P->cum[0] = 0.0;
        for (int i = 0; i < P->n; i++)
            P->cum[i + 1] = P->cum[i] + gsl_cheb_eval(P->F[i], P->x[i + 1]);
    }
    if (st == BK_OK && P->n == 0)
        st = BK_ETOL;
    return st;
}

int bkp_panels_find(const bkp_panels *P, double x)
{
    int lo = 0, hi = P->n - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (x >= P->x[mid])
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

static double clamp(const bkp_panels *P, int i, double x)
{
    return x < P->x[i] ? P->x[i] : (x > P->x[i + 1] ? P->x[i + 1] : x);
}

double bkp_panels_f(const bkp_panels *P, double x)
{
    int i = bkp_panels_find(P, x);
    return gsl_cheb_eval(P->f[i], clamp(P, i, x));
}

double bkp_panels_integral(const bkp_panels *P, double x)
{
    int i = bkp_panels_find(P, x);
    return P->cum[i] + gsl_cheb_eval(P->F[i], clamp(P, i, x));
}

double bkp_panels_ftail(const bkp_panels *P, double x)
{
    return P->ftail[bkp_panels_find(P, x)];
}

double bkp_panels_ferr(const bkp_panels *P, double x)
{
    int i = bkp_panels_find(P, x);
    return P->ftail[i] + P->fnoise[i];
}
