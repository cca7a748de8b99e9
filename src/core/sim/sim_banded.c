/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_banded.c — the simulator's banded systems.
 *
 * The tension's tridiagonal systems (sim_model.c).  GSL's
 * gsl_linalg_solve_tridiag factors inside every call (and allocates its
 * work), so the hinged rod's two right-hand sides per tension solve paid
 * for two factorisations; this is the same elimination without pivoting
 * (Thomas' algorithm, as GSL's) with both right-hand sides eliminated in
 * the factorisation's own pass and substituted back in one more.
 *
 * The implicit bending matrices (sim_step.c), symmetric positive definite
 * and pentadiagonal, by LDL^T.  GSL's gsl_linalg_cholesky_band_decomp and
 * _svx do the same through BLAS calls per row (cblas_dsyr, cblas_dtbsv of
 * the reference CBLAS), which for a band of 2 cost more than the
 * arithmetic: with one factorisation per ARK stage they were 40 % of a
 * step (perf, M = 512).  Same storage as GSL's symmetric band format,
 * AB(i, k) = A(i, i + k), overwritten by the factors (below).
 *
 * Both eliminations are twisted ("burn at both ends"): the rows above a
 * middle row are eliminated downwards and those below it upwards, both in
 * one loop, and the substitution runs outwards from the middle, again both
 * halves in one loop.  The passes are latency-bound recurrences (a
 * multiplication and a subtraction per row, 8 cycles without FMA); two
 * independent ones share a pass for the price of one (perf, M = 512, ARK
 * at tol 1e-8: the tension's solve 1.25 us instead of 1.94 us, the stage
 * matrix's 0.85 us instead of 1.66 us).  The arithmetic per row is the
 * one-ended elimination's; the pivots of the lower half are those of the
 * reversed matrix, and the results differ from the one-ended ones by
 * rounding only (the simulator's tension at tol 1e-8 by ~1e-11).  The
 * tridiagonal's two halves run in the two lanes of one v2 (one division
 * for both pivots: 1.30 -> 1.19 us at n = 511), as do pairs of
 * pentadiagonal matrices; ARK's stage matrices are factored from their
 * parts, never formed (bkp_penta_factor_family). */
#include <math.h>

#include "sim_private.h"

/* the leading minors' scale: th is brought back to [1/2, 1) (exactly, by
 * a power of 2) when it leaves [2^-400, 2^400] */
#define MINOR_BIG 0x1p400
#define MINOR_SMALL 0x1p-400

/* Both chains of the tridiagonal elimination, one per lane of v2
 * (sim_private.h): lane 0 the upper half's (downwards), lane 1 the lower
 * half's (upwards).  Per lane the minors th (of the rows eliminated so
 * far) and tm (of one row fewer; th/tm is the last pivot), ia = tm/th, and
 * the running right-hand sides xp, zp (lane 1's zp is not read: z's
 * right-hand side is 0 on the lower half). */
typedef struct tri_chains {
    v2 th, tm, ia, xp, zp;
} tri_chains;

/* A lane's minor out of [2^-400, 2^400] brought back to [1/2, 1) with its
 * partner tm (exactly, by a power of 2); ok 0 if it is zero or not
 * finite.  By value, out of line: the chains stay in registers on the
 * common path (through a pointer, every row stored them). */
typedef struct tri_scaled {
    v2 th, tm;
    int ok;
} tri_scaled;

__attribute__((noinline, cold)) static tri_scaled tri_rescale(v2 th, v2 tm)
{
    tri_scaled r = {th, tm, 1};
    for (int l = 0; l < 2; l++) {
        double tn = th[l], at = fabs(tn);
        if (!(tn != 0.0) || !isfinite(tn))
            r.ok = 0;
        else if (!(at <= MINOR_BIG) || !(at >= MINOR_SMALL)) {
            int ex;
            (void)frexp(tn, &ex);
            r.th[l] = ldexp(tn, -ex);
            r.tm[l] = ldexp(tm[l], -ex);
        }
    }
    return r;
}

/* The next row of both chains, per lane: diagonal dg, couplings cin (of
 * this row to the eliminated neighbour) and cout (of the neighbour to this
 * row), right-hand side b: the minor th' = dg th - cin cout tm without a
 * division (the reciprocal pivot hangs off the recurrence; both lanes' in
 * one division), rescaled when out of range; *mult = cout/pivot of the
 * neighbour, the neighbour's back-substitution coefficient.  *x (and *z)
 * get the scaled eliminated right-hand sides.  0 on a zero or non-finite
 * minor. */
__attribute__((always_inline)) static inline int tri_row(tri_chains *c, v2 dg, v2 cin, v2 cout,
                                                         v2 b, v2 *mult, v2 *x, v2 *z)
{
    v2 tn = dg * c->th - cin * cout * c->tm;
    c->tm = c->th;
    c->th = tn;
    /* one branch, predicted, for the rare minor out of the range: zero,
     * not finite (NaN fails both tests) or to be rescaled */
    v2 at = abs2(tn);
    mask2 in = (at <= MINOR_BIG) & (at >= MINOR_SMALL);
    int ok = 1;
    if (!(in[0] & in[1])) {
        tri_scaled r = tri_rescale(c->th, c->tm);
        c->th = r.th;
        c->tm = r.tm;
        ok = r.ok;
    }
    v2 l = cin * c->ia;
    *mult = cout * c->ia;
    c->ia = c->tm / c->th;
    c->xp = b - l * c->xp;
    *x = c->xp * c->ia;
    c->zp = -l * c->zp;
    *z = c->zp * c->ia;
    return ok;
}

/* The first row of lane l */
static inline int tri_first(tri_chains *c, int l, double dg, double b, double zb, double *x,
                            double *z)
{
    c->tm[l] = 1.0;
    c->th[l] = dg;
    c->ia[l] = 1.0 / dg;
    c->xp[l] = b;
    c->zp[l] = zb;
    *x = b * c->ia[l];
    if (z)
        *z = zb * c->ia[l];
    return dg != 0.0 && isfinite(dg);
}

/* Rows 1 .. k-1 downwards (multipliers us[i-1]) and n-2 .. k+1 upwards
 * (us[i]), one per lane while both halves have rows; with k = n/2 the
 * upper half has as many rows as the lower one or one more, which goes
 * with an idle lower lane (dg 1, no couplings: its minor stays, its ia
 * is put back) */
static int tri_sweep(size_t n, size_t k, const double *dg, const double *up, const double *lo,
                     double *us, const double *b, double *x, double *z, tri_chains *c)
{
    int ok = 1;
    size_t i = 1, j = n >= 2 ? n - 2 : 0; /* the next rows of each half */
    v2 m, xv, zv;
    for (; i < k && j > k; i++, j--) {
        ok &= tri_row(c, (v2){dg[i], dg[j]}, (v2){lo[i - 1], up[j]}, (v2){up[i - 1], lo[j]},
                      (v2){b[i], b[j]}, &m, &xv, &zv);
        us[i - 1] = m[0];
        us[j] = m[1];
        x[i] = xv[0];
        x[j] = xv[1];
        if (z)
            z[i] = zv[0];
    }
    if (i < k) { /* the upper half's one more row */
        double ia = c->ia[1];
        ok &= tri_row(c, (v2){dg[i], 1.0}, (v2){lo[i - 1], 0.0}, (v2){up[i - 1], 0.0},
                      (v2){b[i], 0.0}, &m, &xv, &zv);
        c->ia[1] = ia;
        us[i - 1] = m[0];
        x[i] = xv[0];
        if (z)
            z[i] = zv[0];
    }
    return ok;
}

/* The middle row k, then both halves substituted outwards */
static int tri_meet(size_t n, size_t k, const double *dg, const double *up, const double *lo,
                    double *us, const double *b, double *x, double z0, double *z,
                    const tri_chains *c)
{
    double a = dg[k], rx = b[k], rz = k == 0 ? z0 : 0.0;
    if (k > 0) { /* the upper half's last row */
        us[k - 1] = up[k - 1] * c->ia[0];
        a -= lo[k - 1] * us[k - 1];
        rx -= lo[k - 1] * x[k - 1];
        rz -= z ? lo[k - 1] * z[k - 1] : 0.0;
    }
    if (k + 1 < n) { /* the lower half's last row */
        us[k] = lo[k] * c->ia[1];
        a -= up[k] * us[k];
        rx -= up[k] * x[k + 1];
    }
    if (!(a != 0.0) || !isfinite(a))
        return 0;
    double xp = x[k] = rx / a, xq = xp, zp = rz / a, zq = zp;
    if (z)
        z[k] = zp;
    /* outwards: x_i = x_i - us_i x_i+1 above, x_j = x_j - us_j-1 x_j-1
     * below; the last values in registers (through memory, the
     * store-to-load forwarding would join the recurrence's latency) */
    size_t i = k, j = k + 1;
    for (; i > 0 && j < n; i--, j++) {
        x[i - 1] = xp = x[i - 1] - us[i - 1] * xp;
        x[j] = xq = x[j] - us[j - 1] * xq;
        if (z) {
            z[i - 1] = zp = z[i - 1] - us[i - 1] * zp;
            z[j] = zq = -us[j - 1] * zq;
        }
    }
    if (i > 0) { /* the upper half's one more row (tri_sweep) */
        x[i - 1] = x[i - 1] - us[i - 1] * xp;
        if (z)
            z[i - 1] = z[i - 1] - us[i - 1] * zp;
    }
    return 1;
}

enum bk_status bkp_tridiag_solve2(size_t n, const double *dg, const double *up, const double *lo,
                                  double *us, const double *b, double *x, double z0, double *z)
{
    /* rows 0 .. k-1 eliminated downwards, n-1 .. k+1 upwards, row k last;
     * z's right-hand side z0 e_0 is 0 on the lower half */
    if (n == 0)
        return BK_EDOM;
    size_t k = n / 2;
    tri_chains c = {{1.0, 1.0}, {1.0, 1.0}, {1.0, 1.0}, {0.0, 0.0}, {0.0, 0.0}};
    int ok = 1;
    if (k > 0)
        ok &= tri_first(&c, 0, dg[0], b[0], z0, x, z);
    if (k + 1 < n)
        ok &= tri_first(&c, 1, dg[n - 1], b[n - 1], 0.0, x + n - 1, NULL);
    ok &= tri_sweep(n, k, dg, up, lo, us, b, x, z, &c);
    ok = ok && tri_meet(n, k, dg, up, lo, us, b, x, z0, z, &c);
    return ok ? BK_OK : BK_ETOL;
}

/* The pentadiagonal LDL^T.  From BKP_PENTA_TWIST rows on, the rows 0 ..
 * k-1 (k = (n-2)/2) are factored downwards, the rows n-1 .. k+2 upwards
 * (the LDL^T of the reversed matrix, U_i-1,i and U_i-2,i in row i's
 * places), and the 2 x 2 block of rows k, k+1 that both leave (their
 * Schur complement) by LDL^T too: row k holds (1/d0, l, 1/d1).  Below, one
 * LDL^T downwards. */
#define BKP_PENTA_TWIST 8

/* One row of the LDL^T recurrence: the row's entries a0 = A_ii, a1 =
 * A_i,i+1, a2 = A_i,i+2 (0 past the matrix; mirrored for the upper half)
 * and the carried state v = (E_i-1, 1/D_i-1, F_i-1, F_i-2^2/D_i-2): D_i =
 * a0 - E_i-1^2/D_i-1 - F_i-2^2/D_i-2 with E_i = L_i+1,i D_i = a1 - L_i+1,i-1
 * E_i-1 and F_i = L_i+2,i D_i = a2, one division per row (the reciprocal).
 * out = (1/D_i, L_i+1,i, L_i+2,i); 0 if D_i is not positive. */
__attribute__((always_inline)) static inline int penta_row(double a0, double a1, double a2,
                                                           double *v, double *out)
{
    double e1 = v[0], id1 = v[1], f1 = v[2];
    double d = a0 - e1 * e1 * id1 - v[3];
    int ok = d > 0.0 && isfinite(d);
    double id = 1.0 / d;
    double e = a1 - f1 * id1 * e1;
    out[0] = id;
    out[1] = e * id;
    out[2] = a2 * id;
    v[3] = f1 * f1 * id1;
    v[0] = e;
    v[1] = id;
    v[2] = a2;
    return ok;
}

/* What a family has (a constant at every call, for the compiler): P only
 * (G NULL, plain matrices), P and G (H NULL), all three */
enum { FAM_P, FAM_PG, FAM_PGH };

/* One matrix of a family: its P, alpha and beta, the family's G and H, and
 * where its factors go (out may be P: plain matrices, in place) */
typedef struct fam1 {
    const double *P, *G, *H;
    double al, be, *out;
} fam1;

static fam1 fam_one(const bkp_penta_family *f, size_t j, double *const *out)
{
    return (fam1){f->P[j], f->G, f->H, f->alpha[j], f->beta[j], out[j]};
}

/* Entry (i, i + c) of the matrix (c = 0, 1, 2), formed as P - alpha G -
 * beta H in that order (G, H: c < 2 only) */
__attribute__((always_inline)) static inline double fam_entry(const fam1 *s, int kind, size_t i,
                                                              int c)
{
    double v = (kind == FAM_P ? s->out : s->P)[3 * i + c]; /* in place: one array */
    if (c < 2 && kind != FAM_P)
        v -= s->al * s->G[2 * i + c];
    if (c < 2 && kind == FAM_PGH)
        v -= s->be * s->H[2 * i + c];
    return v;
}

/* Row i downwards (the last two rows without their couplings past the
 * matrix) */
__attribute__((always_inline)) static inline int penta_down(const fam1 *s, int kind, size_t i,
                                                            size_t n, double *v)
{
    return penta_row(fam_entry(s, kind, i, 0), i + 1 < n ? fam_entry(s, kind, i, 1) : 0.0,
                     i + 2 < n ? fam_entry(s, kind, i, 2) : 0.0, v, s->out + 3 * i);
}

/* Row i upwards (i >= 2: its couplings A_i,i-1, A_i,i-2 are entries of the
 * rows above, not yet factored) */
__attribute__((always_inline)) static inline int penta_up(const fam1 *s, int kind, size_t i,
                                                          double *v)
{
    return penta_row(fam_entry(s, kind, i, 0), fam_entry(s, kind, i - 1, 1),
                     fam_entry(s, kind, i - 2, 2), v, s->out + 3 * i);
}

/* The middle block of rows k, k+1: A's entries less both halves'
 * eliminations (the downward state vt after row k-1, the upward vb after
 * row k+2), factored into row k */
__attribute__((always_inline)) static inline int penta_middle(const fam1 *s, int kind, size_t k,
                                                              const double *vt, const double *vb)
{
    double m00 = fam_entry(s, kind, k, 0) - vt[0] * vt[0] * vt[1] - vt[3] - vb[2] * vb[2] * vb[1];
    double m01 = fam_entry(s, kind, k, 1) - vt[2] * vt[1] * vt[0] - vb[2] * vb[1] * vb[0];
    double m11 =
        fam_entry(s, kind, k + 1, 0) - vt[2] * vt[2] * vt[1] - vb[0] * vb[0] * vb[1] - vb[3];
    if (!(m00 > 0.0) || !isfinite(m00))
        return 0;
    double l = m01 / m00, d1 = m11 - l * m01;
    if (!(d1 > 0.0) || !isfinite(d1))
        return 0;
    s->out[3 * k] = 1.0 / m00;
    s->out[3 * k + 1] = l;
    s->out[3 * k + 2] = 1.0 / d1;
    for (int c = 0; c < 3 && kind != FAM_P; c++) /* row k+1 as in place (not read) */
        s->out[3 * (k + 1) + c] = fam_entry(s, kind, k + 1, c);
    return 1;
}

/* penta_row on two matrices at once, one per lane of v2 (sim_private.h):
 * each lane's operations are penta_row's, so each matrix's factors are
 * bit for bit those of penta_row; the reciprocals of both in one
 * division */
__attribute__((always_inline)) static inline int penta_row2(v2 a0, v2 a1, v2 a2, v2 *v,
                                                            double *oa, double *ob)
{
    v2 e1 = v[0], id1 = v[1], f1 = v[2];
    v2 d = a0 - e1 * e1 * id1 - v[3];
    int ok = d[0] > 0.0 && isfinite(d[0]) && d[1] > 0.0 && isfinite(d[1]);
    v2 id = 1.0 / d;
    v2 e = a1 - f1 * id1 * e1, l1 = e * id, l2 = a2 * id;
    oa[0] = id[0], oa[1] = l1[0], oa[2] = l2[0];
    ob[0] = id[1], ob[1] = l1[1], ob[2] = l2[1];
    v[3] = f1 * f1 * id1;
    v[0] = e;
    v[1] = id;
    v[2] = a2;
    return ok;
}

/* Two matrices of a family, one per lane (fam1's fields, paired) */
typedef struct fam2 {
    const double *Pa, *Pb, *G, *H;
    v2 al, be;
    double *oa, *ob;
} fam2;

static fam2 fam_two(const bkp_penta_family *f, size_t ja, size_t jb, double *const *out)
{
    return (fam2){
        f->P[ja], f->P[jb], f->G, f->H, {f->alpha[ja], f->alpha[jb]}, {f->beta[ja], f->beta[jb]},
        out[ja],  out[jb]};
}

/* fam_entry of both, one per lane */
__attribute__((always_inline)) static inline v2 fam_entry2(const fam2 *s, int kind, size_t i,
                                                           int c)
{
    v2 v = kind == FAM_P ? (v2){s->oa[3 * i + c], s->ob[3 * i + c]}
                         : (v2){s->Pa[3 * i + c], s->Pb[3 * i + c]};
    if (c < 2 && kind != FAM_P)
        v -= s->al * s->G[2 * i + c];
    if (c < 2 && kind == FAM_PGH)
        v -= s->be * s->H[2 * i + c];
    return v;
}

/* Row i of both downwards, and row i upwards (i >= 2), as penta_down and
 * penta_up */
__attribute__((always_inline)) static inline int penta_down2(const fam2 *s, int kind, size_t i,
                                                             size_t n, v2 *v)
{
    const v2 zero = {0.0, 0.0};
    return penta_row2(fam_entry2(s, kind, i, 0), i + 1 < n ? fam_entry2(s, kind, i, 1) : zero,
                      i + 2 < n ? fam_entry2(s, kind, i, 2) : zero, v, s->oa + 3 * i,
                      s->ob + 3 * i);
}

__attribute__((always_inline)) static inline int penta_up2(const fam2 *s, int kind, size_t i,
                                                           v2 *v)
{
    return penta_row2(fam_entry2(s, kind, i, 0), fam_entry2(s, kind, i - 1, 1),
                      fam_entry2(s, kind, i - 2, 2), v, s->oa + 3 * i, s->ob + 3 * i);
}

/* The twisted factorisation of nm matrices: two at a time, one per lane
 * (the divider takes both lanes' reciprocals at once), a last odd one by
 * itself; the matrices' recurrences are independent, so they are
 * interleaved as well (perf, M = 512, ARK's five stage matrices: 3.1 us
 * each one at a time) */
__attribute__((always_inline)) static inline int
penta_factor_twisted(const bkp_penta_family *f, int kind, double *const *out, size_t nm, size_t n)
{
    v2 vt[BKP_PENTA_MAX / 2][4] = {{{0.0}}}, vb[BKP_PENTA_MAX / 2][4] = {{{0.0}}};
    double wt[4] = {0.0}, wb[4] = {0.0};
    size_t k = (n - 2) / 2, nb = n - 2 - k, np = nm / 2; /* rows above, below the middle */
    fam2 pr[BKP_PENTA_MAX / 2];
    for (size_t j = 0; j < np; j++)
        pr[j] = fam_two(f, 2 * j, 2 * j + 1, out);
    int odd = nm % 2 != 0, ok = 1;
    fam1 so = fam_one(f, nm - 1, out);
    if (np == 0) { /* one matrix */
        for (size_t i = 0; i < k; i++) {
            ok &= penta_down(&so, kind, i, n, wt);
            ok &= penta_up(&so, kind, n - 1 - i, wb);
        }
        for (size_t i = k; i < nb; i++)
            ok &= penta_up(&so, kind, n - 1 - i, wb);
        return ok && penta_middle(&so, kind, k, wt, wb);
    }
    for (size_t i = 0; i < k; i++) {
        for (size_t j = 0; j < np; j++) {
            ok &= penta_down2(&pr[j], kind, i, n, vt[j]);
            ok &= penta_up2(&pr[j], kind, n - 1 - i, vb[j]);
        }
        if (odd) {
            ok &= penta_down(&so, kind, i, n, wt);
            ok &= penta_up(&so, kind, n - 1 - i, wb);
        }
    }
    for (size_t i = k; i < nb; i++) { /* the lower half's one more row */
        for (size_t j = 0; j < np; j++)
            ok &= penta_up2(&pr[j], kind, n - 1 - i, vb[j]);
        if (odd)
            ok &= penta_up(&so, kind, n - 1 - i, wb);
    }
    for (size_t j = 0; j < np && ok; j++)
        for (int l = 0; l < 2; l++) {
            double t[4], b[4];
            for (int q = 0; q < 4; q++)
                t[q] = vt[j][q][l], b[q] = vb[j][q][l];
            fam1 s = fam_one(f, 2 * j + (size_t)l, out);
            ok = ok && penta_middle(&s, kind, k, t, b);
        }
    return ok && (!odd || penta_middle(&so, kind, k, wt, wb));
}

/* The family's factorisation, or (FAM_P, out[j] = P_j) in place */
__attribute__((always_inline)) static inline int
penta_factor_kind(const bkp_penta_family *f, int kind, double *const *out, size_t k, size_t n)
{
    if (n >= BKP_PENTA_TWIST)
        return penta_factor_twisted(f, kind, out, k, n);
    double v[BKP_PENTA_MAX][4] = {{0.0}};
    int ok = 1;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < k; j++) {
            fam1 s = fam_one(f, j, out);
            ok &= penta_down(&s, kind, i, n, v[j]);
        }
    return ok;
}

/* penta_factor_kind of each kind in a function of its own (one function
 * with all three took 30 % longer for one plain matrix) */
__attribute__((noinline)) static int factor_p(const bkp_penta_family *f, double *const *out,
                                              size_t k, size_t n)
{
    return penta_factor_kind(f, FAM_P, out, k, n);
}

__attribute__((noinline)) static int factor_pg(const bkp_penta_family *f, double *const *out,
                                               size_t k, size_t n)
{
    return penta_factor_kind(f, FAM_PG, out, k, n);
}

__attribute__((noinline)) static int factor_pgh(const bkp_penta_family *f, double *const *out,
                                                size_t k, size_t n)
{
    return penta_factor_kind(f, FAM_PGH, out, k, n);
}

static enum bk_status penta_factor_family(const bkp_penta_family *f, double *const *out, size_t k,
                                          size_t n)
{
    int ok = !f->G   ? factor_p(f, out, k, n)
             : !f->H ? factor_pg(f, out, k, n)
                     : factor_pgh(f, out, k, n);
    return ok ? BK_OK : BK_ETOL;
}

enum bk_status bkp_penta_factor(gsl_matrix *AB)
{
    bkp_penta_family f = {.P = {AB->data}, .G = NULL, .H = NULL}; /* plain, in place */
    return penta_factor_family(&f, &AB->data, 1, AB->size1);
}

enum bk_status bkp_penta_factor_family(const bkp_penta_family *f, gsl_matrix *const *out,
                                       size_t k)
{
    if (k == 0 || k > BKP_PENTA_MAX)
        return BK_EDOM;
    double *o[BKP_PENTA_MAX];
    for (size_t j = 0; j < k; j++)
        o[j] = out[j]->data;
    return penta_factor_family(f, o, k, out[0]->size1);
}

/* L z = b, then D L^T x = z, downwards for all n rows (below
 * BKP_PENTA_TWIST); the last two values in registers (see tri_meet) */
static void penta_solve_down(const double *a, size_t n, double *x)
{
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

/* The twisted factors' forward eliminations, rows 0 .. k-1 downwards and
 * n-1 .. k+2 upwards, both in one loop */
static void penta_forward(const double *a, size_t n, size_t k, double *x)
{
    double t2 = x[0], t1 = x[1] = x[1] - a[1] * x[0];
    double b2 = x[n - 1], b1 = x[n - 2] = x[n - 2] - a[3 * (n - 1) + 1] * x[n - 1];
    size_t i = 2, j = n - 3;
    for (; i < k; i++, j--) {
        double xi = x[i] - a[3 * (i - 2) + 2] * t2 - a[3 * (i - 1) + 1] * t1;
        double xj = x[j] - a[3 * (j + 2) + 2] * b2 - a[3 * (j + 1) + 1] * b1;
        x[i] = xi;
        x[j] = xj;
        t2 = t1;
        t1 = xi;
        b2 = b1;
        b1 = xj;
    }
    if (j >= k + 2) /* the lower half's one more row */
        x[j] = x[j] - a[3 * (j + 2) + 2] * b2 - a[3 * (j + 1) + 1] * b1;
}

/* The middle block, then both halves substituted outwards */
static void penta_backward(const double *a, size_t n, size_t k, double *x)
{
    double c0 = x[k] - a[3 * (k - 1) + 1] * x[k - 1] - a[3 * (k - 2) + 2] * x[k - 2] -
                a[3 * (k + 2) + 2] * x[k + 2];
    double c1 = x[k + 1] - a[3 * (k - 1) + 2] * x[k - 1] - a[3 * (k + 2) + 1] * x[k + 2] -
                a[3 * (k + 3) + 2] * x[k + 3];
    double l = a[3 * k + 1], x1 = (c1 - l * c0) * a[3 * k + 2], x0 = c0 * a[3 * k] - l * x1;
    x[k] = x0;
    x[k + 1] = x1;
    double t1 = x0, t2 = x1, b1 = x1, b2 = x0; /* x_i+1, x_i+2 above; x_j-1, x_j-2 below */
    size_t i = k, j = k + 2;
    for (; i > 0; i--, j++) {
        double xi = x[i - 1] * a[3 * (i - 1)] - a[3 * (i - 1) + 2] * t2 - a[3 * (i - 1) + 1] * t1;
        double xj = x[j] * a[3 * j] - a[3 * j + 2] * b2 - a[3 * j + 1] * b1;
        x[i - 1] = xi;
        x[j] = xj;
        t2 = t1;
        t1 = xi;
        b2 = b1;
        b1 = xj;
    }
    if (j < n) /* the lower half's one more row */
        x[j] = x[j] * a[3 * j] - a[3 * j + 2] * b2 - a[3 * j + 1] * b1;
}

void bkp_penta_solve(const gsl_matrix *LD, double *x)
{
    size_t n = LD->size1;
    if (n < BKP_PENTA_TWIST) {
        penta_solve_down(LD->data, n, x);
        return;
    }
    size_t k = (n - 2) / 2;
    penta_forward(LD->data, n, k, x);
    penta_backward(LD->data, n, k, x);
}
