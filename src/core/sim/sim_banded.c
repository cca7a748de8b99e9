/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_banded.c — the simulator's banded systems, factored once and solved
 * for several right-hand sides.
 *
 * The tension's tridiagonal systems (sim_model.c).  GSL's
 * gsl_linalg_solve_tridiag factors inside every call (and allocates its
 * work), so the hinged rod's two right-hand sides per tension solve paid
 * for two factorisations; this is the same elimination without pivoting
 * (Thomas' algorithm, as GSL's), factored once and with the reciprocal
 * pivots kept, so a solve is multiplications only.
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

enum bk_status bkp_tridiag_factor(bkp_tridiag *f, size_t n, const double *dg, const double *up,
                                  const double *lo)
{
    f->n = n;
    f->up = up;
    double a = dg[0];
    if (!(a != 0.0) || !isfinite(a))
        return BK_ETOL;
    f->ia[0] = 1.0 / a;
    for (size_t i = 1; i < n; i++) {
        double l = lo[i - 1] * f->ia[i - 1];
        a = dg[i] - l * up[i - 1];
        if (!(a != 0.0) || !isfinite(a))
            return BK_ETOL;
        f->l[i] = l;
        f->ia[i] = 1.0 / a;
    }
    return BK_OK;
}

void bkp_tridiag_solve(const bkp_tridiag *f, const double *b, double *x)
{
    size_t n = f->n;
    x[0] = b[0];
    for (size_t i = 1; i < n; i++)
        x[i] = b[i] - f->l[i] * x[i - 1];
    x[n - 1] *= f->ia[n - 1];
    for (size_t i = n - 1; i-- > 0;)
        x[i] = (x[i] - f->up[i] * x[i + 1]) * f->ia[i];
}

enum bk_status bkp_penta_factor(gsl_matrix *AB)
{
    size_t n = AB->size1;
    double *a = AB->data, l1p = 0.0, l2p = 0.0, l2pp = 0.0, dp = 0.0, dpp = 0.0;
    for (size_t i = 0; i < n; i++) { /* l1p = L_{i,i-1}, l2p = L_{i+1,i-1}, l2pp = L_{i,i-2} */
        double *row = a + 3 * i;
        double d = row[0] - l1p * l1p * dp - l2pp * l2pp * dpp;
        if (!(d > 0.0) || !isfinite(d))
            return BK_ETOL;
        double l1 = i + 1 < n ? (row[1] - l2p * dp * l1p) / d : 0.0;
        double l2 = i + 2 < n ? row[2] / d : 0.0;
        row[0] = 1.0 / d;
        row[1] = l1;
        row[2] = l2;
        l2pp = l2p;
        l2p = l2;
        l1p = l1;
        dpp = dp;
        dp = d;
    }
    return BK_OK;
}

void bkp_penta_solve(const gsl_matrix *LD, double *x)
{
    size_t n = LD->size1;
    const double *a = LD->data;
    if (n >= 2) /* L z = b */
        x[1] -= a[1] * x[0] + 0.0;
    for (size_t i = 2; i < n; i++)
        x[i] -= a[3 * (i - 1) + 1] * x[i - 1] + a[3 * (i - 2) + 2] * x[i - 2];
    x[n - 1] *= a[3 * (n - 1)]; /* D L^T x = z */
    if (n >= 2) {
        x[n - 2] *= a[3 * (n - 2)];
        x[n - 2] -= a[3 * (n - 2) + 1] * x[n - 1];
    }
    for (size_t i = n - 2; i-- > 0;) {
        x[i] *= a[3 * i];
        x[i] -= a[3 * i + 1] * x[i + 1];
        x[i] -= a[3 * i + 2] * x[i + 2];
    }
}
