/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_banded.c — the simulator's banded systems.
 *
 * The tension's tridiagonal systems (sim_model.c).  GSL's
 * gsl_linalg_solve_tridiag factors inside every call (and allocates its
 * work), so the hinged rod's two right-hand sides per tension solve paid
 * for two factorisations; this is the same elimination without pivoting
 * (Thomas' algorithm, as GSL's) with both right-hand sides eliminated in
 * the factorisation's own pass and substituted back in one more: the
 * passes are latency-bound recurrences, and two independent ones share a
 * pass for the price of one (perf, M = 512: the factorisation and the two
 * separate solves were a third of an ARK step).
 *
 * The implicit bending matrices (sim_step.c), symmetric positive definite
 * and pentadiagonal, by LDL^T.  GSL's gsl_linalg_cholesky_band_decomp and
 * _svx do the same through BLAS calls per row (cblas_dsyr, cblas_dtbsv of
 * the reference CBLAS), which for a band of 2 cost more than the
 * arithmetic: with one factorisation per ARK stage they were 40 % of a
 * step (perf, M = 512).  Same storage as GSL's symmetric band format,
 * AB(i, k) = A(i, i + k), k = 0, 1, 2, overwritten by (1/D_i, L_{i+1,i},
 * L_{i+2,i}). */
#include <math.h>

#include "sim_private.h"

/* the leading minors' scale: th is brought back to [1/2, 1) (exactly, by
 * a power of 2) when it leaves [2^-400, 2^400] */
#define MINOR_BIG 0x1p400
#define MINOR_SMALL 0x1p-400

enum bk_status bkp_tridiag_solve2(size_t n, const double *dg, const double *up, const double *lo,
                                  double *us, const double *b, double *x, double z0, double *z)
{
    /* forward: the pivots a_i = th_i/th_i-1 from the leading minors, th_i =
     * dg_i th_i-1 - lo_i-1 up_i-1 th_i-2 (th_-1 = 1): the recurrence is a
     * multiply and a subtraction, the divisions hang off it.  x and z
     * eliminated and scaled by 1/a_i, us_i = up_i/a_i. */
    double tm = 1.0, th = dg[0];
    if (!(th != 0.0) || !isfinite(th))
        return BK_ETOL;
    double ia = tm / th, xp = b[0], zp = z0;
    x[0] = xp * ia;
    if (z)
        z[0] = zp * ia;
    for (size_t i = 1; i < n; i++) {
        double tn = dg[i] * th - lo[i - 1] * up[i - 1] * tm;
        tm = th;
        th = tn;
        /* one branch, predicted, for the rare minor out of the range:
         * zero, not finite (NaN fails both tests) or to be rescaled */
        double at = fabs(th);
        if (!(at <= MINOR_BIG) | !(at >= MINOR_SMALL)) {
            if (!(th != 0.0) || !isfinite(th))
                return BK_ETOL;
            int ex;
            (void)frexp(th, &ex);
            th = ldexp(th, -ex);
            tm = ldexp(tm, -ex);
        }
        double l = lo[i - 1] * ia;
        us[i - 1] = up[i - 1] * ia;
        ia = tm / th;
        xp = b[i] - l * xp;
        x[i] = xp * ia;
        if (z) {
            zp = -l * zp;
            z[i] = zp * ia;
        }
    }
    /* backward: x_i = x_i/a_i - us_i x_i+1, both systems in one pass (the
     * last value kept in a register: through memory, the store-to-load
     * forwarding would join the recurrence's latency) */
    xp = x[n - 1];
    if (z) {
        zp = z[n - 1];
        for (size_t i = n - 1; i-- > 0;) {
            xp = x[i] - us[i] * xp;
            zp = z[i] - us[i] * zp;
            x[i] = xp;
            z[i] = zp;
        }
    } else
        for (size_t i = n - 1; i-- > 0;)
            x[i] = xp = x[i] - us[i] * xp;
    return BK_OK;
}

/* Row i of the LDL^T factorisation of one matrix a (see bkp_penta_factor_n)
 * with its carried state v = (E_i-1, 1/D_i-1, F_i-1, F_i-2^2/D_i-2). */
__attribute__((always_inline)) static inline int penta_row(double *a, size_t i, size_t n,
                                                           double *v)
{
    double *row = a + 3 * i, e1 = v[0], id1 = v[1], f1 = v[2];
    double d = row[0] - e1 * e1 * id1 - v[3];
    if (!(d > 0.0) || !isfinite(d))
        return 0;
    double id = 1.0 / d;
    double e = i + 1 < n ? row[1] - f1 * id1 * e1 : 0.0; /* L_i+1,i-1 = F_i-1/D_i-1 */
    double f = i + 2 < n ? row[2] : 0.0;
    row[0] = id;
    row[1] = e * id;
    row[2] = f * id;
    v[3] = f1 * f1 * id1;
    v[0] = e;
    v[1] = id;
    v[2] = f;
    return 1;
}

enum bk_status bkp_penta_factor(gsl_matrix *AB)
{
    double v[4] = {0.0, 0.0, 0.0, 0.0}; /* in registers, once penta_row is inlined */
    for (size_t i = 0, n = AB->size1; i < n; i++)
        if (!penta_row(AB->data, i, n, v))
            return BK_ETOL;
    return BK_OK;
}

enum bk_status bkp_penta_factor_n(gsl_matrix *const *AB, size_t k)
{
    /* D_i = A_ii - E_i-1^2/D_i-1 - F_i-2^2/D_i-2 with E_i = L_i+1,i D_i =
     * A_i+1,i - L_i+1,i-1 E_i-1 and F_i = L_i+2,i D_i = A_i+2,i: one
     * division per row (the reciprocal), the rest multiplications.  The k
     * matrices' rows are interleaved: their recurrences are independent, so
     * the divisions' latencies overlap (perf, M = 512, ARK's five stage
     * matrices: 3.1 us each one at a time) */
    if (k == 0 || k > BKP_PENTA_MAX)
        return BK_EDOM;
    size_t n = AB[0]->size1;
    double v[BKP_PENTA_MAX][4] = {{0.0}};
    double *a[BKP_PENTA_MAX];
    for (size_t j = 0; j < k; j++)
        a[j] = AB[j]->data;
    int ok = 1;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < k; j++)
            ok &= penta_row(a[j], i, n, v[j]);
    return ok ? BK_OK : BK_ETOL;
}

void bkp_penta_solve(const gsl_matrix *LD, double *x)
{
    size_t n = LD->size1;
    const double *a = LD->data;
    /* L z = b, then D L^T x = z; the last two values in registers (see
     * bkp_tridiag_solve2) */
    double x2 = x[0], x1 = n >= 2 ? x[1] - a[1] * x[0] : 0.0;
    if (n >= 2)
        x[1] = x1;
    for (size_t i = 2; i < n; i++) {
        double xi = x[i] - a[3 * (i - 2) + 2] * x2 - a[3 * (i - 1) + 1] * x1;
        x[i] = xi;
        x2 = x1;
        x1 = xi;
    }
    x1 = x[n - 1] *= a[3 * (n - 1)];
    if (n < 2)
        return;
    x2 = x1;
    x1 = x[n - 2] = x[n - 2] * a[3 * (n - 2)] - a[3 * (n - 2) + 1] * x2;
    for (size_t i = n - 2; i-- > 0;) { /* x1 = x_i+1, x2 = x_i+2 */
        double xi = x[i] * a[3 * i] - a[3 * i + 2] * x2 - a[3 * i + 1] * x1;
        x[i] = xi;
        x2 = x1;
        x1 = xi;
    }
}
