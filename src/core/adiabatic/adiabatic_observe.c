/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic_observe.c — observables of a solved free rod beyond the tension
 * (adiabatic.h): the local stored-length release, the local mode spectrum,
 * and the rod integrals w^2, bending energy and dissipation rate.
 *
 * All of them are functions of Phi(s) (and phi(s)) through the moment series
 * of the model: with psi = Phi/sqrt(tau) and I = eps_s F(psi),
 *     Delta eps_l = I                          (Eq. coarse-graining: Phi''/zeta),
 *     e_b = int q^2 eps dq = (1/2) dI/dPhi = eps_s F'(psi) / (2 sqrt(tau)),
 *     de_b/dtau = 2 phi int q^4 eps - 2 int q^6 eps
 *               = (eps_s / tau^(3/2)) (v F''/2 - F'''/4),   v = sqrt(tau) phi,
 * since dI/dPhi = 2 int q^2 eps, d2I/dPhi2 = 4 int q^4 eps, d3I/dPhi3 =
 * 8 int q^6 eps (eps = eps0 A, Eq. amplific-fac).  Rod integrals int_0^L ds
 * run over the half rod in x = s/ell on panels [0, 1], [1, 2], [2, 4], ...
 * up to the midpoint (or to the start of the bulk plateau, beyond which the
 * integrand is constant) with 20- and 10-point Gauss-Legendre rules (GSL
 * gsl_integration_glfixed); their difference is the quadrature error.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "adiabatic_private.h"

#define MAX_PANELS 256
#define RULE_HI 20
#define RULE_LO 10

/* F and its first three derivatives at psi (the scaled sums of
 * bkp_adia_F), and the sum of |terms| of F' (its rounding scale) */
static void series(const bkp_adia_model *m, double psi, double d[4], double *abs1)
{
    double rho = m->rho, z = psi / rho;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, a1 = 0.0;
    /* z^k, z^(k-1), z^(k-2), z^(k-3) */
    double p0 = 1.0, p1 = 0.0, p2 = 0.0, p3 = 0.0;
    for (int k = 0; k <= m->K; k++) {
        double c = m->C[k], dk = (double)k;
        s0 += c * p0;
        s1 += dk * c * p1;
        s2 += dk * (dk - 1.0) * c * p2;
        s3 += dk * (dk - 1.0) * (dk - 2.0) * c * p3;
        a1 += fabs(dk * c * p1);
        p3 = p2;
        p2 = p1;
        p1 = p0;
        p0 *= z;
    }
    d[0] = s0;
    d[1] = s1 / rho;
    d[2] = s2 / (rho * rho);
    d[3] = s3 / (rho * rho * rho);
    *abs1 = a1 / rho;
}

/* ---- local values ----------------------------------------------------------- */

enum bk_status bkp_adia_release_at(const bkp_adia_model *m, double psi, double psi_err,
                                   double *deps, double *deps_err)
{
    double d[4], a1, F, af;
    series(m, psi, d, &a1);
    bkp_adia_F(m, psi, &F, NULL, NULL, &af);
    double es = exp(m->ln_eps_s);
    *deps = es * F;
    *deps_err = es * (fabs(d[1]) * psi_err + (4.0 * DBL_EPSILON + m->c_relerr) * af);
    return isfinite(*deps) && isfinite(*deps_err) ? BK_OK : BK_ERANGE;
}

/* ---- rod integrals ---------------------------------------------------------- */

/* what is integrated at one node */
typedef struct {
    double energy, diss;     /* F'(psi), v F''/2 - F'''/4                  */
    double energy_e, diss_e; /* their errors from psi and v                 */
} local_t;

static void local_at(const bkp_adia_model *m, const bkp_adia_half *h, double x, local_t *l,
                     double *psi_out, double *psi_err_out)
{
    double psi, px, v, pe, ve, d[4], a1;
    bkp_adia_half_eval(h, x, &psi, &px, &v, &pe, &ve);
    series(m, psi, d, &a1);
    l->energy = d[1];
    l->diss = 0.5 * v * d[2] - 0.25 * d[3];
    double r = 4.0 * DBL_EPSILON + m->c_relerr;
    l->energy_e = fabs(d[2]) * pe + r * a1;
    l->diss_e = 0.5 * fabs(d[2]) * ve + (0.5 * fabs(v * d[3]) + 0.25 * fabs(d[3])) * pe +
                r * (fabs(0.5 * v * d[2]) + 0.25 * fabs(d[3]));
    if (psi_out)
        *psi_out = psi;
    if (psi_err_out)
        *psi_err_out = pe;
}

/* The half rod's panels: [0, U] cut where the 20- and 10-point rules of the
 * energy and dissipation integrands disagree by more than a share of tol of
 * their totals (bisection, at most MAX_PANELS panels). */
typedef struct {
    int np;
    double a[MAX_PANELS], b[MAX_PANELS];
    double hi[MAX_PANELS][2], lo[MAX_PANELS][2], pe[MAX_PANELS][2];
    double U, tail; /* x of the plateau's start; Xh - U          */
    gsl_integration_glfixed_table *thi, *tlo;
} nodes_t;

static void nodes_free(nodes_t *q)
{
    if (q->thi)
        gsl_integration_glfixed_table_free(q->thi);
    if (q->tlo)
        gsl_integration_glfixed_table_free(q->tlo);
}

static void panel_eval(const bkp_adia_model *m, const bkp_adia_half *h, nodes_t *q, int p)
{
    local_t l;
    double x, w;
    for (int j = 0; j < 2; j++)
        q->hi[p][j] = q->lo[p][j] = q->pe[p][j] = 0.0;
    for (size_t i = 0; i < RULE_HI; i++) {
        gsl_integration_glfixed_point(q->a[p], q->b[p], i, &x, &w, q->thi);
        local_at(m, h, x, &l, NULL, NULL);
        q->hi[p][0] += w * l.energy;
        q->hi[p][1] += w * l.diss;
        q->pe[p][0] += w * l.energy_e;
        q->pe[p][1] += w * l.diss_e;
    }
    for (size_t i = 0; i < RULE_LO; i++) {
        gsl_integration_glfixed_point(q->a[p], q->b[p], i, &x, &w, q->tlo);
        local_at(m, h, x, &l, NULL, NULL);
        q->lo[p][0] += w * l.energy;
        q->lo[p][1] += w * l.diss;
    }
}

static int panel_bad(const nodes_t *q, int p, const double tot[2], double tol)
{
    double share = (q->b[p] - q->a[p]) / q->U;
    for (int j = 0; j < 2; j++) {
        double d = fabs(q->hi[p][j] - q->lo[p][j]);
        if (d > 0.1 * tol * share * tot[j] && d > 4.0 * DBL_EPSILON * fabs(q->hi[p][j]))
            return 1;
    }
    return 0;
}

/* bisect the panels whose rules disagree, a bounded number of passes */
static void nodes_refine(const bkp_adia_model *m, const bkp_adia_half *h, nodes_t *q)
{
    for (int pass = 0; pass < 16; pass++) {
        double tot[2] = {0.0, 0.0};
        for (int p = 0; p < q->np; p++)
            for (int j = 0; j < 2; j++)
                tot[j] += fabs(q->hi[p][j]);
        int split = 0, np0 = q->np;
        for (int p = 0; p < np0 && q->np < MAX_PANELS; p++) {
            if (!panel_bad(q, p, tot, m->tol))
                continue;
            double mid = 0.5 * (q->a[p] + q->b[p]);
            q->a[q->np] = mid;
            q->b[q->np] = q->b[p];
            q->b[p] = mid;
            panel_eval(m, h, q, p);
            panel_eval(m, h, q, q->np++);
            split++;
        }
        if (split == 0)
            break;
    }
}

static enum bk_status nodes_build(const bkp_adia_model *m, const bkp_adia_half *h, nodes_t *q,
                                  bk_error *err)
{
    memset(q, 0, sizeof *q);
    double Xh = h->Xh;
    q->U = h->plateau ? fmin(h->A0, Xh) : Xh;
    q->tail = h->plateau ? Xh - q->U : 0.0;
    q->thi = gsl_integration_glfixed_table_alloc(RULE_HI);
    q->tlo = gsl_integration_glfixed_table_alloc(RULE_LO);
    if (q->thi == NULL || q->tlo == NULL) {
        nodes_free(q);
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    }
    /* geometric panels from a fraction of 1/k, k^2 = F'(psi_b), the scale on
     * which the profile varies */
    double k = sqrt(fmax(m->dF_b, 0.0)), w0 = 0.25 * fmin(1.0, k > 0.0 ? 1.0 / k : 1.0);
    double a = 0.0;
    for (double b = fmin(w0, q->U); q->np < MAX_PANELS / 4; b *= 2.0) {
        q->a[q->np] = a;
        q->b[q->np] = fmin(b, q->U);
        a = q->b[q->np++];
        if (b >= q->U)
            break;
    }
    if (a < q->U) {
        nodes_free(q);
        return bk_error_set(err, BK_ERANGE, "L",
                            "the half rod spans %.3g similarity lengths: too long for the rod "
                            "integrals; ask a shorter L or a later tau",
                            q->U);
    }
    for (int p = 0; p < q->np; p++)
        panel_eval(m, h, q, p);
    nodes_refine(m, h, q);
    return BK_OK;
}

/* int_0^Xh of the energy and dissipation integrands, with errors */
static void rod_energy(const bkp_adia_model *m, const bkp_adia_half *h, const nodes_t *q,
                       double sum[2], double esum[2])
{
    local_t l;
    local_at(m, h, h->Xh, &l, NULL, NULL); /* the plateau: psi = psi_b, v = v_b */
    for (int j = 0; j < 2; j++) {
        double hi = 0.0, e = 0.0;
        for (int p = 0; p < q->np; p++) {
            hi += q->hi[p][j];
            e += fabs(q->hi[p][j] - q->lo[p][j]) + q->pe[p][j];
        }
        double t = j == 0 ? l.energy : l.diss, te = j == 0 ? l.energy_e : l.diss_e;
        sum[j] = hi + q->tail * t;
        esum[j] = e + q->tail * te + 4.0 * DBL_EPSILON * fabs(sum[j]);
    }
}

/* psi at the nodes of both rules on every panel, for w^2 */
typedef struct {
    size_t n, nlo;
    double *x, *w, *psi, *pe; /* high rule                            */
    double *xl, *wl, *psil;   /* low rule                             */
} wnodes_t;

static void wnodes_free(wnodes_t *g)
{
    free(g->x);
}

static enum bk_status wnodes_fill(const bkp_adia_model *m, const bkp_adia_half *h,
                                  const nodes_t *q, wnodes_t *g, bk_error *err)
{
    g->n = (size_t)q->np * RULE_HI;
    g->nlo = (size_t)q->np * RULE_LO;
    g->x = malloc((4 * g->n + 3 * g->nlo) * sizeof *g->x);
    if (g->x == NULL)
        return bk_error_set(err, BK_ENOMEM, "", "out of memory");
    g->w = g->x + g->n;
    g->psi = g->w + g->n;
    g->pe = g->psi + g->n;
    g->xl = g->pe + g->n;
    g->wl = g->xl + g->nlo;
    g->psil = g->wl + g->nlo;
    local_t l;
    double pe;
    for (int p = 0; p < q->np; p++) {
        for (size_t i = 0; i < RULE_HI; i++) {
            size_t j = (size_t)p * RULE_HI + i;
            gsl_integration_glfixed_point(q->a[p], q->b[p], i, &g->x[j], &g->w[j], q->thi);
            local_at(m, h, g->x[j], &l, &g->psi[j], &g->pe[j]);
        }
        for (size_t i = 0; i < RULE_LO; i++) {
            size_t j = (size_t)p * RULE_LO + i;
            gsl_integration_glfixed_point(q->a[p], q->b[p], i, &g->xl[j], &g->wl[j], q->tlo);
            local_at(m, h, g->xl[j], &l, &g->psil[j], &pe);
        }
    }
    return BK_OK;
}

/* w^2 = (2/L) int ds sum_n eps_n(s)/k_n^2 over the free rod's modes (Eq.
 * golubo1): sum over n of (pi/L) eps0(k_n) k_n^-2 (2 ell/L) int_0^Xh 2 A dx,
 * A = exp(2 q~^2 psi - 2 q~^4), q~ = k_n tau^(1/4).  The modes are summed
 * until the rest, bounded by the largest amplification e^(psi_b^2/2) times
 * the power tail of eps0 k^-2 (or zero past a table's end), is below a
 * thousandth of tol. */
static enum bk_status rod_w2(const bkp_adia_model *m, const bkp_adia_half *h, const nodes_t *q,
                             bk_value *w2, bk_error *err)
{
    const bk_eps0 *sp = &m->sp;
    double L = m->L, st4 = sqrt(m->sqrt_tau);
    wnodes_t g;
    memset(&g, 0, sizeof g);
    enum bk_status st = wnodes_fill(m, h, q, &g, err);
    if (st != BK_OK)
        return st;
    double nlo, nhi;
    bk_eps0 fs = *sp;
    fs.modes = BK_EPS0_FREE;
    if (sp->kind == BK_EPS0_TABLE) {
        nlo = 1.0;
        nhi = INFINITY;
    } else {
        bkp_mode_range(&fs, L, &nlo, &nhi);
    }
    double amax = exp(fmin(0.5 * m->psi_b * m->psi_b, BKP_EXP_CAP));
    double sum = 0.0, esum = 0.0, tailb = 0.0;
    double pref = (BKP_PI / L) * (2.0 * m->ell / L) * 2.0;
    size_t count = 0;
    double n;
    double Xh = q->U + q->tail;
    for (n = nlo; n <= nhi && count < BK_ADIABATIC_MODES_MAX; n += 1.0, count++) {
        double k = bkp_mode_x(BK_EPS0_FREE, n) / L;
        if (sp->kind == BK_EPS0_TABLE && k > m->sp_q1)
            break;
        if ((count & 4095) == 4095 && bk_interrupted()) {
            wnodes_free(&g);
            return bk_error_set(err, BK_ECANCELED, "", "interrupted in the sum over modes");
        }
        double e0 = sp->kind == BK_EPS0_TABLE
                        ? (k >= m->sp_q0 ? bkp_adia_table_eval(m->tab, k) : 0.0)
                        : bk_eps0_eval(sp, k);
        double qt = k * st4, q2 = qt * qt, c = pref * e0 / (k * k);
        if (q2 > m->psi_b && 2.0 * q2 * (q2 - m->psi_b) > BKP_EXP_UNDERFLOW) {
            tailb = 0.0; /* A has underflowed here and for every later mode */
            break;
        }
        double ihi = 0.0, ilo = 0.0, ie = 0.0;
        for (size_t i = 0; i < g.n; i++) {
            double A = exp(2.0 * q2 * (g.psi[i] - q2));
            ihi += g.w[i] * A;
            ie += g.w[i] * A * 2.0 * q2 * g.pe[i];
        }
        for (size_t i = 0; i < g.nlo; i++)
            ilo += g.wl[i] * exp(2.0 * q2 * (g.psil[i] - q2));
        double Ab = exp(2.0 * q2 * (m->psi_b - q2));
        ihi += q->tail * Ab;
        ilo += q->tail * Ab;
        sum += c * ihi;
        esum += c * (fabs(ihi - ilo) + ie + 8.0 * DBL_EPSILON * ihi);
        /* the rest: every later mode has A <= amax and, once q~^2 > psi_b, A
         * decreases from mode to mode: then A <= e^(-2 q~^2 (q~^2 - psi_b)) */
        if (sp->kind != BK_EPS0_TABLE && e0 > 0.0) {
            double b = sp->beta + 2.0;
            double rest = pref * exp((1.0 - sp->beta) * log(sp->Lambda)) * Xh *
                          pow(BKP_PI / L, -b) * bkp_power_sum(b, n + 1.5, nhi + 0.5);
            double bound = q2 > m->psi_b ? exp(-2.0 * q2 * (q2 - m->psi_b)) : amax;
            tailb = rest * bound;
            if (tailb <= 1e-3 * m->tol * sum)
                break;
        }
    }
    if (!isfinite(tailb) || sp->kind == BK_EPS0_TABLE)
        tailb = 0.0;
    wnodes_free(&g);
    if (count >= BK_ADIABATIC_MODES_MAX)
        return bk_error_set(err, BK_ETOL, "tol",
                            "w^2 needs more than %d modes at this tol; ask a larger tol",
                            BK_ADIABATIC_MODES_MAX);
    w2->val = sum;
    w2->err = esum + tailb;
    return BK_OK;
}

enum bk_status bkp_adia_energetics(const bkp_adia_model *m, const bkp_adia_half *h,
                                   bk_adiabatic_energetics *out, bk_error *err)
{
    nodes_t q;
    enum bk_status st = nodes_build(m, h, &q, err);
    if (st != BK_OK)
        return st;
    double sum[2], esum[2];
    rod_energy(m, h, &q, sum, esum);
    double es = exp(m->ln_eps_s), tau = m->tau, st_ = m->sqrt_tau;
    /* int_0^L = 2 ell int_0^Xh */
    double pe = 2.0 * m->ell * es / (2.0 * st_);
    out->energy.val = pe * sum[0];
    out->energy.err = pe * esum[0];
    double pd = -2.0 * m->ell * es / (tau * st_);
    out->dissipation.val = pd * sum[1];
    out->dissipation.err = fabs(pd) * esum[1];
    st = rod_w2(m, h, &q, &out->w2, err);
    nodes_free(&q);
    if (st != BK_OK)
        return st;
    if (!isfinite(out->energy.val) || !isfinite(out->dissipation.val) || !isfinite(out->w2.val))
        return bk_error_set(err, BK_ERANGE, "tau", "an energy integral overflows at tau = %g",
                            tau);
    return BK_OK;
}
