/* SPDX-License-Identifier: GPL-3.0-or-later */
/* amplification.c — the amplification factor A(q, tau), Eq. amplific-fac. */
#include "buckle/amplification.h"

#include <float.h>
#include <math.h>

double bk_amplification_log(double q, double tau, double Phi)
{
    double q2 = q * q;
    return 2.0 * q2 * (Phi - q2 * tau);
}

double bk_amplification_log_scaled(double alpha, double u)
{
    double u2 = u * u;
    return 2.0 * alpha * u2 * (2.0 - u2);
}

enum bk_status bk_amplification_curve(double alpha, double u_max, size_t n, double *u, double *A,
                                      double *logA, bk_error *err)
{
    if (!isfinite(alpha) || alpha < 0.0)
        return bk_error_set(err, BK_EINVAL, "alpha", "alpha must be a finite number >= 0");
    if (n < 2)
        return bk_error_set(err, BK_EINVAL, "n", "n must be at least 2");
    if (!isfinite(u_max))
        return bk_error_set(err, BK_EINVAL, "u_max", "u_max must be finite");
    if (u_max <= 0.0)
        u_max = 1.25 * sqrt(2.0);
    /* The largest value of log A on u >= 0 is 2 alpha (at u = 1). */
    if (A != NULL && 2.0 * alpha >= log(DBL_MAX))
        return bk_error_set(err, BK_ERANGE, "alpha",
                            "the peak exp(2 alpha) overflows double for alpha > %.6g; "
                            "ask for log A instead",
                            0.5 * log(DBL_MAX));
    for (size_t i = 0; i < n; i++) {
        double ui = u_max * (double)i / (double)(n - 1);
        double la = bk_amplification_log_scaled(alpha, ui);
        if (u)
            u[i] = ui;
        if (logA)
            logA[i] = la;
        if (A)
            A[i] = exp(la); /* underflows to 0 for large u: fine */
    }
    return BK_OK;
}
