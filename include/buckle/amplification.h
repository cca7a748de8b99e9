/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle/amplification.h — the amplification factor of a mode.
 *
 * Eq. amplific-fac:  A(q, tau) = exp[2 q^2 (Phi - q^2 tau)],  Phi = int_0^tau phi.
 * Eq. ampl-scalingform2, with Q^2 = Phi/(2 tau) and alpha = tau Q^4 (Eq. alpha-def):
 *                    A = exp[2 alpha u^2 (2 - u^2)],  u = q/Q.
 * Reduced units: tau = kappa t / zeta_perp (length^4), phi = f/kappa (length^-2).
 * A overflows double already for modest tau and Phi; work with log A.
 */
#ifndef BUCKLE_AMPLIFICATION_H
#define BUCKLE_AMPLIFICATION_H

#include "buckle/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* log A(q, tau) = 2 q^2 (Phi - q^2 tau), evaluated as 2 q^2 Phi - 2 q^4 tau
 * in a form that does not overflow for finite inputs whose result is finite.
 * Domain: any finite q, tau >= 0, Phi; the result is exact to a few ulp. */
BK_API double bk_amplification_log(double q, double tau, double Phi);

/* log A in scaling form, 2 alpha u^2 (2 - u^2).  Domain: alpha >= 0, any u. */
BK_API double bk_amplification_log_scaled(double alpha, double u);

/* A = exp[2 alpha u^2 (2 - u^2)] on a uniform grid of n points u in
 * [0, u_max] (u_max = 1.25 sqrt(2) if u_max <= 0), writing u[] and A[] and
 * logA[] (any of them may be NULL).
 * Statuses: BK_EINVAL for alpha < 0, non-finite alpha or n < 2; BK_ERANGE if
 * the peak value exp(2 alpha) overflows double (alpha > 354): use logA. */
BK_API enum bk_status bk_amplification_curve(double alpha, double u_max, size_t n, double *u,
                                             double *A, double *logA, bk_error *err) BK_WUR;

#ifdef __cplusplus
}
#endif
#endif
