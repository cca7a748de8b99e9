/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle/boundary.h — tension profiles of the boundary layer at a free end
 * (paper Secs. ess and ass; DESIGN 1.4 and 1.5).
 *
 * Both solvers use the energy integral of Newton's equation (Eq. newton):
 * the profile is monotone from psi(0) = 0 to its bulk value, so
 *     xi(psi) = int_0^psi dp / psi'(p),   psi'(p) = sqrt(2 [energy]),
 * a quadrature on the whole half line with no shooting and no truncated
 * domain.  Writing y = psi_bulk - psi, the log singularity at y -> 0 is taken
 * out in closed form, xi = (1/k) ln(Y0/y) + int_y^Y0 h, with h regular; h is
 * approximated by adaptive piecewise Chebyshev series (GSL gsl_cheb_*), and
 * each requested xi is found by safeguarded Newton iteration in ln y.
 *
 * tol bounds the absolute error of chi (which runs from 0 to 1) and the
 * error of psi relative to its bulk value psi_inf (type I: psi_inf = 1), in
 * [BK_TOL_MIN, BK_TOL_MAX]; info->err_chi and info->err_psi (absolute) are
 * the estimates.  BK_ETOL: they exceed tol (the arrays and info are filled
 * all the same, with the best double precision gives).  xi[] may be in any order; each xi >= 0 finite.
 * Outputs psi[], dpsi[] (= dpsi/dxi), chi[] have n elements (any may be NULL).
 */
#ifndef BUCKLE_BOUNDARY_H
#define BUCKLE_BOUNDARY_H

#include <stddef.h>

#include "buckle/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Facts about a computed profile. */
typedef struct bk_profile_info {
    double alpha;       /* type II: alpha_beta; type I: alpha_inf            */
    double alpha_err;   /* its absolute error (0 when it is an input)        */
    double psi_inf;     /* bulk value of psi: 2 sqrt(alpha_beta), type I 1   */
    double delta;       /* type II: (3-beta)/8; type I: 1/2 (chi = psi - xi psi'/2) */
    double psi_prime_0; /* psi'(0)                                           */
    double psi_prime_0_err;
    double err_psi; /* largest absolute error estimate of psi[] over xi  */
    double err_chi; /* largest absolute error estimate of chi[] over xi  */
    double alpha_c; /* type I: existence bound on alpha_inf (0 if none)   */
    size_t evals;   /* evaluations of the energy integrand               */
    int panels;     /* Chebyshev panels used                              */
} bk_profile_info;

/* Type II (Eqs. ode-chi, identify-alfa), 1 < beta < 3:
 *     psi'' = F_beta(psi),  psi(0) = 0,  psi(inf) = psi_inf = 2 sqrt(alpha_beta),
 *     sqrt(alpha_beta) chi(xi) = psi/2 - delta xi psi',  delta = (3-beta)/8.
 * Energy: psi'^2 = 2 [H(psi) - H(psi_inf)], H' = F_beta, evaluated from the
 * series of F_beta in a form with positive terms only (no cancellation near
 * psi_inf).  xi = s / lambda_beta, lambda_beta = zeta^-1/2 Lambda^((beta-1)/2) tau^((3-beta)/8).
 * Statuses: BK_EINVAL (bad xi, n, tol), BK_EDOM (beta outside (1,3): the
 * message says which regime and what to ask instead), BK_ETOL, BK_ENOMEM,
 * BK_ERANGE (the energy integrand or F_beta not finite: within about 1e-15 of
 * beta = 1 or 3), BK_EMAXITER (the root psi_inf did not converge). */
BK_API enum bk_status bk_boundary_type2(double beta, const double *xi, size_t n, double tol,
                                        double *psi, double *dpsi, double *chi,
                                        bk_profile_info *info, bk_error *err) BK_WUR;

/* Type I (Sec. ass, corrected form of Eqs. eq-giving-b-of-t and chi-equation;
 * DESIGN 1.5), beta < 1, alpha_inf > 0, p = (1+beta)/2, c = 2 alpha_inf:
 *     1/2 psi'' = psi^-p exp[c (psi^2 - 1)] - 1,  psi(0) = 0,  psi(inf) = 1,
 *     chi(xi) = psi - xi psi' / 2.
 * The paper prints the right-hand side with the opposite sign (then psi = 1
 * is a centre and no monotone solution exists) and drops the factor 2 in
 * the exponent of chi-equation; we follow eq-giving-b-of-t and bulk-Phi2.
 * Energy: psi'^2 = 4 K(psi), K(u) = int_u^1 (1 - v^-p e^{c(v^2-1)}) dv, with
 * int_0^u v^-p e^{c(v^2-1)} dv = u^(1-p)/(1-p) e^{-c(1-u^2)} 1F1(1; (3-p)/2; -c u^2)
 * (1F1 by a positive series / its asymptotic expansion: GSL's 1F1 loses
 * three digits here) and a Taylor series in 1-u near the bulk.
 * A solution exists iff K > 0 on [0, 1); for -1 < beta < 1 that is
 * alpha_inf > alpha_c(beta) (bk_boundary_type1_bound).
 * xi = s / lambda, lambda = 2 (zeta eps0)^-1/2 (tau alpha_inf)^1/4 (Eq. b-of-t).
 * Statuses: BK_EINVAL, BK_EDOM (beta >= 1; alpha_inf > 1e4), BK_ENOSOL
 * (alpha_inf <= alpha_c: the message gives the bound), BK_ETOL (also for
 * alpha_inf within rounding of alpha_c), BK_ENOMEM, BK_ERANGE (1F1 or the
 * energy integrand not finite). */
BK_API enum bk_status bk_boundary_type1(double beta, double alpha_inf, const double *xi, size_t n,
                                        double tol, double *psi, double *dpsi, double *chi,
                                        bk_profile_info *info, bk_error *err) BK_WUR;

/* Existence bound alpha_c(beta) of the type I profile: the alpha_inf at which
 * K(0) = 0, i.e. int_0^1 v^-p e^{2 alpha (v^2-1)} dv = 1 (GSL Brent root).
 * For beta <= -1 every alpha_inf > 0 works and alpha_c = 0 is returned.
 * Domain: beta < 1.  tol: relative.  Statuses: BK_EINVAL, BK_EDOM, BK_ETOL,
 * BK_ERANGE and BK_ENOMEM (the integral), BK_EMAXITER (the root). */
BK_API enum bk_status bk_boundary_type1_bound(double beta, double tol, bk_value *alpha_c,
                                              bk_error *err) BK_WUR;

#ifdef __cplusplus
}
#endif
#endif
