/* SPDX-License-Identifier: GPL-3.0-or-later */
/* adiabatic_private.h — internal: the scaled model of the adiabatic solver
 * (adiabatic.h) and the pieces the method files share.
 *
 * Scaled variables at one time tau (theta = ln tau):
 *     psi = Phi / sqrt(tau),  x = s / ell,  v = sqrt(tau) phi,
 *     ell^2 = sqrt(tau) / (zeta eps_s),
 *     psi_xx = F(psi) = I(sqrt(tau) psi, tau) / eps_s,
 *     F(psi) = sum_{k=0}^{K} C_k psi^k,           C_0 = f_0 < 0, C_k > 0 (k >= 1),
 *     G(psi) = (tau/eps_s) dI/dtau at fixed Phi = sum Cd_k psi^k,
 *     Cd_k = -(k+1)(k+2) C_{k+2} / 2        (dM_k/dtau = -2 M_{k+2}: all Cd_k < 0),
 * with mu_k = tau^(k/2) M_k / eps_s, M_k = int eps0 q^2k e^(-2 q^4 tau) dq,
 * C_k = 2^k mu_k / k!.  The tension is v = sqrt(tau) phi = sqrt(tau) dPhi/dtau.
 * For a power law, eps_s = Lambda^(1-beta) tau^((beta-1)/4), e_s = (beta-1)/4,
 * ell = lambda_beta (Eq. lambda-beta) and, without cutoffs, C_k are the F_beta
 * coefficients of fbeta.h and Cd = 0.
 */
#ifndef BUCKLE_ADIABATIC_PRIVATE_H
#define BUCKLE_ADIABATIC_PRIVATE_H

#include <stddef.h>

#include "buckle/adiabatic.h"
#include "chebpanel.h"
#include "constants.h"

#define BKP_ADIA_KMAX 2000     /* moments C_0 .. C_KMAX (+2 for Cd)           */
#define BKP_ADIA_ALPHA_MAX 150 /* largest alpha_b = psi_b^2/4 (psi_b <= 24.5)  */

typedef struct bkp_adia_model {
    /* input */
    bk_eps0 sp;
    double L, tau, tol;
    /* series */
    int K;      /* C[0..K] and Cd[0..K] used             */
    double rho; /* scale: C[k] = C_k rho^k, Cd[k] = Cd_k rho^(k+2) */
    double C[BKP_ADIA_KMAX + 3];
    double Cd[BKP_ADIA_KMAX + 1];   /* G = (tau/eps_s) dI/dtau|_Phi          */
    int theta_free;                 /* power law without cutoffs: F = F_beta */
    double Crel[BKP_ADIA_KMAX + 3]; /* relative error of each C_k (builders)  */
    double c_relerr;                /* of the terms that matter at psi_b      */
    /* scales */
    double sqrt_tau, ln_eps_s, e_s, ell, delta;
    double zeta; /* zeta_par/zeta_perp (bk_eps0_zeta)      */
    /* bulk */
    double psi_b, psi_b_err; /* root of F                             */
    double v_b;              /* sqrt(tau) phi_b = -G(psi_b)/F'(psi_b)  */
    double dF_b;             /* F'(psi_b)                             */
    double eps_total;        /* int eps0 dq (0 if infinite)           */
    int eps_total_finite;
    /* table interpolant (owned) and its range [sp_q0, sp_q1] */
    void *tab;
    double sp_q0, sp_q1;
} bkp_adia_model;

/* Build the scaled model (coefficients and bulk root) at time tau.  L is
 * used for discrete modes.  Statuses as bk_adiabatic_bulk. */
enum bk_status bkp_adia_model_build(bkp_adia_model *m, const bk_eps0 *sp, double L, double tau,
                                    double tol, bk_error *err);
void bkp_adia_model_free(bkp_adia_model *m);

/* lambda of a built model (adiabatic.h's definitions), relative error */
void bkp_adia_lambda(const bkp_adia_model *m, double *lam, double *rel, enum bk_lambda_def *def);

/* Coefficient builders (one file per spectrum method).  They fill C[0..K+2]
 * (scaled by rho^k, m->rho set by the caller), Crel[0..K+2], theta_free,
 * ln_eps_s, e_s for the given K. */
enum bk_status bkp_adia_power_coeffs(bkp_adia_model *m, int K, bk_error *err);
enum bk_status bkp_adia_table_coeffs(bkp_adia_model *m, int K, bk_error *err);
enum bk_status bkp_adia_discrete_coeffs(bkp_adia_model *m, int K, bk_error *err);
/* table interpolant: build / free / evaluate eps0(q) */
enum bk_status bkp_adia_table_init(bkp_adia_model *m, bk_error *err);
void bkp_adia_table_free(bkp_adia_model *m);
double bkp_adia_table_eval(const void *tab, double q);
/* int_a^b q^-beta dq and sum_{n=a}^{b} n^-beta (Euler-Maclaurin), b may be inf */
double bkp_power_integral(double beta, double a, double b);
double bkp_power_sum(double beta, double a, double b);
/* Modes of a rod (adiabatic_discrete.c): x_n = q_n L of mode n >= 1 (free:
 * bk_free_mode_x; hinged: n pi), sum_{n=a}^{b} (x_n/pi)^-beta, and the index
 * range [nlo, nhi] of the modes within the spectrum's cutoffs (nhi = inf
 * without qmax; nhi < nlo when none). */
double bkp_mode_x(enum bk_eps0_modes modes, double n);
double bkp_mode_power_sum(enum bk_eps0_modes modes, double beta, double a, double b);
void bkp_mode_range(const bk_eps0 *sp, double L, double *nlo, double *nhi);

/* Series sums: F, F', F'' at psi (any pointer NULL).  *abs is the sum of
 * |terms| of F (the scale of its rounding error). */
void bkp_adia_F(const bkp_adia_model *m, double psi, double *F, double *dF, double *d2F,
                double *abs);
/* G at psi (negative terms only) */
double bkp_adia_G(const bkp_adia_model *m, double psi);
/* Divided difference (F(psi_b) - F(psi_m)) / (psi_b - psi_m), a sum of
 * C_k e_k, e_k = sum_j psi_b^j psi_m^(k-1-j) (no cancellation). */
double bkp_adia_dd(const bkp_adia_model *m, double psi_b, double psi_m);
/* Energy coefficients at distance d = t^2 below psi_m, r = 1 - d/psi_m:
 *     W(d) = 2 sum_{k>=1} C_k psi_m^(k-1) T_k(r)/(k+1),   2[H(psi_m - d) - H(psi_m)] = 2 g d + d^2 W(d),
 * T_k(r) = sum_{j=1}^k (1 + r + ... + r^(j-1)) (positive); WPhi = dW/dpsi_m
 * (the same sum with (k+1) C_{k+1}) and Wdot = (tau/eps_s) dW/dtau|_Phi (with
 * Cd_k).  Any output pointer may be NULL. */
void bkp_adia_W(const bkp_adia_model *m, double psi_m, double r, double *W, double *WPhi,
                double *Wdot);
/* (W(0) - W(d)) / d = 2 sum_{k>=2} C_k psi_m^(k-2) U_k(r)/(k+1) >= 0, U_k = U_{k-1} + T_{k-1}
 * (positive terms): S0^2 - S^2 = t^4 Wd1 without cancellation. */
double bkp_adia_Wd1(const bkp_adia_model *m, double psi_m, double r);

/* ---- the half rod (adiabatic_energy.c) ---------------------------------- */

typedef struct bkp_adia_half {
    const bkp_adia_model *m;
    double Xh; /* requested half length L/(2 ell)              */
    double tol;
    /* midpoint */
    double w;           /* root variable: y/psi_m = e^w                  */
    double y, psi_m, T; /* y = psi_b - psi_m, T = sqrt(psi_m)            */
    double g, W0, tc;   /* g = -F(psi_m), W0 = F'(psi_m), tc^2 = 2g/Wsub  */
    double Wsub, dW;    /* max(W0, 2g/(1e12 T^2)) and Wsub - W0 >= 0     */
    double sigT;        /* asinh(T/tc)                                    */
    double ST;          /* S(T): psi_x(0) = T S(T)                        */
    double A0;          /* x of the midpoint (= Xh unless plateau)        */
    double A0_err;      /* its error (panels + root)                      */
    double y_err;
    int plateau;    /* Xh beyond reach: bulk between x = A0 and Xh     */
    int parabolic;  /* F and G constant on [0, psi_m] to double precision:
                             psi = |F(0)| (Xh x - x^2/2), v = |G(0)| (Xh x - x^2/2) */
    double par_err; /* relative error of the parabola                 */
    /* tension */
    double Gm;         /* G(psi_m)                                       */
    double RT;         /* sqrt(T^2 + tc^2)                               */
    double den;        /* -expm1(-2 sigT)                                */
    double pp, pp_err; /* sqrt(tau) dPhi_m/dtau = C(0)/X_m(0)              */
    double Btot, Ctot, Dtot;
    double area, area_err; /* int_0^Xh psi dx, without cancellation           */
    /* panels */
    bkp_panels PA, PB, PC, PD;
    double cumE[BKP_CHEB_MAXPAN + 1]; /* error of x at the panel breakpoints    */
    int haveA, haveB, haveC, haveD;
    size_t evals;
    int bad;
} bkp_adia_half;

/* Solve for the midpoint of a half rod of scaled length Xh (> 0; may be
 * huge: then the ends are independent, plateau = 1) and build s(Phi).
 * Statuses: BK_ETOL, BK_EMAXITER, BK_ERANGE, BK_ENOMEM. */
enum bk_status bkp_adia_half_solve(bkp_adia_half *h, const bkp_adia_model *m, double Xh,
                                   double tol, bk_error *err);
/* Build the panels the tension needs (B, C) or int psi dx needs (D). */
enum bk_status bkp_adia_half_tension(bkp_adia_half *h, bk_error *err);
enum bk_status bkp_adia_half_area(bkp_adia_half *h, bk_error *err);
/* At scaled distance x in [0, Xh] from the end: psi, psi_x and (if v != NULL,
 * after bkp_adia_half_tension) v; error estimates in *psi_err, *v_err. */
void bkp_adia_half_eval(const bkp_adia_half *h, double x, double *psi, double *psi_x, double *v,
                        double *psi_err, double *v_err);
void bkp_adia_half_free(bkp_adia_half *h);

/* ---- observables (adiabatic_observe.c) -------------------------------------- */

/* Delta eps_l = I(sqrt(tau) psi, tau) at scaled psi (error psi_err), with
 * its error.  BK_ERANGE if not finite. */
enum bk_status bkp_adia_release_at(const bkp_adia_model *m, double psi, double psi_err,
                                   double *deps, double *deps_err);
/* w^2, the bending energy and the dissipation rate of a solved half rod
 * (after bkp_adia_half_tension). */
enum bk_status bkp_adia_energetics(const bkp_adia_model *m, const bkp_adia_half *h,
                                   bk_adiabatic_energetics *out, bk_error *err);

#endif
