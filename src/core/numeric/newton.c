/* SPDX-License-Identifier: GPL-3.0-or-later */
/* newton.c — Newton's method from the right (newton.h). */
#include "newton.h"

#include <float.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

int bkp_newton_right(gsl_function_fdf *fdf, double x0, int maxit, double *x_out, double *xprev,
                     int *iters)
{
    gsl_root_fdfsolver *s = gsl_root_fdfsolver_alloc(gsl_root_fdfsolver_newton);
    if (s == NULL)
        return GSL_ENOMEM;
    gsl_root_fdfsolver_set(s, fdf, x0);
    double x = x0, xp = x0;
    int status = GSL_CONTINUE, iter = 0;
    while (status == GSL_CONTINUE && iter++ < maxit) {
        xp = x;
        if (gsl_root_fdfsolver_iterate(s) != GSL_SUCCESS)
            break;
        x = gsl_root_fdfsolver_root(s);
        if (!(x < xp)) { /* monotone from the right: a step up is rounding */
            x = xp;
            status = GSL_SUCCESS;
            break;
        }
        status = gsl_root_test_delta(x, xp, 0.0, 2.0 * DBL_EPSILON);
    }
    gsl_root_fdfsolver_free(s);
    *x_out = x;
    *xprev = xp;
    *iters = iter;
    return status;
}
