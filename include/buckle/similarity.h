/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle/similarity.h — bulk similarity solutions (paper Sec.
 * similarity_solutions) and the exponent table.
 *
 * For the self-affine initial spectrum eps0(q) = Lambda^(1-beta) q^-beta with
 * 1 < beta < 3 (type II, Eq. self-affine-inicond) the bulk tension is exactly
 * phi = sqrt(alpha_beta / tau) (Eq. ansatz), where alpha_beta is the root of
 *
 *     F_beta(2 sqrt(alpha)) = 0,
 *     F_beta(psi) = int_0^inf q^-beta expm1(2 q^2 (psi - q^2)) dq   (Eq. nondimforce).
 *
 * Method (DESIGN 1.3): F_beta is entire in psi; integrating term by term,
 *     F_beta(psi) = sum_{k>=0} c_k psi^k,
 *     c_k = 1/4 2^((2k-1+beta)/4) Gamma((2k+1-beta)/4) / k!,
 * c_0 < 0 (pole at beta -> 1), c_1 -> +inf as beta -> 3, c_k > 0 for k >= 1.
 * c_0 and c_1 come from GSL's gsl_sf_gamma_e; the rest from the exact
 * recurrence c_{k+2} = c_k (2k+1-beta) / (2 (k+1)(k+2)).  No quadrature.
 */
#ifndef BUCKLE_SIMILARITY_H
#define BUCKLE_SIMILARITY_H

#include "buckle/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* F_beta(psi), its derivative F' and antiderivative H (H(0) = 0, H' = F),
 * each with an absolute error estimate (any pointer may be NULL).
 * Domain: 1 < beta < 3, |psi| <= 12.  tol is the accuracy asked of F
 * relative to its scale max(|F(psi)|, |F(0)|) (BK_TOL_MIN <= tol <= BK_TOL_MAX).
 * Statuses: BK_EINVAL (non-finite input, bad tol), BK_EDOM (beta outside
 * (1,3) or |psi| > 12), BK_ETOL (cancellation for psi < 0 prevents tol),
 * BK_ERANGE (within about 1e-15 of beta = 1 or 3 the Gamma factors overflow,
 * or the series did not converge). */
BK_API enum bk_status bk_similarity_fbeta(double beta, double psi, double tol, bk_value *F,
                                          bk_value *dF, bk_value *H, bk_error *err) BK_WUR;

/* alpha_beta: the root of F_beta(2 sqrt(alpha)) = 0, with its absolute error
 * estimate.  Domain: 1 < beta < 3 (type II).  tol: relative.
 * Method: Newton's method (GSL gsl_root_fdfsolver_newton) on the convex,
 * increasing series F_beta(psi), started to the right of the root, so the
 * iterates decrease monotonically to it.
 * Statuses: BK_EINVAL (NaN beta, bad tol); BK_EDOM for beta <= 1 (type I:
 * no finite amplitude, needs an upper cutoff — use the type I profile) and
 * beta >= 3 (ground state); BK_ETOL if the error estimate exceeds tol (the
 * value and its estimate are still stored: the best double precision gives);
 * BK_ERANGE within about 1e-12 .. 1e-15 of beta = 1 (the root lies beyond
 * psi = 9, or the Gamma factors overflow; the message says what to ask);
 * BK_EMAXITER (Newton did not converge); BK_ENOMEM. */
BK_API enum bk_status bk_similarity_alpha(double beta, double tol, bk_value *alpha,
                                          bk_error *err) BK_WUR;

/* The same, also counting the evaluations of the F_beta series (may be NULL). */
BK_API enum bk_status bk_similarity_alpha_ex(double beta, double tol, bk_value *alpha,
                                             size_t *evals, bk_error *err) BK_WUR;

/* Regime of a roughness exponent beta (DESIGN 1.3, Fig. critical-alphas). */
enum bk_regime {
    BK_REGIME_I,     /* beta <= 1: peaked in mode space, needs a cutoff     */
    BK_REGIME_II,    /* 1 < beta < 3: exact similarity solutions            */
    BK_REGIME_GROUND /* beta >= 3: essentially in the ground state          */
};

/* "I", "II" or "ground". */
BK_API const char *bk_regime_name(enum bk_regime regime);

/* The regime of beta: BK_REGIME_I for beta <= 1, BK_REGIME_II for
 * 1 < beta < 3, BK_REGIME_GROUND for beta >= 3 -- the one home of these
 * bounds.  Never fails; a NaN beta gives BK_REGIME_GROUND (check finiteness
 * first). */
BK_API enum bk_regime bk_regime_of(double beta);

/* Scaling exponents (Secs. qual, ess, simulation).  A field is NaN-free:
 * `has_power_laws` is 0 in the ground state, where no power law holds and
 * all exponents are reported as 0. */
typedef struct bk_exponents {
    enum bk_regime regime;
    int has_power_laws;
    double tension;          /* phi ~ tau^tension: -1/2                     */
    double boundary_layer;   /* lambda ~ tau^delta: (3-beta)/8, type I 1/4  */
    double end_to_end_short; /* delta R ~ tau^rho<  (tau << tau_f): (beta+1)/8, type I 1/4 */
    double end_to_end_long;  /* delta R ~ tau^rho>  (tau >> tau_f): (beta-1)/4; type I 0:
                                the rod has straightened, delta R -> eps0 L (Sec.
                                term-rel; test_adiabatic shows the saturation) */
} bk_exponents;

/* Exponent table of any finite beta.  Statuses: BK_EINVAL for non-finite beta. */
BK_API enum bk_status bk_similarity_exponents(double beta, bk_exponents *out,
                                              bk_error *err) BK_WUR;

#ifdef __cplusplus
}
#endif
#endif
