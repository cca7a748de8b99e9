/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_ark.c — BK_SIM_ARK, one of the two time integrators of buckle/sim.h:
 * the additive Runge-Kutta pair ARK4(3)6L[2]SA of Kennedy & Carpenter
 * (Appl. Numer. Math. 44, 139 (2003); the coefficients as SUNDIALS ARKODE
 * ships them, ARK436L2SA_ERK_6_3_4 / ARK436L2SA_DIRK_6_3_4), order 4 with an
 * embedded order-3 solution, on the split
 *
 *     W r' = [-K_kap + B(phi_ref(tau))] r  +  [B(phi(r) - phi_ref(tau)) + K_kap - K] r,
 *             implicit (F_I)                  explicit (F_E)
 *
 * and Phi' = phi(r) (explicit).  K is the bending matrix, K_kap the bending
 * weighted by the tension's instant response to short modes (bending_weights),
 * B(phi) r the tension force (linear in r for a given phi) and phi_ref the
 * tension at the step's start scaled with the drift of its mean
 * (stage_reference): the bending
 * and the tension force on the grid modes are implicit and linear (one
 * pentadiagonal LDL^T of W + gamma h (K_kap - B(phi_ref)) per stage), the
 * explicit remainder is what those leave of the tension's response.  The
 * split is exact, fixed within a step but for phi_ref's time dependence at
 * the stage times, which the ARK order conditions allow.  An attempt costs
 * seven tension solves (stages 2..6, the end and the embedded end, whose
 * difference is the error estimate of phi) and five banded solves per
 * component.  The implicit part is L-stable and stiffly accurate; the
 * explicit part is not unconditionally stable, and on fine grids (M >~ 1024)
 * what it keeps limits the step (docs/SIMULATION.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim_private.h"

/* An ARK pair: ns stages, the explicit tableau ae and the implicit ai
 * (ns x ns, row-major; ai[i][i] = gam for i >= 1, stage 1 explicit in
 * both; the last row of ai is b, stiffly accurate), the weights b of both
 * and the embedded bh; order: of the embedded method's local error
 * (h^order), the step controller's exponent. */
typedef struct ark_pair {
    int ns, order;
    double gam;
    const double *ae, *ai, *b, *bh;
} ark_pair;

/* ARK4(3)6L[2]SA */
static const double AE4[6][6] = {
    {0, 0, 0, 0, 0, 0},
    {0.5, 0, 0, 0, 0, 0},
    {13861.0 / 62500.0, 6889.0 / 62500.0, 0, 0, 0, 0},
    {-116923316275.0 / 2393684061468.0, -2731218467317.0 / 15368042101831.0,
     9408046702089.0 / 11113171139209.0, 0, 0, 0},
    {-451086348788.0 / 2902428689909.0, -2682348792572.0 / 7519795681897.0,
     12662868775082.0 / 11960479115383.0, 3355817975965.0 / 11060851509271.0, 0, 0},
    {647845179188.0 / 3216320057751.0, 73281519250.0 / 8382639484533.0,
     552539513391.0 / 3454668386233.0, 3354512671639.0 / 8306763924573.0, 4040.0 / 17871.0, 0},
};
static const double AI4[6][6] = {
    {0, 0, 0, 0, 0, 0},
    {0.25, 0.25, 0, 0, 0, 0},
    {8611.0 / 62500.0, -1743.0 / 31250.0, 0.25, 0, 0, 0},
    {5012029.0 / 34652500.0, -654441.0 / 2922500.0, 174375.0 / 388108.0, 0.25, 0, 0},
    {15267082809.0 / 155376265600.0, -71443401.0 / 120774400.0, 730878875.0 / 902184768.0,
     2285395.0 / 8070912.0, 0.25, 0},
    {82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0, 0.25},
};
static const double BH4[6] = {4586570599.0 / 29645900160.0, 0.0,
                              178811875.0 / 945068544.0,    814220225.0 / 1159782912.0,
                              -3700637.0 / 11593932.0,      61727.0 / 225920.0};

/* ARK5(4)8L[2]SAb of Kennedy & Carpenter (Appl. Numer. Math. 146, 221
 * (2019); the coefficients as SUNDIALS ARKODE ships them,
 * ARK548L2SAb_ERK_8_4_5 / ARK548L2SAb_DIRK_8_4_5), order 5 with an
 * embedded order-4 solution: test_sim measures both orders and the
 * coefficients' order conditions. */
#define G5 (2.0 / 9.0)
static const double AE5[8][8] = {
    {0, 0, 0, 0, 0, 0, 0, 0},
    {4.0 / 9.0, 0, 0, 0, 0, 0, 0, 0},
    {1.0 / 9.0, 1183333538310.0 / 1827251437969.0, 0, 0, 0, 0, 0, 0},
    {895379019517.0 / 9750411845327.0, 477606656805.0 / 13473228687314.0,
     -112564739183.0 / 9373365219272.0, 0, 0, 0, 0, 0},
    {-4458043123994.0 / 13015289567637.0, -2500665203865.0 / 9342069639922.0,
     983347055801.0 / 8893519644487.0, 2185051477207.0 / 2551468980502.0, 0, 0, 0, 0},
    {-167316361917.0 / 17121522574472.0, 1605541814917.0 / 7619724128744.0,
     991021770328.0 / 13052792161721.0, 2342280609577.0 / 11279663441611.0,
     3012424348531.0 / 12792462456678.0, 0, 0, 0},
    {6680998715867.0 / 14310383562358.0, 5029118570809.0 / 3897454228471.0,
     2415062538259.0 / 6382199904604.0, -3924368632305.0 / 6964820224454.0,
     -4331110370267.0 / 15021686902756.0, -3944303808049.0 / 11994238218192.0, 0, 0},
    {2193717860234.0 / 3570523412979.0, 2193717860234.0 / 3570523412979.0,
     5952760925747.0 / 18750164281544.0, -4412967128996.0 / 6196664114337.0,
     4151782504231.0 / 36106512998704.0, 572599549169.0 / 6265429158920.0,
     -457874356192.0 / 11306498036315.0, 0},
};
static const double AI5[8][8] = {
    {0, 0, 0, 0, 0, 0, 0, 0},
    {G5, G5, 0, 0, 0, 0, 0, 0},
    {2366667076620.0 / 8822750406821.0, 2366667076620.0 / 8822750406821.0, G5, 0, 0, 0, 0, 0},
    {-257962897183.0 / 4451812247028.0, -257962897183.0 / 4451812247028.0,
     128530224461.0 / 14379561246022.0, G5, 0, 0, 0, 0},
    {-486229321650.0 / 11227943450093.0, -486229321650.0 / 11227943450093.0,
     -225633144460.0 / 6633558740617.0, 1741320951451.0 / 6824444397158.0, G5, 0, 0, 0},
    {621307788657.0 / 4714163060173.0, 621307788657.0 / 4714163060173.0,
     -125196015625.0 / 3866852212004.0, 940440206406.0 / 7593089888465.0,
     961109811699.0 / 6734810228204.0, G5, 0, 0},
    {2036305566805.0 / 6583108094622.0, 2036305566805.0 / 6583108094622.0,
     -3039402635899.0 / 4450598839912.0, -1829510709469.0 / 31102090912115.0,
     -286320471013.0 / 6931253422520.0, 8651533662697.0 / 9642993110008.0, G5, 0},
    {0, 0, 3517720773327.0 / 20256071687669.0, 4569610470461.0 / 17934693873752.0,
     2819471173109.0 / 11655438449929.0, 3296210113763.0 / 10722700128969.0,
     -1142099968913.0 / 5710983926999.0, G5},
};
static const double BH5[8] = {0.0,
                              0.0,
                              520639020421.0 / 8300446712847.0,
                              4550235134915.0 / 17827758688493.0,
                              1482366381361.0 / 6201654941325.0,
                              5551607622171.0 / 13911031047899.0,
                              -5266607656330.0 / 36788968843917.0,
                              1074053359553.0 / 5740751784926.0};

static const ark_pair ARK4 = {6, 4, 0.25, AE4[0], AI4[0], AI4[5], BH4};
static const ark_pair ARK5 = {8, 5, G5, AE5[0], AI5[0], AI5[7], BH5};

static const ark_pair *pair(const bkp_sim_stepper *st)
{
    return st->method == BK_SIM_ARK5 ? &ARK5 : &ARK4;
}

int bkp_sim_ark_order(int method)
{
    return method == BK_SIM_ARK5 ? ARK5.order : ARK4.order;
}

/* Element-wise loops two entries at a time (v2, sim_private.h): out =
 * (a - b) s (b NULL: a s), out = a b; out may be a or b. */
static void sub_scale(double *out, const double *a, const double *b, double s, size_t n)
{
    size_t k = 0;
    if (b)
        for (; k + 1 < n; k += 2)
            store2(out + k, (load2(a + k) - load2(b + k)) * s);
    else
        for (; k + 1 < n; k += 2)
            store2(out + k, load2(a + k) * s);
    for (; k < n; k++)
        out[k] = (b ? a[k] - b[k] : a[k]) * s;
}

static void mul(double *out, const double *a, const double *b, size_t n)
{
    size_t k = 0;
    for (; k + 1 < n; k += 2)
        store2(out + k, load2(a + k) * load2(b + k));
    for (; k < n; k++)
        out[k] = a[k] * b[k];
}

/* The bending weights kap of the implicit part at the step's start (slopes
 * m->t of y_n): the tension's instantaneous response to a short mode on a
 * locally uniform slope t scales its rate by (1 + zeta' t t^T)^-1 (zeta' =
 * zeta, plus 1 - zeta with the anisotropy term: the coefficient of
 * t.(u_{e+1} - u_e) in the constraint's row), a stiff rate ~ eps q^4 that
 * the explicit part cannot carry at large steps.  The implicit bending gets
 * that factor's diagonal, kap_c = 1 - zeta' t_c^2/(1 + zeta' |t|^2) with t
 * the mean slope at the curvature's node, and the explicit part the
 * difference (K_kap - K) r: the split stays exact, the explicit part keeps
 * only what varies along the rod.
 *
 * Measured: on the free beta = 2 rod of the checks (L = 600, eps 0.02,
 * tol 1e-4) 33 steps per realisation instead of about 400, but on the
 * hinged rod at eps0 = 1e-8 (test_sim's exactness, M = 1024, tol 1e-10)
 * 12082 steps instead of 1531: there the explicit part's response, a
 * fraction ~ zeta' t^2 of the implicit bending rate, is small enough for
 * the L-stable implicit part to carry, and the weighted split does worse.
 * So the weights are used only where the largest zeta' t^2 reaches
 * KAP_MIN. */
#define KAP_MIN 1e-4
/* zeta' t_c^2 at curvature node j per component into a, their sum returned */
static inline double slope_response(const bkp_sim_model *m, double zp, size_t j, double *a)
{
    double tot = 0.0;
    for (size_t c = 0; c < m->d; c++) {
        double tl = m->t[(j - 1) * m->d + c], tr = m->t[j * m->d + c];
        a[c] = zp * 0.5 * (tl * tl + tr * tr);
        tot += a[c];
    }
    return tot;
}

/* The largest |sum_c zeta' t_c^2| over the curvature nodes, as fmax (a NaN
 * is skipped), without its libm call; for d = 1 two nodes at a time,
 * slope_response's operations on each lane */
static double max_response(const bkp_sim_model *m, double zp)
{
    size_t M = m->M, j = 1;
    double amax = 0.0, a[2];
    if (m->d == 1) {
        v2 mx = {0.0, 0.0};
        for (; j + 1 < M; j += 2) {
            v2 tl = load2(m->t + j - 1), tr = load2(m->t + j);
            v2 r = abs2(zp * 0.5 * (tl * tl + tr * tr));
            mask2 gt = r > mx; /* false for a NaN */
            mx = (v2)((gt & (mask2)r) | (~gt & (mask2)mx));
        }
        amax = mx[0] > mx[1] ? mx[0] : mx[1];
    }
    for (; j < M; j++) {
        double r = fabs(slope_response(m, zp, j, a));
        amax = r > amax ? r : amax;
    }
    return amax;
}

static void bending_weights(bkp_sim_stepper *st)
{
    bkp_sim_model *m = st->m;
    size_t d = m->d, M = m->M, nr = (M + 1) * d;
    double zp = m->zeta + (m->aniso ? 1.0 - m->zeta : 0.0), a[2];
    st->kap_on = max_response(m, zp) >= KAP_MIN; /* a weak response: the plain split is
                                                   better (see above) */
    if (!st->kap_on)
        return; /* kap is not read */
    for (size_t i = 0; i < nr; i++)
        st->kap[i] = 1.0;
    for (size_t j = 1; j < M; j++) {
        double tot = slope_response(m, zp, j, a);
        for (size_t c = 0; c < d; c++)
            st->kap[j * d + c] = 1.0 - a[c] / (1.0 + tot);
    }
}

/* K_kap r per node (0 at fixed nodes) from the curvatures m->c, into out */
static void bend_kappa(bkp_sim_stepper *st, double *out)
{
    bkp_sim_model *m = st->m;
    size_t d = m->d, M = m->M, nr = (M + 1) * d;
    double k = 1.0 / (m->ds * m->ds), *kc = st->kc;
    for (size_t i = 0; i < nr; i++)
        kc[i] = st->kap[i] * m->c[i];
    for (size_t j = 0; j <= M; j++)
        for (size_t c = 0; c < d; c++) {
            double cm = j > 0 ? kc[(j - 1) * d + c] : 0.0;
            double cp = j < M ? kc[(j + 1) * d + c] : 0.0;
            out[j * d + c] = m->iw[j] == 0.0 ? 0.0 : (cm - 2.0 * kc[j * d + c] + cp) * k;
        }
}

/* out = iw (a - b) per node, over the r part: a node's d (1 or 2)
 * entries in one v2 for d = 2, two nodes' for d = 1; out may be a or b */
static void node_rate(const bkp_sim_model *m, const double *a, const double *b, double *out)
{
    size_t M = m->M, j = 0;
    const double *iw = m->iw;
    if (m->d == 2)
        for (; j <= M; j++)
            store2(out + 2 * j, iw[j] * (load2(a + 2 * j) - load2(b + 2 * j)));
    else
        for (; j + 1 <= M; j += 2)
            store2(out + j, load2(iw + j) * (load2(a + j) - load2(b + j)));
    for (; j <= M; j++) /* d = 1: the last node of an even M */
        out[j] = iw[j] * (a[j] - b[j]);
}

/* The rates at y_n (stage 1): F_I = W^-1 [-K_kap + B(phi_n)] y_n and
 * F_E = (W^-1 (K_kap - K) y_n, phi_n). */
static void first_rates(bkp_sim_stepper *st)
{
    bkp_sim_model *m = st->m;
    size_t d = m->d, nr = (m->M + 1) * d;
    double *fi = st->FI[0], *fe = st->FE[0]; /* m->t: y_n's slopes (bkp_sim_attempt_ark) */
    bkp_sim_curvatures(m);
    bkp_sim_bend(m, st->y, m->Kr);
    bkp_sim_tension_force(m, st->phi0, m->force);
    if (!st->kap_on) { /* K_kap = K: F_E has no r part */
        node_rate(m, m->force, m->Kr, fi);
        memset(fe, 0, nr * sizeof *fe);
    } else {
        bend_kappa(st, fe);
        node_rate(m, m->force, fe, fi);
        node_rate(m, fe, m->Kr, fe);
    }
    memcpy(fe + nr, st->phi0, m->M * sizeof(double)); /* F_I has no Phi part */
}

/* y_n's slopes (m->t), the bending weights and the rates at y_n */
static void start_rates(bkp_sim_stepper *st)
{
    bkp_sim_slopes(st->m, st->y, st->m->t);
    bending_weights(st);
    first_rates(st);
}

/* The reference tension of stage i, phi_ref = phi_n (1 + p(c_i h)/pbar_n),
 * p the quadratic drift of the mean tension pbar through the last three
 * accepted steps (sim_step.c; linear after one step, 0 on a realisation's
 * first): the profile scaled with its mean (shifted instead while the drift
 * exceeds half the mean), into phiref, phi_n times *scale plus *shift
 * (one of them 1 or 0).  The tension's change within a
 * step, B(phi - phi_n) on the grid modes, is a rate ~ h (dphi/dtau) q^2
 * that limits the explicit part on fine grids (steps ~ M); with the drift
 * in the implicit part only what it misses is left explicit.  Measured,
 * steps + rejected: hinged flat N = 8, eps0 = 1e-6, tau to 1e-2, M = 512,
 * tol 3.2e-6 / the free beta = 2 rod of the checks, 16 realisations: no
 * drift 163 + 62 / -, each edge's linear drift 77 + 25 / 503 + 0, each
 * edge's quadratic 181 + 60 / - (the differences of each edge's tension
 * carry the step's own error, which the quadratic amplifies), the mean's
 * quadratic as a uniform shift 69 + 20 / 990 + 18 (the free rod's tension
 * vanishes at its ends), scaled 69 + 20 / 460 + 0.  F_I depends on tau
 * through phi_ref only, at the stage times c_i shared by both tableaus,
 * which the ARK order conditions allow. */
static void stage_reference(bkp_sim_stepper *st, double h, int i, double *phiref, double *scale,
                            double *shift)
{
    bkp_sim_model *m = st->m;
    const ark_pair *T = pair(st);
    double ch = 0.0;
    for (int j = 0; j <= i; j++)
        ch += h * T->ai[i * T->ns + j];                /* c_i h */
    double dp = st->rate_ok ? ch * st->drift[0] : 0.0; /* the mean's drift */
    if (st->rate_ok > 1)
        dp += ch * (ch + st->h_prev) * st->drift[1];
    double pbar = st->drift[2];
    *scale = 1.0;
    *shift = 0.0;
    if (dp != 0.0 && fabs(dp) <= 0.5 * fabs(pbar)) { /* the profile scaled with its mean */
        *scale = 1.0 + dp / pbar;
        sub_scale(phiref, st->phi0, NULL, *scale, m->M);
    } else { /* no drift yet, or a mean near 0: shifted */
        *shift = dp;
        for (size_t e = 0; e < m->M; e++)
            phiref[e] = st->phi0[e] + dp;
    }
}

/* Every implicit stage's phi_ref and matrix at the step's start (they
 * depend on y_n and h only), factorised together as one family
 * (bkp_penta_factor_family): stage i's matrix of component c, W + g K_kap
 * - g B(phi_ref) = P_c - alpha_i G - beta_i H with P_c = W + g K_kap, G and
 * H the tension's matrix of phi_n and of a uniform unit tension
 * (bkp_sim_band_tension_parts), alpha_i = g/ds^2 times phi_ref's scale and
 * beta_i = g/ds^2 times its shift, into st->band[(i - 1) d + c]; its
 * phi_ref at st->phiref + (i - 1) M.  The matrices are never formed. */
static enum bk_status stage_matrices(bkp_sim_stepper *st, double h)
{
    bkp_sim_model *m = st->m;
    const ark_pair *T = pair(st);
    size_t d = m->d, n = m->nmov, nb = (size_t)(T->ns - 1) * d;
    double g = T->gam * h, kb = g / (m->ds * m->ds);
    bkp_penta_family f = {.G = st->tG, .H = NULL};
    for (size_t c = 0; c < d; c++) {
        gsl_matrix_view P = gsl_matrix_view_array(st->bendP + 3 * n * c, n, 3);
        bkp_sim_band_bending(m, g, st->kap_on ? st->kap : NULL, c, &P.matrix);
        bkp_sim_band_friction(m, &P.matrix);
    }
    bkp_sim_band_tension_parts(m, st->phi0, st->tG); /* st->tH: at init */
    for (int i = 1; i < T->ns; i++) {
        double scale, shift;
        stage_reference(st, h, i, st->phiref + (size_t)(i - 1) * m->M, &scale, &shift);
        for (size_t c = 0; c < d; c++) {
            size_t j = (size_t)(i - 1) * d + c;
            f.P[j] = st->bendP + 3 * n * c;
            f.alpha[j] = kb * scale;
            f.beta[j] = kb * shift;
            if (shift != 0.0)
                f.H = st->tH;
        }
    }
    return bkp_penta_factor_family(&f, st->band, nb);
}

/* Stage i's implicit solve: r part of Y = (W + gamma h (K_kap - B))^-1 W Z
 * (0 at the fixed nodes, whose iw is 0), F_I = (Y - Z)/(gamma h); their Phi
 * parts are not read (F_I has none, and no rate depends on Phi). */
static enum bk_status implicit_stage(bkp_sim_stepper *st, double h, int stage, double *Y,
                                     double *FI)
{
    bkp_sim_model *m = st->m;
    size_t d = m->d, M = m->M, nr = (M + 1) * d, j0 = m->j0, n = m->nmov;
    double *bv = st->b->data, ig = 1.0 / (pair(st)->gam * h);
    gsl_matrix *const *band = st->band + (size_t)(stage - 1) * d;
    if (d == 1) { /* solved in place */
        mul(Y + j0, m->w + j0, st->z + j0, n);
        bkp_penta_solve(band[0], Y + j0);
    } else
        for (size_t c = 0; c < d; c++) {
            for (size_t i = 0; i < n; i++)
                bv[i] = m->w[i + j0] * st->z[(i + j0) * d + c];
            bkp_penta_solve(band[c], bv);
            for (size_t i = 0; i < n; i++)
                Y[(i + j0) * d + c] = bv[i];
        }
    for (size_t j = 0; j <= M; j += M) /* the end nodes, fixed or not */
        for (size_t c = 0; c < d && m->iw[j] == 0.0; c++)
            Y[j * d + c] = 0.0;
    sub_scale(FI, Y, st->z, ig, nr);
    return BK_OK;
}

/* The explicit rate at stage state Y: W^-1 [B(phi(Y) - phi_n) + K_kap - K] r
 * and phi(Y). */
static enum bk_status explicit_stage(bkp_sim_stepper *st, int stage, const double *Y, double *FE)
{
    bkp_sim_model *m = st->m;
    size_t M = m->M, d = m->d, nr = (M + 1) * d;
    double *dphi = st->phi1;
    const double *phiref = st->phiref + (size_t)(stage - 1) * M;
    enum bk_status s = bkp_sim_tension(m, Y, FE + nr); /* leaves m->t, m->c, m->Kr of Y */
    st->evals++;
    if (s != BK_OK)
        return s;
    sub_scale(dphi, FE + nr, phiref, 1.0, M);
    if (!st->kap_on) { /* K_kap = K: the force times iw, which is 1 exactly inside */
        bkp_sim_tension_force(m, dphi, FE);
        for (size_t c = 0; c < d; c++) {
            FE[c] *= m->iw[0];
            FE[M * d + c] *= m->iw[M];
        }
        return BK_OK;
    }
    bkp_sim_tension_force(m, dphi, m->force);
    bend_kappa(st, FE); /* K_kap r, then the rate */
    for (size_t j = 0; j <= M; j++)
        for (size_t c = 0; c < d; c++) {
            size_t i = j * d + c;
            FE[i] = m->iw[j] * (m->force[i] + FE[i] - m->Kr[i]);
        }
    return BK_OK;
}

/* |err|/|y| (0 for err = 0), two entries at a time */
static double rms_rel(const double *err, const double *y, size_t n)
{
    v2 s2 = {0.0, 0.0}, q2 = s2;
    size_t i = 0;
    for (; i + 1 < n; i += 2) {
        v2 e = load2(err + i), v = load2(y + i);
        s2 += e * e;
        q2 += v * v;
    }
    double s = s2[0] + s2[1], q = q2[0] + q2[1];
    for (; i < n; i++) {
        s += err[i] * err[i];
        q += y[i] * y[i];
    }
    if (s == 0.0)
        return 0.0;
    return q > 0.0 ? sqrt(s / q) : INFINITY;
}

/* The nonzero terms of a sum over stages: coefficient pairs (of F_E, of
 * F_I) and their rates, in the stages' order */
typedef struct stage_terms {
    int n;
    double ce[BKP_SIM_STAGES], ci[BKP_SIM_STAGES];
    const double *fe[BKP_SIM_STAGES], *fi[BKP_SIM_STAGES];
} stage_terms;

static void add_term(stage_terms *t, double ce, double ci, const double *fe, const double *fi)
{
    if (ce == 0.0 && ci == 0.0)
        return; /* a zero of the tableaus adds zeros */
    t->ce[t->n] = ce;
    t->ci[t->n] = ci;
    t->fe[t->n] = fe;
    t->fi[t->n] = fi;
    t->n++;
}

/* out[k] = y[k] + sum_j (ce_j fe_j[k] + ci_j fi_j[k]), k < n, each term
 * added in the stages' order; one pass, four entries at a time */
static void sum_terms(const stage_terms *t, const double *restrict y, size_t n,
                      double *restrict out)
{
    size_t k = 0;
    for (; k + 3 < n; k += 4) { /* two independent sums in flight */
        v2 z = load2(y + k), w = load2(y + k + 2);
        for (int j = 0; j < t->n; j++) {
            const double *fe = t->fe[j], *fi = t->fi[j];
            z += t->ce[j] * load2(fe + k) + t->ci[j] * load2(fi + k);
            w += t->ce[j] * load2(fe + k + 2) + t->ci[j] * load2(fi + k + 2);
        }
        store2(out + k, z);
        store2(out + k + 2, w);
    }
    for (; k < n; k++) {
        double z = y[k];
        for (int j = 0; j < t->n; j++)
            z += t->ce[j] * t->fe[j][k] + t->ci[j] * t->fi[j][k];
        out[k] = z;
    }
}

/* Stage i's starting state z = y_n + h sum_j<i (ae_ij F_E,j + ai_ij F_I,j),
 * its r part only: no rate depends on Phi. */
static void stage_sum(bkp_sim_stepper *st, double h, int i)
{
    const ark_pair *T = pair(st);
    size_t nr = (st->m->M + 1) * st->m->d;
    stage_terms t = {0};
    for (int j = 0; j < i; j++)
        add_term(&t, h * T->ae[i * T->ns + j], h * T->ai[i * T->ns + j], st->FE[j], st->FI[j]);
    sum_terms(&t, st->y, nr, st->z);
}

/* The step's end st->ynew = y_n + h sum_i b_i F_i and the difference to
 * the embedded end, err = h sum_i (b_i - bh_i) F_i, F = F_E + F_I; one
 * pass, two entries at a time. */
static void step_sum(bkp_sim_stepper *st, double h, double *restrict err)
{
    const ark_pair *T = pair(st);
    size_t ny = st->ny, nr = (st->m->M + 1) * st->m->d, k = 0;
    double *restrict yn = st->ynew;
    const double *restrict y = st->y;
    stage_terms t = {0};            /* ce: b_i h, ci: (b_i - bh_i) h */
    for (int i = 0; i < T->ns; i++) /* ARK4's stage 2, ARK5's 1 and 2 drop out */
        add_term(&t, h * T->b[i], h * (T->b[i] - T->bh[i]), st->FE[i], st->FI[i]);
    for (; k + 3 < nr; k += 4) { /* four independent sums in flight */
        v2 z = load2(y + k), w = load2(y + k + 2), e = {0.0, 0.0}, g = e;
        for (int j = 0; j < t.n; j++) {
            v2 f = load2(t.fe[j] + k) + load2(t.fi[j] + k);
            v2 q = load2(t.fe[j] + k + 2) + load2(t.fi[j] + k + 2);
            z += t.ce[j] * f;
            e += t.ci[j] * f;
            w += t.ce[j] * q;
            g += t.ci[j] * q;
        }
        store2(yn + k, z);
        store2(yn + k + 2, w);
        store2(err + k, e);
        store2(err + k + 2, g);
    }
    for (; k < nr; k++) {
        double z = y[k], e = 0.0;
        for (int j = 0; j < t.n; j++) {
            double f = t.fe[j][k] + t.fi[j][k];
            z += t.ce[j] * f;
            e += t.ci[j] * f;
        }
        yn[k] = z;
        err[k] = e;
    }
    for (; k + 1 < ny; k += 2) { /* F_I has no Phi part */
        v2 z = load2(y + k), e = {0.0, 0.0};
        for (int j = 0; j < t.n; j++) {
            v2 f = load2(t.fe[j] + k);
            z += t.ce[j] * f;
            e += t.ci[j] * f;
        }
        store2(yn + k, z);
        store2(err + k, e);
    }
    for (; k < ny; k++) {
        double z = y[k], e = 0.0;
        for (int j = 0; j < t.n; j++) {
            z += t.ce[j] * t.fe[j][k];
            e += t.ci[j] * t.fe[j][k];
        }
        yn[k] = z;
        err[k] = e;
    }
}

/* One attempted step of size h from st->y (tension st->phi0) into
 * st->ynew; the error estimate over tol in *e. */
enum bk_status bkp_sim_attempt_ark(bkp_sim_stepper *st, double h, double tol, double *e)
{
    bkp_sim_model *m = st->m;
    size_t nr = (m->M + 1) * m->d;
    start_rates(st);
    int ns = pair(st)->ns;
    enum bk_status s = stage_matrices(st, h);
    for (int i = 1; i < ns && s == BK_OK; i++) {
        stage_sum(st, h, i);
        s = implicit_stage(st, h, i, st->ynew, st->FI[i]);
        if (s == BK_OK)
            s = explicit_stage(st, i, st->ynew, st->FE[i]);
    }
    if (s != BK_OK)
        return s;
    double *err = st->z;
    step_sum(st, h, err);
    double eP = rms_rel(err + nr, st->ynew + nr, m->M);
    /* the tension at the end and at the embedded solution ynew - err */
    sub_scale(err, st->ynew, err, 1.0, nr);
    s = bkp_sim_tension(m, err, st->phi1);
    if (s == BK_OK)
        s = bkp_sim_tension(m, st->ynew, st->phin);
    st->evals += 2;
    if (s != BK_OK)
        return s;
    sub_scale(st->phi1, st->phi1, st->phin, 1.0, m->M);
    double ep = rms_rel(st->phi1, st->phin, m->M);
    double x = fmax(eP, ep) / tol;
    *e = isfinite(x) ? x : INFINITY;
    return BK_OK;
}

/* A realisation's first step for ARK (sim.c): the starting step of Hairer,
 * Norsett & Wanner (Solving Ordinary Differential Equations I, Sec. II.4)
 * in the error estimate's terms.  The state's relative rate lam_r =
 * |F(y_0)|/|y_0| (r part) sets an Euler probe y_0 + d F(y_0), d =
 * 0.01/lam_r, whose tension gives phi's relative rate lam_phi = |phi(probe)
 * - phi_0|/(d |phi_0|); a step h changes the state by about lam h, and the
 * error estimate of a pair of order p grows as (lam h)^p, so h =
 * START_SAFETY tol^(1/p)/lam, lam the larger rate, but not below the
 * grid's rule h_rule (bkp_sim_first_step) nor beyond tau_0.  Without a
 * finite rate (y_0 = 0, or the probe's tension not finite): h_rule.  Uses
 * st->z and st->phi1; st->phi0 is y_0's tension.
 *
 * Measured (attempts, accepted + rejected): hinged flat N = 8, eps0 =
 * 1e-6, tau to 1e-2, M = 512, tol 1e-8 179 + 2 with h_rule (1e-3 ds^4,
 * then 13 steps of growth by GROW_MAX) against 169 + 2; tol 1e-6 78 + 14
 * against 67 + 11; the free beta = 2 rod of the checks (L = 600, M = 1200,
 * tol 1e-4, 16 realisations) 460 + 0 against 419 + 3.  START_SAFETY 0.5
 * took 417 + 18 there, 0.35 417 + 7. */
#define START_SAFETY 0.25
double bkp_sim_ark_first_step(bkp_sim_stepper *st, double tol, double h_rule, double tau0)
{
    bkp_sim_model *m = st->m;
    size_t nr = (m->M + 1) * m->d;
    double *f = st->z;
    start_rates(st);
    for (size_t i = 0; i < nr; i++)
        f[i] = st->FE[0][i] + st->FI[0][i];
    double lam = rms_rel(f, st->y, nr);
    if (!(lam > 0.0) || !isfinite(lam))
        return h_rule;
    double d = 0.01 / lam;
    for (size_t i = 0; i < nr; i++)
        st->z[i] = st->y[i] + d * f[i]; /* the probe, in place of F */
    st->evals++;
    if (bkp_sim_tension(m, st->z, st->phi1) == BK_OK) {
        sub_scale(st->phi1, st->phi1, st->phi0, 1.0, m->M);
        double lp = rms_rel(st->phi1, st->phi0, m->M) / d;
        if (isfinite(lp))
            lam = fmax(lam, lp);
    }
    double h = START_SAFETY * pow(tol, 1.0 / pair(st)->order) / lam;
    return fmin(tau0, fmax(h_rule, h));
}
