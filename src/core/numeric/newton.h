/* SPDX-License-Identifier: GPL-3.0-or-later */
/* newton.h — internal: Newton's method from the right of the root of an
 * increasing convex function (GSL gsl_root_fdfsolver_newton), shared by the
 * F_beta root (fbeta.c) and the adiabatic bulk root. */
#ifndef BUCKLE_NEWTON_H
#define BUCKLE_NEWTON_H

#include <gsl/gsl_math.h>

/* Iterates from x0 (right of the root: then they decrease monotonically; a
 * step up is rounding and ends the iteration at the previous point) until
 * |dx| <= 2 eps |x|, at most maxit steps.  *x is the root, *xprev the
 * iterate before it, *iters the loop count (maxit + 1 when it ran out).
 * Returns GSL_SUCCESS, GSL_CONTINUE (did not converge), GSL_ENOMEM (no
 * solver), or GSL_CONTINUE after a failed GSL step. */
int bkp_newton_right(gsl_function_fdf *fdf, double x0, int maxit, double *x, double *xprev,
                     int *iters);

#endif
