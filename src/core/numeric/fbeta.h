/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fbeta.h — internal: the Gamma-function series of F_beta (DESIGN 1.3),
 * shared by similarity.c (alpha_beta) and boundary_type2.c (profiles). */
#ifndef BUCKLE_FBETA_H
#define BUCKLE_FBETA_H

#include "buckle/status.h"

#define BKP_FBETA_KMAX 480

typedef struct bkp_fbeta {
    double beta;
    int kmax;                     /* c[k] stored for k <= kmax            */
    double c[BKP_FBETA_KMAX + 1]; /* series coefficients                  */
    double c_relerr;              /* relative error of c[0], c[1] (GSL)   */
} bkp_fbeta;

/* Coefficients c_0 .. c_kmax for 1 < beta < 3 (BK_EDOM otherwise; BK_ERANGE
 * if GSL fails).  The series at |psi| needs kmax > 2 psi^2 + ~20:
 * BKP_FBETA_K_ROOT covers psi <= 9.5 (alpha_beta and the profiles),
 * BKP_FBETA_KMAX covers |psi| <= 12 (the public F_beta). */
#define BKP_FBETA_K_ROOT 200
enum bk_status bkp_fbeta_init(bkp_fbeta *fb, double beta, int kmax, bk_error *err);

/* Series sums at psi: F, F' and H (any may be NULL), each with a rounding
 * error bound.  Returns BK_ERANGE if the series does not converge within
 * kmax terms (|psi| too large). */
enum bk_status bkp_fbeta_eval(const bkp_fbeta *fb, double psi, bk_value *F, bk_value *dF,
                              bk_value *H);

/* Root psi_inf = 2 sqrt(alpha_beta) of F (Newton, monotone from the right),
 * with its absolute error; *evals (may be NULL) counts series evaluations. */
enum bk_status bkp_fbeta_root(const bkp_fbeta *fb, bk_value *psi_inf, int *evals, bk_error *err);

#endif
