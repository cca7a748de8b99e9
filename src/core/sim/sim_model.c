/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_model.c — the discrete rod of buckle/sim.h: slopes, bending force and
 * the tension as the Lagrange multiplier of the local constraint.
 *
 * The constraint at edge e (sim.h, Eqs. local-const and parallel-eq-motion):
 * the stored length eps_e ds = r_par,e+1 - r_par,e changes as
 *
 *     zeta t_e.(u_{e+1} - u_e) = V_{e+1} - V_e,                           (C)
 *
 * u_j = d_tau r_j = iw_j [-(K r)_j + (phi_{j-1} t_{j-1} - phi_j t_j)/ds]
 * (Eq. perp-eq-motion at node j) and V_j = zeta d_tau r_par,j from the
 * longitudinal balance of node j (Eq. parallel-eq-motion, leading terms),
 *
 *     V_j = (phi_j - phi_{j-1})/(w_j ds) + (1 - zeta) tbar_j.u_j,
 *
 * with phi = 0 beyond a free end (Eq. free-bc) and V = 0 at a wall.  Both
 * sides are affine in phi and couple phi_{e-1}, phi_e, phi_{e+1} only: one
 * tridiagonal system per evaluation.  For hinged ends the system's matrix
 * is nearly singular (a constant phi changes the rates only at O(eps)): its
 * row 0 is replaced by the sum of all rows, in which the V terms telescope
 * away exactly -- the conservation law d/dtau sum eps_e ds = -ds^2 sum_j
 * c_j.u_j = 0 -- and rows 1..M-1 are solved for phi_1.. given phi_0 (two
 * tridiagonal solves); the sum row then fixes phi_0 without cancellation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "sim_private.h"

enum bk_status bkp_sim_model_init(bkp_sim_model *m, const bk_sim_params *p)
{
    memset(m, 0, sizeof *m);
    m->M = p->M;
    m->d = (size_t)p->components;
    m->L = p->L;
    m->ds = p->L / (double)p->M;
    m->zeta = p->zeta;
    m->hinged = p->ends == BK_SIM_HINGED;
    m->aniso = (p->effects & BK_SIM_ANISOTROPY) != 0;
    m->j0 = m->hinged ? 1 : 0;
    m->nmov = m->hinged ? m->M - 1 : m->M + 1;
    size_t M = m->M, nn = (M + 1) * m->d, ne = M * m->d;
    m->w = calloc(M + 1, sizeof *m->w);
    m->iw = calloc(M + 1, sizeof *m->iw);
    m->t = calloc(ne, sizeof *m->t);
    m->Kr = calloc(nn, sizeof *m->Kr);
    m->u0 = calloc(nn, sizeof *m->u0);
    m->force = calloc(nn, sizeof *m->force);
    m->dg = gsl_vector_alloc(M);
    m->up = gsl_vector_alloc(M - 1);
    m->lo = gsl_vector_alloc(M - 1);
    m->rhs = gsl_vector_alloc(M);
    m->x = gsl_vector_alloc(M);
    m->bdg = gsl_vector_alloc(M - 1);
    m->bup = gsl_vector_alloc(M - 2);
    m->blo = gsl_vector_alloc(M - 2);
    m->brhs = gsl_vector_alloc(M - 1);
    m->by = gsl_vector_alloc(M - 1);
    m->bz = gsl_vector_alloc(M - 1);
    if (!m->w || !m->iw || !m->t || !m->Kr || !m->u0 || !m->force || !m->dg || !m->up ||
        !m->lo || !m->rhs || !m->x || !m->bdg || !m->bup || !m->blo || !m->brhs || !m->by ||
        !m->bz)
        return BK_ENOMEM;
    for (size_t j = 0; j <= M; j++) {
        m->w[j] = (j == 0 || j == M) ? 0.5 : 1.0;
        m->iw[j] = 1.0 / m->w[j];
    }
    if (m->hinged) {
        m->w[0] = m->w[M] = 1.0; /* unused: the end nodes do not move */
        m->iw[0] = m->iw[M] = 0.0;
    }
    return BK_OK;
}

void bkp_sim_model_free(bkp_sim_model *m)
{
    if (m == NULL)
        return;
    free(m->w);
    free(m->iw);
    free(m->t);
    free(m->Kr);
    free(m->u0);
    free(m->force);
    gsl_vector *v[] = {m->dg, m->up, m->lo, m->rhs, m->x, m->bdg, m->bup, m->blo, m->brhs,
                       m->by, m->bz};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (v[i])
            gsl_vector_free(v[i]);
    memset(m, 0, sizeof *m);
}

void bkp_sim_slopes(const bkp_sim_model *m, const double *r, double *t)
{
    size_t d = m->d;
    for (size_t e = 0; e < m->M; e++)
        for (size_t c = 0; c < d; c++)
            t[e * d + c] = (r[(e + 1) * d + c] - r[e * d + c]) / m->ds;
}

/* curvature c_j at an interior node (0 outside 1..M-1), component c */
static double curv(const bkp_sim_model *m, const double *t, size_t j, size_t c)
{
    if (j == 0 || j >= m->M)
        return 0.0;
    return (t[j * m->d + c] - t[(j - 1) * m->d + c]) / m->ds;
}

void bkp_sim_bend(const bkp_sim_model *m, const double *r, double *Kr)
{
    (void)r; /* from the slopes m->t of r, which the caller has set */
    size_t d = m->d;
    for (size_t j = 0; j <= m->M; j++)
        for (size_t c = 0; c < d; c++) {
            double cm = j > 0 ? curv(m, m->t, j - 1, c) : 0.0;
            double cp = curv(m, m->t, j + 1, c);
            Kr[j * d + c] = m->iw[j] == 0.0 ? 0.0
                                            : (cm - 2.0 * curv(m, m->t, j, c) + cp) / (m->ds * m->ds);
        }
}

static double dot(const double *a, const double *b, size_t d)
{
    double s = 0.0;
    for (size_t c = 0; c < d; c++)
        s += a[c] * b[c];
    return s;
}

/* mean slope at node j (one edge at an end) into tb[d] */
static void tbar(const bkp_sim_model *m, size_t j, double *tb)
{
    size_t d = m->d;
    for (size_t c = 0; c < d; c++) {
        double a = j > 0 ? m->t[(j - 1) * d + c] : NAN;
        double b = j < m->M ? m->t[j * d + c] : NAN;
        tb[c] = j == 0 ? b : (j == m->M ? a : 0.5 * (a + b));
    }
}

/* Add coef * (a . u_j) to row e (times ds): its constant part goes to the
 * right-hand side with the opposite sign, its phi parts to the matrix. */
static void add_u(bkp_sim_model *m, size_t e, size_t j, const double *a, double coef)
{
    size_t d = m->d, M = m->M;
    if (m->iw[j] == 0.0)
        return;
    double k = coef * m->iw[j];
    *gsl_vector_ptr(m->rhs, e) -= coef * m->ds * dot(a, m->u0 + j * d, d);
    if (j >= 1) { /* phi_{j-1} t_{j-1} */
        double v = k * dot(a, m->t + (j - 1) * d, d);
        size_t col = j - 1;
        if (col == e) *gsl_vector_ptr(m->dg, e) += v;
        else if (col + 1 == e) *gsl_vector_ptr(m->lo, col) += v;
        else *gsl_vector_ptr(m->up, e) += v;
    }
    if (j <= M - 1) { /* -phi_j t_j */
        double v = -k * dot(a, m->t + j * d, d);
        size_t col = j;
        if (col == e) *gsl_vector_ptr(m->dg, e) += v;
        else if (col + 1 == e) *gsl_vector_ptr(m->lo, col) += v;
        else *gsl_vector_ptr(m->up, e) += v;
    }
}

/* Add sign * V_j to row e (V_j: longitudinal balance of node j, 0 at a wall). */
static void add_V(bkp_sim_model *m, size_t e, size_t j, double sign)
{
    size_t d = m->d, M = m->M;
    if (m->hinged && (j == 0 || j == M))
        return;
    double k = sign / m->w[j];
    if (j <= M - 1) { /* +phi_j */
        if (j == e) *gsl_vector_ptr(m->dg, e) += k;
        else *gsl_vector_ptr(m->up, e) += k;
    }
    if (j >= 1) { /* -phi_{j-1} */
        if (j - 1 == e) *gsl_vector_ptr(m->dg, e) -= k;
        else *gsl_vector_ptr(m->lo, j - 1) -= k;
    }
    if (m->aniso) {
        double tb[2];
        tbar(m, j, tb);
        add_u(m, e, j, tb, sign * (1.0 - m->zeta));
    }
    (void)d;
}

/* Assemble (C) for every edge: matrix (dg, up, lo) and rhs, times ds. */
static void assemble(bkp_sim_model *m)
{
    size_t d = m->d;
    gsl_vector_set_zero(m->dg);
    gsl_vector_set_zero(m->up);
    gsl_vector_set_zero(m->lo);
    gsl_vector_set_zero(m->rhs);
    for (size_t e = 0; e < m->M; e++) {
        const double *te = m->t + e * d;
        add_u(m, e, e + 1, te, m->zeta);
        add_u(m, e, e, te, -m->zeta);
        add_V(m, e, e + 1, -1.0);
        add_V(m, e, e, 1.0);
    }
}

static int finite_vec(const gsl_vector *v)
{
    for (size_t i = 0; i < v->size; i++)
        if (!isfinite(gsl_vector_get(v, i)))
            return 0;
    return 1;
}

/* Hinged ends: rows 1..M-1 for phi_1.. given phi_0, and the sum row. */
static enum bk_status solve_hinged(bkp_sim_model *m, double *phi)
{
    size_t M = m->M, d = m->d;
    for (size_t i = 0; i + 1 < M; i++) {
        gsl_vector_set(m->bdg, i, gsl_vector_get(m->dg, i + 1));
        gsl_vector_set(m->brhs, i, gsl_vector_get(m->rhs, i + 1));
        if (i + 2 < M) {
            gsl_vector_set(m->bup, i, gsl_vector_get(m->up, i + 1));
            gsl_vector_set(m->blo, i, gsl_vector_get(m->lo, i + 1));
        }
    }
    if (gsl_linalg_solve_tridiag(m->bdg, m->bup, m->blo, m->brhs, m->by) != GSL_SUCCESS)
        return BK_ETOL;
    gsl_vector_set_zero(m->brhs);
    gsl_vector_set(m->brhs, 0, gsl_vector_get(m->lo, 0)); /* A[1][0] */
    if (gsl_linalg_solve_tridiag(m->bdg, m->bup, m->blo, m->brhs, m->bz) != GSL_SUCCESS)
        return BK_ETOL;
    /* the sum row: S_k = -zeta ds t_k.(iw_{k+1} c_{k+1} - iw_k c_k), and
     * sum rhs = zeta ds^2 sum_j c_j.u0_j */
    double num = 0.0, den = 0.0;
    for (size_t k = 0; k < M; k++) {
        double S = 0.0;
        for (size_t c = 0; c < d; c++)
            S -= m->zeta * m->ds * m->t[k * d + c] *
                 (m->iw[k + 1] * curv(m, m->t, k + 1, c) - m->iw[k] * curv(m, m->t, k, c));
        if (k == 0)
            den += S;
        else {
            num -= S * gsl_vector_get(m->by, k - 1);
            den -= S * gsl_vector_get(m->bz, k - 1);
        }
        for (size_t c = 0; c < d; c++)
            num += m->zeta * m->ds * m->ds * curv(m, m->t, k, c) * m->u0[k * d + c];
    }
    if (!(den != 0.0) || !isfinite(num / den))
        return BK_ETOL;
    phi[0] = num / den;
    for (size_t k = 1; k < M; k++)
        phi[k] = gsl_vector_get(m->by, k - 1) - phi[0] * gsl_vector_get(m->bz, k - 1);
    return BK_OK;
}

enum bk_status bkp_sim_tension(bkp_sim_model *m, const double *r, double *phi)
{
    size_t nn = (m->M + 1) * m->d;
    bkp_sim_slopes(m, r, m->t);
    bkp_sim_bend(m, r, m->Kr);
    for (size_t i = 0; i < nn; i++)
        m->u0[i] = -m->iw[i / m->d] * m->Kr[i];
    assemble(m);
    if (m->hinged) {
        enum bk_status st = solve_hinged(m, phi);
        if (st != BK_OK)
            return st;
    } else {
        if (gsl_linalg_solve_tridiag(m->dg, m->up, m->lo, m->rhs, m->x) != GSL_SUCCESS ||
            !finite_vec(m->x))
            return BK_ETOL;
        memcpy(phi, m->x->data, m->M * sizeof *phi);
    }
    for (size_t e = 0; e < m->M; e++)
        if (!isfinite(phi[e]))
            return BK_ETOL;
    return BK_OK;
}

void bkp_sim_tension_force(const bkp_sim_model *m, const double *phi, double *force)
{
    size_t d = m->d, M = m->M;
    for (size_t j = 0; j <= M; j++)
        for (size_t c = 0; c < d; c++) {
            double a = j >= 1 ? phi[j - 1] * m->t[(j - 1) * d + c] : 0.0;
            double b = j < M ? phi[j] * m->t[j * d + c] : 0.0;
            force[j * d + c] = m->iw[j] == 0.0 ? 0.0 : (a - b) / m->ds;
        }
}
