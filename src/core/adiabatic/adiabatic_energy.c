/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic_energy.c — the energy integral of a symmetric free rod and its
 * tau-derivative (adiabatic.h, adiabatic_private.h).
 *
 * Half rod 0 <= x <= Xh = L/(2 ell), scaled: psi_xx = F(psi), psi(0) = 0,
 * psi_x(Xh) = 0, psi(Xh) = psi_m = psi_b - y.  With psi = psi_m - t^2,
 *     psi_x^2 = 2[H(psi) - H(psi_m)] = t^2 S(t)^2,   S^2 = 2g + t^2 W(t^2),
 *     g = F(psi_b) - F(psi_m) = y ddF > 0,            W(0) = F'(psi_m) = W0,
 * (W from bkp_adia_W, positive terms), the distance from the end is
 *     x(t) = int_t^T 2 dt'/S(t'),  T = sqrt(psi_m),
 * and t = tc sinh(sigma), tc^2 = 2g/W0, makes it int 2 R/S dsigma with
 * R = tc cosh(sigma) = sqrt(t^2 + tc^2): the square root of the turning point
 * and the logarithm of a far midpoint (g -> 0) both disappear; the integrand
 * tends to 2/sqrt(W0) where t << 1.  The panels (chebpanel.h) are built in
 * u = sigma_T - sigma, which is 0 at the end: their running integral from
 * u = 0 is x itself, and near the end, where the profile varies, u carries no
 * rounding of the large sigma_T (~ 320 when the ends are far apart), so
 *     t = T e^-u expm1(-2v)/expm1(-2 sigma_T),  R = T e^-u (1 + e^-2v)/(-expm1(-2 sigma_T)),
 * v = sigma_T - u, are accurate where it matters.
 *
 * Midpoint: A0(y) = x(t = 0) = Xh, a root in w = ln(y/psi_m) (y and psi_m
 * both without cancellation), by safeguarded secant steps on ln A0 - ln Xh.
 * If even y = 1e-280 psi_b gives A0 < Xh, the two ends are independent to
 * double precision ("plateau"): psi = psi_b for A0 <= x <= Xh.
 *
 * Tension (unscaled: phi = dPhi/dtau at fixed s, Phi_m(tau) free, L fixed).
 * With Phi = Phi_m - t_u^2 and s(t_u; Phi_m, tau) the quadrature above,
 *     phi = Phi_m' - Phi_s [X_m Phi_m' + X_tau],  X_m = ds/dPhi_m|_t, X_tau = ds/dtau|_t,
 * and Phi_m' from ds(0)/dtau = 0.  In the scaled variables (v = sqrt(tau) phi):
 *     v = p (1 - t S X_m(t)) + t S C(t),        p = C(0) / X_m(0)  (= v at L/2),
 *     X_m(t) = 1/(S_T T) + B(t),   B = int_t^T (2 W0 - t^2 W_Phi)/S^3 dt,
 *     C(t) = int_t^T (-2 G(psi_m) + t^2 W[G](t^2))/S^3 dt,
 * G = (tau/eps_s) dI/dtau|_Phi = sum Cd_k psi^k, all Cd_k = -(k+1)(k+2) C_{k+2}/2 < 0.
 * Nothing is referred to the bulk or to the similarity scaling, so no large
 * terms cancel: not when the ends are far apart (B, C ~ 1/y but their ratio
 * is computed as such), and not when the tension has decayed far below
 * Phi/tau (terminal relaxation), where every term is small by itself.  B and
 * C grow by up to 280 orders of magnitude towards the midpoint: their parts
 * 2 W0/S0^3 and -2 G(psi_m)/S0^3, S0^2 = W0 R^2, are integrated in closed
 * form, int_t^T dt'/S0^3 = sinh(u)/(W0^(3/2) R_T R), and panels take only the
 * bounded remainders, with S0^2 - S^2 = t^4 Wd1 from a positive series.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "adiabatic_private.h"

#define W_LO (-645.0) /* y/psi_b ~ 1e-280 */
#define W_HI 690.0

typedef struct {
    const bkp_adia_half *h;
    int which; /* 0: x, 1: B remainder, 2: C remainder, 3: area */
    size_t n;
    int bad;
} ictx;

/* The point u: t, R = sqrt(t^2 + tc^2), S and the energy sums.  b = S/R,
 * th = t/R = tanh(v) and sech = tc/R are O(1) for every tc (~ 1e-140 when the
 * ends are far apart): the integrands are written in them, so no product of
 * small numbers underflows. */
typedef struct {
    double t, R, S, b, th, W, WPhi, Wdot, Wd1;
} pt_t;

static void at(const bkp_adia_half *h, double u, int want, pt_t *p)
{
    double v = h->sigT - u;
    if (v < 0.0)
        v = 0.0;
    double e2v = exp(-2.0 * v), em = -expm1(-2.0 * v);
    double eu = exp(-u) / h->den;
    double t = h->T * eu * em, R = h->T * eu * (1.0 + e2v);
    if (u <= 0.0)
        t = h->T;
    double th = em / (1.0 + e2v), sech = 2.0 * exp(-v) / (1.0 + e2v);
    double d = t * t;
    double r = (h->psi_m - d) / h->psi_m;
    if (r < 0.0)
        r = 0.0;
    p->WPhi = p->Wdot = p->Wd1 = 0.0;
    bkp_adia_W(h->m, h->psi_m, r, &p->W, want ? &p->WPhi : NULL, want ? &p->Wdot : NULL);
    if (want)
        p->Wd1 = bkp_adia_Wd1(h->m, h->psi_m, r);
    p->t = t;
    p->R = R;
    p->th = th;
    p->b = sqrt(h->Wsub * sech * sech + th * th * p->W);
    p->S = R * p->b;
}

/* R (1/S^3 - 1/S0^3) with S0^2 = Wsub R^2 = S^2 + t^2 (dW + t^2 Wd1), without
 * cancellation:  = th^2 (dW/R^2 + th^2 Wd1) (a^2 + a b + b^2) / (a^3 b^3 (a + b)),
 * a = sqrt(Wsub), b = S/R (dW = 0 unless W0 is so small that tc would exceed
 * 1e6 T: then the substitution uses Wsub, a change of variables only) */
static double dinv3(const bkp_adia_half *h, const pt_t *p)
{
    double a = sqrt(h->Wsub), b = p->b, t2 = p->th * p->th;
    double dd = h->dW / (p->R * p->R) + t2 * p->Wd1;
    return t2 * dd * (a * a + a * b + b * b) / (a * a * a * b * b * b * (a + b));
}

/* int_t^T dt'/S0^3 = sinh(u) / (Wsub^(3/2) R_T R) */
static double model3(const bkp_adia_half *h, double u, double R)
{
    return sinh(u) / (h->Wsub * sqrt(h->Wsub) * h->RT * R);
}

static double integrand(double u, void *p)
{
    ictx *c = p;
    const bkp_adia_half *h = c->h;
    c->n++;
    pt_t q;
    at(h, u, c->which == 1 || c->which == 2, &q);
    if (!(q.b > 0.0)) {
        c->bad = 1;
        return 0.0;
    }
    /* dt = R du; R/S = 1/b, t^2 R/S^3 = th^2/b^3 */
    double b3 = q.b * q.b * q.b, th2 = q.th * q.th;
    switch (c->which) {
    case 0: return 2.0 / q.b;
    case 1: return 2.0 * h->W0 * dinv3(h, &q) - th2 * q.WPhi / b3;
    case 2: return -2.0 * h->Gm * dinv3(h, &q) + th2 * q.Wdot / b3;
    default: return q.t * q.t * 2.0 / q.b;
    }
}

static enum bk_status build(bkp_adia_half *h, bkp_panels *P, int which, double abstol,
                            bk_error *err)
{
    ictx c = {h, which, 0, 0};
    bkp_panels_free(P);
    enum bk_status st = bkp_panels_build(P, integrand, &c, 0.0, h->sigT, NULL, 0, abstol, NULL);
    h->evals += c.n;
    if (c.bad)
        st = BK_ERANGE;
    if (st == BK_ENOMEM)
        return bk_error_set(err, st, "", "out of memory");
    if (st == BK_ERANGE)
        return bk_error_set(err, st, "tau",
                            "the energy integrand is not finite (psi_m = %g, y = %g)", h->psi_m,
                            h->y);
    if (st != BK_OK)
        return bk_error_set(err, BK_ETOL, "tol",
                            "the energy-integral quadrature could not reach its tolerance "
                            "(%.3g reached, %.3g asked); ask a larger tol",
                            P->err, abstol);
    return BK_OK;
}

/* midpoint quantities for a given w = ln(y/psi_m) */
static void set_mid(bkp_adia_half *h, double w)
{
    const bkp_adia_model *m = h->m;
    double pb = m->psi_b;
    h->w = w;
    if (w < 0.0) {
        double e = exp(w);
        h->y = pb * e / (1.0 + e);
        h->psi_m = pb / (1.0 + e);
    } else {
        double e = exp(-w);
        h->y = pb / (1.0 + e);
        h->psi_m = pb * e / (1.0 + e);
    }
    h->g = h->y * bkp_adia_dd(m, pb, h->psi_m);
    bkp_adia_F(m, h->psi_m, NULL, &h->W0, NULL, NULL);
    h->T = sqrt(h->psi_m);
    /* nearly tension-free release (W0 psi_m << g): cap tc at 1e6 T */
    h->Wsub = fmax(h->W0, 2.0 * h->g / (1e12 * h->psi_m));
    h->dW = h->Wsub - h->W0;
    h->tc = sqrt(2.0 * h->g / h->Wsub);
    h->sigT = asinh(h->T / h->tc);
    h->den = -expm1(-2.0 * h->sigT);
    h->RT = sqrt(h->T * h->T + h->tc * h->tc);
    double WT;
    bkp_adia_W(m, h->psi_m, 0.0, &WT, NULL, NULL);
    h->ST = sqrt(2.0 * h->g + h->psi_m * WT);
}

static double xtol_of(const bkp_adia_half *h)
{
    /* |dpsi| <= psi_x(0) |dx| <= tol psi_m */
    return 0.02 * h->tol * h->psi_m / (h->T * h->ST);
}

/* A0(w): builds PA and the running error sums of x */
static enum bk_status eval_A(bkp_adia_half *h, double w, double *A, bk_error *err)
{
    set_mid(h, w);
    enum bk_status st = build(h, &h->PA, 0, xtol_of(h), err);
    h->haveA = st == BK_OK;
    const bkp_panels *P = &h->PA;
    h->cumE[0] = 0.0;
    for (int i = 0; i < P->n; i++) {
        double wi = P->x[i + 1] - P->x[i];
        /* as chebpanel's estimate: the fit tail integrates to ~ tail/(n-2) */
        h->cumE[i + 1] = h->cumE[i] + wi * P->ftail[i] / (BKP_CHEB_ORDER - 2.0) +
                         4.0 * DBL_EPSILON * fabs(P->cum[i + 1]);
    }
    *A = P->n > 0 ? P->cum[P->n] : 0.0;
    return st;
}

void bkp_adia_half_free(bkp_adia_half *h)
{
    bkp_panels_free(&h->PA);
    bkp_panels_free(&h->PB);
    bkp_panels_free(&h->PC);
    bkp_panels_free(&h->PD);
    h->haveA = h->haveB = h->haveC = h->haveD = 0;
}

/* Terminal limit: if F and G are constant over [0, psi_m] of the parabola
 * psi_m = |F(0)| Xh^2/2 to double precision (every live mode has relaxed:
 * F'(psi) underflows), the tension-free release Phi'' = zeta I(0, tau) is
 * exact and the energy substitution (tc^2 = 2g/F' -> inf) is not needed.
 * Returns 1 (and fills h) when it holds. */
static int solve_parabolic(bkp_adia_half *h)
{
    const bkp_adia_model *m = h->m;
    double Xh = h->Xh;
    double c0 = fabs(m->C[0]), pm = 0.5 * c0 * Xh * Xh;
    if (!(isfinite(pm) && pm < 0.5 * m->psi_b))
        return 0;
    double F1, G0 = bkp_adia_G(m, 0.0), Gm = bkp_adia_G(m, pm), Fm;
    bkp_adia_F(m, pm, &Fm, &F1, NULL, NULL);
    double rel = fmax(F1 * pm / c0, fabs(Gm - G0) / fabs(G0));
    if (!(rel <= 1e-17 && fabs(Fm + c0) <= 1e-17 * c0))
        return 0;
    h->parabolic = 1;
    h->par_err = rel + 4.0 * DBL_EPSILON;
    h->psi_m = pm;
    h->y = m->psi_b - pm;
    h->T = sqrt(pm);
    h->ST = c0 * Xh / h->T;
    h->g = c0;
    h->W0 = F1;
    h->Wsub = F1;
    h->dW = 0.0;
    h->A0 = Xh;
    h->A0_err = 0.0;
    h->y_err = 4.0 * DBL_EPSILON * pm;
    h->Gm = G0;
    h->PA.err = h->PB.err = h->PC.err = h->PD.err = 0.0;
    return 1;
}

/* The root in w of f(w) = ln(A0(w)/Xh) (decreasing): its bracket [a, b]
 * with f(a) > 0 > f(b), the previous point (wp, fp) and the next wc. */
typedef struct {
    double a, fa, b, fb;
    double wp, fp, wc;
} mid_root;

/* The bracket from W_LO (f(W_LO) = ln(A_lo/Xh) > 0) and w = 0, and an
 * asymptotic guess for the second point: separated ends, y ~ e^(-k dx); or
 * overlapping, psi_m ~ Xh^2 (the parabola of a tension-free release).
 * *A0 = A0(0). */
static enum bk_status mid_bracket(bkp_adia_half *h, double A_lo, mid_root *R, double *A0,
                                  bk_error *err)
{
    const bkp_adia_model *m = h->m;
    double Xh = h->Xh;
    R->a = W_LO;
    R->fa = log(A_lo / Xh);
    R->b = W_HI;
    R->fb = -INFINITY;
    double w0 = 0.0;
    enum bk_status st = eval_A(h, w0, A0, err);
    if (st != BK_OK)
        return st;
    double f0 = log(*A0 / Xh);
    if (f0 > 0.0) {
        R->a = w0;
        R->fa = f0;
    } else {
        R->b = w0;
        R->fb = f0;
    }
    double w1;
    if (Xh > *A0) {
        double k = sqrt(m->dF_b), dx = Xh - *A0;
        w1 = -k * dx - log(2.0 - exp(-k * dx));
    } else {
        double r = Xh / *A0;
        double pm = 0.5 * m->psi_b * r * r;
        w1 = log((m->psi_b - pm) / pm);
    }
    if (!(w1 > R->a && w1 < R->b))
        w1 = 0.5 * (R->a + R->b);
    R->wp = w0;
    R->fp = f0;
    R->wc = w1;
    return BK_OK;
}

/* Secant from the last two points, safeguarded into (a, b) (regula falsi,
 * then bisection), at most 80 steps; *A1 and *slope at the last point. */
static enum bk_status mid_secant(bkp_adia_half *h, mid_root *R, double *A1, double *slope,
                                 bk_error *err)
{
    double Xh = h->Xh, fc = 0.0;
    enum bk_status st;
    int it;
    for (it = 0; it < 80; it++) {
        double wc = R->wc;
        if ((st = eval_A(h, wc, A1, err)) != BK_OK)
            return st;
        fc = log(*A1 / Xh);
        if (wc != R->wp)
            *slope = (fc - R->fp) / (wc - R->wp);
        if (fc == 0.0)
            break;
        if (fc > 0.0) {
            R->a = wc;
            R->fa = fc;
        } else {
            R->b = wc;
            R->fb = fc;
        }
        double wn = *slope != 0.0 ? wc - fc / *slope : NAN;
        if (!(wn > R->a && wn < R->b) || !isfinite(wn)) {
            if (isfinite(R->fb) && isfinite(R->fa))
                wn = R->a - R->fa * (R->b - R->a) / (R->fb - R->fa); /* regula falsi */
            if (!(wn > R->a && wn < R->b))
                wn = 0.5 * (R->a + R->b);
        }
        double step = fabs(wn - wc);
        R->wp = wc;
        R->fp = fc;
        if (step <= 1e-14 * fmax(1.0, fabs(wc)) || fabs(fc) <= 4.0 * DBL_EPSILON)
            break;
        R->wc = wn;
    }
    if (it >= 80)
        return bk_error_set(err, BK_EMAXITER, "L",
                            "the midpoint of the rod (s(Phi_m) = L/2) did not converge");
    return BK_OK;
}

enum bk_status bkp_adia_half_solve(bkp_adia_half *h, const bkp_adia_model *m, double Xh,
                                   double tol, bk_error *err)
{
    bkp_adia_half_free(h);
    h->m = m;
    h->Xh = Xh;
    h->tol = tol;
    h->evals = 0;
    h->plateau = 0;
    h->pp = h->pp_err = 0.0;
    h->parabolic = 0;
    if (solve_parabolic(h))
        return BK_OK;
    enum bk_status st;
    double A_lo;
    if ((st = eval_A(h, W_LO, &A_lo, err)) != BK_OK)
        return st;
    if (!(Xh < A_lo)) {
        /* the ends do not reach each other: semi-infinite to double precision */
        h->plateau = 1;
        h->A0 = A_lo;
        h->A0_err = h->PA.err;
        h->y_err = h->y;
        return BK_OK;
    }
    mid_root R;
    double A1, slope = 0.0;
    if ((st = mid_bracket(h, A_lo, &R, &A1, err)) != BK_OK ||
        (st = mid_secant(h, &R, &A1, &slope, err)) != BK_OK)
        return st;
    h->A0 = A1;
    /* error of y: the residual and the panel error through dA0/dy */
    double dAdw = fabs(slope) * Xh;
    double dydw = h->y * h->psi_m / m->psi_b;
    h->A0_err = fabs(A1 - Xh) + h->PA.err;
    h->y_err = h->A0_err / fmax(dAdw, 1e-300) * dydw + 4.0 * DBL_EPSILON * fmin(h->y, h->psi_m);
    return BK_OK;
}

enum bk_status bkp_adia_half_tension(bkp_adia_half *h, bk_error *err)
{
    const bkp_adia_model *m = h->m;
    if (h->haveB && h->haveC)
        return BK_OK;
    if (h->parabolic) {
        /* v = |G(0)| (Xh x - x^2/2): p = |G(0)| Xh^2/2 */
        h->pp = 0.5 * fabs(h->Gm) * h->Xh * h->Xh;
        h->pp_err = h->pp * (h->par_err + m->c_relerr);
        h->haveB = h->haveC = 1;
        return BK_OK;
    }
    h->Gm = bkp_adia_G(m, h->psi_m);
    enum bk_status st;
    /* the remainders are O(1); scale them by their closed-form parts at the end */
    double sw = sqrt(h->Wsub), T2 = h->T * h->T;
    double Bs = 2.0 / (sw * fmax(T2, 1e-300)) + 1.0 / (sw * h->psi_m);
    if ((st = build(h, &h->PB, 1, 0.02 * h->tol * Bs, err)) != BK_OK)
        return st;
    h->haveB = 1;
    double Cs = fabs(h->Gm) / h->Wsub * Bs + 1e-300;
    if ((st = build(h, &h->PC, 2, 0.02 * h->tol * Cs, err)) != BK_OK)
        return st;
    h->haveC = 1;
    double M0 = model3(h, h->sigT, h->tc);
    h->Btot = 2.0 * h->W0 * M0 + h->PB.cum[h->PB.n];
    h->Ctot = -2.0 * h->Gm * M0 + h->PC.cum[h->PC.n];
    double Xm0 = 1.0 / (h->ST * h->T) + h->Btot;
    h->pp = h->Ctot / Xm0;
    h->pp_err = fabs(h->pp) * (h->PC.err / fabs(h->Ctot) + h->PB.err / Xm0 + 8.0 * DBL_EPSILON +
                               2.0 * m->c_relerr);
    if (!isfinite(h->pp))
        return bk_error_set(err, BK_ERANGE, "tau", "dPhi_m/dtau is not finite");
    return BK_OK;
}

enum bk_status bkp_adia_half_area(bkp_adia_half *h, bk_error *err)
{
    if (h->haveD)
        return BK_OK;
    if (h->parabolic) {
        double c0 = fabs(h->m->C[0]), X3 = h->Xh * h->Xh * h->Xh;
        h->Dtot = h->y * h->Xh + c0 * X3 / 6.0;
        h->area = c0 * X3 / 3.0;
        h->area_err = (h->par_err + 4.0 * DBL_EPSILON + h->m->c_relerr) * h->area;
        h->haveD = 1;
        return BK_OK;
    }
    enum bk_status st = build(h, &h->PD, 3, 0.01 * h->tol * h->psi_m * h->A0, err);
    if (st != BK_OK)
        return st;
    h->haveD = 1;
    double It2 = h->PD.cum[h->PD.n]; /* int_0^A0 t^2 dx = int (psi_m - psi) dx */
    h->Dtot = h->y * h->A0 + It2;
    /* int psi dx = psi_m A0 - int t^2 dx (+ the bulk plateau): at most a factor
     * 3 cancels (the parabola), not psi_b Xh - D when psi_m << psi_b */
    h->area = h->psi_m * h->A0 - It2 + (h->plateau ? h->m->psi_b * (h->Xh - h->A0) : 0.0);
    h->area_err = h->PD.err + h->y_err * h->A0 + 4.0 * DBL_EPSILON * h->psi_m * h->A0 +
                  (h->plateau ? h->m->psi_b_err * (h->Xh - h->A0) : 0.0) + h->psi_m * h->A0_err;
    return BK_OK;
}

/* u with x(u) = int_0^u a = x (0 <= x <= A0), safeguarded Newton */
static double find_u(const bkp_adia_half *h, double x, double *res)
{
    *res = 0.0;
    if (x <= 0.0)
        return 0.0;
    if (x >= h->A0)
        return h->sigT;
    double lo = 0.0, hi = h->sigT;
    double s = x * sqrt(h->Wsub) / 2.0;
    if (!(s > lo && s < hi))
        s = 0.5 * (lo + hi);
    double best = s, fbest = INFINITY;
    for (int it = 0; it < 100; it++) {
        double f = bkp_panels_integral(&h->PA, s) - x;
        if (fabs(f) < fbest) {
            best = s;
            fbest = fabs(f);
        }
        if (f == 0.0)
            break;
        if (f > 0.0)
            hi = s;
        else
            lo = s;
        double d = bkp_panels_f(&h->PA, s);
        double step = d > 0.0 ? f / d : INFINITY;
        if (fabs(step) <= 4.0 * DBL_EPSILON * fmax(1e-3, s))
            break;
        double sn = s - step;
        if (!(sn > lo && sn < hi))
            sn = 0.5 * (lo + hi);
        if (!(hi - lo > 4.0 * DBL_EPSILON * fmax(1e-3, s)))
            break;
        s = sn;
    }
    *res = fbest;
    return best;
}

void bkp_adia_half_eval(const bkp_adia_half *h, double x, double *psi, double *psi_x, double *v,
                        double *psi_err, double *v_err)
{
    const bkp_adia_model *m = h->m;
    double eps4 = 4.0 * DBL_EPSILON;
    if (h->plateau && x >= h->A0) {
        *psi = m->psi_b;
        *psi_x = 0.0;
        if (v)
            *v = m->v_b;
        *psi_err = h->y + m->psi_b_err + eps4 * m->psi_b;
        if (v_err)
            *v_err = (eps4 + 2.0 * m->c_relerr + 2.0 * m->psi_b_err / m->psi_b) * fabs(m->v_b);
        return;
    }
    if (h->parabolic) {
        double c0 = fabs(m->C[0]), q = h->Xh * x - 0.5 * x * x;
        *psi = c0 * q;
        *psi_x = c0 * (h->Xh - x);
        *psi_err = (h->par_err + eps4 + m->c_relerr) * c0 * q;
        if (v) {
            *v = fabs(h->Gm) * q;
            *v_err = (h->par_err + eps4 + m->c_relerr) * fabs(h->Gm) * q;
        }
        return;
    }
    if (x <= 0.0) {
        /* the free end: Phi = 0 and phi = 0 exactly (Eq. free-bc) */
        *psi = 0.0;
        *psi_x = h->T * h->ST;
        *psi_err = 4.0 * DBL_EPSILON * h->psi_m;
        if (v) {
            *v = 0.0;
            *v_err = 4.0 * DBL_EPSILON * fabs(h->pp);
        }
        return;
    }
    double res;
    double u = find_u(h, x, &res);
    pt_t q;
    at(h, u, 0, &q);
    double t = q.t, S = q.S;
    double p = (h->T - t) * (h->T + t);
    if (p < 0.0)
        p = 0.0;
    double px = t * S;
    /* the panels' error accumulates from the end up to u */
    int ip = bkp_panels_find(&h->PA, u);
    double dx = h->cumE[ip + 1] + res + (h->plateau ? 0.0 : fabs(h->A0 - h->Xh) * x / h->A0);
    *psi = p;
    *psi_x = px;
    /* psi_xx = F(psi) = -(psi_b - psi) ddF (relative accuracy near the bulk) */
    double F = -(h->y + t * t) * bkp_adia_dd(m, m->psi_b, p);
    *psi_err = px * dx + h->y_err + eps4 * h->psi_m + m->psi_b_err * p / m->psi_b;
    if (v == NULL)
        return;
    /* B(u), C(u): closed-form part plus the panels' running integral */
    double M3 = model3(h, u, q.R);
    double B = 2.0 * h->W0 * M3 + bkp_panels_integral(&h->PB, u);
    double C = -2.0 * h->Gm * M3 + bkp_panels_integral(&h->PC, u);
    double Xm = 1.0 / (h->ST * h->T) + B;
    double vv = h->pp * (1.0 - px * Xm) + px * C;
    *v = vv;
    /* error: the x error through v_x = -F (p Xm - C) + psi_x (C' - p B') with
     * B' = (2 W0 - t^2 W_Phi)/(2 S^2), C' likewise; the quadratures of B and C; p */
    double vx = fabs(F) * (fabs(h->pp * Xm) + fabs(C)) +
                (q.th / q.b) * (fabs(h->pp) * 2.0 * h->W0 + 2.0 * fabs(h->Gm)) / 2.0;
    *v_err = vx * dx + px * (h->PC.err + fabs(h->pp) * h->PB.err) +
             h->pp_err * fabs(1.0 - px * Xm) +
             eps4 * (fabs(h->pp) * (1.0 + fabs(px * Xm)) + fabs(px * C)) + m->c_relerr * fabs(vv);
}
