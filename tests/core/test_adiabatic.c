/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_adiabatic.c — the general adiabatic solver (buckle/adiabatic.h).
 *
 * References: tests/ref/adiabatic.tsv (mpmath, >= 17 digits: the energy
 * integral in P by tanh-sinh, phi by a 5-point difference in tau at 30 and
 * 40 digits; tests/ref/make_adiabatic_refs.py), the lead's similarity
 * solutions (bk_similarity_alpha, bk_boundary_type2, themselves tested
 * against tests/ref/profile2.tsv), and the scaling laws of the paper:
 *   - beta = 2, L >> lambda: mid-rod phi = sqrt(alpha_2/tau), end profile
 *     = sqrt(alpha_2/tau) chi_2(s/lambda_2) (Eqs. ansatz, phi-from-chi);
 *   - lambda ~ tau^(1/8) (type II, beta = 2) and tau^(1/4) (type I), measured
 *     on the solution (displacement thickness of Phi), not from the formula;
 *   - delta R ~ tau^(3/8) for tau << tau_f and tau^(1/4) for tau >> tau_f
 *     (Eq. rparsum), crossing over at tau_f (Eq. tension-rel-time);
 *   - delta R_G ~ tau^(1/2) at short times (Eq. dtrg2).
 * Plus: every spectrum path against the others (table = power law with
 * cutoffs, discrete -> continuum), the statuses, extreme tau and tol, and a
 * bounded random run (never a NaN, never a crash). */
#include <float.h>
#include <math.h>

#include "bk_test.h"
#include "buckle/adiabatic.h"
#include "buckle/boundary.h"
#include "buckle/similarity.h"

static bk_adiabatic *A;

/* ---- mpmath references ---------------------------------------------------- */
static void test_refs(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "adiabatic.tsv");
    bkt_ok(t.nrow >= 60, "adiabatic.tsv has rows (%d)", t.nrow);
    double worst = 0.0;
    int cases = 0;
    for (int r0 = 0; r0 < t.nrow;) {
        int c = (int)BKT_AT(t, r0, 0);
        int r1 = r0;
        while (r1 < t.nrow && (int)BKT_AT(t, r1, 0) == c)
            r1++;
        double beta = BKT_AT(t, r0, 1), qmin = BKT_AT(t, r0, 2), qmax = BKT_AT(t, r0, 3);
        int modes = (int)BKT_AT(t, r0, 4);
        double L = BKT_AT(t, r0, 5), tau = BKT_AT(t, r0, 6);
        bk_eps0 sp = bk_eps0_power(beta, 1.0);
        sp.qmin = qmin;
        sp.qmax = qmax;
        sp.modes = modes ? BK_EPS0_DISCRETE : BK_EPS0_CONTINUUM;
        bk_error err;
        enum bk_status st = bk_adiabatic_solve(A, &sp, L, tau, 1e-11, &err);
        bkt_ok(st == BK_OK, "case %d: solve status %d %s", c, st, err.msg);
        bk_adiabatic_result res;
        bk_value rg = {0, 0};
        if (st == BK_OK) {
            BKT_OK(bk_adiabatic_get(A, &res, &err));
            st = bk_adiabatic_delta_RG(A, &rg, &err);
            bkt_ok(st == BK_OK, "case %d: delta_RG status %d %s", c, st, err.msg);
        }
        for (int r = r0; r < r1 && st == BK_OK; r++) {
            int q = (int)BKT_AT(t, r, 7);
            double s = BKT_AT(t, r, 8), ref = BKT_AT(t, r, 9);
            double v, e, scale;
            const char *what;
            if (q == 3 || q == 4) {
                double P, f, Pe, fe;
                BKT_OK(bk_adiabatic_profile(A, &s, 1, &P, &f, &Pe, &fe, &err));
                v = q == 3 ? P : f;
                e = q == 3 ? Pe : fe;
                scale = q == 3 ? res.Phi_mid.val : res.phi_mid.val;
                what = q == 3 ? "Phi(s)" : "phi(s)";
            } else {
                bk_value b =
                    q == 1 ? res.Phi_bulk : (q == 2 ? res.phi_bulk : (q == 5 ? res.delta_R : rg));
                v = b.val;
                e = b.err;
                scale = fabs(ref);
                what = q == 1 ? "Phi_b" : (q == 2 ? "phi_b" : (q == 5 ? "delta_R" : "delta_RG"));
            }
            double d = fabs(v - ref) / scale;
            worst = fmax(worst, d);
            bkt_ok(d <= 1e-12,
                   "case %d beta=%g qmin=%g qmax=%g %s L=%g tau=%g: %s(s=%g) %.17g "
                   "ref %.17g rel %.2g",
                   c, beta, qmin, qmax, modes ? "discrete" : "continuum", L, tau, what, s, v, ref,
                   d);
            bkt_ok(fabs(v - ref) <= fmax(e, 1e-12 * scale) * 1.0 + 2.0 * DBL_EPSILON * scale,
                   "case %d %s(s=%g): error %.2g within max(estimate %.2g, tol)", c, what, s,
                   fabs(v - ref), e);
        }
        cases++;
        r0 = r1;
    }
    bkt_ok(cases >= 10, "%d reference cases", cases);
    printf("mpmath references: worst relative error %.3g (tol 1e-12)\n", worst);
    free(t.v);
}

/* ---- table == power law with cutoffs; discrete -> continuum ----------------- */
static void test_paths(void)
{
    /* a table collinear in log-log is the power law exactly */
    double q[40], e[40];
    for (int i = 0; i < 40; i++) {
        q[i] = 0.3 * pow(100.0, i / 39.0);
        e[i] = pow(q[i], -1.5);
    }
    q[39] = 30.0;
    e[39] = pow(30.0, -1.5);
    bk_eps0 tab = bk_eps0_table(q, e, 40), pw = bk_eps0_power(1.5, 1.0);
    pw.qmin = 0.3;
    pw.qmax = 30.0;
    bk_error err;
    double s[5] = {0.0, 0.5, 2.5, 5.0, 7.5}, Pt[5], ft[5], Pp[5], fp[5];
    enum bk_status st = bk_adiabatic_solve(A, &tab, 10.0, 0.3, 1e-11, &err);
    bkt_ok(st == BK_OK, "table solve: %d %s", st, err.msg);
    BKT_OK(bk_adiabatic_profile(A, s, 5, Pt, ft, NULL, NULL, &err));
    bk_adiabatic_result rt, rp;
    BKT_OK(bk_adiabatic_get(A, &rt, &err));
    st = bk_adiabatic_solve(A, &pw, 10.0, 0.3, 1e-11, &err);
    bkt_ok(st == BK_OK, "power with cutoffs solve: %d %s", st, err.msg);
    BKT_OK(bk_adiabatic_profile(A, s, 5, Pp, fp, NULL, NULL, &err));
    BKT_OK(bk_adiabatic_get(A, &rp, &err));
    double w = 0.0;
    for (int i = 0; i < 5; i++) {
        w = fmax(w, fabs(Pt[i] - Pp[i]) / rp.Phi_mid.val);
        w = fmax(w, fabs(ft[i] - fp[i]) / rp.phi_mid.val);
    }
    bkt_ok(w <= 1e-10,
           "table (Steffen in log-log, Gauss-Legendre) = incomplete-Gamma power law "
           "with cutoffs: worst %.2g",
           w);
    bkt_ok(fabs(rt.delta_R.val - rp.delta_R.val) <= 1e-10 * rp.delta_R.val,
           "table vs power: delta_R %.17g %.17g", rt.delta_R.val, rp.delta_R.val);
    bkt_ok(rt.lambda_def == BK_LAMBDA_GENERAL && rp.lambda_def == BK_LAMBDA_BETA,
           "lambda: general for tables, lambda-beta for 1 < beta < 3");

    /* discrete modes approach the continuum with the 1/N of Euler-Maclaurin
     * for beta = 2 (the sum misses half the q -> 0 value of q^-2 (A - 1) = 2 Phi) */
    double prev = 1.0;
    int mono = 1;
    for (double L = 10.0; L <= 10000.0; L *= 10.0) {
        bk_eps0 c = bk_eps0_power(2.0, 1.0), d = c;
        d.modes = BK_EPS0_DISCRETE;
        bk_value Pc, Pd;
        BKT_OK(bk_adiabatic_bulk(&c, L, 1.0, 1e-12, &Pc, NULL, NULL, &err));
        st = bk_adiabatic_bulk(&d, L, 1.0, 1e-12, &Pd, NULL, NULL, &err);
        double rel = fabs(Pd.val - Pc.val) / Pc.val;
        double Dt = 3.14159265358979323846 / L;
        bkt_ok(st == BK_OK && rel < 2.0 * Dt, "discrete bulk at pi/L = %g: |dPhi|/Phi = %.3g", Dt,
               rel);
        if (!(rel < prev / 5.0))
            mono = 0;
        prev = rel;
    }
    bkt_ok(mono, "discrete -> continuum at the rate of the mode spacing");
}

/* ---- scaling limits ----------------------------------------------------------- */

/* displacement thickness of Phi, int_0^{L/2} (1 - Phi/Phi_b) ds, from delta R_G */
static double thickness(const bk_eps0 *sp, double L, double tau)
{
    bk_error err;
    if (bk_adiabatic_solve(A, sp, L, tau, 1e-10, &err) != BK_OK)
        return NAN;
    bk_adiabatic_result r;
    bk_value rg;
    BKT_OK(bk_adiabatic_get(A, &r, &err));
    BKT_OK(bk_adiabatic_delta_RG(A, &rg, &err));
    double area = rg.val * BK_ZETA_HAT * L * L / (2.0 * sqrt(3.0)); /* int_0^L Phi ds */
    return 0.5 * (L - area / r.Phi_bulk.val);
}

static void test_type2_limits(void)
{
    bk_value al;
    bk_error err;
    BKT_OK(bk_similarity_alpha(2.0, 1e-13, &al, &err));
    double sa = sqrt(al.val);
    bk_eps0 sp = bk_eps0_thermal(0.7);
    double worst_mid = 0.0, worst_chi = 0.0;
    for (double tau = 1e-12; tau <= 1e12; tau *= 1e4) {
        bk_value lam;
        BKT_OK(bk_adiabatic_lambda(&sp, 1.0, tau, 1e-12, &lam, NULL, &err));
        double L = 300.0 * lam.val;
        enum bk_status st = bk_adiabatic_solve(A, &sp, L, tau, 1e-10, &err);
        bkt_ok(st == BK_OK, "beta=2 L=300 lambda tau=%g: %d %s", tau, st, err.msg);
        bk_adiabatic_result r;
        BKT_OK(bk_adiabatic_get(A, &r, &err));
        double pb = sa / sqrt(tau);
        double dm = fabs(r.phi_mid.val - pb) / pb;
        worst_mid = fmax(worst_mid, dm);
        bkt_ok(dm <= 1e-12, "tau=%g: mid-rod tension %.17g = sqrt(alpha_2/tau) %.17g (rel %.2g)",
               tau, r.phi_mid.val, pb, dm);
        /* the end profile on xi = s/lambda_2 in [0, 12] against chi_2 */
        double s[25], xi[25], phi[25], chi[25];
        for (int i = 0; i < 25; i++) {
            xi[i] = 0.5 * i;
            s[i] = xi[i] * lam.val;
        }
        BKT_OK(bk_adiabatic_profile(A, s, 25, NULL, phi, NULL, NULL, &err));
        bk_profile_info info;
        BKT_OK(bk_boundary_type2(2.0, xi, 25, 1e-12, NULL, NULL, chi, &info, &err));
        double w = 0.0;
        for (int i = 0; i < 25; i++)
            w = fmax(w, fabs(phi[i] / pb - chi[i]));
        worst_chi = fmax(worst_chi, w);
        bkt_ok(w <= 1e-6,
               "tau=%g: phi/sqrt(alpha_2/tau) collapses onto chi_2(s/lambda_2): max "
               "dev %.2g <= 1e-6",
               tau, w);
        bkt_ok(fabs(r.lambda.val - lam.val) <= 1e-14 * lam.val && r.lambda_def == BK_LAMBDA_BETA,
               "lambda = lambda_2 = zeta^-1/2 Lambda^1/2 tau^1/8 (Eq. lambda-2)");
    }
    printf(
        "type II limits: mid-rod tension within %.2g of sqrt(alpha_2/tau), chi_2 within %.2g\n",
        worst_mid, worst_chi);
    /* lambda ~ tau^(1/8), measured as the displacement thickness on a long rod */
    double Lr = 1e4;
    double d1 = thickness(&sp, Lr, 1.0), d2 = thickness(&sp, Lr, 256.0);
    double p = log(d2 / d1) / log(256.0);
    bkt_ok(fabs(p - 0.125) <= 1e-9, "type II beta=2: boundary-layer thickness ~ tau^%.12f (1/8)",
           p);
}

static void test_type1_growth(void)
{
    /* beta = 0 with q_N = 1e4: Q << q_N and lambda << L over tau in [1e-8, 1e-4] */
    bk_eps0 sp = bk_eps0_power(0.0, 1.0);
    sp.qmax = 1e4;
    bk_error err;
    double L = 1e3, taus[4] = {1e-8, 1e-7, 1e-6, 1e-5}, d[4], lam[4], al[4];
    for (int i = 0; i < 4; i++) {
        d[i] = thickness(&sp, L, taus[i]);
        bk_value lv;
        enum bk_lambda_def def;
        BKT_OK(bk_adiabatic_lambda(&sp, L, taus[i], 1e-12, &lv, &def, &err));
        BKT_OK(bk_adiabatic_bulk(&sp, L, taus[i], 1e-12, NULL, NULL, &al[i], &err));
        lam[i] = lv.val;
        bkt_ok(def == BK_LAMBDA_B_OF_T, "type I lambda from Eq. b-of-t");
    }
    for (int i = 0; i + 1 < 4; i++) {
        double p = log(d[i + 1] / d[i]) / log(10.0);
        double pl = log(lam[i + 1] / lam[i]) / log(10.0);
        /* alpha_inf drifts logarithmically (Eq. bulk-Phi2): lambda ~ (tau alpha)^(1/4) */
        double pa = 0.25 * log(al[i + 1] / al[i]) / log(10.0);
        bkt_ok(fabs(p - 0.25) <= 0.03, "type I: thickness ~ tau^%.4f (1/4)", p);
        bkt_ok(fabs(pl - 0.25 - pa) <= 1e-12, "type I: lambda ~ tau^1/4 alpha^1/4 exactly (%.6f)",
               pl);
        bkt_ok(fabs(p - pl) <= 0.01, "type I: measured thickness grows as lambda (%.4f vs %.4f)",
               p, pl);
    }
}

static void test_observables(void)
{
    bk_eps0 sp = bk_eps0_power(2.0, 1.0);
    bk_error err;
    double L = 10.0;
    bk_value tf;
    enum bk_status st = bk_adiabatic_tau_f(&sp, L, 1e-12, &tf, &err);
    bkt_ok(st == BK_OK, "tau_f: %d", st);
    bk_value lam;
    BKT_OK(bk_adiabatic_lambda(&sp, L, tf.val, 1e-12, &lam, NULL, &err));
    bkt_ok(fabs(lam.val - L) <= 1e-12 * L, "lambda(tau_f) = L (Eq. tension-rel-time): %.17g",
           lam.val);
    /* delta R: local exponents and the crossover */
    double r[61], lt[61], rg[61];
    int n = 0;
    for (double x = -10.0; x <= 10.0001; x += 1.0 / 3.0) {
        double tau = tf.val * pow(10.0, x);
        st = bk_adiabatic_solve(A, &sp, L, tau, 1e-10, &err);
        if (st != BK_OK) {
            bkt_ok(0, "delta R sweep tau=%g: %d %s", tau, st, err.msg);
            continue;
        }
        bk_adiabatic_result res;
        bk_value g;
        BKT_OK(bk_adiabatic_get(A, &res, &err));
        BKT_OK(bk_adiabatic_delta_RG(A, &g, &err));
        lt[n] = log(tau);
        r[n] = log(res.delta_R.val);
        rg[n] = log(g.val);
        n++;
    }
    double p_short = (r[1] - r[0]) / (lt[1] - lt[0]);
    double p_long = (r[n - 1] - r[n - 2]) / (lt[n - 1] - lt[n - 2]);
    bkt_ok(fabs(p_short - 0.375) <= 2e-3, "delta R ~ tau^%.5f for tau = 1e-10 tau_f (3/8)",
           p_short);
    bkt_ok(fabs(p_long - 0.25) <= 2e-3, "delta R ~ tau^%.5f for tau = 1e10 tau_f (1/4)", p_long);
    /* crossover: where the local exponent passes (3/8 + 1/4)/2 */
    double tx = 0.0;
    for (int i = 0; i + 2 < n; i++) {
        double pa = (r[i + 1] - r[i]) / (lt[i + 1] - lt[i]);
        double pb = (r[i + 2] - r[i + 1]) / (lt[i + 2] - lt[i + 1]);
        if (pa >= 0.3125 && pb < 0.3125) {
            double ta = 0.5 * (lt[i] + lt[i + 1]), tb = 0.5 * (lt[i + 1] + lt[i + 2]);
            tx = exp(ta + (0.3125 - pa) * (tb - ta) / (pb - pa));
        }
    }
    /* The asymptotes 2 eps_s lambda psi'(0) (Eq. del-r-exact) and |C_0| eps_s L
     * (tau >> tau_f: the whole rod releases at zero tension) meet where
     * lambda/L = |c_0|/(2 psi'(0)) = 0.665 for beta = 2; tau_f (lambda = L) is the
     * paper's definition "for definiteness": in lambda the crossover is at
     * O(1) lambda/L, in tau (lambda ~ tau^(1/8)) a factor 0.665^8 = 0.038 earlier. */
    bk_profile_info info;
    double x0 = 0.0, chi0;
    BKT_OK(bk_boundary_type2(2.0, &x0, 1, 1e-12, NULL, NULL, &chi0, &info, &err));
    double c0 = 0.25 * pow(2.0, 0.25) * tgamma(-0.25); /* F_2(0) */
    double lx = fabs(c0) / (2.0 * info.psi_prime_0);
    double lam_x = pow(tx / tf.val, 0.125);
    bkt_ok(lam_x > 0.5 && lam_x < 1.0,
           "delta R: the exponent passes 5/16 at lambda/L = %.3f (tau = %.3g tau_f), O(1) as "
           "lambda(tau_f) = L defines it",
           lam_x, tx / tf.val);
    bkt_ok(fabs(lam_x - lx) < 0.1,
           "delta R: asymptotes meet at lambda/L = |c_0|/(2 psi'(0)) = "
           "%.4f, the exponent midpoint at %.4f",
           lx, lam_x);
    printf("delta R: exponents %.5f (tau = 1e-10 tau_f) and %.5f (1e10 tau_f); the exponent "
           "passes 5/16 at tau = %.3g tau_f (lambda/L = %.3f), the asymptotes meet at lambda/L "
           "= %.4f\n",
           p_short, p_long, tx / tf.val, lam_x, lx);
    /* the long-time asymptote exactly: delta R -> |I(0, tau)| L */
    {
        double tau = tf.val * 1e10;
        BKT_OK(bk_adiabatic_solve(A, &sp, L, tau, 1e-10, &err));
        bk_adiabatic_result rr;
        BKT_OK(bk_adiabatic_get(A, &rr, &err));
        double want = fabs(c0) * pow(tau, 0.25) * L; /* Lambda = 1: eps_s = tau^(1/4) */
        bkt_ok(fabs(rr.delta_R.val - want) <= 1e-3 * want,
               "tau = 1e10 tau_f: delta R = |I(0,tau)| L = %.6g (got %.6g)", want,
               rr.delta_R.val);
    }
    /* delta R_G ~ tau^(1/2) at short times, with the bulk formula 2 sqrt3 Phi_b/(zeta L) */
    st = bk_adiabatic_solve(A, &sp, L, tf.val * 1e-24, 1e-10, &err);
    bk_adiabatic_result res;
    bk_value g1, g2;
    BKT_OK(bk_adiabatic_get(A, &res, &err));
    BKT_OK(bk_adiabatic_delta_RG(A, &g1, &err));
    double lead = 2.0 * sqrt(3.0) * res.Phi_bulk.val / (BK_ZETA_HAT * L);
    st = bk_adiabatic_solve(A, &sp, L, tf.val * 1e-24 * 16.0, 1e-10, &err);
    BKT_OK(bk_adiabatic_delta_RG(A, &g2, &err));
    double pg = log(g2.val / g1.val) / log(16.0);
    bkt_ok(fabs(pg - 0.5) <= 1e-3, "delta R_G ~ tau^%.5f at tau = 1e-24 tau_f (1/2)", pg);
    bkt_ok(fabs(g1.val - lead) <= 5e-3 * lead,
           "delta R_G -> 2 sqrt3 Phi_b/(zeta L) (Eq. dtrg2): %.6g vs %.6g", g1.val, lead);
    /* and for moderate times, 1/2 minus the layers' share */
    double pm = (rg[1] - rg[0]) / (lt[1] - lt[0]);
    bkt_ok(pm < 0.5 && pm > 0.4, "delta R_G exponent %.4f below 1/2 once the layers grow", pm);
    /* terminal relaxation, tau >> tau_f: the tension-free release,
     * Phi = zeta |I(0,tau)| s (L - s)/2 and phi = zeta |dI(0,tau)/dtau| s (L - s)/2,
     * I(0, tau) = c_0 tau^(1/4) for beta = 2, Lambda = 1 */
    {
        double taus[2] = {tf.val * 1e16, tf.val * 1e200};
        for (int i = 0; i < 2; i++) {
            double tau = taus[i];
            st = bk_adiabatic_solve(A, &sp, L, tau, 1e-10, &err);
            double sq[3] = {0.1 * L, 0.3 * L, 0.5 * L}, P[3], f[3];
            BKT_OK(bk_adiabatic_profile(A, sq, 3, P, f, NULL, NULL, &err));
            double w = 0.0;
            for (int k = 0; k < 3; k++) {
                double g = 0.5 * BK_ZETA_HAT * sq[k] * (L - sq[k]);
                double P0 = g * fabs(c0) * pow(tau, 0.25),
                       f0 = g * fabs(c0) * 0.25 * pow(tau, -0.75);
                w = fmax(w, fmax(fabs(P[k] / P0 - 1.0), fabs(f[k] / f0 - 1.0)));
            }
            bkt_ok(st == BK_OK && w < (i == 0 ? 1e-3 : 1e-12),
                   "tau = %g tau_f: the tension-free parabola, rel dev %.2g", tau / tf.val, w);
        }
    }
    /* delta R = -int I ds = 2 Phi'(0)/zeta */
    st = bk_adiabatic_solve(A, &sp, L, tf.val, 1e-10, &err);
    BKT_OK(bk_adiabatic_get(A, &res, &err));
    bkt_ok(fabs(res.delta_R.val - 2.0 * res.Phi_prime_0.val / BK_ZETA_HAT) <=
               1e-14 * res.delta_R.val,
           "delta R = 2 Phi'(0)/zeta");
}

/* type I with q_N: lambda(tau_f) = L by the root */
static void test_tau_f_root(void)
{
    bk_eps0 sp = bk_eps0_power(0.0, 1.0);
    sp.qmax = 1e3;
    bk_error err;
    bk_value tf, lam;
    enum bk_status st = bk_adiabatic_tau_f(&sp, 1.0, 1e-10, &tf, &err);
    bkt_ok(st == BK_OK, "type I tau_f: %d %s", st, err.msg);
    st = bk_adiabatic_lambda(&sp, 1.0, tf.val, 1e-12, &lam, NULL, &err);
    bkt_ok(st == BK_OK && fabs(lam.val - 1.0) <= 1e-9, "type I: lambda(tau_f) = L (%.15g)",
           lam.val);
    double q[3] = {0.5, 2.0, 8.0}, e[3] = {1.0, 0.3, 0.01};
    bk_eps0 tab = bk_eps0_table(q, e, 3);
    st = bk_adiabatic_tau_f(&tab, 3.0, 1e-10, &tf, &err);
    bkt_ok(st == BK_OK, "table tau_f: %d %s", st, err.msg);
    if (st == BK_OK) {
        BKT_OK(bk_adiabatic_lambda(&tab, 3.0, tf.val, 1e-12, &lam, NULL, &err));
        bkt_ok(fabs(lam.val - 3.0) <= 1e-8 * 3.0, "table: lambda(tau_f) = L (%.15g)", lam.val);
    }
}

/* ---- statuses, extremes ---------------------------------------------------- */
static void test_status(void)
{
    bk_error err;
    bk_eps0 sp = bk_eps0_power(2.0, 1.0);
    struct {
        bk_eps0 sp;
        double L, tau, tol;
        enum bk_status want;
        const char *param;
    } rows[] = {
        {.sp = bk_eps0_power(2.0, 1.0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 0.0,
         .want = BK_EINVAL,
         .param = "tol"},
        {.sp = bk_eps0_power(2.0, 1.0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 0.5,
         .want = BK_EINVAL,
         .param = "tol"},
        {.sp = bk_eps0_power(2.0, 1.0),
         .L = 0.0,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EINVAL,
         .param = "L"},
        {.sp = bk_eps0_power(2.0, 1.0),
         .L = INFINITY,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EINVAL,
         .param = "L"},
        {.sp = bk_eps0_power(2.0, 1.0),
         .L = 1.0,
         .tau = -1.0,
         .tol = 1e-8,
         .want = BK_EINVAL,
         .param = "tau"},
        {.sp = bk_eps0_power(2.0, 1.0),
         .L = 1.0,
         .tau = NAN,
         .tol = 1e-8,
         .want = BK_EINVAL,
         .param = "tau"},
        {.sp = bk_eps0_power(2.0, 1.0),
         .L = 1.0,
         .tau = 1e-301,
         .tol = 1e-8,
         .want = BK_EDOM,
         .param = "tau"},
        {.sp = bk_eps0_power(NAN, 1.0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EINVAL,
         .param = "beta"},
        {.sp = bk_eps0_power(2.0, -1.0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EINVAL,
         .param = "Lambda"},
        {.sp = bk_eps0_power(0.5, 1.0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EDOM,
         .param = "qmax"},
        {.sp = bk_eps0_power(3.5, 1.0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EDOM,
         .param = "qmin"},
        {.sp = bk_eps0_power(5.5, 1.0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EDOM,
         .param = "qmin"},
        {.sp = bk_eps0_table(NULL, NULL, 0),
         .L = 1.0,
         .tau = 1.0,
         .tol = 1e-8,
         .want = BK_EINVAL,
         .param = "q"},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        enum bk_status st =
            bk_adiabatic_solve(A, &rows[i].sp, rows[i].L, rows[i].tau, rows[i].tol, &err);
        bkt_ok(st == rows[i].want && strcmp(err.param, rows[i].param) == 0,
               "status row %zu: want %d (%s), got %d (%s: %s)", i, rows[i].want, rows[i].param,
               st, err.param, err.msg);
    }
    /* table checks */
    double q[3] = {1, 2, 2}, e[3] = {1, 1, 1}, en[3] = {1, -1, 1};
    bk_eps0 t1 = bk_eps0_table(q, e, 3);
    bkt_ok(bk_adiabatic_solve(A, &t1, 1, 1, 1e-8, &err) == BK_EINVAL, "table q must increase");
    double q2[3] = {1, 2, 3};
    bk_eps0 t2 = bk_eps0_table(q2, en, 3);
    bkt_ok(bk_adiabatic_solve(A, &t2, 1, 1, 1e-8, &err) == BK_EINVAL, "table eps must be > 0");
    /* profile before a solve, and outside [0, L] */
    bk_adiabatic *b = bk_adiabatic_alloc();
    double s = 0.5, P;
    bkt_ok(bk_adiabatic_profile(b, &s, 1, &P, NULL, NULL, NULL, &err) == BK_EINVAL,
           "profile before solve: BK_EINVAL");
    bkt_ok(bk_adiabatic_solve(b, &sp, 1.0, 1.0, 1e-8, &err) == BK_OK, "solve");
    s = 1.5;
    bkt_ok(bk_adiabatic_profile(b, &s, 1, &P, NULL, NULL, NULL, &err) == BK_EINVAL &&
               strcmp(err.param, "s") == 0,
           "s outside [0, L]: BK_EINVAL naming s");
    bk_adiabatic_free(b);
    bk_adiabatic_free(NULL);
    /* type I bulk too peaked: alpha > 150 is refused with the reason */
    bk_eps0 t3 = bk_eps0_power(0.0, 1.0);
    t3.qmax = 1e200;
    enum bk_status st = bk_adiabatic_bulk(&t3, 1.0, 1.0, 1e-8, NULL, NULL, NULL, &err);
    bkt_ok(st == BK_ERANGE && err.msg[0] != '\0',
           "type I with q_N tau^1/4 = 1e200: %s, expected %s (%s)", bk_strerror(st),
           bk_strerror(BK_ERANGE), err.msg);
}

/* Extreme tau (1e-300 .. 1e300) at L = 0.1, 3 and 1000 lambda, and
 * tolerances 1e-2 .. 1e-14: each row pins its status; the counts of solved
 * cases are asserted. */
static void test_extremes(void)
{
    bk_error err;
    bk_eps0 sp = bk_eps0_power(2.0, 1.0);
    static const struct {
        double tau;
        double L_over_lambda[3];
        enum bk_status want[3];
    } ext[] = {
        {.tau = 1e-300, .L_over_lambda = {0.1, 3.0, 1e3}, .want = {BK_OK, BK_OK, BK_OK}},
        {.tau = 1e-150, .L_over_lambda = {0.1, 3.0, 1e3}, .want = {BK_OK, BK_OK, BK_OK}},
        {.tau = 1e150, .L_over_lambda = {0.1, 3.0, 1e3}, .want = {BK_OK, BK_OK, BK_OK}},
        {.tau = 1e300, .L_over_lambda = {0.1, 3.0, 1e3}, .want = {BK_OK, BK_OK, BK_OK}},
    };
    int solved = 0, cases = 0;
    for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++) {
        bk_value lam;
        BKT_OK(bk_adiabatic_lambda(&sp, 1.0, ext[i].tau, 1e-10, &lam, NULL, &err));
        for (int j = 0; j < 3; j++) {
            double L = ext[i].L_over_lambda[j] * lam.val;
            enum bk_status st = bk_adiabatic_solve(A, &sp, L, ext[i].tau, 1e-10, &err);
            cases++;
            bkt_ok(st == ext[i].want[j], "tau = %g, L = %g lambda: %s, expected %s (%s)",
                   ext[i].tau, ext[i].L_over_lambda[j], bk_strerror(st),
                   bk_strerror(ext[i].want[j]), err.msg);
            if (st != BK_OK)
                continue;
            solved++;
            bk_adiabatic_result r;
            BKT_OK(bk_adiabatic_get(A, &r, &err));
            bkt_ok(isfinite(r.Phi_mid.val) && isfinite(r.phi_mid.val) &&
                       isfinite(r.delta_R.val) && r.phi_mid.val > 0.0,
                   "tau = %g, L = %g lambda: finite values", ext[i].tau, ext[i].L_over_lambda[j]);
        }
    }
    bkt_ok(solved == 12 && cases == 12, "extremes: %d of %d solved (12 of 12 expected)", solved,
           cases);
    /* tolerances at L = 5, tau = 1: met (within tol) or refused with BK_ETOL */
    static const struct {
        double tol;
        enum bk_status want;
    } tols[] = {
        {.tol = 1e-2, .want = BK_OK},
        {.tol = 1e-4, .want = BK_OK},
        {.tol = 1e-6, .want = BK_OK},
        {.tol = 1e-8, .want = BK_OK},
        {.tol = 1e-10, .want = BK_OK},
        {.tol = 1e-12, .want = BK_OK},
        /* the mid-rod values are known to ~4e-14 relative only */
        {.tol = 1e-14, .want = BK_ETOL},
    };
    solved = 0;
    for (size_t i = 0; i < sizeof tols / sizeof tols[0]; i++) {
        enum bk_status st = bk_adiabatic_solve(A, &sp, 5.0, 1.0, tols[i].tol, &err);
        bkt_ok(st == tols[i].want, "tol = %g: %s, expected %s (%s)", tols[i].tol, bk_strerror(st),
               bk_strerror(tols[i].want), err.msg);
        bk_adiabatic_result r;
        if (st != BK_OK || BKT_OK(bk_adiabatic_get(A, &r, &err)) != BK_OK)
            continue;
        solved++;
        bkt_ok(r.phi_mid.err <= tols[i].tol * r.phi_mid.val &&
                   r.Phi_mid.err <= tols[i].tol * r.Phi_mid.val,
               "tol = %g: mid-rod estimates within tol", tols[i].tol);
    }
    bkt_ok(solved == 6, "tolerances: %d of 7 met (6 expected)", solved);
}

/* bounded random run: statuses only, never a NaN */
static void test_random(void)
{
    unsigned long x = 88172645463325252UL;
    int nan_seen = 0, ok = 0, n = 0, by_status[BK_ECANCELED + 1] = {0};
    for (int i = 0; i < 300; i++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        double u1 = (x % 100000) / 1e5, u2 = ((x >> 17) % 100000) / 1e5,
               u3 = ((x >> 34) % 100000) / 1e5;
        bk_eps0 sp = bk_eps0_power(-1.0 + 5.5 * u1, pow(10.0, -3.0 + 6.0 * u2));
        if (u3 < 0.5)
            sp.qmax = pow(10.0, 3.0 * u3);
        if (u3 > 0.3)
            sp.qmin = pow(10.0, -2.0 + 2.0 * u2);
        if (sp.qmax > 0.0 && sp.qmax <= sp.qmin)
            sp.qmax = 10.0 * sp.qmin;
        if ((x >> 50) & 1)
            sp.modes = BK_EPS0_DISCRETE;
        double tau = pow(10.0, -10.0 + 20.0 * u2 * u3), L = pow(10.0, -2.0 + 4.0 * u1 * u3);
        bk_error err;
        enum bk_status st = bk_adiabatic_solve(A, &sp, L, tau, 1e-8, &err);
        n++;
        if (st >= BK_OK && st <= BK_ECANCELED)
            by_status[st]++;
        if (st == BK_OK) {
            ok++;
            bk_adiabatic_result r;
            BKT_OK(bk_adiabatic_get(A, &r, &err));
            double s[3] = {0.0, 0.1 * L, 0.5 * L}, P[3], f[3], Pe[3], fe[3];
            BKT_OK(bk_adiabatic_profile(A, s, 3, P, f, Pe, fe, &err));
            for (int k = 0; k < 3; k++)
                if (!isfinite(P[k]) || !isfinite(f[k]) || !isfinite(Pe[k]) || !isfinite(fe[k]))
                    nan_seen = 1;
            if (!isfinite(r.delta_R.val) || !isfinite(r.lambda.val) || !isfinite(r.Phi_mid.val))
                nan_seen = 1;
        } else {
            bkt_ok(st >= BK_EINVAL && st <= BK_ENOMEM && err.msg[0] != '\0',
                   "random %d: status %d with a message", i, st);
        }
    }
    bkt_ok(!nan_seen, "random run: no NaN or Inf in %d solves (%d solved)", n, ok);
    printf("random run: %d of %d solved, the rest refused with a status\n", ok, n);
    /* the inputs are deterministic: so is the tally of statuses */
    static const int want[BK_ECANCELED + 1] = {
        [BK_OK] = 164,   [BK_EINVAL] = 52,  [BK_EDOM] = 84,  [BK_ENOSOL] = 0,   [BK_ETOL] = 0,
        [BK_ERANGE] = 0, [BK_EMAXITER] = 0, [BK_ENOMEM] = 0, [BK_ECANCELED] = 0};
    for (int k = 0; k <= BK_ECANCELED; k++)
        bkt_ok(by_status[k] == want[k], "random run: %d solves with status %s (%d expected)",
               by_status[k], bk_strerror((enum bk_status)k), want[k]);
    bkt_ok(n == 300 && ok == 164, "random run: %d of %d solved (164 of 300 expected)", ok, n);
}

int main(void)
{
    bk_library_init();
    A = bk_adiabatic_alloc();
    test_refs();
    test_paths();
    test_type2_limits();
    test_type1_growth();
    test_observables();
    test_tau_f_root();
    test_status();
    test_extremes();
    test_random();
    bk_adiabatic_free(A);
    return bkt_done("test_adiabatic");
}
