/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_noise.c — thermal noise during relaxation (buckle/sim.h, "Thermal
 * noise"): the stochastic integrator of
 *
 *     d_tau r = -r'''' - (phi r')' + eta,
 *     <eta_c(s, tau) eta_c'(s', tau')> = (2/lp) delta_cc' delta(s - s') delta(tau - tau'),
 *
 * Eq. perp-eq-motion with the solvent's random force (zeta_perp d_t r = ...
 * + xi, <xi xi> = 2 kB T zeta_perp delta delta) in the reduced units of
 * DESIGN (tau = kappa t/zeta_perp, lp = kappa/(kB T) in the length unit),
 * and phi the Lagrange multiplier of the local constraint (sim_model.c).
 *
 * One step of size h from r_n (W: friction weights w_j, K: the bending
 * matrix, both as sim_step.c's bkp_sim_factor builds them):
 *
 *  1. the random force eta = sqrt(2 h w_j/(lp ds)) z_j per movable node and
 *     component (node j's increment has variance 2h/(lp w_j ds)), plus
 *     (h/sqrt(lp ds)) D^T z'/ds^2 over the interior curvatures (D the
 *     curvature stencil, K = D^T D/ds^4), z, z' standard normal (GSL's
 *     ziggurat, the realisation's stream); for free ends its rigid part
 *     (translation, rotation: the null space of K) is removed, so the rod's
 *     frame stays the one its initial state fixes;
 *  2. the implicit bending step (W + h K) y~ = W r_n + eta;
 *  3. the tension phi as the Lagrange multiplier of the constraint for the
 *     whole move dr = y~ - r_n + h W^-1 F(phi) (the tension force F explicit,
 *     on the slopes t of r_n): each edge's stored length changes exactly by
 *     t.dt + |dt|^2/2 (the Ito term), which Newton's method solves with the
 *     model's tridiagonal system (sim_model.c: the rate (y~ - r_n)/h for the
 *     bending rate, row slopes t + dt, the rate -|dt|^2/(2h)), to
 *     NEWTON_TOL in the slope changes; the stored length a free rod gains
 *     from the noise thus pulls its ends in.  Hinged ends add a global law,
 *     the stored length's conservation, which an explicit uniform tension
 *     cannot always meet in one step (its kick on the grid's stiff modes
 *     grows quadratically): the uniform part of phi is applied instead as
 *     the exact flow of a uniform tension over the step on the sines (exact
 *     eigenvectors), its level the root of the conservation law
 *     (uniform_flow), and Newton's residual is corrected by the difference;
 *     the stored length is conserved to rounding;
 *  4. r_{n+1} = r_n + dr, Phi += h phi; the reported tension is the step's phi,
 *     a white noise of variance ~ 1/h in the time: Phi is its integral.
 *
 * Why implicit Euler with the curvature noise: for the linear rod the step
 * is (1 + h lambda) a' = a + noise per mode, whose stationary variance
 * sigma^2/(h lambda (2 + h lambda)) is the equilibrium 1/(lp ds lambda)
 * exactly when sigma^2 = (2h/(lp ds))(1 + h lambda/2): the curvature noise
 * is the h lambda/2 part, so every mode gets its equipartition variance
 * whatever h q^4 is (without it, 1/(1 + h lambda/2) of it: test_sim_noise
 * turns red), and stiff modes (h q^4 >> 1) are redrawn from equilibrium at
 * every step.  The trapezoidal rule (Crank-Nicolson) has the exact variance
 * too, but a stiff mode's factor (1 - h lambda/2)/(1 + h lambda/2) -> -1
 * keeps it from relaxing (a rod heated from straight lags by h^2 lambda/16),
 * and the tension's white noise, which multiplies every mode, grows a mode
 * whose factor is near -1 sooner.  The price: order 1 in the relaxation of
 * the resolved modes (a rate error h lambda/2), as the explicit tension.
 *
 * Step schedule (deterministic, so that no error estimate selects steps on a
 * noise path): h = rho (tau + tau_g), tau_g = ds^4/16 (the grid's fastest
 * relaxation time), rho = sqrt(tol) (the mode relaxing on the time tau
 * itself relaxes with a rate error rho/2), at most rho (L/pi)^4 and a grid
 * cap GRID_CAP x ds^4 (times sqrt(tol)/RHO_REF below RHO_REF): the explicit
 * tension's white noise kicks the stiff
 * modes by ~ sqrt(h) q^2 per step, and beyond the cap Newton's method stops
 * converging (measured, see the constants).  The steps land on the requested
 * times; h_fixed > 0 replaces the schedule.  A noise run therefore costs
 * ~ tau_end/(GRID_CAP ds^4) steps once tau exceeds the cap's time: O(M^4)
 * per unit time, the price of resolving the grid's bending time. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>

#include "constants.h"
#include "sim_private.h"

#define NEWTON_ITER 10 /* tension solves per step, at most */
/* the step's grid cap h <= this x ds^4 (file comment, "Step schedule"),
 * measured: free, M = 32, lp = 10, from straight, 1 ds^4 .. 10 ds^4 converge
 * (a few steps in 1e5 at 10 not to NEWTON_TOL), 30 ds^4 fails; hinged, M = 8
 * and 16, eps0 = 0.02, 0.04 ds^4 runs, 0.1 ds^4 fails within tau = 0.02 */
#define GRID_CAP_FREE 1.0
#define GRID_CAP_HINGED 0.04
/* the grid caps hold at rho = sqrt(tol) = RHO_REF and scale with rho below:
 * a smaller tol is the lever when a step fails (measured: hinged, M = 8, a
 * tensile state storing 1/6 of its thermal length, 0.02 ds^4 fails for two
 * seeds of three, 0.004 ds^4 (tol 1e-6) runs all three) */
#define RHO_REF 1e-2
#define NEWTON_TOL 1e-12 /* change of the slope changes, relative to the largest, that ends it */
#define FLOW_ITER 60     /* Newton steps of the uniform flow's root, at most */
#define FLOW_TOL 1e-14

static void nz_zero(bkp_sim_noise *nz)
{
    memset(nz, 0, sizeof *nz);
}

void bkp_sim_noise_free(bkp_sim_noise *nz)
{
    if (nz == NULL)
        return;
    double *v[] = {nz->eta,  nz->ytil, nz->ut,  nz->dr,   nz->next,  nz->trow,
                   nz->corr, nz->kick, nz->amp, nz->rate, nz->rate2, nz->dphi};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        free(v[i]);
    if (nz->AB)
        gsl_matrix_free(nz->AB);
    if (nz->b)
        gsl_vector_free(nz->b);
    nz_zero(nz);
}

/* the schedule's constants (file comment) */
static void schedule(const bk_sim_params *p, double ds, double *rho, double *tau_g, double *cap)
{
    double lq = p->L / BKP_PI, ds4 = ds * ds * ds * ds;
    *rho = sqrt(p->tol);
    *tau_g = ds4 / 16.0;
    double grid = (p->ends == BK_SIM_HINGED ? GRID_CAP_HINGED : GRID_CAP_FREE) * ds4;
    *cap = fmin(*rho * lq * lq * lq * lq, grid * fmin(1.0, *rho / RHO_REF));
}

enum bk_status bkp_sim_noise_init(bkp_sim_noise *nz, const bkp_sim_model *m,
                                  const bk_sim_params *p)
{
    nz_zero(nz);
    size_t nn = (m->M + 1) * m->d;
    nz->lp = p->noise_lp;
    schedule(p, m->ds, &nz->rho, &nz->tau_g, &nz->h_cap);
    double **nv[] = {&nz->eta,  &nz->ytil, &nz->ut,   &nz->dr, &nz->next,
                     &nz->trow, &nz->corr, &nz->kick, &nz->amp};
    for (size_t i = 0; i < sizeof nv / sizeof nv[0]; i++)
        if ((*nv[i] = calloc(nn, sizeof(double))) == NULL)
            return BK_ENOMEM;
    double **ev[] = {&nz->rate, &nz->rate2, &nz->dphi};
    for (size_t i = 0; i < sizeof ev / sizeof ev[0]; i++)
        if ((*ev[i] = calloc(m->M, sizeof(double))) == NULL)
            return BK_ENOMEM;
    nz->AB = gsl_matrix_alloc(m->nmov, 3);
    nz->b = gsl_vector_alloc(m->nmov);
    return nz->AB && nz->b ? BK_OK : BK_ENOMEM;
}

double bkp_sim_noise_steps(const bk_sim_params *p, double ds, double tau_end)
{
    if (p->h_fixed > 0.0)
        return ceil(tau_end / p->h_fixed);
    double rho, tg, cap;
    schedule(p, ds, &rho, &tg, &cap);
    double tc = cap / rho - tg; /* where rho (tau + tau_g) reaches the cap */
    if (tau_end <= tc)
        return ceil(log((tau_end + tg) / tg) / rho);
    return ceil(log((tc + tg) / tg) / rho + (tau_end - tc) / cap);
}

/* Step 1 (file comment): the random force of one component c into nz->eta. */
static void random_force(bkp_sim_noise *nz, const bkp_sim_model *m, gsl_rng *rng, double h,
                         size_t c)
{
    size_t M = m->M, d = m->d;
    double a = 2.0 * h / (nz->lp * m->ds), k = h / (sqrt(nz->lp * m->ds) * m->ds * m->ds);
    for (size_t j = 0; j <= M; j++)
        nz->eta[j * d + c] =
            m->iw[j] != 0.0 ? sqrt(a * m->w[j]) * gsl_ran_gaussian_ziggurat(rng, 1.0) : 0.0;
    if (!m->hinged) { /* remove translation and rotation: v^T eta = 0 for v = 1, s - L/2 */
        double s0 = 0.0, s1 = 0.0, n0 = 0.0, n1 = 0.0;
        for (size_t j = 0; j <= M; j++) {
            double x = (double)j * m->ds - 0.5 * m->L;
            s0 += nz->eta[j * d + c];
            s1 += x * nz->eta[j * d + c];
            n0 += m->w[j];
            n1 += m->w[j] * x * x;
        }
        for (size_t j = 0; j <= M; j++) {
            double x = (double)j * m->ds - 0.5 * m->L;
            nz->eta[j * d + c] -= m->w[j] * (s0 / n0 + x * s1 / n1);
        }
    }
    for (size_t i = 1; i < M; i++) { /* the curvature noise, D^T z' (null on rigid motion) */
        double z = k * gsl_ran_gaussian_ziggurat(rng, 1.0);
        double *e = nz->eta + c;
        if (m->iw[i - 1] != 0.0)
            e[(i - 1) * d] += z;
        e[i * d] -= 2.0 * z;
        if (m->iw[i + 1] != 0.0)
            e[(i + 1) * d] += z;
    }
}

/* v <- (W + h K)^-1 v per component (the factors nz->AB), 0 at fixed nodes */
static void filter(bkp_sim_noise *nz, const bkp_sim_model *m, double *v)
{
    size_t d = m->d;
    double *bv = nz->b->data;
    for (size_t c = 0; c < d; c++) {
        for (size_t i = 0; i < m->nmov; i++)
            bv[i] = v[(i + m->j0) * d + c];
        bkp_penta_solve(nz->AB, bv);
        for (size_t j = 0; j <= m->M; j++)
            v[j * d + c] = m->iw[j] == 0.0 ? 0.0 : bv[j - m->j0];
    }
}

/* Step 2: y~ of every component, and the rate correction ut that makes the
 * model's bending rate -W^-1 K r_n the step's (y~ - r_n)/h. */
static enum bk_status implicit_step(bkp_sim_noise *nz, bkp_sim_model *m, gsl_rng *rng,
                                    const double *r, double h)
{
    size_t M = m->M, d = m->d;
    if (bkp_sim_factor(m, h, nz->AB) != BK_OK)
        return BK_ETOL; /* W + h K is positive definite: cannot happen */
    for (size_t c = 0; c < d; c++) {
        random_force(nz, m, rng, h, c);
        for (size_t j = 0; j <= M; j++)
            nz->ytil[j * d + c] = m->w[j] * r[j * d + c] + nz->eta[j * d + c];
    }
    filter(nz, m, nz->ytil);
    bkp_sim_slopes(m, r, m->t);
    bkp_sim_curvatures(m);
    bkp_sim_bend(m, r, m->Kr);
    for (size_t j = 0; j <= M; j++)
        for (size_t c = 0; c < d; c++) {
            size_t i = j * d + c;
            nz->ut[i] = (nz->ytil[i] - r[i]) / h + m->iw[j] * m->Kr[i];
        }
    return BK_OK;
}

/* The Newton iterate's row slopes t_e + dt_e and the rate -|dt_e|^2/(2h)
 * of the move nz->dr (file comment, step 3); returns the largest |dt|. */
static double newton_rows(bkp_sim_noise *nz, const bkp_sim_model *m, double h)
{
    size_t d = m->d;
    double ids = 1.0 / m->ds, big = 0.0;
    for (size_t e = 0; e < m->M; e++) {
        double s = 0.0;
        for (size_t c = 0; c < d; c++) {
            size_t i = e * d + c;
            double dt = (nz->dr[i + d] - nz->dr[i]) * ids;
            nz->trow[i] = m->t[i] + dt;
            s += dt * dt;
            big = fmax(big, fabs(dt));
        }
        nz->rate[e] = -0.5 * s / h;
    }
    return big;
}

/* Hinged ends: the uniform part of the tension as the exact flow of the
 * uniform tension force over the step, a_n -> a_n exp(u h q~_n^2) on the
 * sines (exact eigenvectors, sim.h), u the root of the conservation law
 * S(u) = sum_{n,c} q~_n^2/4 a_{n,c}^2 exp(2 u h q~_n^2) L = S0 (discrete
 * Parseval: S is the grid's stored length), monotone and convex in u, so
 * Newton's method converges (monotonically once above the root); the move nz->next is
 * r_n + v flowed, minus r_n.  Returns u. */
static double uniform_flow(bkp_sim_noise *nz, bkp_sim_model *m, const double *r, const double *v,
                           double h, double S0, double u)
{
    size_t M = m->M, d = m->d, nn = (M + 1) * d, n = M - 1;
    bkp_sim_modes *md = m->modes;
    for (size_t i = 0; i < nn; i++)
        nz->next[i] = r[i] + v[i];
    for (size_t c = 0; c < d; c++)
        (void)bkp_sim_modes_project(md, nz->next + c, d, m->w, nz->amp + c * n);
    for (int it = 0; it < FLOW_ITER; it++) {
        double S = 0.0, dS = 0.0;
        for (size_t c = 0; c < d; c++)
            for (size_t i = 0; i < n; i++) {
                double q2 = md->qt[i] * md->qt[i], a = nz->amp[c * n + i];
                double x = 0.25 * q2 * a * a * m->L * exp(2.0 * u * h * q2);
                S += x;
                dS += 2.0 * h * q2 * x;
            }
        if (!(dS > 0.0) || S == S0) /* a straight rod (no root), or the root */
            break;
        double du = (S - S0) / dS; /* Newton: from above the root it descends monotonically,
                                      from below it overshoots once to above */
        u -= du;
        if (fabs(du) * h * md->qt[n - 1] * md->qt[n - 1] <= FLOW_TOL)
            break;
    }
    for (size_t c = 0; c < d; c++) {
        for (size_t i = 0; i < n; i++)
            nz->amp[c * n + i] *= exp(u * h * md->qt[i] * md->qt[i]);
        (void)bkp_sim_modes_synth(md, nz->amp + c * n, nz->next + c, d);
    }
    for (size_t c = 0; c < d; c++)
        nz->next[c] = nz->next[M * d + c] = 0.0;
    for (size_t i = 0; i < nn; i++)
        nz->next[i] -= r[i];
    return u;
}

/* the grid's stored length sum_e eps_e ds of r */
static double stored(const bkp_sim_model *m, const double *r)
{
    double S = 0.0, ids = 1.0 / m->ds;
    for (size_t i = 0; i < m->M * m->d; i++) {
        double t = (r[i + m->d] - r[i]) * ids;
        S += 0.5 * t * t * m->ds;
    }
    return S;
}

/* Step 3: the tension by Newton's method on the exact change of the stored
 * length, and the move; for hinged ends the uniform part by uniform_flow,
 * the rest explicit, the model's rate corrected by the difference (so its
 * residual is the move's exact one and only its Jacobian is approximate). */
static enum bk_status constrained_move(bkp_sim_noise *nz, bkp_sim_stepper *st, const double *r,
                                       double h)
{
    bkp_sim_model *m = st->m;
    size_t M = m->M, d = m->d, nn = (M + 1) * d;
    double S0 = m->hinged ? stored(m, r) : 0.0, u = 0.0;
    for (size_t i = 0; i < nn; i++)
        nz->dr[i] = nz->ytil[i] - r[i];
    memcpy(nz->corr, nz->ut, nn * sizeof *nz->corr);
    enum bk_status s = BK_OK;
    for (int it = 0; it < NEWTON_ITER && s == BK_OK; it++) {
        double big = newton_rows(nz, m, h);
        m->u_extra = nz->corr;
        m->eps_rate = nz->rate;
        m->t_row = nz->trow;
        s = bkp_sim_tension(m, r, nz->dphi); /* leaves m->t of r_n */
        m->u_extra = m->eps_rate = m->t_row = NULL;
        st->evals++;
        nz->iters++;
        if (s != BK_OK)
            break;
        double pm = 0.0; /* hinged: the uniform part goes to uniform_flow */
        for (size_t e = 0; m->hinged && e < M; e++)
            pm += nz->dphi[e] / (double)M;
        for (size_t e = 0; e < M; e++)
            nz->dphi[e] -= pm;
        bkp_sim_tension_force(m, nz->dphi, m->force);
        for (size_t j = 0; j <= M; j++)
            for (size_t c = 0; c < d; c++) {
                size_t i = j * d + c;
                nz->kick[i] = (nz->corr[i] - nz->ut[i]) * h + nz->ytil[i] - r[i] +
                              h * m->iw[j] * m->force[i]; /* the model's move */
                nz->next[i] = nz->ytil[i] - r[i] + h * m->iw[j] * m->force[i];
            }
        if (m->hinged) {
            u = uniform_flow(nz, m, r, nz->next, h, S0, it ? u : pm);
            /* the model's move had pm explicit: corr makes its next residual exact */
            double *kf = nz->kick;
            for (size_t e = 0; e < M; e++)
                nz->rate2[e] = pm;
            bkp_sim_tension_force(m, nz->rate2, m->force);
            for (size_t j = 0; j <= M; j++)
                for (size_t c = 0; c < d; c++) {
                    size_t i = j * d + c;
                    kf[i] += h * m->iw[j] * m->force[i];
                    nz->corr[i] += (nz->next[i] - kf[i]) / h;
                }
        }
        double change = 0.0; /* of the slope changes */
        for (size_t i = 0; i < M * d; i++)
            change =
                fmax(change, fabs(nz->next[i + d] - nz->next[i] - nz->dr[i + d] + nz->dr[i]));
        memcpy(nz->dr, nz->next, nn * sizeof *nz->dr);
        change /= m->ds;
        if (change <= NEWTON_TOL * big)
            break;
    }
    for (size_t e = 0; e < M; e++)
        nz->dphi[e] += u;
    return s;
}

/* One step of size h from st->y; the tension into st->phi0. */
static enum bk_status noise_step(bkp_sim_noise *nz, bkp_sim_stepper *st, gsl_rng *rng, double h)
{
    bkp_sim_model *m = st->m;
    size_t M = m->M, nn = (M + 1) * m->d;
    double *r = st->y, *Phi = st->y + nn;
    enum bk_status s = implicit_step(nz, m, rng, r, h);
    if (s == BK_OK)
        s = constrained_move(nz, st, r, h);
    if (s != BK_OK)
        return s;
    for (size_t i = 0; i < nn; i++) {
        r[i] += nz->dr[i];
        if (!isfinite(r[i]))
            return BK_ETOL;
    }
    for (size_t e = 0; e < M; e++) {
        Phi[e] += h * nz->dphi[e];
        st->phi0[e] = nz->dphi[e];
    }
    return BK_OK;
}

enum bk_status bkp_sim_noise_advance(bkp_sim_noise *nz, bkp_sim_stepper *st, gsl_rng *rng,
                                     double *tau, double tau_end, double tau_final,
                                     size_t *steps_left, const bk_sim_params *p, double done,
                                     double share, bk_error *err)
{
    while (*tau < tau_end) {
        enum bk_status ps =
            bkp_sim_step_poll(*tau, tau_end, *steps_left,
                              "a noise run takes about ln(tau/tau_g)/sqrt(tol) steps; ask a "
                              "larger tol, a coarser grid or a larger max_steps",
                              err);
        if (ps != BK_OK)
            return ps;
        double H = p->h_fixed > 0.0 ? p->h_fixed : fmin(nz->rho * (*tau + nz->tau_g), nz->h_cap);
        int last = H >= (tau_end - *tau) * (1.0 - 1e-6); /* no sliver of a last step */
        if (last)
            H = tau_end - *tau;
        (*steps_left)--;
        if (noise_step(nz, st, rng, H) != BK_OK)
            return bk_error_set(err, BK_ETOL, p->h_fixed > 0.0 ? "h_fixed" : "tol",
                                "a noise step of %.3g failed at tau = %.6g (the state or its "
                                "tension stopped being finite): ask a smaller %s",
                                H, *tau, p->h_fixed > 0.0 ? "h_fixed" : "tol");
        enum bk_status as =
            bkp_sim_step_accepted(st, tau, H, last, tau_end, p, done, share, tau_final, err);
        if (as != BK_OK)
            return as;
    }
    return BK_OK;
}
