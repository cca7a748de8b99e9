/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic.c — the public adiabatic solver (adiabatic.h): bulk values, the
 * boundary-layer width lambda, the crossover time tau_f, the whole-rod
 * profile and the observables delta R_par and delta R_G_par. */
#include "buckle/adiabatic.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "adiabatic_private.h"
#include "regime.h"
#include "tolerance.h"

struct bk_adiabatic {
    bkp_adia_model m;
    bkp_adia_half h;
    int solved;
    bk_adiabatic_result res;
    int have_rg;
    bk_value rg;
};

const char *bk_lambda_def_name(enum bk_lambda_def def)
{
    switch (def) {
    case BK_LAMBDA_BETA: return "lambda-beta";
    case BK_LAMBDA_B_OF_T: return "b-of-t";
    case BK_LAMBDA_GENERAL: return "general";
    }
    return "?";
}

/* lambda of a built model, with its relative error */
void bkp_adia_lambda(const bkp_adia_model *m, double *lam, double *rel, enum bk_lambda_def *def)
{
    const bk_eps0 *sp = &m->sp;
    double lt = log(m->tau);
    double rb = m->psi_b_err / m->psi_b;
    if (sp->kind != BK_EPS0_TABLE && bkp_regime_of(sp->beta) == BK_REGIME_II) {
        *def = BK_LAMBDA_BETA;
        *lam = exp(-0.5 * log(m->zeta) + 0.5 * (sp->beta - 1.0) * log(sp->Lambda) +
                   0.125 * (3.0 - sp->beta) * lt);
        *rel = 8.0 * DBL_EPSILON * (1.0 + fabs(lt));
    } else if (sp->kind != BK_EPS0_TABLE && bkp_regime_of(sp->beta) == BK_REGIME_I &&
               m->eps_total_finite) {
        *def = BK_LAMBDA_B_OF_T;
        /* 2 (zeta eps0)^-1/2 (tau alpha_b)^1/4, alpha_b = psi_b^2/4 */
        *lam =
            2.0 * exp(-0.5 * log(m->zeta * m->eps_total) + 0.25 * lt + 0.5 * log(0.5 * m->psi_b));
        *rel = 0.5 * rb + 8.0 * DBL_EPSILON * (1.0 + fabs(lt)) + m->c_relerr;
    } else {
        *def = BK_LAMBDA_GENERAL;
        *lam = m->ell * sqrt(2.0 * m->psi_b / fabs(m->C[0]));
        *rel = 0.5 * rb + 0.5 * m->c_relerr + 8.0 * DBL_EPSILON * (1.0 + fabs(lt));
    }
}

static bkp_adia_model *model_new(void)
{
    return calloc(1, sizeof(bkp_adia_model));
}

static void model_delete(bkp_adia_model *m)
{
    if (m) {
        bkp_adia_model_free(m);
        free(m);
    }
}

enum bk_status bk_adiabatic_bulk(const bk_eps0 *sp, double L, double tau, double tol,
                                 bk_value *Phi_b, bk_value *phi_b, double *alpha_b, bk_error *err)
{
    bkp_adia_model *m = model_new();
    if (m == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    enum bk_status st = bkp_adia_model_build(m, sp, L, tau, tol, err);
    if (st == BK_OK) {
        double rel = m->psi_b_err / m->psi_b;
        if (rel > tol)
            st = bk_error_set(err, BK_ETOL, "tol",
                              "the bulk value is known to a relative %.3g only; ask tol >= %.3g",
                              rel, rel);
    }
    if (st == BK_OK) {
        if (Phi_b) {
            Phi_b->val = m->sqrt_tau * m->psi_b;
            Phi_b->err = m->sqrt_tau * m->psi_b_err;
        }
        if (phi_b) {
            phi_b->val = m->v_b / m->sqrt_tau;
            phi_b->err = fabs(m->v_b) *
                         (2.0 * m->c_relerr + 2.0 * m->psi_b_err / m->psi_b + 4.0 * DBL_EPSILON) /
                         m->sqrt_tau;
        }
        if (alpha_b)
            *alpha_b = 0.25 * m->psi_b * m->psi_b;
    }
    model_delete(m);
    return st;
}

enum bk_status bk_adiabatic_lambda(const bk_eps0 *sp, double L, double tau, double tol,
                                   bk_value *lambda, enum bk_lambda_def *def, bk_error *err)
{
    bkp_adia_model *m = model_new();
    if (m == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    enum bk_status st = bkp_adia_model_build(m, sp, L, tau, tol, err);
    if (st == BK_OK) {
        double lam, rel;
        enum bk_lambda_def d;
        bkp_adia_lambda(m, &lam, &rel, &d);
        lambda->val = lam;
        lambda->err = rel * lam;
        if (def)
            *def = d;
    }
    model_delete(m);
    return st;
}

/* ln lambda(theta) - ln L for the tau_f root */
typedef struct {
    bkp_adia_model *m;
    const bk_eps0 *sp;
    double L, tol;
    enum bk_status st;
    bk_error *err;
    double rel;
} tf_ctx;

static double tf_fn(double theta, void *p)
{
    tf_ctx *c = p;
    if (c->st != BK_OK)
        return GSL_NAN;
    c->st = bkp_adia_model_build(c->m, c->sp, c->L, exp(theta), c->tol, c->err);
    if (c->st != BK_OK)
        return GSL_NAN;
    double lam, rel;
    enum bk_lambda_def d;
    bkp_adia_lambda(c->m, &lam, &rel, &d);
    c->rel = rel;
    return log(lam) - log(c->L);
}

/* Eq. lambda-beta solved for tau: tau_f = (L zeta^1/2 Lambda^((1-beta)/2))^(8/(3-beta)) */
static enum bk_status tau_f_closed(const bk_eps0 *sp, double L, bk_value *tau_f, bk_error *err)
{
    double dl = 0.125 * (3.0 - sp->beta);
    double lt =
        (log(L) + 0.5 * log(bk_eps0_zeta(sp)) - 0.5 * (sp->beta - 1.0) * log(sp->Lambda)) / dl;
    if (!(lt >= log(1e-300) && lt <= log(1e300)))
        return bk_error_set(err, BK_ENOSOL, "L",
                            "lambda(tau) = L at tau = exp(%.6g), outside [1e-300, 1e300]", lt);
    tau_f->val = exp(lt);
    tau_f->err = tau_f->val * 8.0 * DBL_EPSILON * (1.0 + fabs(lt));
    return BK_OK;
}

/* The secant iteration on f(theta) = ln(lambda/L) in theta = ln tau: its
 * bracket [a, b] (infinite ends until a sign change), the last two points
 * and the steps taken. */
typedef struct {
    double a, b, th, f, thp, fp;
    int it;
} tf_iter;

/* secant in theta from tau = L^4 with the type I slope 1/4, bracketed and
 * clamped to [1e-300, 1e300], at most 100 steps */
static void tf_secant(tf_ctx *c, double L, tf_iter *I)
{
    double th0 = fmax(fmin(4.0 * log(L), 680.0), -680.0);
    double f0 = tf_fn(th0, c);
    I->a = -INFINITY;
    I->b = INFINITY;
    I->th = I->thp = th0;
    I->f = I->fp = f0;
    for (I->it = 0; I->it < 100 && c->st == BK_OK; I->it++) {
        double th = I->th, f = I->f;
        if (f < 0.0)
            I->a = th;
        else
            I->b = th;
        double tn;
        if (I->it == 0)
            tn = th - f / 0.25;
        else
            tn = th - f * (th - I->thp) / (f - I->fp);
        if (isfinite(I->a) && isfinite(I->b) && !(tn > I->a && tn < I->b))
            tn = 0.5 * (I->a + I->b);
        if (!isfinite(tn))
            tn = th - f / 0.25;
        tn = fmax(fmin(tn, log(1e300)), log(1e-300));
        double step = fabs(tn - th);
        I->thp = th;
        I->fp = f;
        I->th = tn;
        if (step <= 1e-13 * fmax(1.0, fabs(tn)))
            break;
        I->f = tf_fn(tn, c);
        if (c->st == BK_OK && fabs(I->f) <= 2.0 * DBL_EPSILON)
            break;
        if (isfinite(I->a) && isfinite(I->b) && I->b - I->a <= 1e-13 * fmax(1.0, fabs(tn)))
            break;
    }
}

enum bk_status bk_adiabatic_tau_f(const bk_eps0 *sp, double L, double tol, bk_value *tau_f,
                                  bk_error *err)
{
    enum bk_status st;
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if (!isfinite(L) || !(L > 0.0))
        return bk_error_set(err, BK_EINVAL, "L", "L must be a finite number > 0");
    if ((st = bk_eps0_check(sp, L, err)) != BK_OK)
        return st;
    if (sp->kind != BK_EPS0_TABLE && bkp_regime_of(sp->beta) == BK_REGIME_II)
        return tau_f_closed(sp, L, tau_f, err);
    bkp_adia_model *m = model_new();
    if (m == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    tf_ctx c = {m, sp, L, fmin(tol, 1e-10), BK_OK, err, 0.0};
    tf_iter I;
    tf_secant(&c, L, &I);
    double th = I.th, f = I.f, thp = I.thp, fp = I.fp;
    double slope = fp != f && thp != th ? fabs((f - fp) / (th - thp)) : 0.25;
    double rel = c.rel;
    model_delete(m);
    if (c.st != BK_OK)
        return c.st;
    if (I.it >= 100)
        return bk_error_set(err, BK_ENOSOL, "L",
                            "no crossover time tau_f with lambda(tau_f) = L was found");
    /* a clamp of the range is no root: without a sign change the secant has
     * only walked to the edge (lambda > L, or < L, at every tau) */
    if (!(isfinite(I.a) && isfinite(I.b)) && !(fabs(f) <= 1e-6))
        return bk_error_set(err, BK_ENOSOL, "L",
                            "lambda(tau) %s L at every tau in [1e-300, 1e300] (lambda/L = "
                            "%.3g at tau = %.3g): no crossover time tau_f exists",
                            f > 0.0 ? ">" : "<", exp(f), exp(th));
    tau_f->val = exp(th);
    tau_f->err = tau_f->val * (rel / fmax(slope, 1e-3) + 1e-13 * (1.0 + fabs(th)));
    if (tau_f->err > tol * tau_f->val)
        return bk_error_set(err, BK_ETOL, "tol", "tau_f is known to a relative %.3g only",
                            tau_f->err / tau_f->val);
    return BK_OK;
}

/* ---- whole rod ---------------------------------------------------------- */

bk_adiabatic *bk_adiabatic_alloc(void)
{
    return calloc(1, sizeof(bk_adiabatic));
}

void bk_adiabatic_free(bk_adiabatic *a)
{
    if (a == NULL)
        return;
    bkp_adia_half_free(&a->h);
    bkp_adia_model_free(&a->m);
    free(a);
}

/* the end's tail and deficit of a built model (Xh = inf) */
static enum bk_status end_profile(bk_adiabatic *a, bk_adiabatic_end *out, bk_error *err)
{
    const bkp_adia_model *m = &a->m;
    bkp_adia_half *h = &a->h;
    enum bk_status st = bkp_adia_half_solve(h, m, DBL_MAX, m->tol, err);
    if (st != BK_OK)
        return st;
    out->lnY = log(h->y) + out->k * h->A0;
    if ((st = bkp_adia_half_area(h, err)) != BK_OK)
        return st;
    out->D.val = h->Dtot;
    out->D.err = h->PD.err + 4.0 * DBL_EPSILON * h->Dtot;
    return BK_OK;
}

enum bk_status bk_adiabatic_end_solve(bk_adiabatic *a, const bk_eps0 *sp, double L, double tau,
                                      double tol, int with_end, bk_adiabatic_end *out,
                                      bk_error *err)
{
    if (a == NULL || out == NULL)
        return bk_error_set(err, BK_EINVAL, "", "no workspace or no output");
    a->solved = 0;
    a->have_rg = 0;
    memset(out, 0, sizeof *out);
    const bkp_adia_model *m = &a->m;
    enum bk_status st = bkp_adia_model_build(&a->m, sp, L, tau, tol, err);
    if (st != BK_OK)
        return st;
    out->psi_b = m->psi_b;
    out->v_b = m->v_b;
    out->dF_b = m->dF_b;
    out->k = sqrt(m->dF_b);
    out->ell = m->ell;
    double rel;
    bkp_adia_lambda(m, &out->lambda.val, &rel, &out->lambda_def);
    out->lambda.err = rel * out->lambda.val;
    out->lnY = -INFINITY;
    return with_end ? end_profile(a, out, err) : BK_OK;
}

enum bk_status bk_adiabatic_solve(bk_adiabatic *a, const bk_eps0 *sp, double L, double tau,
                                  double tol, bk_error *err)
{
    if (a == NULL)
        return bk_error_set(err, BK_EINVAL, "", "no workspace");
    a->solved = 0;
    a->have_rg = 0;
    if (!isfinite(L) || !(L > 0.0))
        return bk_error_set(err, BK_EINVAL, "L", "L must be a finite number > 0");
    enum bk_status st;
    bkp_adia_half_free(&a->h);
    bkp_adia_model *m = &a->m;
    if ((st = bkp_adia_model_build(m, sp, L, tau, tol, err)) != BK_OK)
        return st;
    double Xh = 0.5 * L / m->ell;
    if (!isfinite(Xh))
        Xh = DBL_MAX;
    if (!(Xh > 0.0))
        return bk_error_set(err, BK_ERANGE, "L",
                            "L/lambda = %g underflows: the rod is all end; ask a larger L or "
                            "an earlier tau",
                            Xh);
    bkp_adia_half *h = &a->h;
    if ((st = bkp_adia_half_solve(h, m, Xh, tol, err)) != BK_OK)
        return st;
    if ((st = bkp_adia_half_tension(h, err)) != BK_OK)
        return st;
    bk_adiabatic_result *r = &a->res;
    memset(r, 0, sizeof *r);
    r->tau = tau;
    r->L = L;
    r->tol = tol;
    double st_ = m->sqrt_tau;
    r->Phi_bulk.val = st_ * m->psi_b;
    r->Phi_bulk.err = st_ * m->psi_b_err;
    r->phi_bulk.val = m->v_b / st_;
    r->phi_bulk.err = fabs(m->v_b) *
                      (2.0 * m->c_relerr + 2.0 * m->psi_b_err / m->psi_b + 4.0 * DBL_EPSILON) /
                      st_;
    double pm, px, vm, pe, ve;
    bkp_adia_half_eval(h, Xh, &pm, &px, &vm, &pe, &ve);
    r->Phi_mid.val = st_ * pm;
    r->Phi_mid.err = st_ * pe;
    r->phi_mid.val = vm / st_;
    r->phi_mid.err = ve / st_;
    r->alpha_bulk = 0.25 * m->psi_b * m->psi_b;
    r->Q_bulk = sqrt(0.5 * m->psi_b) / sqrt(st_); /* sqrt(Phi_b/(2 tau)) */
    double lam, lrel;
    bkp_adia_lambda(m, &lam, &lrel, &r->lambda_def);
    r->lambda.val = lam;
    r->lambda.err = lrel * lam;
    r->lambda_over_L = lam / L;
    r->ell = m->ell;
    r->mid_deficit = h->y / m->psi_b;
    r->ends_independent = h->plateau;
    double px0 = h->T * h->ST;
    /* d psi_x(0)/dy = g / psi_x(0) */
    double epx0 = h->g / px0 * h->y_err + (4.0 * DBL_EPSILON + m->c_relerr) * px0;
    r->Phi_prime_0.val = st_ / m->ell * px0;
    r->Phi_prime_0.err = st_ / m->ell * epx0;
    double es = exp(m->ln_eps_s);
    r->delta_R.val = 2.0 * es * m->ell * px0;
    r->delta_R.err = 2.0 * es * m->ell * epx0 + 8.0 * DBL_EPSILON * r->delta_R.val;
    r->evals = h->evals;
    r->panels = h->PA.n;
    r->K = m->K;
    if (!isfinite(r->delta_R.val) || !isfinite(r->Phi_prime_0.val) || !isfinite(r->lambda.val))
        return bk_error_set(err, BK_ERANGE, "tau", "an observable overflows at tau = %g", tau);
    double scale_p = fmax(r->Phi_mid.val, DBL_MIN), scale_v = fmax(fabs(r->phi_mid.val), DBL_MIN);
    if (r->Phi_mid.err > tol * scale_p || r->phi_mid.err > tol * scale_v)
        return bk_error_set(err, BK_ETOL, "tol",
                            "the mid-rod values are known to a relative %.3g only; ask tol >= "
                            "%.3g",
                            fmax(r->Phi_mid.err / scale_p, r->phi_mid.err / scale_v),
                            fmax(r->Phi_mid.err / scale_p, r->phi_mid.err / scale_v));
    a->solved = 1;
    return BK_OK;
}

/* a solved rod and n >= 1 arc lengths in [0, L] */
static enum bk_status check_s(const bk_adiabatic *a, const double *s, size_t n, bk_error *err)
{
    if (a == NULL || !a->solved)
        return bk_error_set(err, BK_EINVAL, "", "solve first (bk_adiabatic_solve)");
    if (n == 0 || s == NULL)
        return bk_error_set(err, BK_EINVAL, "s", "at least one s is needed");
    double L = a->res.L;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(s[i]) || s[i] < 0.0 || s[i] > L)
            return bk_error_set(err, BK_EINVAL, "s",
                                "s must lie in [0, L] = [0, %g] (s[%zu] = %g)", L, i, s[i]);
    return BK_OK;
}

enum bk_status bk_adiabatic_profile(bk_adiabatic *a, const double *s, size_t n, double *Phi,
                                    double *phi, double *Phi_err, double *phi_err, bk_error *err)
{
    enum bk_status st = check_s(a, s, n, err);
    if (st != BK_OK)
        return st;
    double L = a->res.L;
    const bkp_adia_model *m = &a->m;
    double st_ = m->sqrt_tau, ell = m->ell;
    double worst_p = 0.0, worst_v = 0.0;
    int want_v = phi != NULL || phi_err != NULL;
    for (size_t i = 0; i < n; i++) {
        double sd = fmin(s[i], L - s[i]);
        double x = fmin(sd / ell, a->h.Xh);
        double p, px, v = 0.0, pe, ve = 0.0;
        bkp_adia_half_eval(&a->h, x, &p, &px, want_v ? &v : NULL, &pe, want_v ? &ve : NULL);
        /* the arc length itself is rounded: dpsi = psi_x dx */
        pe += px * 2.0 * DBL_EPSILON * x;
        if (Phi)
            Phi[i] = st_ * p;
        if (Phi_err)
            Phi_err[i] = st_ * pe;
        if (phi)
            phi[i] = v / st_;
        if (phi_err)
            phi_err[i] = ve / st_;
        worst_p = fmax(worst_p, pe);
        worst_v = fmax(worst_v, ve);
    }
    double tol = a->res.tol;
    double sp = fmax(a->res.Phi_mid.val / st_, DBL_MIN);
    double sv = fmax(fabs(a->res.phi_mid.val) * st_, DBL_MIN);
    if (worst_p > tol * sp || (want_v && worst_v > tol * sv))
        return bk_error_set(err, BK_ETOL, "tol",
                            "the profile is accurate to a relative %.3g only; ask tol >= %.3g",
                            fmax(worst_p / sp, want_v ? worst_v / sv : 0.0),
                            fmax(worst_p / sp, want_v ? worst_v / sv : 0.0));
    return BK_OK;
}

enum bk_status bk_adiabatic_get(const bk_adiabatic *a, bk_adiabatic_result *out, bk_error *err)
{
    if (a == NULL || !a->solved)
        return bk_error_set(err, BK_EINVAL, "", "solve first (bk_adiabatic_solve)");
    *out = a->res;
    out->evals = a->h.evals;
    return BK_OK;
}

enum bk_status bk_adiabatic_delta_RG(bk_adiabatic *a, bk_value *delta_RG, bk_error *err)
{
    if (a == NULL || !a->solved)
        return bk_error_set(err, BK_EINVAL, "", "solve first (bk_adiabatic_solve)");
    if (!a->have_rg) {
        enum bk_status st = bkp_adia_half_area(&a->h, err);
        if (st != BK_OK)
            return st;
        const bkp_adia_model *m = &a->m;
        const bkp_adia_half *h = &a->h;
        double L = a->res.L;
        double area = h->area; /* int_0^Xh psi dx */
        double pre = 2.0 * sqrt(3.0) / (m->zeta * L * L) * 2.0 * m->sqrt_tau * m->ell;
        double e = h->area_err + m->c_relerr * fabs(area);
        a->rg.val = pre * area;
        a->rg.err = pre * e;
        a->have_rg = 1;
        if (!isfinite(a->rg.val))
            return bk_error_set(err, BK_ERANGE, "tau", "delta R_G overflows");
        if (a->rg.err > a->res.tol * fabs(a->rg.val))
            return bk_error_set(err, BK_ETOL, "tol",
                                "delta R_G is known to a relative %.3g only; ask tol >= %.3g",
                                a->rg.err / fabs(a->rg.val), a->rg.err / fabs(a->rg.val));
    }
    *delta_RG = a->rg;
    return BK_OK;
}

/* ---- further observables (adiabatic_observe.c) ------------------------------ */

/* scaled psi and its error at arc length s */
static void psi_at(const bk_adiabatic *a, double s, double *psi, double *pe)
{
    double sd = fmin(s, a->res.L - s);
    double x = fmin(sd / a->m.ell, a->h.Xh), px;
    bkp_adia_half_eval(&a->h, x, psi, &px, NULL, pe, NULL);
    *pe += px * 2.0 * DBL_EPSILON * x;
}

enum bk_status bk_adiabatic_release(bk_adiabatic *a, const double *s, size_t n, double *deps,
                                    double *deps_err, bk_error *err)
{
    enum bk_status st = check_s(a, s, n, err);
    if (st != BK_OK)
        return st;
    double worst = 0.0, scale = 0.0;
    for (size_t i = 0; i < n; i++) {
        double psi, pe, d, de;
        psi_at(a, s[i], &psi, &pe);
        if (bkp_adia_release_at(&a->m, psi, pe, &d, &de) != BK_OK)
            return bk_error_set(err, BK_ERANGE, "tau", "the release overflows at s = %g", s[i]);
        deps[i] = d;
        if (deps_err)
            deps_err[i] = de;
        worst = fmax(worst, de);
        scale = fmax(scale, fabs(d));
    }
    /* relative to the release at the free end, where it is largest */
    double e0, ee0;
    bkp_adia_release_at(&a->m, 0.0, 0.0, &e0, &ee0);
    scale = fmax(scale, fabs(e0));
    if (worst > a->res.tol * fmax(scale, DBL_MIN))
        return bk_error_set(err, BK_ETOL, "tol",
                            "the release is known to a relative %.3g only; ask tol >= %.3g",
                            worst / scale, worst / scale);
    return BK_OK;
}

enum bk_status bk_adiabatic_spectrum(bk_adiabatic *a, double s, const double *q, size_t n,
                                     double *eps, double *eps_err, bk_error *err)
{
    enum bk_status st = check_s(a, &s, 1, err);
    if (st != BK_OK)
        return st;
    double psi, pe;
    psi_at(a, s, &psi, &pe);
    double Phi = a->m.sqrt_tau * psi, Phie = a->m.sqrt_tau * pe, tau = a->m.tau;
    bk_eps0 sp = a->m.sp;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(q[i]) || !(q[i] > 0.0))
            return bk_error_set(err, BK_EINVAL, "q",
                                "wave numbers must be finite and > 0 "
                                "(q[%zu] = %g)",
                                i, q[i]);
        double q2 = q[i] * q[i];
        double e0 = sp.kind == BK_EPS0_TABLE ? (q[i] >= a->m.sp_q0 && q[i] <= a->m.sp_q1
                                                    ? bkp_adia_table_eval(a->m.tab, q[i])
                                                    : 0.0)
                                             : bk_eps0_eval(&sp, q[i]);
        double ex = 2.0 * q2 * (Phi - q2 * tau);
        double v = ex < -BKP_EXP_UNDERFLOW ? 0.0 : e0 * exp(fmin(ex, BKP_EXP_CAP));
        if (!(ex <= BKP_EXP_CAP) || !isfinite(v))
            return bk_error_set(err, BK_ERANGE, "q",
                                "eps(q) = eps0(q) A(q) is not representable at q = %g", q[i]);
        eps[i] = v;
        if (eps_err)
            eps_err[i] = v * (2.0 * q2 * Phie + 8.0 * DBL_EPSILON * (1.0 + fabs(ex)));
    }
    return BK_OK;
}

enum bk_status bk_adiabatic_energetics_get(bk_adiabatic *a, bk_adiabatic_energetics *out,
                                           bk_error *err)
{
    if (a == NULL || !a->solved)
        return bk_error_set(err, BK_EINVAL, "", "solve first (bk_adiabatic_solve)");
    enum bk_status st = bkp_adia_energetics(&a->m, &a->h, out, err);
    if (st != BK_OK)
        return st;
    double tol = a->res.tol;
    const bk_value *v[3] = {&out->w2, &out->energy, &out->dissipation};
    static const char *names[3] = {"w^2", "the bending energy", "the dissipation rate"};
    for (int i = 0; i < 3; i++)
        if (v[i]->err > tol * fabs(v[i]->val))
            return bk_error_set(err, BK_ETOL, "tol",
                                "%s is known to a relative %.3g only; ask tol >= %.3g", names[i],
                                v[i]->err / fabs(v[i]->val), v[i]->err / fabs(v[i]->val));
    return BK_OK;
}

void bk_adiabatic_spectrum_grid(const bk_eps0 *sp, double L, double tau, double *q, size_t n)
{
    double lo = bk_free_mode_x(1.0) / L, hi = 4.0 / sqrt(sqrt(tau));
    double slo = sp->kind == BK_EPS0_TABLE ? sp->q[0] : sp->qmin;
    double shi = sp->kind == BK_EPS0_TABLE ? sp->q[sp->n - 1] : sp->qmax;
    lo = fmax(lo, slo);
    if (shi > 0.0)
        hi = fmin(hi, shi);
    if (!(hi > lo * 1.0001))
        hi = 10.0 * lo;
    for (size_t j = 0; j < n; j++)
        q[j] = j + 1 == n ? hi : lo * exp(log(hi / lo) * (double)j / (double)(n - 1));
}
