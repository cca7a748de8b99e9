/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_private.h — internal to the simulation module (sim*.c): the grid,
 * the model's operators (sim_model.c), the stepper (sim_step.c), the
 * initial states (sim_init.c) and the observables (sim_observe.c). */
#ifndef BUCKLE_SIM_PRIVATE_H
#define BUCKLE_SIM_PRIVATE_H

#include <stddef.h>
#include <string.h>

#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_vector.h>

#include "buckle/sim.h"

/* Two doubles, one per node or row: loops that take two at a time, each
 * lane by the scalar operations in their order (bit for bit the scalar
 * loop's results).  gcc -O2 does not vectorise such loops itself (its
 * very-cheap cost model takes no loop whose trip count is not a known
 * multiple of the vector length). */
typedef double v2 __attribute__((vector_size(2 * sizeof(double))));

static inline v2 load2(const double *p)
{
    v2 v;
    memcpy(&v, p, sizeof v);
    return v;
}

static inline void store2(double *p, v2 v)
{
    memcpy(p, &v, sizeof v);
}

/* A lane mask (the comparisons of v2 give all ones or 0 per lane), and
 * |v| per lane (the sign bit cleared, as fabs) */
typedef long long mask2 __attribute__((vector_size(2 * sizeof(long long))));

static inline v2 abs2(v2 v)
{
    const mask2 m = {0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
    return (v2)((mask2)v & m);
}

/* Solve the tridiagonal system (diagonal dg[n], super-diagonal up[n-1],
 * sub-diagonal lo[n-1]) for x (right-hand side b[n]) and, if z is not
 * NULL, for z (right-hand side z0 e_0), by elimination without pivoting
 * (sim_banded.c); us[n-1] is work.  x may be b.  BK_ETOL on a zero or
 * non-finite pivot. */
enum bk_status bkp_tridiag_solve2(size_t n, const double *dg, const double *up, const double *lo,
                                  double *us, const double *b, double *x, double z0, double *z);
/* A symmetric positive definite pentadiagonal matrix in GSL's symmetric
 * band storage (n x 3, AB(i, k) = A(i, i + k)) factored in place, LDL^T;
 * BK_ETOL if a pivot is not positive.  Then x <- A^-1 x. */
enum bk_status bkp_penta_factor(gsl_matrix *AB);
/* A family of k <= BKP_PENTA_MAX such matrices over n rows, A_j = P_j -
 * alpha_j G - beta_j H (sim_ark.c's stage matrices): P_j in the band
 * storage (n x 3; several j may share one), G and H n x 2 (the diagonal
 * and the first off-diagonal, 2 i + c; H NULL: beta_j = 0), each entry
 * formed in that order.  Factored into out[j] (n x 3), bit for bit what
 * bkp_penta_factor makes of the formed A_j; P, G, H are not written.  The
 * rows' recurrences are latency-bound, and the k independent ones share a
 * pass.  BK_ETOL if any is not positive definite (the others may then be
 * left half done). */
#define BKP_PENTA_MAX 16
typedef struct bkp_penta_family {
    const double *P[BKP_PENTA_MAX];
    double alpha[BKP_PENTA_MAX], beta[BKP_PENTA_MAX];
    const double *G, *H;
} bkp_penta_family;
enum bk_status bkp_penta_factor_family(const bkp_penta_family *f, gsl_matrix *const *out,
                                       size_t k);
void bkp_penta_solve(const gsl_matrix *LD, double *x);
/* The rod's own modes on the grid (sim_modes.c): the free rod's bending
 * modes W_n (free ends, n = 1 .. M-2) or the sines (hinged, n = 1 .. M-1). */
typedef struct bkp_sim_modes {
    size_t M, n; /* grid intervals, modes                           */
    double L, ds;
    int free;            /* 1: bending modes, 0: sines   */
    double *k, *qt;      /* k_n and (2/ds) sin(k_n ds/2), index n - 1 */
    double *sigma, *rho; /* free: the coefficients of W_n */
    double *stored;      /* the grid's stored length per length of mode n
                                        at amplitude 1 (sines: q~^2/4) */
    double *buf, *buf2;  /* 2M each                       */
    double *res, *da;    /* the fit's residual (M+1) and update (M) */
    double *wave;        /* free: cos(k s_j) - sigma sin(k s_j) of the first modes, (M+1) each */
    double *phase;       /* free: cos t - sin t, sin t + cos t at node j, t = pi j/(2M) */
    size_t nspec;        /* modes in the mode spectrum: M/2 (free), M-1 */
    gsl_fft_halfcomplex_wavetable *hc; /* GSL FFTs of length 2M */
    gsl_fft_real_wavetable *rw;
    gsl_fft_real_workspace *ws;
} bkp_sim_modes;

enum bk_status bkp_sim_modes_init(bkp_sim_modes *md, size_t M, double L, int free_ends);
void bkp_sim_modes_free(bkp_sim_modes *md);
/* r[j stride] = sum_n a[n-1] W_n(s_j), j = 0 .. M */
enum bk_status bkp_sim_modes_synth(bkp_sim_modes *md, const double *a, double *r, size_t stride);
/* r[j stride] = sum_k A[k-1] cos(k pi j/M) + B[k-1] sin(k pi j/M), k = 1 .. M-1
 * (the 2L-periodic extension's modes; md only lends its FFT) */
enum bk_status bkp_sim_waves_synth(bkp_sim_modes *md, const double *A, const double *B, double *r,
                                   size_t stride);
/* a[n-1] = sum_j w_j ds r[j stride] W_n(s_j) / norm_n (w: friction weights) */
enum bk_status bkp_sim_modes_project(bkp_sim_modes *md, const double *r, size_t stride,
                                     const double *w, double *a);

/* a[n-1], n <= nspec, the least-squares amplitudes of r on the modes n <=
 * nspec with the weights w (0 beyond): the mode spectrum's projection */
enum bk_status bkp_sim_modes_fit(bkp_sim_modes *md, const double *r, size_t stride,
                                 const double *w, double *a);

/* The discrete rod and the work arrays of one right-hand side. */
typedef struct bkp_sim_model {
    size_t M, d; /* intervals (= edges), components               */
    double L, ds, zeta;
    int hinged;
    int aniso;       /* BK_SIM_ANISOTROPY                              */
    int lbend;       /* BK_SIM_LONG_BENDING                            */
    size_t j0, nmov; /* first movable node, movable nodes             */
    double *w, *iw;  /* friction weight per node and its inverse (0: fixed) */
    /* work: (M+1) d for node vectors, M d for edge vectors, M scalars */
    double *t, *c, *Kr, *u0, *force; /* slopes, curvatures, K r, -W^-1 K r, force */
    double *dg, *up, *lo, *rhs;      /* the tension's tridiagonal system, M each */
    double *by, *bz, *us;            /* hinged: rows 1..M-1's solutions; solver work; M each */
    bkp_sim_modes *modes;            /* the rod's own modes (sim_modes.c) */
    double *amp, *amp2;              /* work: one component's mode amplitudes, M */
    double *spec;                    /* the mode spectrum of the last observation, M */
    double *rigid;                   /* work: one component without its rigid part, M + 1 */
    double *onem, *kpar, *Ppar;      /* longitudinal bending: 1 - eps_e (M), the curvatures of
                                   r_par and iw r_par'''' per node (M+1) */
    /* thermal noise (sim_noise.c), borrowed for one tension solve, NULL: none:
     * u_extra is added to the bending rate u0 (nodes), eps_rate to each edge's
     * stored-length rate in the constraint, and t_row (edges) replaces the
     * slopes t_e that weigh the rates in each edge's row, t_e.(u_{e+1} - u_e)
     * (a Newton step on eps = t^2/2; the forces keep t) */
    const double *u_extra, *eps_rate, *t_row;
    double *cr; /* work: the curvatures of t_row, (M+1) d */
} bkp_sim_model;

enum bk_status bkp_sim_model_init(bkp_sim_model *m, const bk_sim_params *p);
void bkp_sim_model_free(bkp_sim_model *m);

/* Slopes t_e of r (nodes, (M+1) d values). */
void bkp_sim_slopes(const bkp_sim_model *m, const double *r, double *t);
/* Curvatures m->c from the slopes m->t (0 at the end nodes). */
void bkp_sim_curvatures(bkp_sim_model *m);
/* Bending force K r per node (zero at fixed nodes): (c_{j-1} - 2 c_j + c_{j+1})/ds^2,
 * from the curvatures m->c (bkp_sim_curvatures). */
void bkp_sim_bend(const bkp_sim_model *m, const double *r, double *Kr);
/* The tension phi[M] of state r: the constraint's tridiagonal system.
 * Also leaves m->t and m->Kr for r.  BK_ETOL if the solve is not finite. */
enum bk_status bkp_sim_tension(bkp_sim_model *m, const double *r, double *phi);
/* Tension force per node, (phi_{j-1} t_{j-1} - phi_j t_j)/ds, from m->t. */
void bkp_sim_tension_force(const bkp_sim_model *m, const double *phi, double *force);

/* The stepper (sim_step.c) and its integrators: the extrapolated IMEX
 * Euler (sim_extrap.c) and the ARK pairs ARK4(3)6L[2]SA and
 * ARK5(4)8L[2]SAb (sim_ark.c). */
#define BKP_SIM_ORDER 4  /* extrapolation and ARK4: local error ~ h^4 of the embedded method */
#define BKP_SIM_STAGES 8 /* ARK stages, at most */
/* implicit matrices: the extrapolation's ORDER, ARK's implicit stages times 2 components */
#define BKP_SIM_BANDS (2 * (BKP_SIM_STAGES - 1))
typedef struct bkp_sim_stepper {
    bkp_sim_model *m;
    int method;   /* enum bk_sim_method                             */
    int ark;      /* an ARK pair (BK_SIM_ARK, BK_SIM_ARK5)          */
    int order;    /* of the error estimate: the controller's exponent */
    size_t ny;    /* (M+1) d + M: r then Phi                        */
    double *work; /* the tableau (extrapolation) or the stage rates  */
    double *T;    /* extrapolation tableau, ORDER (ORDER+1)/2 x ny  */
    double *FE[BKP_SIM_STAGES], *FI[BKP_SIM_STAGES]; /* ARK stage rates    */
    double *y, *z, *ynew;              /* state, scratch, the attempt's end             */
    double *phi0, *phin, *phi1, *phi2; /* tension of y, of ynew; scratch  */
    gsl_matrix *band[BKP_SIM_BANDS];   /* implicit matrices, LDL^T factors: the
                                          extrapolation's substeps; ARK: stage i's of
                                          component c at (i - 1) d + c */
    double *kap, *kc;    /* ARK: bending weight per curvature (sim_ark.c), kap c; (M+1) d */
    double *phiref;      /* ARK: stage i's phi_ref at (i - 1) M, (STAGES - 1) M    */
    double *bendP;       /* ARK: W + g K_kap of component c at 3 nmov c (sim_ark.c) */
    double *tG, *tH;     /* ARK: the stage matrices' tension parts, 2 nmov each (tH,
                            the geometry's, set at init; sim_ark.c) */
    double drift[3];     /* ARK: the mean tension's divided differences (sim_step.c) */
    double h_prev;       /* ARK: the last accepted step                            */
    int rate_ok;         /* ARK: 0 at a realisation's start, 1: drift[0] set, 2: both */
    int kap_on;          /* ARK: the bending weights kap differ from 1 this step   */
    gsl_vector *b;       /* one component's right-hand side, nmov        */
    double h;            /* next step to try                              */
    double rej_h, rej_e; /* the last rejected attempt at this tau and its error (0: none) */
    size_t steps, rejected, evals;
    double h_min, h_max;
} bkp_sim_stepper;

enum bk_status bkp_sim_stepper_init(bkp_sim_stepper *st, bkp_sim_model *m, int method);
/* The order of an ARK pair's error estimate (method BK_SIM_ARK or _ARK5). */
int bkp_sim_ark_order(int method);
/* ARK's first step at the stepper's y_0 (tension st->phi0), from the
 * state's and the tension's rates (sim_ark.c); at least h_rule, at most
 * tau0 */
double bkp_sim_ark_first_step(bkp_sim_stepper *st, double tol, double h_rule, double tau0);
void bkp_sim_stepper_free(bkp_sim_stepper *st);
/* W + g K in band storage, factorised (sim_step.c). */
enum bk_status bkp_sim_factor(const bkp_sim_model *m, double g, gsl_matrix *AB);
/* The implicit matrices' parts, in the band storage: g K_kap into AB, K_kap
 * = D^T diag(kap) D / ds^4 (kap[j d + comp] per curvature, j the interior
 * node; NULL: K), component comp; W added to AB's diagonal; and the
 * tension's part of ARK's stage matrices (bkp_penta_family), 2 nmov:
 * G = ds^2 B(phi) (diagonal phi_{a-1} + phi_a, off-diagonal -phi_a; the
 * ends' missing edges 0), phi NULL: of a uniform unit tension (H). */
void bkp_sim_band_bending(const bkp_sim_model *m, double g, const double *kap, size_t comp,
                          gsl_matrix *AB);
void bkp_sim_band_friction(const bkp_sim_model *m, gsl_matrix *AB);
void bkp_sim_band_tension_parts(const bkp_sim_model *m, const double *phi, double *G);
/* One attempt of step h from st->y (tension st->phi0): the end into
 * st->ynew, its tension into st->phin, the error estimate over tol into *e. */
enum bk_status bkp_sim_attempt_ark(bkp_sim_stepper *st, double h, double tol, double *e);
enum bk_status bkp_sim_attempt_extrap(bkp_sim_stepper *st, double h, double tol, double *e);
/* Advance y (= st->y) from tau to tau_end with adaptive steps, local
 * relative error tol per step; at most *steps_left steps (decremented). */
enum bk_status bkp_sim_advance(bkp_sim_stepper *st, double *tau, double tau_end, double tau_final,
                               double tol, size_t *steps_left, const bk_sim_params *p,
                               double done, double share, bk_error *err);

/* The two step drivers' shared parts (bkp_sim_advance, bkp_sim_noise_advance):
 * at the loop's head the interrupt hook and the step budget (BK_ECANCELED,
 * BK_EMAXITER with hint, what to ask instead); after an accepted step of H
 * the time (tau_end exactly if last), the counts, and the progress callback
 * (BK_ECANCELED). */
enum bk_status bkp_sim_step_poll(double tau, double tau_end, size_t steps_left, const char *hint,
                                 bk_error *err);
enum bk_status bkp_sim_step_accepted(bkp_sim_stepper *st, double *tau, double H, int last,
                                     double tau_end, const bk_sim_params *p, double done,
                                     double share, double tau_final, bk_error *err);

/* Step-size law of bkp_sim_advance for bk_sim_cost_estimate: the
 * estimated step attempts of one realisation over the times tau[0..n-1]
 * (validated), grid spacing ds; and the cost of one step attempt per grid
 * point and component in seconds.  bench/bench_simulate's cost per step
 * (CPU, load 1.6, M = 256 .. 4096) is 0.14 .. 0.15 us for ARK and 0.19 ..
 * 0.20 us for the extrapolation (0.21 .. 0.25 us for both before the
 * stage matrices were factored together and the tension's passes
 * specialised); the constant is 5 times the largest, a margin for a loaded
 * machine (the older table at load 13 on 2 cores: up to 0.63 us), rejections beyond the
 * law's 10 %, and the work outside the steps, which the law does not count:
 * the free beta = 2 rod of the checks (M = 1200, 8 realisations, 5 times)
 * spends most of its time in the initial state's and the observations' mode
 * projections (sim_modes.c) and takes 0.63 us per estimated point-step
 * with the extrapolation, 0.51 us with ARK (16 realisations: 0.59 and
 * 0.48 s CPU against the estimate's 0.95 s; 1.2 us before the mode fit's
 * tables). */
double bkp_sim_first_step(double ds, double tau0); /* the first step tried */
double bkp_sim_steps_estimate(const bk_sim_params *p, double ds, const double *tau, size_t n);
#define BKP_SIM_SEC_PER_POINT_STEP 1e-6

/* Thermal noise during relaxation (sim_noise.c; buckle/sim.h "Thermal
 * noise"): the stochastic integrator's work and its step schedule. */
typedef struct bkp_sim_noise {
    double lp;         /* persistence length kappa/(kB T), > 0 */
    double rho, tau_g; /* the schedule h = rho (tau + tau_g), at most h_cap */
    double h_cap;
    double *eta;            /* the step's random force per node, (M+1) d */
    double *ytil, *ut, *dr; /* the implicit step, its rate correction, the move; (M+1) d */
    double *next, *trow;    /* the next Newton iterate's move; the row slopes t + dt */
    double *corr, *kick;    /* the model's corrected rate; its move */
    double *amp;            /* hinged: sine amplitudes, (M-1) d */
    double *rate2;          /* work, M */
    double *rate;           /* the rows' rate term -|dt_e|^2/(2h), M */
    double *dphi;           /* the step's tension, M */
    gsl_matrix *AB;         /* W + h K, LDL^T */
    gsl_vector *b;          /* one component's right-hand side, nmov */
    size_t iters;           /* tension solves of the Ito iteration, all steps */
} bkp_sim_noise;

enum bk_status bkp_sim_noise_init(bkp_sim_noise *nz, const bkp_sim_model *m,
                                  const bk_sim_params *p);
void bkp_sim_noise_free(bkp_sim_noise *nz);
/* The step-size schedule's steps over [0, tau_end] (h_fixed: tau_end/h_fixed), the
 * cost estimate's law for noise runs. */
double bkp_sim_noise_steps(const bk_sim_params *p, double ds, double tau_end);
/* a noise step's cost against BKP_SIM_SEC_PER_POINT_STEP's extrapolation step
 * (measured, one core: 0.34 .. 0.47 us per point-step hinged, M = 8 .. 32,
 * 0.09 .. 0.11 us free, M = 16 and 64; rounded up) */
#define BKP_SIM_NOISE_COST_HINGED 0.5
#define BKP_SIM_NOISE_COST_FREE 0.12
/* As bkp_sim_advance, with the noise (rng: the realisation's stream); st->phi0
 * holds the tension of the last step, st->y r then Phi. */
enum bk_status bkp_sim_noise_advance(bkp_sim_noise *nz, bkp_sim_stepper *st, gsl_rng *rng,
                                     double *tau, double tau_end, double tau_final,
                                     size_t *steps_left, const bk_sim_params *p, double done,
                                     double share, bk_error *err);

/* Stored length per unit length of each grid mode k = 1..M-1 (eps[0] = 0). */
void bkp_sim_mode_eps(const bkp_sim_model *m, const bk_sim_params *p, double *eps);
/* Initial state into r ((M+1) d values) for one realisation, from the
 * modes' stored lengths eps[] (bkp_sim_mode_eps) or the contour. */
enum bk_status bkp_sim_initial(const bkp_sim_model *m, const bk_sim_params *p, const double *eps,
                               gsl_rng *rng, double *r, bk_error *err);

/* Observables of the state (r, Phi, phi); r_par(0) reference eps0e[M]. */
void bkp_sim_observe(const bkp_sim_model *m, const double *r, const double *Phi,
                     const double *phi, const double *eps_init, double *scalars, double *eps_out);

#endif
