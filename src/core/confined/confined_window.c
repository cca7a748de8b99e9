/* SPDX-License-Identifier: GPL-3.0-or-later */
/* confined_window.c — the live window: which modes must be summed at one
 * tau, and a bound on what the others carry.
 *
 * On [1, M] the exponent g(x) = ell(x) + a(x) has at most three critical
 * points (roots of g' = ell' + 2x (C - A4 (2x^2 - 1)):
 *   flat    x^2 = (C + A4) / (2 A4)                        (one maximum)
 *   power   x g' = -beta + 2 (C + A4) x^2 - 4 A4 x^4: a quadratic in x^2
 *   peaked  a cubic; g'' is monotone in x^2, so g' has at most two monotone
 *           pieces, each searched by Brent's method (GSL gsl_root_fsolver_brent)
 * and beyond X, where a(X) = -(T + 60) and a is concave and decreasing,
 * every mode is negligible: sum_{n > X} e^a <= e^a(X) (1 + 1/|a'(X)|).
 * Between critical points g is monotone.  On a piece [p, r] where g
 * increases, the modes n < x_e with H(x_e) = g(x_e) + ln(x_e - p + 1) = -T
 * are dropped: they are at most x_e - p + 1, each at most e^g(x_e), so
 * together at most e^-T (symmetrically where g decreases).  This bound is
 * rigorous, needs no concavity, and is what lets 1e20 modes of weight
 * 1e-20 each count as alive.  The same is done for the exponent of the
 * moment r^-1 of w^2 (g - 2 ln x: the low modes count more there) and the
 * union of the windows is summed; for power laws with beta > 5 the upper
 * window also extends until the closed-form tail of phi's n^4 moment,
 * e^a sum_{n>x} n^(4-beta) <= e^a (x^(5-beta)/(beta-5) + x^(4-beta)), is
 * below e^-T of the n^4 term at the start of the tail's segment. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "confined_private.h"

#define XMAX_ABS 1e150 /* beyond, x^2 would not fit; never live (see header) */

static double gprime(const bkp_expo *e, double x)
{
    double d[2];
    bkp_logw_derivs(e->s, x, 1, d);
    return d[1] + 2.0 * x * (e->C - e->A4 * (2.0 * x * x - 1.0)) + e->sm / x;
}

static double gval(const bkp_expo *e, double x)
{
    double v = bkp_ellx(e->s, x) + bkp_a(e, x);
    return e->sm != 0.0 ? v + e->sm * (log(x) - log(e->xs)) : v;
}

/* g'' (for the peaked spectrum's inflection point) */
static double gsecond(const bkp_expo *e, double x)
{
    double d[3];
    bkp_logw_derivs(e->s, x, 2, d);
    return d[2] + 2.0 * (e->C + e->A4) - 12.0 * e->A4 * x * x - e->sm / (x * x);
}

/* ---- a monotone root by Brent's method, in x or in ln x ------------------ */
typedef struct {
    const bkp_expo *e;
    int kind;        /* 0: g', 1: g - level, 2: g + ln(x - p + 1) + T, 3: g + ln(r - x + 1) + T,
                        4: power-law n^4 tail, 5: g'' */
    double level, p; /* parameters */
    double wt;       /* kind 4: the maximum of a */
    int logvar;
} mono_ctx;

static double mono_fn(double t, void *v)
{
    const mono_ctx *m = v;
    double x = m->logvar ? exp(t) : t;
    double y;
    switch (m->kind) {
    case 0: y = gprime(m->e, x); break;
    case 1: y = gval(m->e, x) - m->level; break;
    case 2: y = gval(m->e, x) + log(x - m->p + 1.0) - m->level; break;
    case 3: y = gval(m->e, x) + log(m->p - x + 1.0) - m->level; break;
    case 5: y = gsecond(m->e, x); break;
    default: {
        /* power law, beta > 5: ln of e^amax(x..) sum_{n>=x} n^(4-beta) / S0 */
        const bkp_spec *s = m->e->s;
        double amx = bkp_a(m->e, x);
        if (m->wt > x)
            amx = fmax(amx, bkp_a(m->e, m->wt));
        y = amx - s->beta * log(x) + 4.0 * log(x) + log(x / (s->beta - 5.0) + 1.0) - s->log_s0 -
            m->level;
        break;
    }
    }
    /* Brent needs finite values; -inf (a vanishing weight) is "very negative" */
    if (!(y > -1e300))
        y = -1e300;
    if (!(y < 1e300))
        y = 1e300;
    return y;
}

/* A root of the monotone mono_fn in [lo, hi] whose values there have
 * opposite signs.  Returns the end of the final bracket on the side where
 * the function has the sign of fn(want_side ? hi : lo). */
static double mono_root(mono_ctx *m, double lo, double hi, int want_hi)
{
    m->logvar = hi > 4.0 * lo;
    double tl = m->logvar ? log(lo) : lo, th = m->logvar ? log(hi) : hi;
    gsl_function F = {mono_fn, m};
    gsl_root_fsolver *s = m->e->brent;
    double fl = mono_fn(tl, m), fh = mono_fn(th, m);
    if (fl == 0.0)
        return lo;
    if (fh == 0.0)
        return hi;
    if ((fl < 0.0) == (fh < 0.0))
        return want_hi ? hi : lo;
    if (s == NULL || gsl_root_fsolver_set(s, &F, tl, th) != GSL_SUCCESS) {
        /* bisection, if the workspace is missing */
        for (int i = 0; i < 200; i++) {
            double tm = 0.5 * (tl + th), fm = mono_fn(tm, m);
            if ((fm < 0.0) == (fl < 0.0))
                tl = tm, fl = fm;
            else
                th = tm;
        }
    } else {
        for (int i = 0; i < 200; i++) {
            if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS)
                break;
            tl = gsl_root_fsolver_x_lower(s);
            th = gsl_root_fsolver_x_upper(s);
            if (gsl_root_test_interval(tl, th, 0.0, 1e-13) == GSL_SUCCESS)
                break;
        }
    }
    double t = want_hi ? th : tl;
    double x = m->logvar ? exp(t) : t;
    return fmin(fmax(x, lo), hi);
}

/* ---- critical points -------------------------------------------------------- */
static int add_pt(double *xc, int n, double x, double lo, double hi)
{
    if (x > lo && x < hi && isfinite(x))
        xc[n++] = x;
    return n;
}

int bkp_critical_points(const bkp_expo *e, double lo, double hi, double *xc)
{
    const bkp_spec *s = e->s;
    double C = e->C, A4 = e->A4, sC = C + A4;
    int n = 0;
    if (s->kind == BK_SPECTRUM_FLAT && e->sm == 0.0) {
        n = add_pt(xc, n, sqrt(0.5 * (C / A4 + 1.0)), lo, hi);
    } else if (s->kind != BK_SPECTRUM_PEAKED) {
        /* x g' = -beta + sm + 2 sC x^2 - 4 A4 x^4: 4 A4 y^2 - 2 sC y + beta - sm = 0 */
        double beta = (s->kind == BK_SPECTRUM_POWER ? s->beta : 0.0) - e->sm;
        double rho = 4.0 * beta * (A4 / sC) / sC;
        if (rho <= 1.0) {
            double yp = sC * (1.0 + sqrt(1.0 - rho)) / (4.0 * A4);
            if (beta > 0.0) {
                double ym = beta / (4.0 * A4 * yp);
                n = add_pt(xc, n, sqrt(ym), lo, hi);
            }
            n = add_pt(xc, n, sqrt(yp), lo, hi);
        }
    } else {
        /* g'' = -1/w^2 + 2 sC - 12 A4 x^2 - sm/x^2 decreases (sm <= 0): g'
         * increases up to its root xi, decreases after */
        double w2 = s->w * s->w, num = 2.0 * sC - 1.0 / w2;
        double xi = num > 0.0 ? sqrt(num / (12.0 * A4)) : lo;
        if (e->sm != 0.0) {
            mono_ctx m5 = {e, 5, 0.0, 0.0, 0.0, 0};
            double g2l = gsecond(e, lo), g2h = gsecond(e, hi);
            xi = g2l <= 0.0 ? lo : (g2h >= 0.0 ? hi : mono_root(&m5, lo, hi, 0));
        }
        double br[3] = {lo, fmin(fmax(xi, lo), hi), hi};
        mono_ctx m = {e, 0, 0.0, 0.0, 0.0, 0};
        for (int i = 0; i < 2; i++) {
            double a = br[i], b = br[i + 1];
            if (!(b > a))
                continue;
            double fa = gprime(e, a), fb = gprime(e, b);
            if ((fa < 0.0) != (fb < 0.0) && fa != 0.0 && fb != 0.0)
                n = add_pt(xc, n, mono_root(&m, a, b, 0), lo, hi);
        }
    }
    /* sort (n <= 3) */
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && xc[j - 1] > xc[j]; j--) {
            double t = xc[j];
            xc[j] = xc[j - 1];
            xc[j - 1] = t;
        }
    return n;
}

/* g' at x if g is concave on [x, inf) and decreasing at x, else 0:
 * g'' is decreasing for flat, peaked and power with beta >= 0 (g''' < 0);
 * for beta < 0, g''' is itself decreasing, so g'''(x) <= 0 suffices. */
static double concave_beyond(const bkp_expo *e, double x)
{
    double d[4];
    bkp_logw_derivs(e->s, x, 3, d);
    double sC = e->C + e->A4, A4 = e->A4;
    double g1 = d[1] + 2.0 * x * (e->C - A4 * (2.0 * x * x - 1.0)) + e->sm / x;
    double g2 = d[2] + 2.0 * sC - 12.0 * A4 * x * x - e->sm / (x * x);
    double g3 = d[3] - 24.0 * A4 * x + 2.0 * e->sm / (x * x * x);
    if (e->sm > 0.0) /* g''' need not decrease: no claim */
        return 0.0;
    if (!(g1 < 0.0) || !(g2 <= 0.0))
        return 0.0;
    if (e->s->kind == BK_SPECTRUM_POWER && e->s->beta < 0.0 && !(g3 <= 0.0))
        return 0.0;
    return g1;
}

/* X: a(x) <= -B for x >= X, a concave and decreasing there. */
static double xcap(const bkp_expo *e, double B)
{
    double sC = e->C + e->A4, A4 = e->A4;
    double r = (4.0 * B / sC) * (A4 / sC);
    double y = sC * (1.0 + sqrt(1.0 + r)) / (2.0 * A4);
    double X = sqrt(y) * (1.0 + 1e-12) + 1.0;
    return fmin(X, XMAX_ABS);
}

/* integer ranges of the segment [B_i, B_{i+1}): first..last */
static void seg_ints(double bl, double br, int is_last, double M, double *f, double *l)
{
    *f = ceil(bl);
    *l = is_last ? floor(br) : ceil(br) - 1.0;
    if (*l > M)
        *l = M;
}

static void push_range(double *a, double *b, int *n, int max, double lo, double hi)
{
    if (!(hi >= lo))
        return;
    if (*n > 0 && lo <= b[*n - 1] + 1.0) {
        if (hi > b[*n - 1])
            b[*n - 1] = hi;
        return;
    }
    if (*n < max) {
        a[*n] = lo;
        b[*n] = hi;
        (*n)++;
    } else if (hi > b[*n - 1]) {
        b[*n - 1] = hi; /* cannot happen for <= 4 segments; stay safe */
    }
}

static void complement(const bkp_expo *e, bkp_window *W);

/* Records a dropped piece lo..hi (largest term e^g, tail slope) if room. */
static void push_dropped(bkp_window *W, double lo, double hi, double slope, double g)
{
    if (W->nds < 6) {
        W->ds_lo[W->nds] = lo;
        W->ds_hi[W->nds] = hi;
        W->ds_slope[W->nds] = slope;
        W->ds_g[W->nds++] = g;
    }
}

/* Breakpoints of g on [1, X] (1, the critical points, X) into br, g there
 * into gb; the critical points and the largest g are kept in W.  Returns
 * their number. */
static int breakpoints(const bkp_expo *e, double X, bkp_window *W, double br[6], double gb[6])
{
    double xc[4];
    int nc = X > 1.0 ? bkp_critical_points(e, 1.0, X, xc) : 0;
    W->ncrit = nc;
    for (int i = 0; i < nc; i++)
        W->crit[i] = xc[i];
    int nb = 0;
    br[nb++] = 1.0;
    for (int i = 0; i < nc; i++)
        br[nb++] = xc[i];
    if (X > 1.0)
        br[nb++] = X;
    for (int i = 0; i < nb; i++) {
        gb[i] = gval(e, br[i]);
        if (gb[i] > W->gmax)
            W->gmax = gb[i];
    }
    return nb;
}

/* An increasing segment f..l: drop its low end below the level lvl;
 * returns the first kept mode (l + 1 if all are dropped). */
static double keep_rising(const bkp_expo *e, bkp_window *W, double f, double l, double lvl)
{
    mono_ctx m = {.e = e, .kind = 2, .level = lvl, .p = f};
    double kf;
    double Hr = gval(e, l) + log(l - f + 1.0);
    if (Hr <= lvl) {
        kf = l + 1.0; /* all dropped */
    } else if (gval(e, f) > lvl) {
        kf = f;
    } else {
        /* modes n <= xe go: at most xe - f + 1 of them, each <= e^g(xe) */
        double xe = mono_root(&m, f, l, 0); /* H(xe) <= lvl */
        kf = fmax(f, floor(xe) + 1.0);
    }
    if (kf > f) {
        double ge = gval(e, fmin(kf - 1.0, l));
        W->out_bound += fmin(exp(lvl), exp(ge) * (kf - f));
        push_dropped(W, f, kf - 1.0, 0.0, ge);
    }
    return kf;
}

/* A decreasing segment f..l: drop its high end below the level lvl;
 * returns the last kept mode (f - 1 if all are dropped). */
static double keep_falling(const bkp_expo *e, bkp_window *W, double f, double l, double lvl)
{
    const bkp_spec *s = e->s;
    mono_ctx m = {.e = e, .kind = 3, .level = lvl, .p = l};
    double kl;
    double Hf = gval(e, f) + log(l - f + 1.0);
    if (Hf <= lvl) {
        kl = f - 1.0;
    } else if (gval(e, l) > lvl) {
        kl = l;
    } else {
        /* modes n >= xe go */
        double xe = mono_root(&m, f, l, 1); /* H(xe) <= lvl */
        kl = fmin(l, ceil(xe) - 1.0);
        if (s->kind == BK_SPECTRUM_POWER && s->beta > 5.0 && kl < l && e->sm == 0.0) {
            /* the n^4 moment (phi's numerator) of a slowly decaying power
             * law: keep modes until its closed-form tail, relative to the
             * n^4 term at the segment's start, is below e^-T */
            mono_ctx m4 = {e, 4, lvl + gval(e, f) + 4.0 * log(f), 0.0, 0.0, 0};
            m4.wt = sqrt(0.5 * (e->C + e->A4) / e->A4); /* maximum of a */
            if (mono_fn(kl + 1.0, &m4) > 0.0) {
                if (mono_fn(l, &m4) > 0.0) {
                    kl = l; /* the whole segment */
                } else {
                    double x4 = mono_root(&m4, kl + 1.0, l, 1);
                    kl = fmin(l, fmax(kl, ceil(x4) - 1.0));
                }
            }
        }
    }
    if (kl < l) {
        double ge = gval(e, fmax(kl + 1.0, f));
        W->out_bound += fmin(exp(lvl), exp(ge) * (l - kl));
        push_dropped(W, kl + 1.0, l, concave_beyond(e, fmax(kl + 1.0, f)), ge);
    }
    return kl;
}

/* The modes beyond X: a bound of their weight (W->beyond). */
static void beyond_cap(const bkp_expo *e, bkp_window *W, double X)
{
    const bkp_spec *s = e->s;
    double M = s->M;
    double aX = bkp_a(e, X), dX = 2.0 * X * (e->C - e->A4 * (2.0 * X * X - 1.0));
    /* largest weight beyond X: power laws are monotone, a Gaussian peaks at n0 */
    double lsup = fmax(bkp_logw(s, X), bkp_logw(s, M));
    if (s->kind == BK_SPECTRUM_PEAKED)
        lsup = bkp_logw(s, fmin(fmax(s->n0, X), M));
    lsup -= s->log_s0;
    W->beyond = exp(fmin(lsup, 0.0) + aX) * (1.0 + 1.0 / fabs(dX));
    W->out_bound += W->beyond;
}

void bkp_window_find(const bkp_expo *e, double T, bkp_window *W)
{
    double M = e->s->M;
    double X = fmin(M, xcap(e, T + 60.0));
    W->xcap = X;
    W->nr = 0;
    W->nd = 0;
    W->out_bound = 0.0;
    W->nds = 0;
    W->beyond = 0.0;
    W->gmax = -INFINITY;
    W->amax = 0.0;
    double br[6], gb[6];
    int nb = breakpoints(e, X, W, br, gb);
    if (nb == 1) {
        /* X <= 1: only mode 1 is alive */
        push_range(W->a, W->b, &W->nr, BKP_MAX_RANGES, 1.0, 1.0);
    }
    double lvl = -T;
    for (int i = 0; i + 1 < nb; i++) {
        double f, l;
        seg_ints(br[i], br[i + 1], i + 2 == nb, M, &f, &l);
        if (l < f)
            continue;
        double kf = f, kl = l; /* kept integers */
        if (gb[i + 1] >= gb[i])
            kf = keep_rising(e, W, f, l, lvl);
        else
            kl = keep_falling(e, W, f, l, lvl);
        if (kf <= kl)
            push_range(W->a, W->b, &W->nr, BKP_MAX_RANGES, kf, kl);
    }
    if (W->nr == 0) /* cannot happen at the upper bracket; keep mode 1 */
        push_range(W->a, W->b, &W->nr, BKP_MAX_RANGES, 1.0, 1.0);
    if (X < M)
        beyond_cap(e, W, X);
    complement(e, W);
}

/* discarded ranges (the complement of the kept ones in [1, M]) and max |a| */
static void complement(const bkp_expo *e, bkp_window *W)
{
    double M = e->s->M;
    W->nd = 0;
    W->amax = 0.0;
    double prev = 0.0;
    for (int i = 0; i < W->nr; i++) {
        if (W->a[i] > prev + 1.0 && W->nd < BKP_MAX_RANGES + 2) {
            W->da[W->nd] = prev + 1.0;
            W->db[W->nd] = W->a[i] - 1.0;
            W->nd++;
        }
        prev = W->b[i];
    }
    if (prev < M && W->nd < BKP_MAX_RANGES + 2) {
        W->da[W->nd] = prev + 1.0;
        W->db[W->nd] = M;
        W->nd++;
    }
    /* max |a| over the kept ranges: ends and the maximum of a */
    double sC = e->C + e->A4, xa = sqrt(0.5 * sC / e->A4);
    for (int i = 0; i < W->nr; i++) {
        W->amax = fmax(W->amax, fabs(bkp_a(e, W->a[i])));
        W->amax = fmax(W->amax, fabs(bkp_a(e, W->b[i])));
        if (xa > W->a[i] && xa < W->b[i])
            W->amax = fmax(W->amax, fabs(bkp_a(e, xa)));
    }
}

void bkp_window_union(const bkp_expo *e, bkp_window *W, const bkp_window *W2)
{
    double a[2 * BKP_MAX_RANGES], b[2 * BKP_MAX_RANGES];
    int n = 0, i = 0, j = 0;
    /* merge the two sorted lists */
    while (i < W->nr || j < W2->nr) {
        int takeW = j >= W2->nr || (i < W->nr && W->a[i] <= W2->a[j]);
        double lo = takeW ? W->a[i] : W2->a[j], hi = takeW ? W->b[i] : W2->b[j];
        if (takeW)
            i++;
        else
            j++;
        if (n > 0 && lo <= b[n - 1] + 1.0) {
            b[n - 1] = fmax(b[n - 1], hi);
        } else {
            a[n] = lo;
            b[n] = hi;
            n++;
        }
    }
    if (n > BKP_MAX_RANGES) { /* join the closest (cannot happen: <= 4 + 4 pieces) */
        b[BKP_MAX_RANGES - 1] = b[n - 1];
        n = BKP_MAX_RANGES;
    }
    W->nr = n;
    for (int k = 0; k < n; k++) {
        W->a[k] = a[k];
        W->b[k] = b[k];
    }
    complement(e, W);
}

int bkp_superlevel(const bkp_expo *e, double level, double *a, double *b, int maxr)
{
    const bkp_spec *s = e->s;
    double M = s->M;
    double X = fmin(M, xcap(e, fmax(-level, 0.0) + 60.0));
    double xc[4];
    int nc = X > 1.0 ? bkp_critical_points(e, 1.0, X, xc) : 0;
    double br[6];
    int nb = 0, nr = 0;
    br[nb++] = 1.0;
    for (int i = 0; i < nc; i++)
        br[nb++] = xc[i];
    if (X > 1.0)
        br[nb++] = X;
    if (nb == 1) {
        if (gval(e, 1.0) >= level)
            push_range(a, b, &nr, maxr, 1.0, 1.0);
        return nr;
    }
    for (int i = 0; i + 1 < nb; i++) {
        double f, l;
        seg_ints(br[i], br[i + 1], i + 2 == nb, M, &f, &l);
        if (l < f)
            continue;
        double gf = gval(e, f), gl = gval(e, l);
        mono_ctx m = {e, 1, level, 0.0, 0.0, 0};
        double kf = f, kl = l;
        if (gf >= level && gl >= level) {
            /* all */
        } else if (gf < level && gl < level) {
            /* monotone piece entirely below (its ends are its extremes) */
            continue;
        } else if (gf < level) {
            double xe = mono_root(&m, f, l, 1); /* g(xe) >= level */
            kf = ceil(xe);
            if (gval(e, kf) < level)
                kf += 1.0;
        } else {
            double xe = mono_root(&m, f, l, 0);
            kl = floor(xe);
            if (gval(e, kl) < level)
                kl -= 1.0;
        }
        if (kf <= kl)
            push_range(a, b, &nr, maxr, kf, kl);
    }
    return nr;
}
