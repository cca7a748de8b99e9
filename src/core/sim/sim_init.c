/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_init.c — initial states of buckle/sim.h: mode amplitudes from a
 * spectrum (deterministic or Gaussian, GSL's RNG) on the rod's own modes
 * (sim_modes.c), or an explicit contour.
 *
 *   hinged ends, and the confined rod's mode spectra: the sines
 *       r_j = sum_n B_n sin(n pi j/M); a sine of wave number q_n = n pi/L
 *       carries the stored length q~_n^2 B_n^2/4 per unit length on the grid,
 *       q~_n = (2/ds) sin(q_n ds/2) (exact discrete Parseval sum), so a mode
 *       asked to store eps_n does so exactly on the grid;
 *   free ends with eps0(q), BK_SIM_UNIFORM_FIELD: r_j = sum_k A_k cos(pi k j/M)
 *       + B_k sin(pi k j/M), k = 1 .. M-1 (the 2L-periodic extension, one FFT),
 *       A and B of variance 2 eps_k/(d q~_k^2) each: stored length eps_k
 *       per length, uniform along the rod in the mean;
 *   free ends with eps0(q), BK_SIM_BENDING_MODES: the free rod's bending modes W_n (mean square 1)
 *       at k_n, cos(k_n L) cosh(k_n L) = 1, n = 1 .. M-2, each of weight
 *       pi/L as the theory sums them (adiabatic.h, BK_EPS0_FREE):
 *       eps_n = eps0(k_n) pi/L is mode n's stored length per length in the
 *       bulk (the theory's local, plane-wave sense: eps = q^2 <a^2>/2, Eq.
 *       golubo1's w^2 = 2 sum eps_n/q_n^2), amplitude variance
 *       2 eps_n/(d q~_n^2) per component.  For the thermal spectrum
 *       (Lambda = pi lp with two components, 2 pi lp with one) that is
 *       equipartition, <a_n^2> = kB T/(kappa k_n^4 L) (q~ for k in the
 *       grid's q^2).  A free mode stores more than its bulk share: near the
 *       ends, within ~1/k_n, int W_n'^2 ds = k_n^2 L (1 + 6/(k_n L)) (to
 *       e^(-k_n L); 2.21 k_1^2 L for n = 1), which the theory's free-mode sum
 *       leaves out; the grid's exact per-mode stored length is
 *       bkp_sim_modes.stored (docs/SIMULATION.md, "What disagrees"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>

#include "constants.h"
#include "sim_private.h"

/* free ends with eps0(q) on the free rod's bending modes (file comment) */
static int bending_modes(const bkp_sim_model *m, const bk_sim_params *p)
{
    return !m->hinged && p->init == BK_SIM_INIT_EPS0 && p->free_field == BK_SIM_BENDING_MODES;
}

/* free ends with eps0(q) on the 2L-periodic extension's cos and sin */
static int uniform_field(const bkp_sim_model *m, const bk_sim_params *p)
{
    return !m->hinged && p->init == BK_SIM_INIT_EPS0 && p->free_field != BK_SIM_BENDING_MODES;
}

/* log weight of mode n of a confined-rod spectrum (confined.h) */
static double log_weight(const bk_spectrum *sp, double n)
{
    switch (sp->kind) {
    case BK_SPECTRUM_FLAT: return 0.0;
    case BK_SPECTRUM_POWER: return -sp->beta * log(n);
    case BK_SPECTRUM_PEAKED: return -(n - sp->n0) * (n - sp->n0) / (2.0 * sp->w * sp->w);
    }
    return -INFINITY;
}

void bkp_sim_mode_eps(const bkp_sim_model *m, const bk_sim_params *p, double *eps)
{
    size_t M = m->M;
    for (size_t k = 0; k < M; k++)
        eps[k] = 0.0;
    if (p->init == BK_SIM_INIT_MODES) {
        size_t N = (size_t)floor(p->modes.N);
        double lmax = -INFINITY, sum = 0.0;
        for (size_t n = 1; n <= N; n++)
            lmax = fmax(lmax, log_weight(&p->modes, (double)n));
        for (size_t n = 1; n <= N; n++)
            sum += (eps[n] = exp(log_weight(&p->modes, (double)n) - lmax));
        for (size_t n = 1; n <= N; n++)
            eps[n] *= p->eps0 / sum;
    } else if (bending_modes(m, p)) {
        double dq = BKP_PI / m->L;
        for (size_t n = 1; n <= m->modes->n; n++)
            eps[n] = bk_eps0_eval(&p->spectrum, m->modes->k[n - 1]) * dq;
    } else if (p->init == BK_SIM_INIT_EPS0) {
        double dq = BKP_PI / m->L;
        for (size_t k = 1; k < M; k++)
            eps[k] = bk_eps0_eval(&p->spectrum, BKP_PI * (double)k / m->L) * dq;
    }
}

/* amplitudes of one component c: a[n-1] for mode n, from eps[n] */
static void amplitudes(const bkp_sim_model *m, const bkp_sim_modes *md, const bk_sim_params *p,
                       const double *eps, gsl_rng *rng, size_t c, double *a)
{
    int random = p->init == BK_SIM_INIT_EPS0 || p->random;
    double d = (double)m->d;
    for (size_t i = 0; i < md->n; i++) {
        /* the bulk stored length of amplitude 1: q~^2/2 (mean square 1), q~^2/4 (sines) */
        double e = eps[i + 1], unit = (md->free ? 0.5 : 0.25) * md->qt[i] * md->qt[i];
        if (!(e > 0.0))
            a[i] = 0.0;
        else if (!random)
            a[i] = c == 0 ? sqrt(e / unit) : 0.0;
        else
            a[i] = gsl_ran_gaussian(rng, sqrt(e / (d * unit)));
    }
}

/* the uniform field's cos (A) and sin (B) amplitudes of one component */
static void waves(const bkp_sim_model *m, const bkp_sim_modes *md, const double *eps,
                  gsl_rng *rng, double *A, double *B)
{
    for (size_t i = 0; i + 1 < m->M; i++) {
        double e = eps[i + 1], sd = sqrt(2.0 * e / (double)m->d) / md->qt[i];
        A[i] = e > 0.0 ? gsl_ran_gaussian(rng, sd) : 0.0;
        B[i] = e > 0.0 ? gsl_ran_gaussian(rng, sd) : 0.0;
    }
}

enum bk_status bkp_sim_initial(const bkp_sim_model *m, const bk_sim_params *p, const double *eps,
                               gsl_rng *rng, double *r, bk_error *err)
{
    size_t M = m->M, d = m->d;
    if (p->init == BK_SIM_INIT_CONTOUR) {
        memcpy(r, p->contour, (M + 1) * d * sizeof *r);
    } else {
        bkp_sim_modes sines, *md = m->modes;
        int own = !m->hinged && !bending_modes(m, p); /* a free rod on the sines/waves */
        if (own && bkp_sim_modes_init(md = &sines, M, m->L, 0) != BK_OK) {
            bkp_sim_modes_free(&sines);
            return bk_error_set(err, BK_ENOMEM, "", "out of memory for the initial state");
        }
        enum bk_status st = BK_OK;
        for (size_t c = 0; c < d && st == BK_OK; c++) {
            if (uniform_field(m, p)) {
                waves(m, md, eps, rng, m->amp, m->amp2);
                st = bkp_sim_waves_synth(md, m->amp, m->amp2, r + c, d);
            } else {
                amplitudes(m, md, p, eps, rng, c, m->amp);
                st = bkp_sim_modes_synth(md, m->amp, r + c, d);
            }
        }
        if (own)
            bkp_sim_modes_free(&sines);
        if (st != BK_OK)
            return bk_error_set(err, st, "", "the initial state's FFT failed");
    }
    if (m->hinged)
        for (size_t c = 0; c < d; c++)
            r[c] = r[M * d + c] = 0.0;
    return BK_OK;
}
