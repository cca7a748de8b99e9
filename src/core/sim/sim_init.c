/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_init.c — initial states of buckle/sim.h: mode amplitudes from a
 * spectrum (deterministic or Gaussian, GSL's RNG), evaluated on the grid as
 * r_j = sum_k A_k cos(pi k j/M) + B_k sin(pi k j/M) with GSL's half-complex
 * FFT of length 2M (the 2L-periodic extension), or an explicit contour.
 *
 * Amplitudes are set for the discrete rod: a sine mode of wave number
 * q_k = k pi/L carries the stored length q~_k^2 B_k^2/4 per unit length on
 * the grid, q~_k = (2/ds) sin(q_k ds/2) (exact discrete Parseval sum), so a
 * mode asked to store eps_k does so exactly on the grid. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_randist.h>

#include "sim_private.h"

static double qtilde(const bkp_sim_model *m, size_t k)
{
    double q = M_PI * (double)k / m->L;
    return 2.0 / m->ds * sin(0.5 * q * m->ds);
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
    } else if (p->init == BK_SIM_INIT_EPS0) {
        double dq = M_PI / m->L;
        for (size_t k = 1; k < M; k++)
            eps[k] = bk_eps0_eval(&p->spectrum, M_PI * (double)k / m->L) * dq;
    }
}

/* r_j from the coefficients (data: half-complex, length 2M), component c */
static enum bk_status synth(const bkp_sim_model *m, double *data, double *r, size_t c)
{
    size_t n = 2 * m->M;
    gsl_fft_halfcomplex_wavetable *wt = gsl_fft_halfcomplex_wavetable_alloc(n);
    gsl_fft_real_workspace *ws = gsl_fft_real_workspace_alloc(n);
    enum bk_status st = BK_ENOMEM;
    if (wt && ws && gsl_fft_halfcomplex_backward(data, 1, n, wt, ws) == GSL_SUCCESS) {
        for (size_t j = 0; j <= m->M; j++)
            r[j * m->d + c] = data[j];
        st = BK_OK;
    }
    if (wt)
        gsl_fft_halfcomplex_wavetable_free(wt);
    if (ws)
        gsl_fft_real_workspace_free(ws);
    return st;
}

enum bk_status bkp_sim_initial(const bkp_sim_model *m, const bk_sim_params *p, const double *eps,
                               gsl_rng *rng, double *r, bk_error *err)
{
    size_t M = m->M, d = m->d;
    if (p->init == BK_SIM_INIT_CONTOUR) {
        memcpy(r, p->contour, (M + 1) * d * sizeof *r);
    } else {
        double *data = malloc(2 * M * sizeof *data);
        if (!data) {
            return bk_error_set(err, BK_ENOMEM, "", "out of memory for the initial state");
        }
        int random = p->init == BK_SIM_INIT_EPS0 || p->random;
        int sines_only = m->hinged || p->init == BK_SIM_INIT_MODES;
        enum bk_status st = BK_OK;
        for (size_t c = 0; c < d && st == BK_OK; c++) {
            memset(data, 0, 2 * M * sizeof *data);
            for (size_t k = 1; k < M; k++) {
                if (!(eps[k] > 0.0))
                    continue;
                double qt = qtilde(m, k), A = 0.0, B;
                if (!random) {
                    B = c == 0 ? 2.0 * sqrt(eps[k]) / qt : 0.0;
                } else if (sines_only) {
                    B = gsl_ran_gaussian(rng, 2.0 * sqrt(eps[k] / (double)d) / qt);
                } else {
                    double sd = sqrt(2.0 * eps[k] / (double)d) / qt;
                    A = gsl_ran_gaussian(rng, sd);
                    B = gsl_ran_gaussian(rng, sd);
                }
                data[2 * k - 1] = 0.5 * A;
                data[2 * k] = -0.5 * B;
            }
            st = synth(m, data, r, c);
        }
        free(data);
        if (st != BK_OK)
            return bk_error_set(err, st, "", "the initial state's FFT failed");
    }
    if (m->hinged)
        for (size_t c = 0; c < d; c++)
            r[c] = r[M * d + c] = 0.0;
    return BK_OK;
}
