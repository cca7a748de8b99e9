/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_observe.c — the per-realisation observables of buckle/sim.h
 * (enum bk_sim_scalar) from a state: r at the nodes, Phi and phi at the
 * edges, and the stored length at tau = 0. */
#include <math.h>

#include "sim_private.h"

/* mean of v[e] over the edges whose midpoints lie in the middle quarter */
static double mid_mean(const bkp_sim_model *m, const double *v)
{
    double s = 0.0;
    size_t n = 0;
    for (size_t e = 0; e < m->M; e++) {
        double x = ((double)e + 0.5) / (double)m->M;
        if (x >= 0.375 && x <= 0.625) {
            s += v[e];
            n++;
        }
    }
    return n ? s / (double)n : 0.0;
}

/* trapezoid moments of x(s) = s - p(s) with p the node values of r_par */
typedef struct {
    double var_s, cov, var_p;
} moments;

static moments rpar_moments(const bkp_sim_model *m, const double *eps)
{
    size_t M = m->M;
    double ds = m->ds, L = m->L, p = 0.0;
    double ms = 0.0, mp = 0.0, ss = 0.0, sp = 0.0, pp = 0.0;
    for (size_t j = 0; j <= M; j++) {
        if (j > 0)
            p += eps[j - 1] * ds;
        double w = (j == 0 || j == M ? 0.5 : 1.0) * ds / L, s = (double)j * ds;
        ms += w * s;
        mp += w * p;
        ss += w * s * s;
        sp += w * s * p;
        pp += w * p * p;
    }
    moments o = {ss - ms * ms, sp - ms * mp, pp - mp * mp};
    return o;
}

static double delta_RG(const bkp_sim_model *m, const double *eps, const double *eps_init)
{
    moments a = rpar_moments(m, eps), b = rpar_moments(m, eps_init);
    double R2 = a.var_s - 2.0 * a.cov + a.var_p, R02 = b.var_s - 2.0 * b.cov + b.var_p;
    double dR2 = -2.0 * (a.cov - b.cov) + (a.var_p - b.var_p);
    double den = sqrt(fmax(R2, 0.0)) + sqrt(fmax(R02, 0.0));
    return den > 0.0 ? dR2 / den : 0.0;
}

static double w2(const bkp_sim_model *m, const double *r)
{
    size_t d = m->d, M = m->M;
    double tot = 0.0;
    for (size_t c = 0; c < d; c++) {
        double mean = 0.0, sq = 0.0;
        for (size_t j = 0; j <= M; j++) {
            double w = (j == 0 || j == M ? 0.5 : 1.0) / (double)M;
            mean += w * r[j * d + c];
            sq += w * r[j * d + c] * r[j * d + c];
        }
        tot += sq - mean * mean;
    }
    return fmax(tot, 0.0);
}

/* one component of r (stride d) into x without its rigid part c0 + c1 (s - L/2),
 * the weighted least squares on {1, s - L/2} (the free rod's null space of
 * the bending: no stored length, and not a bending mode; the sampled W_n are
 * orthogonal to it only to O(ds^2), so it would leak into every mode) */
static void without_rigid(const bkp_sim_model *m, const double *r, double *x)
{
    size_t M = m->M, d = m->d;
    double sw = 0.0, swr = 0.0, swx = 0.0, swxx = 0.0;
    for (size_t j = 0; j <= M; j++) {
        double u = (double)j * m->ds - 0.5 * m->L, w = m->w[j];
        sw += w;
        swr += w * r[j * d];
        swx += w * u * r[j * d];
        swxx += w * u * u;
    }
    double c0 = swr / sw, c1 = swx / swxx;
    for (size_t j = 0; j <= M; j++)
        x[j] = r[j * d] - c0 - c1 * ((double)j * m->ds - 0.5 * m->L);
}

/* the mode spectrum into m->spec: eps_n = u_n sum_c a_{n,c}^2, the least-squares
 * amplitudes on the rod's modes (sim_modes.c; free ends: of the contour
 * without its rigid part) and u_n the bulk stored length of amplitude 1,
 * q~_n^2/2 (bending modes, mean square 1) or q~_n^2/4 (sines) */
static void spectrum(const bkp_sim_model *m, const double *r)
{
    bkp_sim_modes *md = m->modes;
    double u = md->free ? 0.5 : 0.25;
    double *x = md->free ? m->rigid : NULL;
    for (size_t i = 0; i < m->M; i++)
        m->spec[i] = 0.0;
    for (size_t c = 0; c < m->d; c++) {
        if (x)
            without_rigid(m, r + c, x);
        if (bkp_sim_modes_fit(md, x ? x : r + c, x ? 1 : m->d, m->w, m->amp) != BK_OK)
            continue; /* cannot happen: the FFTs' tables are allocated */
        for (size_t i = 0; i < md->nspec; i++)
            m->spec[i] += u * md->qt[i] * md->qt[i] * m->amp[i] * m->amp[i];
    }
}

void bkp_sim_observe(const bkp_sim_model *m, const double *r, const double *Phi,
                     const double *phi, const double *eps_init, double *sc, double *eps)
{
    size_t M = m->M, d = m->d;
    bkp_sim_slopes(m, r, m->t);
    double stored = 0.0, released = 0.0, pm = 0.0;
    for (size_t e = 0; e < M; e++) {
        double t2 = 0.0;
        for (size_t c = 0; c < d; c++)
            t2 += m->t[e * d + c] * m->t[e * d + c];
        eps[e] = 0.5 * t2;
        stored += eps[e] * m->ds;
        released -= (eps[e] - eps_init[e]) * m->ds;
        pm += phi[e];
    }
    sc[BK_SIM_PHI_MEAN] = pm / (double)M;
    sc[BK_SIM_PHI_MID] = mid_mean(m, phi);
    double Pm = sc[BK_SIM_PHI_INT_MID] = mid_mean(m, Phi);
    double width = 0.0;
    if (!m->hinged && Pm != 0.0) {
        for (size_t e = 0; e < M; e++)
            width += (1.0 - Phi[e] / Pm) * m->ds;
        width *= 0.5;
    }
    sc[BK_SIM_WIDTH] = width;
    sc[BK_SIM_DELTA_R] = released;
    sc[BK_SIM_DELTA_RG] = delta_RG(m, eps, eps_init);
    sc[BK_SIM_W2] = w2(m, r);
    sc[BK_SIM_STORED] = stored / m->L;
    spectrum(m, r);
}
