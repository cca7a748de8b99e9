/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic_model.c — spectra, the moment series of the scaled model and
 * its bulk root (adiabatic.h, adiabatic_private.h).
 *
 * The bulk value psi_b is the root of F (Eq. constr-continuum in the scaled
 * variables).  F is increasing and convex for psi >= 0 (C_k > 0, k >= 1) with
 * F(0) = C_0 < 0, so Newton's method (GSL gsl_root_fdfsolver_newton) started
 * right of the root decreases monotonically to it, as in fbeta.c.  The number
 * of moments K grows with psi_b (about 2 psi_b^2 + 80, as for F_beta).
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "adiabatic_private.h"
#include "buckle/units.h"
#include "newton.h"
#include "regime.h"
#include "tolerance.h"

/* ---- spectra ----------------------------------------------------------- */

bk_eps0 bk_eps0_power(double beta, double Lambda)
{
    bk_eps0 sp;
    memset(&sp, 0, sizeof sp);
    sp.kind = BK_EPS0_POWER;
    sp.beta = beta;
    sp.Lambda = Lambda;
    return sp;
}

bk_eps0 bk_eps0_thermal_dims(double lp, int dims)
{
    bk_eps0 sp = bk_eps0_power(2.0, bk_thermal_Lambda(lp, dims));
    sp.kind = BK_EPS0_THERMAL;
    sp.dims = dims == 2 ? 2 : 3;
    return sp;
}

bk_eps0 bk_eps0_thermal(double lp)
{
    return bk_eps0_thermal_dims(lp, 3);
}

double bk_eps0_zeta(const bk_eps0 *sp)
{
    return sp->zeta_hat > 0.0 ? sp->zeta_hat : BK_ZETA_HAT;
}

bk_eps0 bk_eps0_table(const double *q, const double *eps, size_t n)
{
    bk_eps0 sp;
    memset(&sp, 0, sizeof sp);
    sp.kind = BK_EPS0_TABLE;
    sp.q = q;
    sp.eps = eps;
    sp.n = n;
    return sp;
}

enum bk_status bk_eps0_check(const bk_eps0 *sp, double L, bk_error *err)
{
    if (sp == NULL)
        return bk_error_set(err, BK_EINVAL, "spectrum", "no spectrum given");
    int discrete = sp->modes == BK_EPS0_DISCRETE || sp->modes == BK_EPS0_FREE;
    if (!(sp->modes == BK_EPS0_CONTINUUM || discrete))
        return bk_error_set(err, BK_EINVAL, "modes", "modes must be continuum, free or hinged");
    if (discrete && !(isfinite(L) && L > 0.0))
        return bk_error_set(err, BK_EINVAL, "L", "the modes of a rod need a finite L > 0");
    if (!isfinite(sp->zeta_hat) || sp->zeta_hat < 0.0 || sp->zeta_hat > 1.0)
        return bk_error_set(err, BK_EINVAL, "zeta_hat",
                            "zeta_hat = zeta_par/zeta_perp must be in (0, 1] (0: 1/2)");
    if (sp->kind == BK_EPS0_TABLE) {
        if (discrete)
            return bk_error_set(err, BK_EINVAL, "modes",
                                "a tabulated spectrum is continuous; discrete modes need a "
                                "power-law or thermal spectrum");
        if (sp->q == NULL || sp->eps == NULL || sp->n < 2)
            return bk_error_set(err, BK_EINVAL, "q", "a table needs at least two points");
        for (size_t i = 0; i < sp->n; i++) {
            if (!isfinite(sp->q[i]) || !(sp->q[i] > 0.0))
                return bk_error_set(err, BK_EINVAL, "q",
                                    "table wave numbers must be finite and > 0 (q[%zu] = %g)", i,
                                    sp->q[i]);
            if (i > 0 && !(sp->q[i] > sp->q[i - 1]))
                return bk_error_set(err, BK_EINVAL, "q",
                                    "table wave numbers must increase (q[%zu] = %g after %g)", i,
                                    sp->q[i], sp->q[i - 1]);
            if (!isfinite(sp->eps[i]) || !(sp->eps[i] > 0.0))
                return bk_error_set(err, BK_EINVAL, "eps",
                                    "table values must be finite and > 0 (log-log "
                                    "interpolation; eps[%zu] = %g)",
                                    i, sp->eps[i]);
        }
        if (sp->q[sp->n - 1] / sp->q[0] > 1e30)
            return bk_error_set(err, BK_EDOM, "q", "the table spans more than 30 decades");
        return BK_OK;
    }
    if (!(sp->kind == BK_EPS0_POWER || sp->kind == BK_EPS0_THERMAL))
        return bk_error_set(err, BK_EINVAL, "spectrum", "unknown spectrum kind");
    if (!isfinite(sp->beta))
        return bk_error_set(err, BK_EINVAL, "beta", "beta must be a finite number");
    if (sp->kind == BK_EPS0_THERMAL && sp->beta != 2.0)
        return bk_error_set(err, BK_EINVAL, "beta", "a thermal spectrum has beta = 2");
    if (!isfinite(sp->Lambda) || !(sp->Lambda > 0.0))
        return bk_error_set(err, BK_EINVAL, sp->kind == BK_EPS0_THERMAL ? "lp" : "Lambda",
                            "%s must be a finite number > 0",
                            sp->kind == BK_EPS0_THERMAL ? "lp" : "Lambda");
    if (!isfinite(sp->qmin) || sp->qmin < 0.0)
        return bk_error_set(err, BK_EINVAL, "qmin", "qmin must be >= 0 (0: no lower cutoff)");
    if (!isfinite(sp->qmax) || sp->qmax < 0.0)
        return bk_error_set(err, BK_EINVAL, "qmax", "qmax must be >= 0 (0: no upper cutoff)");
    if (sp->qmax > 0.0 && !(sp->qmax > sp->qmin))
        return bk_error_set(err, BK_EINVAL, "qmax", "qmax must be larger than qmin");
    if (sp->kind == BK_EPS0_THERMAL && !(sp->dims == 0 || sp->dims == 2 || sp->dims == 3))
        return bk_error_set(err, BK_EINVAL, "dims", "dims must be 2 or 3");
    int has_lo = sp->qmin > 0.0 || discrete;
    if (bkp_regime_of(sp->beta) == BK_REGIME_I && !(sp->qmax > 0.0))
        return bk_error_set(err, BK_EDOM, "qmax",
                            "beta = %g <= 1 is type I: the stored length int eps0 dq diverges "
                            "at large q; give an upper cutoff qmax (q_N)",
                            sp->beta);
    if (bkp_regime_of(sp->beta) == BK_REGIME_GROUND && !has_lo)
        return bk_error_set(err, BK_EDOM, "qmin",
                            "beta = %g >= 3: the release integral diverges at q -> 0 (the rod is "
                            "essentially in its ground state); give a lower cutoff qmin, e.g. "
                            "pi/L, or discrete modes",
                            sp->beta);
    if (sp->beta >= 5.0)
        return bk_error_set(err, BK_EDOM, "beta",
                            "beta = %g: the adiabatic solver supports beta < 5 (for beta >= 3 "
                            "the lowest mode dominates anyway)",
                            sp->beta);
    return BK_OK;
}

double bk_eps0_eval(const bk_eps0 *sp, double q)
{
    if (sp == NULL || !(q > 0.0) || !isfinite(q))
        return 0.0;
    if (sp->kind == BK_EPS0_TABLE) {
        if (sp->n < 2 || q < sp->q[0] || q > sp->q[sp->n - 1])
            return 0.0;
        /* the same interpolant the solver uses */
        bkp_adia_model m;
        memset(&m, 0, sizeof m);
        m.sp = *sp;
        if (bkp_adia_table_init(&m, NULL) != BK_OK)
            return 0.0;
        double v = bkp_adia_table_eval(m.tab, q);
        bkp_adia_table_free(&m);
        return v;
    }
    if ((sp->qmin > 0.0 && q < sp->qmin) || (sp->qmax > 0.0 && q > sp->qmax))
        return 0.0;
    return exp((1.0 - sp->beta) * log(sp->Lambda) - sp->beta * log(q));
}

enum bk_status bk_eps0_stored_length(const bk_eps0 *sp, double L, double *eps_total, int *finite,
                                     bk_error *err)
{
    enum bk_status st = bk_eps0_check(sp, L, err);
    *eps_total = 0.0;
    *finite = 0;
    if (st != BK_OK && st != BK_EDOM)
        return st;
    if (sp->kind == BK_EPS0_TABLE) {
        /* by the solver's quadrature: at tau -> inf every mode is released */
        bkp_adia_model m;
        memset(&m, 0, sizeof m);
        m.sp = *sp;
        m.tau = 1e300;
        if ((st = bkp_adia_table_init(&m, err)) != BK_OK)
            return st;
        st = bkp_adia_table_coeffs(&m, 2, err);
        bkp_adia_table_free(&m);
        if (st != BK_OK)
            return st;
        *eps_total = m.eps_total;
        *finite = 1;
        return BK_OK;
    }
    double beta = sp->beta, pre = exp((1.0 - beta) * log(sp->Lambda));
    if (sp->modes == BK_EPS0_DISCRETE || sp->modes == BK_EPS0_FREE) {
        double nlo, nhi;
        bkp_mode_range(sp, L, &nlo, &nhi);
        if (!isfinite(nhi) && beta <= 1.0)
            return BK_OK;
        if (!(nhi >= nlo))
            return BK_OK;
        *eps_total = pre * exp((1.0 - beta) * log(BKP_PI / L)) *
                     bkp_mode_power_sum(sp->modes, beta, nlo, nhi);
        *finite = isfinite(*eps_total);
        return BK_OK;
    }
    double a = sp->qmin, b = sp->qmax > 0.0 ? sp->qmax : INFINITY;
    if ((a <= 0.0 && beta >= 1.0) || (!isfinite(b) && beta <= 1.0))
        return BK_OK;
    *eps_total = pre * bkp_power_integral(beta, a, b);
    *finite = isfinite(*eps_total) && *eps_total > 0.0;
    if (!*finite)
        *eps_total = 0.0;
    return BK_OK;
}

/* ---- series ------------------------------------------------------------ */

/* The coefficients are stored scaled, C[k] = C_k rho^k, and every sum runs
 * in z = psi/rho: with rho ~ psi_b no term under- or overflows even when the
 * live modes sit far above tau^(-1/4) (C_k ~ e^(-2 q~^4) tiny, psi^k huge). */

void bkp_adia_F(const bkp_adia_model *m, double psi, double *F, double *dF, double *d2F,
                double *abs)
{
    double rho = m->rho, z = psi / rho;
    double f = 0.0, df = 0.0, d2f = 0.0, af = 0.0;
    double pk = 1.0, pk1 = 0.0, pk2 = 0.0; /* z^k, z^(k-1), z^(k-2) */
    double prev = INFINITY, p2 = psi * psi;
    for (int k = 0; k <= m->K; k++) {
        double c = m->C[k];
        double t = c * pk;
        f += t;
        df += k * c * pk1;
        d2f += (double)k * (k - 1.0) * c * pk2;
        af += fabs(t);
        double last = fabs(t) + fabs(k * c * pk1);
        if (k > 8 && p2 < 0.5 * k && last + prev <= 1e-18 * (af + fabs(df)))
            break;
        prev = last;
        pk2 = pk1;
        pk1 = pk;
        pk *= z;
    }
    if (F)
        *F = f;
    if (dF)
        *dF = df / rho;
    if (d2F)
        *d2F = d2f / (rho * rho);
    if (abs)
        *abs = af;
}

double bkp_adia_G(const bkp_adia_model *m, double psi)
{
    double rho = m->rho, z = psi / rho;
    double f = 0.0, pk = 1.0, prev = INFINITY;
    for (int k = 0; k <= m->K; k++) {
        double t = m->Cd[k] * pk;
        f += t;
        if (k > 8 && psi * psi < 0.5 * k && fabs(t) + prev <= 1e-18 * fabs(f))
            break;
        prev = fabs(t);
        pk *= z;
    }
    return f / (rho * rho);
}

double bkp_adia_dd(const bkp_adia_model *m, double pb, double pm)
{
    double rho = m->rho, zb = pb / rho, zm = pm / rho;
    double e = 1.0;  /* e_k(zb, zm), k = 1 */
    double pbk = zb; /* zb^k */
    double a = 0.0;
    for (int k = 1; k <= m->K; k++) {
        double t = m->C[k] * e;
        a += t;
        if (k > 8 && pb * pb < 0.5 * k && t <= 1e-18 * a)
            break;
        e = pbk + zm * e;
        pbk *= zb;
    }
    return a / rho;
}

void bkp_adia_W(const bkp_adia_model *m, double pm, double r, double *W, double *WPhi,
                double *Wdot)
{
    double rho = m->rho, zm = pm / rho;
    double S = 0.0, T = 0.0, rk = 1.0, pk = 1.0; /* r^(k-1), zm^(k-1) */
    double w = 0.0, wp = 0.0, wd = 0.0, aw = 0.0;
    double prev = INFINITY;
    int want_p = WPhi != NULL, want_d = Wdot != NULL;
    for (int k = 1; k <= m->K; k++) {
        S += rk;
        T += S;
        double f = 2.0 * pk * T / (k + 1.0);
        double tw = m->C[k] * f;
        w += tw;
        aw += tw;
        double last = tw;
        if (want_p) {
            double tp = (k + 1.0) * m->C[k + 1] * f / rho;
            wp += tp;
            last += tp;
            aw += tp;
        }
        if (want_d) {
            double td = m->Cd[k] * f / (rho * rho);
            wd += td;
            last += fabs(td);
            aw += fabs(td);
        }
        if (k > 8 && pm * pm < 0.5 * k && last + prev <= 1e-18 * aw)
            break;
        prev = last;
        rk *= r;
        pk *= zm;
    }
    if (W)
        *W = w / rho;
    if (WPhi)
        *WPhi = wp / rho;
    if (Wdot)
        *Wdot = want_d ? wd / rho : 0.0;
}

double bkp_adia_Wd1(const bkp_adia_model *m, double pm, double r)
{
    double rho = m->rho, zm = pm / rho;
    double S = 1.0, T = 1.0, U = 0.0; /* S_1, T_1, U_1 */
    double rk = r;                    /* r^(k-1) for k = 2 */
    double pk = 1.0;                  /* zm^(k-2) */
    double w = 0.0, prev = INFINITY;
    for (int k = 2; k <= m->K; k++) {
        U += T;
        S += rk;
        T += S;
        double t = 2.0 * m->C[k] * pk * U / (k + 1.0);
        w += t;
        if (k > 8 && pm * pm < 0.5 * k && t + prev <= 1e-18 * w)
            break;
        prev = t;
        rk *= r;
        pk *= zm;
    }
    return w / (rho * rho);
}

/* ---- the model --------------------------------------------------------- */

static enum bk_status coeffs(bkp_adia_model *m, int K, bk_error *err)
{
    if (m->sp.kind == BK_EPS0_TABLE)
        return bkp_adia_table_coeffs(m, K, err);
    if (m->sp.modes == BK_EPS0_DISCRETE || m->sp.modes == BK_EPS0_FREE)
        return bkp_adia_discrete_coeffs(m, K, err);
    return bkp_adia_power_coeffs(m, K, err);
}

/* The terms of F at psi beyond K are negligible (the series converged). */
static int covers(const bkp_adia_model *m, double psi)
{
    double z = psi / m->rho, af = 0.0, pk = 1.0, tail = 0.0;
    for (int k = 0; k <= m->K; k++) {
        double t = fabs(m->C[k]) * pk;
        af += t;
        if (k >= m->K - 3)
            tail += (k + 1.0) * (k + 1.0) * t;
        pk *= z;
    }
    return isfinite(af) && tail <= 1e-17 * af && psi * psi < 0.5 * m->K;
}

static double rf(double psi, void *p)
{
    double F;
    bkp_adia_F(p, psi, &F, NULL, NULL, NULL);
    return F;
}

static double rdf(double psi, void *p)
{
    double dF;
    bkp_adia_F(p, psi, NULL, &dF, NULL, NULL);
    return dF;
}

static void rfdf(double psi, void *p, double *f, double *df)
{
    bkp_adia_F(p, psi, f, df, NULL, NULL);
}

static int k_for(double psi)
{
    /* F_beta-like decay needs 2 psi^2 + O(1) terms; a few modes at q~^2 ~ psi
     * (discrete or cut-off spectra late on) give (2 q~^2 psi)^k / k!, which
     * needs about 2 psi^2 + 10 sqrt(2) psi more */
    double k = 2.0 * psi * psi + 15.0 * psi + 90.0;
    return k > BKP_ADIA_KMAX ? BKP_ADIA_KMAX : (int)k;
}

static enum bk_status bulk_root(bkp_adia_model *m, bk_error *err)
{
    const double psi_cap = 2.0 * sqrt((double)BKP_ADIA_ALPHA_MAX);
    /* a start right of the root: the tangent at 0, then steps up */
    double psi = -m->C[0] * m->rho / m->C[1];
    if (!(psi > 0.0) || !isfinite(psi))
        psi = 1.0;
    psi = fmin(psi, 3.0);
    double F;
    for (int i = 0;; i++) {
        if (!covers(m, psi)) {
            enum bk_status st;
            int K = k_for(psi * 1.05 + 0.5);
            if (K <= m->K)
                K = m->K + m->K / 2;
            if (m->K >= BKP_ADIA_KMAX)
                return bk_error_set(err, BK_ERANGE, "tau",
                                    "the moment series does not converge at psi = %g with %d "
                                    "terms: the live modes sit too far above tau^(-1/4); ask "
                                    "an earlier tau",
                                    psi, m->K);
            if (K > BKP_ADIA_KMAX)
                K = BKP_ADIA_KMAX;
            /* rescale so that z = psi/rho stays O(1) where the root is sought */
            m->rho = fmax(1.0, 1.1 * psi);
            if ((st = coeffs(m, K, err)) != BK_OK)
                return st;
            continue;
        }
        F = rf(psi, m);
        if (F > 0.0)
            break;
        psi = psi * 1.25 + 0.25;
        if (psi > psi_cap || i > 200)
            return bk_error_set(err, BK_EDOM, "tau",
                                "the bulk amplitude alpha = Phi_b^2/(4 tau) exceeds %d at tau = "
                                "%g: the live modes have reached the lowest (or the type I "
                                "bulk is so peaked that chi = min(xi, 1)); ask an earlier tau "
                                "or a smaller cutoff ratio",
                                BKP_ADIA_ALPHA_MAX, m->tau);
    }
    gsl_function_fdf fdf = {rf, rdf, rfdf, m};
    double x, x0;
    int iter, status = bkp_newton_right(&fdf, psi, 200, &x, &x0, &iter);
    if (status == GSL_ENOMEM)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    if (status != GSL_SUCCESS || !isfinite(x) || !(x > 0.0))
        return bk_error_set(err, BK_EMAXITER, "tau",
                            "Newton's method for the bulk value did not converge at tau = %g",
                            m->tau);
    double Fx, dFx, af;
    bkp_adia_F(m, x, &Fx, &dFx, NULL, &af);
    /* relative error of the terms of F that matter at the root */
    double ae = 0.0, pk = 1.0, zx = x / m->rho;
    for (int k = 0; k <= m->K; k++) {
        ae += fabs(m->C[k]) * pk * m->Crel[k];
        pk *= zx;
    }
    m->c_relerr = ae / af + 2.0 * DBL_EPSILON;
    m->psi_b = x;
    m->dF_b = dFx;
    m->psi_b_err = (fabs(Fx) + 4.0 * DBL_EPSILON * af + m->c_relerr * af) / dFx + fabs(x - x0) +
                   2.0 * DBL_EPSILON * x;
    return BK_OK;
}

void bkp_adia_model_free(bkp_adia_model *m)
{
    if (m)
        bkp_adia_table_free(m);
}

enum bk_status bkp_adia_model_build(bkp_adia_model *m, const bk_eps0 *sp, double L, double tau,
                                    double tol, bk_error *err)
{
    enum bk_status st;
    if ((st = bkp_check_tol(tol, err)) != BK_OK)
        return st;
    if (!isfinite(tau) || !(tau > 0.0))
        return bk_error_set(err, BK_EINVAL, "tau", "tau must be a finite number > 0");
    if (!(tau >= 1e-300 && tau <= 1e300))
        return bk_error_set(err, BK_EDOM, "tau", "tau must lie in [1e-300, 1e300]");
    if ((st = bk_eps0_check(sp, L, err)) != BK_OK)
        return st;
    bkp_adia_table_free(m);
    m->sp = *sp;
    m->L = L;
    m->tau = tau;
    m->tol = tol;
    m->sqrt_tau = sqrt(tau);
    m->eps_total = 0.0;
    m->eps_total_finite = 0;
    if (sp->kind == BK_EPS0_TABLE) {
        if ((st = bkp_adia_table_init(m, err)) != BK_OK)
            return st;
        /* the interpolant keeps copies; the caller's arrays are borrowed */
        m->sp_q0 = sp->q[0];
        m->sp_q1 = sp->q[sp->n - 1];
        m->sp.q = NULL;
        m->sp.eps = NULL;
    }
    m->rho = 1.0;
    if ((st = coeffs(m, 120, err)) != BK_OK)
        return st;
    if ((st = bulk_root(m, err)) != BK_OK)
        return st;
    /* K for the energy sums at psi <= psi_b */
    int Kn = k_for(m->psi_b * 1.02 + 0.2);
    if (Kn > m->K || !covers(m, m->psi_b)) {
        if ((st = coeffs(m, Kn > m->K ? Kn : m->K + 100, err)) != BK_OK)
            return st;
        if ((st = bulk_root(m, err)) != BK_OK)
            return st;
    }
    if (!covers(m, m->psi_b))
        return bk_error_set(err, BK_ERANGE, "tau",
                            "the moment series does not converge at the bulk value psi_b = %g",
                            m->psi_b);
    double lt = log(tau);
    m->zeta = bk_eps0_zeta(sp);
    m->ell = exp(0.5 * (0.5 * lt - log(m->zeta) - m->ln_eps_s));
    m->delta = 0.25 - 0.5 * m->e_s;
    /* G: the tau-derivative of I at fixed Phi, in the scaled units */
    for (int k = 0; k <= m->K; k++)
        m->Cd[k] = -0.5 * (k + 1.0) * (k + 2.0) * m->C[k + 2]; /* Cd_k rho^(k+2) */
    /* phi_b = dPhi_b/dtau = -I_tau/I_Phi; for F = F_beta exactly sqrt(alpha/tau) */
    m->v_b = m->theta_free ? 0.5 * m->psi_b : -bkp_adia_G(m, m->psi_b) / m->dF_b;
    if (sp->kind != BK_EPS0_TABLE) {
        int fin;
        double et;
        if (bk_eps0_stored_length(sp, L, &et, &fin, NULL) == BK_OK) {
            m->eps_total = et;
            m->eps_total_finite = fin;
        }
    }
    if (!isfinite(m->ell) || !(m->ell > 0.0) || !isfinite(m->v_b))
        return bk_error_set(err, BK_ERANGE, "tau", "the similarity length overflows at tau = %g",
                            tau);
    return BK_OK;
}
