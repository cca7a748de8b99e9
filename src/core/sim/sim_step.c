/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_step.c — the time stepping of buckle/sim.h, common to its two
 * integrators (BK_SIM_EXTRAPOLATION, sim_extrap.c; BK_SIM_ARK and BK_SIM_ARK5,
 * sim_ark.c):
 * the work arrays, the implicit matrix, the adaptive step loop and the
 * step-size law the cost estimate uses.
 *
 * Step control: an attempt returns its error estimate over tol, e; it is
 * accepted when e <= 1, and the next step is h 0.9 e^(-1/p), limited to
 * [h/5, 4h]; a rejected step is retried at h max(1/5, 0.9 e^(-1/p)) (p:
 * the order of the error estimate, 4, and 5 for BK_SIM_ARK5; from the
 * second retry at the same tau on, the order the retries show,
 * retry_step).  (A PI controller, Gustafsson's 0.7/0.4, took a third more
 * steps here; capping the step below one that jumped past the explicit
 * part's stability limit took more, too: that limit depends on the state.)
 * An attempt whose implicit matrix is not positive definite or whose
 * tension is not finite is retried at h/4.
 * The steps land exactly on the requested times. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_private.h"

#define SAFETY 0.9
#define GROW_MAX 4.0
#define SHRINK_MIN 0.2

enum bk_status bkp_sim_stepper_init(bkp_sim_stepper *st, bkp_sim_model *m, int method)
{
    memset(st, 0, sizeof *st);
    st->m = m;
    st->method = method;
    int ark = st->ark = method != BK_SIM_EXTRAPOLATION;
    st->order = ark ? bkp_sim_ark_order(method) : BKP_SIM_ORDER;
    size_t ny = st->ny = (m->M + 1) * m->d + m->M;
    size_t nvec = ark ? 2 * BKP_SIM_STAGES : BKP_SIM_ORDER * (BKP_SIM_ORDER + 1) / 2;
    st->work = calloc(nvec * ny, sizeof(double));
    double **v[] = {&st->y, &st->z, &st->ynew};
    for (size_t i = 0; i < 3; i++)
        *v[i] = calloc(ny, sizeof(double));
    double **p[] = {&st->phi0, &st->phin, &st->phi1, &st->phi2};
    for (size_t i = 0; i < 4; i++)
        *p[i] = calloc(m->M, sizeof(double));
    st->b = gsl_vector_alloc(m->nmov);
    if (!st->work || !st->y || !st->z || !st->ynew || !st->phi0 || !st->phin || !st->phi1 ||
        !st->phi2 || !st->b)
        return BK_ENOMEM;
    for (size_t k = 0; k < (ark ? (BKP_SIM_STAGES - 1) * m->d : BKP_SIM_ORDER); k++)
        if ((st->band[k] = gsl_matrix_alloc(m->nmov, 3)) == NULL)
            return BK_ENOMEM;
    if (ark && (!(st->bendP = calloc(3 * m->nmov * m->d, sizeof(double))) ||
                !(st->tG = calloc(2 * m->nmov, sizeof(double))) ||
                !(st->tH = calloc(2 * m->nmov, sizeof(double))) ||
                !(st->kap = calloc((m->M + 1) * m->d, sizeof(double))) ||
                !(st->kc = calloc((m->M + 1) * m->d, sizeof(double))) ||
                !(st->phiref = calloc((BKP_SIM_STAGES - 1) * m->M, sizeof(double)))))
        return BK_ENOMEM;
    if (ark)
        bkp_sim_band_tension_parts(m, NULL, st->tH); /* geometry only */
    st->T = st->work;
    for (int i = 0; ark && i < BKP_SIM_STAGES; i++) {
        st->FE[i] = st->work + (size_t)i * ny;
        st->FI[i] = st->work + (size_t)(BKP_SIM_STAGES + i) * ny;
    }
    st->h_min = INFINITY;
    return BK_OK;
}

void bkp_sim_stepper_free(bkp_sim_stepper *st)
{
    if (st == NULL)
        return;
    double *v[] = {st->work, st->y,   st->z,  st->ynew,   st->phi0,  st->phin, st->phi1,
                   st->phi2, st->kap, st->kc, st->phiref, st->bendP, st->tG,   st->tH};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        free(v[i]);
    if (st->b)
        gsl_vector_free(st->b);
    for (int k = 0; k < BKP_SIM_BANDS; k++)
        if (st->band[k])
            gsl_matrix_free(st->band[k]);
    memset(st, 0, sizeof *st);
}

/* The implicit matrices' parts (sim_private.h) */
/* Row i of bkp_sim_band_bending (node a = i + j0): K_kap = D^T diag(kap) D,
 * the curvature at node j (1 .. M-1) adds kap_j (1, -2, 1)^T (1, -2, 1) on
 * nodes j-1, j, j+1; entries summed in the order of j.  kj(n): the weight
 * of node n's curvature (0 at the ends).  inner: the curvatures of nodes
 * a-1, a, a+1 all exist and rows i+1, i+2 move; plain: kap NULL (each
 * weight k); constants, for the compiler. */
__attribute__((always_inline)) static inline void bending_row(const bkp_sim_model *m, double k,
                                                              const double *kap, size_t comp,
                                                              size_t i, int inner, int plain,
                                                              double *A)
{
    size_t M = m->M, a = i + m->j0, n = m->nmov;
#define KJ(q) ((inner || ((q) >= 1 && (q) < M)) ? (plain ? k : k * kap[(q)*m->d + comp]) : 0.0)
    double km = inner || a >= 1 ? KJ(a - 1) : 0.0, k0 = KJ(a), kp = KJ(a + 1), v = 0.0;
#undef KJ
    v += km;
    v += 4.0 * k0;
    v += kp;
    A[3 * i] = v;
    v = 0.0;
    v += -2.0 * k0;
    v += -2.0 * kp;
    A[3 * i + 1] = inner || i + 1 < n ? v : 0.0;
    A[3 * i + 2] = inner || i + 2 < n ? kp : 0.0;
}

void bkp_sim_band_bending(const bkp_sim_model *m, double g, const double *kap, size_t comp,
                          gsl_matrix *AB)
{
    size_t M = m->M, j0 = m->j0, n = m->nmov, i = 0;
    double k = g / (m->ds * m->ds * m->ds * m->ds);
    double *A = AB->data;
    /* the inner rows [lo, end): nodes 2 .. M-2 (i + j0), rows i+1, i+2 move */
    size_t lo = 2 - j0, end = n >= 2 ? n - 2 : 0; /* j0 is 0 or 1 */
    if (M < end + j0 + 1)
        end = M >= j0 + 1 ? M - j0 - 1 : 0;
    for (; i < n && i < lo; i++)
        bending_row(m, k, kap, comp, i, 0, kap == NULL, A);
    if (kap == NULL)
        for (; i < end; i++)
            bending_row(m, k, NULL, comp, i, 1, 1, A);
    else
        for (; i < end; i++)
            bending_row(m, k, kap, comp, i, 1, 0, A);
    for (; i < n; i++)
        bending_row(m, k, kap, comp, i, 0, kap == NULL, A);
}

void bkp_sim_band_friction(const bkp_sim_model *m, gsl_matrix *AB)
{
    for (size_t i = 0; i < m->nmov; i++)
        AB->data[3 * i] += m->w[i + m->j0];
}

void bkp_sim_band_tension_parts(const bkp_sim_model *m, const double *phi, double *G)
{
    size_t n = m->nmov, M = m->M;
    for (size_t i = 0; i < n; i++) {
        size_t a = i + m->j0; /* node: its edges a-1 and a, the coupling to a+1 by edge a */
        double pa = a >= 1 ? (phi ? phi[a - 1] : 1.0) : 0.0; /* edge a-1 */
        double pb = a < M ? (phi ? phi[a] : 1.0) : 0.0;      /* edge a */
        G[2 * i] = pa + pb;
        G[2 * i + 1] = i + 1 < n ? -pb : 0.0;
    }
}

/* W + g K over the movable nodes (D: second differences at the interior
 * nodes, K = D^T D / ds^4), in GSL's symmetric band storage AB(i, k) =
 * A(i, i + k), and its LDL^T factors (bkp_penta_factor).  BK_ETOL if it is
 * not positive definite. */
enum bk_status bkp_sim_factor(const bkp_sim_model *m, double g, gsl_matrix *AB)
{
    bkp_sim_band_bending(m, g, NULL, 0, AB);
    bkp_sim_band_friction(m, AB);
    return bkp_penta_factor(AB);
}

/* ARK's drift of the mean tension pbar after an accepted step H (phi0 ->
 * phin; sim_ark.c, stage_matrix): the divided differences drift[0] =
 * [tau_n+1, tau_n] pbar and, from the second step on, drift[1] = [tau_n+1,
 * tau_n, tau_n-1] pbar of the quadratic through the last three accepted
 * means, and drift[2] = pbar(tau_n+1) */
static void tension_history(bkp_sim_stepper *st, double H)
{
    size_t M = st->m->M;
    v2 s0 = {0.0, 0.0}, s1 = s0; /* two entries at a time */
    size_t k = 0;
    for (; k + 1 < M; k += 2)
        s0 += load2(st->phi0 + k), s1 += load2(st->phin + k);
    double p0 = s0[0] + s0[1], p1 = s1[0] + s1[1];
    for (; k < M; k++)
        p0 += st->phi0[k], p1 += st->phin[k];
    double d1 = (p1 - p0) / ((double)M * H);
    st->drift[1] = st->rate_ok ? (d1 - st->drift[0]) / (H + st->h_prev) : 0.0;
    st->drift[0] = d1;
    st->drift[2] = p1 / (double)M;
    st->rate_ok = st->rate_ok ? 2 : 1;
    st->h_prev = H;
}

/* the next step after an attempt with error ratio e, order the error
 * estimate's (or, for a retry, the one the retries show: retry_step) */
static double next_step(double H, double e, double order)
{
    double f = e > 0.0 ? SAFETY * pow(e, -1.0 / order) : GROW_MAX;
    return H * fmin(GROW_MAX, fmax(SHRINK_MIN, f));
}

/* The retry after attempt H failed (s) or was rejected with error ratio e
 * > 1.  The first retry assumes the estimate's order; a second one at the
 * same tau measures the order the two attempts show, p = log(e'/e) /
 * log(H'/H) in [1, order], and shrinks with it: on fine grids the stiff
 * modes reduce the order (ARK5, hinged M = 512, late times: e 5.45, 2.28,
 * 1.35 at H 4.6e-5, 3.0e-5, 2.3e-5, p ~ 2), and the full order's
 * shrinking took three to five retries per rejected step. */
static double retry_step(bkp_sim_stepper *st, double H, double e, enum bk_status s)
{
    if (s != BK_OK) {
        st->rej_h = 0.0;
        return 0.25 * H;
    }
    double p = st->order;
    if (st->rej_h > H && st->rej_e > e)
        p = fmin(p, fmax(1.0, log(st->rej_e / e) / log(st->rej_h / H)));
    st->rej_h = H;
    st->rej_e = e;
    return next_step(H, e, p); /* e > 1: the factor is below SAFETY, no growth */
}

enum bk_status bkp_sim_step_poll(double tau, double tau_end, size_t steps_left, const char *hint,
                                 bk_error *err)
{
    if (bk_interrupted())
        return bk_error_set(err, BK_ECANCELED, "", "interrupted at tau = %.6g", tau);
    if (steps_left == 0)
        return bk_error_set(err, BK_EMAXITER, "max_steps",
                            "max_steps reached at tau = %.6g (before %.6g): %s", tau, tau_end,
                            hint);
    return BK_OK;
}

enum bk_status bkp_sim_step_accepted(bkp_sim_stepper *st, double *tau, double H, int last,
                                     double tau_end, const bk_sim_params *p, double done,
                                     double share, double tau_final, bk_error *err)
{
    *tau = last ? tau_end : *tau + H;
    st->steps++;
    st->h_min = fmin(st->h_min, H);
    st->h_max = fmax(st->h_max, H);
    if (p->progress && p->progress(p->progress_ctx, done + share * (*tau / tau_final)))
        return bk_error_set(err, BK_ECANCELED, "",
                            "cancelled by the progress callback at tau = %.6g", *tau);
    return BK_OK;
}

enum bk_status bkp_sim_advance(bkp_sim_stepper *st, double *tau, double tau_end, double tau_final,
                               double tol, size_t *steps_left, const bk_sim_params *p,
                               double done, double share, bk_error *err)
{
    while (*tau < tau_end) {
        enum bk_status ps = bkp_sim_step_poll(*tau, tau_end, *steps_left,
                                              "ask fewer grid points, a larger tol or a larger "
                                              "max_steps",
                                              err);
        if (ps != BK_OK)
            return ps;
        double H = p->h_fixed > 0.0 ? p->h_fixed : st->h;
        if (H >= (tau_end - *tau) * (1.0 - 1e-6)) /* no sliver of a last step */
            H = tau_end - *tau;
        int last = H >= tau_end - *tau;
        if (!(H > 4.0 * DBL_EPSILON * *tau) || !(H > 0.0))
            return bk_error_set(err, BK_ETOL, "tol",
                                "the step fell to %.3g at tau = %.6g, below the rounding level "
                                "of tau: ask a larger tol",
                                H, *tau);
        double e = INFINITY;
        enum bk_status s = st->ark ? bkp_sim_attempt_ark(st, H, tol, &e)
                                   : bkp_sim_attempt_extrap(st, H, tol, &e);
        (*steps_left)--;
        if (p->h_fixed > 0.0 && s != BK_OK) /* a fixed step cannot shrink: say so */
            return bk_error_set(err, BK_ETOL, "h_fixed",
                                "the fixed step %.3g failed at tau = %.6g (the state or its "
                                "tension stopped being finite): ask a smaller h_fixed or "
                                "adaptive steps",
                                H, *tau);
        if (p->h_fixed > 0.0)
            e = 0.0; /* fixed steps: always accepted */
        if (s != BK_OK || e > 1.0) {
            st->rejected++;
            st->h = retry_step(st, H, e, s);
            continue;
        }
        if (st->ark)
            tension_history(st, H);
        memcpy(st->y, st->ynew, st->ny * sizeof *st->y);
        memcpy(st->phi0, st->phin, st->m->M * sizeof *st->phi0);
        double hn = next_step(H, e, st->order);
        st->rej_h = 0.0;
        st->h = last ? fmax(st->h, hn) : hn; /* a clipped last step does not shrink h */
        enum bk_status as =
            bkp_sim_step_accepted(st, tau, H, last, tau_end, p, done, share, tau_final, err);
        if (as != BK_OK)
            return as;
    }
    return BK_OK;
}

/* Calibration of the step-size law (hinged flat N = 8, M = 128, tau = 1e-6
 * .. 1 in half decades: 135 attempts at tol 1e-5, 1311 at 1e-9): steps per
 * decade of tau ~ STEPS_PER_DECADE tol^(-1/BKP_SIM_ORDER) once the step has
 * grown from the first step (1e-3 ds^4, GROW_MAX per step) to the accuracy
 * limit; one more per requested time, and rejections (~10 %).  BK_SIM_ARK
 * gets the same law: on that rod it takes 2.2 (tol 1e-5) to 3.6 (1e-9)
 * times fewer steps, so the law is an upper bound there, but on flat N = 32
 * (M = 512, tol 1e-7) its explicit part limits the step to 0.8 times the
 * extrapolation's, and on a free rod storing much length in short modes
 * (sim_ark.c) to a tenth: there the estimate is low and the interrupt
 * hook has to stop the run. */
#define STEPS_PER_DECADE 0.55
#define FIRST_STEP_FACTOR 1e-3

double bkp_sim_first_step(double ds, double tau0)
{
    return fmin(tau0, FIRST_STEP_FACTOR * pow(ds, 4.0));
}

double bkp_sim_steps_estimate(const bk_sim_params *p, double ds, const double *tau, size_t n)
{
    double tend = tau[n - 1];
    if (p->h_fixed > 0.0)
        return ceil(tend / p->h_fixed) + (double)n;
    double h0 = bkp_sim_first_step(ds, tau[0]);
    double decades = log10(fmax(tend / h0, 1.0));
    double per_decade = STEPS_PER_DECADE * pow(p->tol, -1.0 / BKP_SIM_ORDER);
    double growth =
        log(fmax(tau[0] * pow(p->tol, 1.0 / BKP_SIM_ORDER) / h0, 1.0)) / log(GROW_MAX);
    return 1.1 * (decades * per_decade + growth) + (double)n + 1.0;
}
