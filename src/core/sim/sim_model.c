/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_model.c — the discrete rod of buckle/sim.h: slopes, bending force and
 * the tension as the Lagrange multiplier of the local constraint.
 *
 * The constraint at edge e (sim.h, Eqs. local-const and parallel-eq-motion):
 * the stored length eps_e ds = r_par,e+1 - r_par,e changes as
 *
 *     zeta t_e.(u_{e+1} - u_e) = V_{e+1} - V_e,                           (C)
 *
 * u_j = d_tau r_j = iw_j [-(K r)_j + (phi_{j-1} t_{j-1} - phi_j t_j)/ds]
 * (Eq. perp-eq-motion at node j) and V_j = zeta d_tau r_par,j from the
 * longitudinal balance of node j (Eq. parallel-eq-motion, leading terms),
 *
 *     V_j = (phi_j - phi_{j-1})/(w_j ds) - (1 - zeta) tbar_j.u_j
 *
 * with phi = 0 beyond a free end (Eq. free-bc) and V = 0 at a wall.  Both
 * sides are affine in phi and couple phi_{e-1}, phi_e, phi_{e+1} only: one
 * tridiagonal system per evaluation.  For hinged ends the system's matrix
 * is nearly singular (a constant phi changes the rates only at O(eps)): its
 * row 0 is replaced by the sum of all rows, in which the V terms telescope
 * away exactly -- the conservation law d/dtau sum eps_e ds = -ds^2 sum_j
 * c_j.u_j = 0 -- and rows 1..M-1 are solved for phi_1.. given phi_0 (two
 * tridiagonal solves); the sum row then fixes phi_0 without cancellation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_private.h"

enum bk_status bkp_sim_model_init(bkp_sim_model *m, const bk_sim_params *p)
{
    memset(m, 0, sizeof *m);
    m->M = p->M;
    m->d = (size_t)p->components;
    m->L = p->L;
    m->ds = p->L / (double)p->M;
    m->zeta = p->zeta;
    m->hinged = p->ends == BK_SIM_HINGED;
    m->aniso = (p->effects & BK_SIM_ANISOTROPY) != 0;
    m->lbend = (p->effects & BK_SIM_LONG_BENDING) != 0;
    m->j0 = m->hinged ? 1 : 0;
    m->nmov = m->hinged ? m->M - 1 : m->M + 1;
    size_t M = m->M, nn = (M + 1) * m->d, ne = M * m->d;
    m->w = calloc(M + 1, sizeof *m->w);
    m->iw = calloc(M + 1, sizeof *m->iw);
    m->t = calloc(ne, sizeof *m->t);
    m->Kr = calloc(nn, sizeof *m->Kr);
    m->c = calloc(nn, sizeof *m->c);
    m->u0 = calloc(nn, sizeof *m->u0);
    m->force = calloc(nn, sizeof *m->force);
    double **sys[] = {&m->dg, &m->up, &m->lo, &m->rhs, &m->by, &m->bz, &m->us};
    int ok = 1;
    for (size_t i = 0; i < sizeof sys / sizeof sys[0]; i++)
        ok = ok && (*sys[i] = calloc(M, sizeof(double))) != NULL;
    m->modes = calloc(1, sizeof *m->modes);
    m->amp = calloc(M, sizeof *m->amp);
    m->amp2 = calloc(M, sizeof *m->amp2);
    m->spec = calloc(M, sizeof *m->spec);
    m->rigid = calloc(M + 1, sizeof *m->rigid);
    m->onem = calloc(M, sizeof *m->onem);
    m->kpar = calloc(M + 1, sizeof *m->kpar);
    m->Ppar = calloc(M + 1, sizeof *m->Ppar);
    m->cr = calloc(nn, sizeof *m->cr);
    if (!ok || !m->cr || !m->w || !m->iw || !m->t || !m->c || !m->Kr || !m->u0 || !m->force ||
        !m->modes || !m->amp || !m->amp2 || !m->spec || !m->rigid || !m->onem || !m->kpar ||
        !m->Ppar || bkp_sim_modes_init(m->modes, M, m->L, !m->hinged) != BK_OK)
        return BK_ENOMEM;
    for (size_t j = 0; j <= M; j++) {
        m->w[j] = (j == 0 || j == M) ? 0.5 : 1.0;
        m->iw[j] = 1.0 / m->w[j];
    }
    if (m->hinged) {
        m->w[0] = m->w[M] = 1.0; /* unused: the end nodes do not move */
        m->iw[0] = m->iw[M] = 0.0;
    }
    for (size_t e = 0; e < M; e++)
        m->onem[e] = 1.0; /* without BK_SIM_LONG_BENDING (long_bending): 1 and Ppar = 0 */
    return BK_OK;
}

void bkp_sim_model_free(bkp_sim_model *m)
{
    if (m == NULL)
        return;
    bkp_sim_modes_free(m->modes);
    double *d[] = {m->w,    m->iw,    m->t,    m->Kr,   m->c,    m->u0, m->force, m->dg,
                   m->up,   m->lo,    m->rhs,  m->by,   m->bz,   m->us, m->amp,   m->amp2,
                   m->spec, m->rigid, m->onem, m->kpar, m->Ppar, m->cr};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        free(d[i]);
    free(m->modes);
    memset(m, 0, sizeof *m);
}

/* The difference quotient (hi - lo)/ds: a slope of two nodes, a curvature
 * of two slopes (ids = 1/ds). */
static inline double quot(double lo, double hi, double ids)
{
    return (hi - lo) * ids;
}

/* The bending stencil (c_{j-1} - 2 c_j + c_{j+1})/ds^2 (k = 1/ds^2). */
static inline double bend3(double cm, double c0, double cp, double k)
{
    return (cm - 2.0 * c0 + cp) * k;
}

void bkp_sim_slopes(const bkp_sim_model *m, const double *r, double *t)
{
    size_t n = m->M * m->d, d = m->d;
    double ids = 1.0 / m->ds;
    for (size_t i = 0; i < n; i++)
        t[i] = quot(r[i], r[i + d], ids);
}

/* curvatures k_j = (t_j - t_{j-1})/ds at the interior nodes, 0 at the end
 * nodes, of the slopes t */
static void curvatures_of(const bkp_sim_model *m, const double *t, double *k)
{
    size_t d = m->d, M = m->M;
    double ids = 1.0 / m->ds;
    for (size_t c = 0; c < d; c++)
        k[c] = k[M * d + c] = 0.0;
    for (size_t i = d; i < M * d; i++)
        k[i] = quot(t[i - d], t[i], ids);
}

/* from m->t into m->c */
void bkp_sim_curvatures(bkp_sim_model *m)
{
    curvatures_of(m, m->t, m->c);
}

/* K r at the end nodes from the curvatures m->c: 0 at a fixed node, c = 0
 * beyond the ends */
static void bend_ends(const bkp_sim_model *m, double *Kr)
{
    size_t d = m->d, M = m->M;
    double k = 1.0 / (m->ds * m->ds);
    const double *cv = m->c;
    for (size_t c = 0; c < d; c++) {
        Kr[c] = m->iw[0] == 0.0 ? 0.0 : (cv[d + c] - 2.0 * cv[c]) * k;
        Kr[M * d + c] = m->iw[M] == 0.0 ? 0.0 : ((cv[(M - 1) * d + c] - 2.0 * cv[M * d + c]) * k);
    }
}

void bkp_sim_bend(const bkp_sim_model *m, const double *r, double *Kr)
{
    (void)r; /* from the curvatures m->c of r, which the caller has set */
    size_t d = m->d, M = m->M;
    double k = 1.0 / (m->ds * m->ds);
    const double *cv = m->c;
    for (size_t i = d; i < M * d; i++) /* the interior nodes move, hinged or free */
        Kr[i] = bend3(cv[i - d], cv[i], cv[i + d], k);
    bend_ends(m, Kr);
}

/* One component's running values in node_sweep: t_{j-1}, c_{j-1}, c_{j-2}. */
typedef struct sweep {
    double tp, c1, c2;
} sweep;

/* node_sweep at index i = j d + c: t_j, c_j into the arrays and K r and u0
 * of node j - 1 */
__attribute__((always_inline)) static inline void
sweep_step(sweep *w, size_t i, size_t d, const double *restrict r, double *restrict t,
           double *restrict cv, double *restrict Kr, double *restrict u0,
           const double *restrict ux, double ids, double k, int extra)
{
    double tj = quot(r[i], r[i + d], ids), cj = quot(w->tp, tj, ids);
    t[i] = tj;
    cv[i] = cj;
    double kr = bend3(w->c2, w->c1, cj, k);
    Kr[i - d] = kr;
    u0[i - d] = -kr + (extra ? ux[i - d] : 0.0);
    w->tp = tj;
    w->c2 = w->c1;
    w->c1 = cj;
}

/* node_sweep's steps j and j + 1 for d = 1, one per lane: tp = (t_{j-2},
 * t_{j-1}) and cp = (c_{j-2}, c_{j-1}) on entry, (t_j, t_{j+1}) and (c_j,
 * c_{j+1}) on return; sweep_step's operations on each lane. */
__attribute__((always_inline)) static inline void
sweep2(v2 *tp, v2 *cp, size_t j, const double *restrict r, double *restrict t,
       double *restrict cv, double *restrict Kr, double *restrict u0, const double *restrict ux,
       double ids, double k, int extra)
{
    v2 tj = (load2(r + j + 1) - load2(r + j)) * ids; /* quot */
    v2 tm = {(*tp)[1], tj[0]};
    v2 cj = (tj - tm) * ids;
    v2 cm = {(*cp)[1], cj[0]};
    v2 kr = (*cp - 2.0 * cm + cj) * k; /* bend3 */
    store2(t + j, tj);
    store2(cv + j, cj);
    store2(Kr + j - 1, kr);
    store2(u0 + j - 1, extra ? -kr + load2(ux + j - 1) : -kr + 0.0);
    *tp = tj;
    *cp = cj;
}

/* The tension's node sweep of r: m->t, m->c and m->Kr as bkp_sim_slopes,
 * bkp_sim_curvatures and bkp_sim_bend leave them, and the bending rate u0 =
 * -iw K r + u_extra, the same operations on each value in one pass, the
 * last slopes and curvatures in registers (read back from memory, each
 * load would wait on the store just made); the interior nodes' iw is 1
 * exactly (bkp_sim_model_init), their -iw K r is -K r bit for bit.  The
 * end nodes' K r and u0 last (the first step's are not theirs).  d (1 or
 * 2) and extra (u_extra set) are constants at each call, for the
 * compiler. */
__attribute__((always_inline)) static inline void
node_sweep(bkp_sim_model *m, const double *restrict r, size_t d, int extra)
{
    size_t M = m->M, n = M * d;
    double ids = 1.0 / m->ds, k = 1.0 / (m->ds * m->ds);
    double *restrict t = m->t, *restrict cv = m->c, *restrict Kr = m->Kr, *restrict u0 = m->u0;
    const double *restrict ux = m->u_extra;
    sweep w[2];
    for (size_t c = 0; c < d; c++) {
        w[c].tp = t[c] = quot(r[c], r[d + c], ids);
        w[c].c1 = w[c].c2 = cv[c] = cv[n + c] = 0.0;
    }
    size_t j = 1;
    if (d == 1) { /* pairs of nodes (sweep2), then the last alone */
        v2 tp = {0.0, w[0].tp}, cp = {0.0, 0.0};
        for (; j + 1 < M; j += 2)
            sweep2(&tp, &cp, j, r, t, cv, Kr, u0, ux, ids, k, extra);
        w[0] = (sweep){.tp = tp[1], .c1 = cp[1], .c2 = cp[0]};
    }
    for (; j < M; j++) {
        sweep_step(&w[0], j * d, d, r, t, cv, Kr, u0, ux, ids, k, extra);
        if (d == 2)
            sweep_step(&w[1], j * d + 1, d, r, t, cv, Kr, u0, ux, ids, k, extra);
    }
    for (size_t c = 0; c < d; c++) { /* node M - 1, c_M = 0 */
        size_t i = (M - 1) * d + c;
        Kr[i] = bend3(w[c].c2, w[c].c1, 0.0, k);
        u0[i] = -Kr[i] + (extra ? ux[i] : 0.0);
    }
    bend_ends(m, Kr);
    for (size_t c = 0; c < d; c++) {
        u0[c] = -m->iw[0] * Kr[c] + (extra ? ux[c] : 0.0);
        u0[n + c] = -m->iw[M] * Kr[n + c] + (extra ? ux[n + c] : 0.0);
    }
}

static void node_sweep_of(bkp_sim_model *m, const double *r)
{
    int extra = m->u_extra != NULL;
    if (m->d == 1 && extra)
        node_sweep(m, r, 1, 1);
    else if (m->d == 1)
        node_sweep(m, r, 1, 0);
    else if (extra)
        node_sweep(m, r, 2, 1);
    else
        node_sweep(m, r, 2, 0);
}

__attribute__((always_inline)) static inline double dot(const double *a, const double *b,
                                                        size_t d)
{
    return d == 1 ? a[0] * b[0] : a[0] * b[0] + a[1] * b[1];
}

/* What the rows of (C) read and write, taken from the model once per
 * evaluation: in locals the compiler need not reload zeta and ds after
 * every store into the system. */
typedef struct rows {
    size_t M;
    double zeta, al, ds, zdd; /* al: 1 - zeta with the anisotropy, else 0; zeta ds^2 */
    const double *t, *tr, *u0, *iw, *onem, *Ppar, *eps_rate;
    double *dg, *up, *lo, *rhs;
} rows;

static rows rows_of(bkp_sim_model *m)
{
    return (rows){.M = m->M,
                  .zeta = m->zeta,
                  .al = m->aniso ? 1.0 - m->zeta : 0.0,
                  .ds = m->ds,
                  .zdd = m->zeta * m->ds * m->ds,
                  .t = m->t,
                  .tr = m->t_row ? m->t_row : m->t, /* the row's slopes (noise: t + dt) */
                  .u0 = m->u0,
                  .iw = m->iw,
                  .onem = m->onem,
                  .Ppar = m->Ppar,
                  .eps_rate = m->eps_rate,
                  .dg = m->dg,
                  .up = m->up,
                  .lo = m->lo,
                  .rhs = m->rhs};
}

/* The weights a+ (on u_{e+1}) and a- (on u_e) of row e of (C):
 * zeta t_e +/- (1 - zeta) tbar_j with the anisotropy term, tbar_j the mean
 * slope at node j (the one edge's at an end).  inner: 0 < e < M - 1; d =
 * m->d; plain: neither effect (row_plain); constants at every call, for
 * the compiler. */
__attribute__((always_inline)) static inline void
row_weights(const rows *q, size_t e, int inner, size_t d, int plain, double *ap, double *am)
{
    const double *t = q->t;
    for (size_t c = 0; c < d; c++) {
        double te = t[e * d + c];
        if (plain) {
            ap[c] = q->zeta * q->tr[e * d + c];
            am[c] = -q->zeta * q->tr[e * d + c];
            continue;
        }
        double tn = inner || e + 1 < q->M ? 0.5 * (te + t[(e + 1) * d + c]) : te; /* tbar_{e+1} */
        double tp = inner || e > 0 ? 0.5 * (te + t[(e - 1) * d + c]) : te;        /* tbar_e */
        ap[c] = q->zeta * q->tr[e * d + c] + q->al * tn;
        am[c] = -q->zeta * q->tr[e * d + c] - q->al * tp;
    }
}

/* The longitudinal bending terms of Eq. parallel-eq-motion (BK_SIM_LONG_BENDING):
 * -(phi r_par')' puts 1 - eps_e on each edge's phi in phi' (m->onem), and
 * r_par'''' = eps''' is the bending force of r_par, bkp_sim_bend's stencil on
 * the slopes eps_e (curvatures (eps_j - eps_{j-1})/ds inside, 0 at the end
 * nodes: r_par'' = r_par''' = 0 at a free end), times iw_j (m->Ppar).
 * Called only with the effect; without it they stay 1 and 0
 * (bkp_sim_model_init). */
static void long_bending(bkp_sim_model *m)
{
    size_t d = m->d, M = m->M;
    double ids = 1.0 / m->ds;
    for (size_t e = 0; e < M; e++)
        m->onem[e] = 1.0 - 0.5 * dot(m->t + e * d, m->t + e * d, d);
    for (size_t j = 0; j <= M; j++)
        m->kpar[j] = j > 0 && j < M ? (m->onem[j - 1] - m->onem[j]) * ids : 0.0;
    for (size_t j = 0; j <= M; j++) {
        double km = j > 0 ? m->kpar[j - 1] : 0.0, kp = j < M ? m->kpar[j + 1] : 0.0;
        m->Ppar[j] = m->iw[j] * (km - 2.0 * m->kpar[j] + kp) * ids * ids;
    }
}

/* Row e of (C) (times ds): sub-diagonal lo[e-1] (phi_{e-1}), diagonal
 * dg[e], super-diagonal up[e] (phi_{e+1}) and rhs[e], but for the noise's
 * eps_rate (assemble).  inner: 0 < e < M - 1, where both nodes move (hinged
 * or free), with iw = 1 exactly (bkp_sim_model_init: the products by iw
 * are the identity), and both neighbours exist; d = m->d; plain (row_plain):
 * onem = 1, Ppar = 0 and al = 0, whose terms change no bit of the row
 * (from b = 0 on, b - ds (x + 0) = b - ds x, and with the anisotropy's al
 * tbar = +-0 only a zero weight's sign differs, which the row's sums
 * absorb); constants, as for row_weights. */
__attribute__((always_inline)) static inline void assemble_row(const rows *q, size_t e, int inner,
                                                               size_t d, int plain)
{
    size_t M = q->M;
    const double *t = q->t, *u0 = q->u0;
    double ap[2] = {0.0, 0.0}, am[2] = {0.0, 0.0};
    double diag = 0.0, sup = 0.0, sub = 0.0, b = 0.0;
    row_weights(q, e, inner, d, plain, ap, am);
    double iwn = inner ? 1.0 : q->iw[e + 1], iwe = inner ? 1.0 : q->iw[e];
    double on = plain ? 1.0 : q->onem[e], onn = 1.0, onp = 1.0; /* 1 - eps: e, e + 1, e - 1 */
    if (!plain && (inner || e + 1 < M))
        onn = q->onem[e + 1];
    if (!plain && (inner || e > 0))
        onp = q->onem[e - 1];
    if (inner || iwn != 0.0) { /* u_{e+1} = u0 + iw (phi_e t_e - phi_{e+1} t_{e+1})/ds */
        diag += iwn * dot(ap, t + e * d, d);
        if (inner || e + 1 < M)
            sup -= iwn * dot(ap, t + (e + 1) * d, d);
        double x = dot(ap, u0 + (e + 1) * d, d);
        b -= q->ds * (plain ? x : x + q->Ppar[e + 1]);
        diag += on * iwn; /* -V_{e+1}: phi_e - phi_{e+1} over w */
        if (inner || e + 1 < M)
            sup -= onn * iwn;
    }
    if (inner || iwe != 0.0) { /* u_e = u0 + iw (phi_{e-1} t_{e-1} - phi_e t_e)/ds */
        if (inner || e > 0)
            sub += iwe * dot(am, t + (e - 1) * d, d);
        diag -= iwe * dot(am, t + e * d, d);
        double x = dot(am, u0 + e * d, d);
        b -= q->ds * (plain ? x : x - q->Ppar[e]);
        diag += on * iwe; /* +V_e: phi_e - phi_{e-1} over w */
        if (inner || e > 0)
            sub -= onp * iwe;
    }
    q->dg[e] = diag;
    q->rhs[e] = b;
    if (inner || e + 1 < M)
        q->up[e] = sup;
    if (inner || e > 0)
        q->lo[e - 1] = sub;
}

/* Rows e and e + 1 of (C), inner and plain, d = 1: assemble_row's
 * operations on both rows at once (iw, onem = 1: the products by them
 * are the identity; Ppar, al = 0). */
static inline void rows2_plain(const rows *q, size_t e)
{
    const v2 zero = {0.0, 0.0};
    v2 tr = load2(q->tr + e), te = load2(q->t + e);
    v2 ap = q->zeta * tr, am = -q->zeta * tr;
    v2 diag = zero + ap * te;
    v2 sup = zero - ap * load2(q->t + e + 1);
    v2 b = zero - q->ds * (ap * load2(q->u0 + e + 1));
    diag = diag + 1.0;
    sup = sup - 1.0;
    v2 sub = zero + am * load2(q->t + e - 1);
    diag = diag - am * te;
    b = b - q->ds * (am * load2(q->u0 + e));
    diag = diag + 1.0;
    sub = sub - 1.0;
    store2(q->dg + e, diag);
    store2(q->rhs + e, b);
    store2(q->up + e, sup);
    store2(q->lo + e - 1, sub);
}

__attribute__((always_inline)) static inline void assemble_d(const rows *q, size_t d, int plain)
{
    size_t M = q->M, e = 1;
    assemble_row(q, 0, 0, d, 0);
    if (d == 1 && plain) { /* rows 1 .. M-2 in pairs, the last pair again if odd */
        for (; e + 2 < M; e += 2)
            rows2_plain(q, e);
        if (e + 1 < M)
            rows2_plain(q, M - 3);
    } else
        for (; e + 1 < M; e++)
            assemble_row(q, e, 1, d, plain);
    assemble_row(q, M - 1, 0, d, 0);
}

/* Every row of (C), specialised for one and two components and for a rod
 * without the anisotropy and the longitudinal bending (plain), the noise's
 * eps_rate last, as the last term of each rhs. */
static void assemble(bkp_sim_model *m)
{
    rows q = rows_of(m);
    int plain = !m->aniso && !m->lbend;
    if (m->d == 1 && plain)
        assemble_d(&q, 1, 1);
    else if (m->d == 1)
        assemble_d(&q, 1, 0);
    else if (plain)
        assemble_d(&q, 2, 1);
    else
        assemble_d(&q, 2, 0);
    if (q.eps_rate) /* the row is zeta ds^2 d_tau eps_e - ds (V_{e+1} - V_e) */
        for (size_t e = 0; e < m->M; e++)
            q.rhs[e] -= q.zdd * q.eps_rate[e];
}

/* Term k of the sum row (solve_hinged), its parts of num and den: S_k =
 * -zeta ds t_k.(iw_{k+1} c_{k+1} - iw_k c_k) on phi_k (on phi_0 itself
 * for k = 0, else through phi_k = y_k-1 - phi_0 z_k-1) and zeta ds^2
 * (c_k.u0_k - eps_rate_k) of the rhs.  inner: 0 < k < M - 1, iw = 1
 * exactly; d; eps: eps_rate set; constants. */
__attribute__((always_inline)) static inline void sum_term(const bkp_sim_model *m,
                                                           const double *c, size_t k, int inner,
                                                           size_t d, int eps, double *num,
                                                           double *den)
{
    const double *t = m->t;
    double zd = m->zeta * m->ds, zdd = zd * m->ds;
    double iwn = inner ? 1.0 : m->iw[k + 1], iwk = inner ? 1.0 : m->iw[k];
    double S = 0.0;
    for (size_t q = 0; q < d; q++)
        S -= zd * t[k * d + q] * (iwn * c[(k + 1) * d + q] - iwk * c[k * d + q]);
    double r = zdd * dot(c + k * d, m->u0 + k * d, d) - (eps ? zdd * m->eps_rate[k] : 0.0);
    *num = k == 0 ? r : r - S * m->by[k - 1];
    *den = k == 0 ? S : -S * m->bz[k - 1];
}

/* The sum row's phi_0 = num/den, from the curvatures c; d, eps as for
 * sum_term.  The terms go into two sums each, of the even and the odd k:
 * one sum's additions are a recurrence of the adder's latency per term. */
__attribute__((always_inline)) static inline double sum_row_d(const bkp_sim_model *m,
                                                              const double *c, size_t d, int eps)
{
    size_t M = m->M, k = 1;
    double num[2] = {0.0, 0.0}, den[2] = {0.0, 0.0}, a, b;
    sum_term(m, c, 0, 0, d, eps, &num[0], &den[0]);
    if (d == 1) { /* k and k + 1 inner, one per lane: sum_term's operations */
        double zd = m->zeta * m->ds, zdd = zd * m->ds;
        v2 nv = {num[1], num[0]}, dv = {den[1], den[0]};
        for (; k + 2 < M; k += 2) {
            v2 S = -(zd * load2(m->t + k) * (load2(c + k + 1) - load2(c + k)));
            v2 r = zdd * (load2(c + k) * load2(m->u0 + k));
            if (eps)
                r = r - zdd * load2(m->eps_rate + k);
            nv += r - S * load2(m->by + k - 1);
            dv += -S * load2(m->bz + k - 1);
        }
        num[1] = nv[0], num[0] = nv[1], den[1] = dv[0], den[0] = dv[1];
    }
    for (; k + 2 < M; k += 2) { /* k and k + 1 inner */
        sum_term(m, c, k, 1, d, eps, &a, &b);
        num[1] += a, den[1] += b;
        sum_term(m, c, k + 1, 1, d, eps, &a, &b);
        num[0] += a, den[0] += b;
    }
    if (k + 1 < M) { /* one more inner term */
        sum_term(m, c, k, 1, d, eps, &a, &b);
        num[1] += a, den[1] += b;
    }
    sum_term(m, c, M - 1, 0, d, eps, &a, &b);
    num[0] += a, den[0] += b;
    double nu = num[0] + num[1], de = den[0] + den[1];
    return !(de != 0.0) ? NAN : nu / de;
}

/* 1 if x[0..n-1] are all finite, two at a time: 0 x is 0 for a finite x,
 * NaN for an infinite or NaN one, and a NaN stays in the sum. */
static int all_finite(const double *x, size_t n)
{
    v2 s2 = {0.0, 0.0};
    size_t i = 0;
    for (; i + 1 < n; i += 2)
        s2 += 0.0 * load2(x + i);
    double s = s2[0] + s2[1];
    for (; i < n; i++)
        s += 0.0 * x[i];
    return s == 0.0;
}

/* phi_k = y_{k-1} - phi_0 z_{k-1}, k = 1 .. M-1, two at a time; 1 if every
 * phi_k is finite (as all_finite, in the same pass). */
static int phi_rest(const double *restrict y, const double *restrict z, double p0, size_t M,
                    double *restrict phi)
{
    v2 s2 = {0.0, 0.0}, s4 = s2; /* two sums in flight */
    size_t k = 1;
    for (; k + 3 < M; k += 4) {
        v2 p = load2(y + k - 1) - p0 * load2(z + k - 1);
        v2 q = load2(y + k + 1) - p0 * load2(z + k + 1);
        store2(phi + k, p);
        store2(phi + k + 2, q);
        s2 += 0.0 * p;
        s4 += 0.0 * q;
    }
    for (; k + 1 < M; k += 2) {
        v2 p = load2(y + k - 1) - p0 * load2(z + k - 1);
        store2(phi + k, p);
        s2 += 0.0 * p;
    }
    s2 += s4;
    double s = s2[0] + s2[1];
    for (; k < M; k++) {
        phi[k] = y[k - 1] - p0 * z[k - 1];
        s += 0.0 * phi[k];
    }
    return s == 0.0;
}

/* Hinged ends: rows 1..M-1 for phi_1.. given phi_0, and the sum row;
 * BK_ETOL if phi is not finite. */
static enum bk_status solve_hinged(bkp_sim_model *m, double *phi)
{
    size_t M = m->M;
    /* rows 1..M-1 (one elimination): y for phi_0 = 0, z per unit phi_0
     * (right-hand side A[1][0] e_0) */
    if (bkp_tridiag_solve2(M - 1, m->dg + 1, m->up + 1, m->lo + 1, m->us, m->rhs + 1, m->by,
                           m->lo[0], m->bz) != BK_OK)
        return BK_ETOL;
    /* the sum row: S_k = -zeta ds t_k.(iw_{k+1} c_{k+1} - iw_k c_k), and
     * sum rhs = zeta ds^2 sum_j c_j.u0_j */
    const double *c = m->c;
    if (m->t_row) { /* the rows' curvatures, of the row slopes */
        curvatures_of(m, m->t_row, m->cr);
        c = m->cr;
    }
    int eps = m->eps_rate != NULL;
    double p0;
    if (m->d == 1)
        p0 = eps ? sum_row_d(m, c, 1, 1) : sum_row_d(m, c, 1, 0);
    else
        p0 = eps ? sum_row_d(m, c, 2, 1) : sum_row_d(m, c, 2, 0);
    if (!isfinite(p0))
        return BK_ETOL;
    phi[0] = p0;
    return phi_rest(m->by, m->bz, p0, M, phi) ? BK_OK : BK_ETOL;
}

enum bk_status bkp_sim_tension(bkp_sim_model *m, const double *r, double *phi)
{
    node_sweep_of(m, r);
    if (m->lbend)
        long_bending(m);
    assemble(m);
    if (m->hinged)
        return solve_hinged(m, phi);
    if (bkp_tridiag_solve2(m->M, m->dg, m->up, m->lo, m->us, m->rhs, phi, 0.0, NULL) != BK_OK)
        return BK_ETOL;
    return all_finite(phi, m->M) ? BK_OK : BK_ETOL;
}

/* bkp_sim_tension_force for d components (1 or 2, a constant at each call) */
__attribute__((always_inline)) static inline void tension_force_d(const bkp_sim_model *m,
                                                                  const double *restrict phi,
                                                                  double *restrict force,
                                                                  size_t d)
{
    size_t M = m->M;
    double ids = 1.0 / m->ds;
    const double *restrict t = m->t;
    size_t j = 1; /* the interior nodes move, hinged or free */
    if (d == 2)   /* a node's two components in one v2 */
        for (; j < M; j++)
            store2(force + 2 * j,
                   (phi[j - 1] * load2(t + 2 * (j - 1)) - phi[j] * load2(t + 2 * j)) * ids);
    else /* two nodes in one v2 */
        for (; j + 1 < M; j += 2)
            store2(force + j,
                   (load2(phi + j - 1) * load2(t + j - 1) - load2(phi + j) * load2(t + j)) * ids);
    for (; j < M; j++) /* d = 1: the last interior node of an even M */
        force[j] = (phi[j - 1] * t[j - 1] - phi[j] * t[j]) * ids;
    for (size_t c = 0; c < d; c++) { /* phi = 0 beyond the ends */
        force[c] = m->iw[0] == 0.0 ? 0.0 : -phi[0] * t[c] * ids;
        force[M * d + c] = m->iw[M] == 0.0 ? 0.0 : phi[M - 1] * t[(M - 1) * d + c] * ids;
    }
}

void bkp_sim_tension_force(const bkp_sim_model *m, const double *phi, double *force)
{
    if (m->d == 1)
        tension_force_d(m, phi, force, 1);
    else
        tension_force_d(m, phi, force, 2);
}
