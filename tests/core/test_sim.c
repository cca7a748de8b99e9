/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_sim.c — the rod simulator (buckle/sim.h) against the confined-rod
 * solver (buckle/confined.h, the /bulk endpoint) and itself:
 *  - statuses of bad parameters and times, one row each;
 *  - reproducibility: the same seed gives the same bits, another seed not;
 *  - conservation of the stored length between walls;
 *  - exactness: hinged rod, deterministic flat N = 8 and N = 32 modes,
 *    phi(tau) -> bk_confined's over tau in [1e-6, 1] as eps0, ds, dtau -> 0:
 *    a convergence table in eps0 (order 1), ds (order 2, and the
 *    Richardson extrapolation in ds within 1e-6 of /bulk) and tol;
 *  - the integrator's order in a fixed step h (4) and the grid's in ds (2).
 * Run time about 20 s on one core. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bk_test.h"
#include "bkt_sanitized.h"
#include "bkt_sim_rods.h"
#include "buckle/confined.h"
#include "buckle/sim.h"

#define NTAU 13 /* tau = 1e-6 .. 1, half decades */

static double taus[NTAU];

/* mean tension phi(tau_i) of one run; returns the status */
static enum bk_status run_phi(const bk_sim_params *p, const double *tau, size_t n, double *phi,
                              bk_sim_stats *stats)
{
    bk_error e;
    bk_sim *s = bk_sim_alloc(p, &e);
    if (s == NULL) {
        printf("alloc: %s\n", e.msg);
        return e.status;
    }
    enum bk_status st = bk_sim_run(s, tau, n, 1, &e);
    for (size_t i = 0; st == BK_OK && i < n; i++) {
        bk_value v;
        st = bk_sim_scalar(s, i, BK_SIM_PHI_MEAN, &v, &e);
        phi[i] = v.val;
    }
    if (st != BK_OK)
        printf("run: %s\n", e.msg);
    if (stats)
        bk_sim_stats_get(s, stats);
    bk_sim_free(s);
    return st;
}

static void confined_phi(double N, const double *tau, size_t n, double *phi)
{
    bk_spectrum sp = {BK_SPECTRUM_FLAT, N, 0, 0, 0};
    bk_error e;
    bk_confined *c = bk_confined_alloc(&sp, &e);
    for (size_t i = 0; i < n; i++) {
        bk_confined_point pt;
        enum bk_status st = bk_confined_solve(c, tau[i], 1e-13, &pt, &e);
        bkt_ok(st == BK_OK, "confined N=%g tau=%g solves", N, tau[i]);
        phi[i] = pt.phi.val;
    }
    bk_confined_free(c);
}

static double worst_rel(const double *a, const double *b, size_t n)
{
    double w = 0.0;
    for (size_t i = 0; i < n; i++)
        w = fmax(w, fabs(a[i] / b[i] - 1.0));
    return w;
}

#define MUT(name, body)                                                                          \
    static void name(bk_sim_params *p)                                                           \
    {                                                                                            \
        body;                                                                                    \
    }
MUT(m_L0, p->L = 0.0)
MUT(m_Lnan, p->L = NAN)
MUT(m_M, p->M = 4)
MUT(m_comp, p->components = 3)
MUT(m_ends, p->ends = (enum bk_sim_ends)7)
MUT(m_zeta, p->zeta = 0.0)
MUT(m_eff, p->effects = 0x80)
MUT(m_tol, p->tol = 1e-14)
MUT(m_N, p->modes.N = 300)
MUT(m_eps0, p->eps0 = 0.2)
MUT(m_eps0n, p->eps0 = -1.0)
MUT(m_contour, {
    p->init = BK_SIM_INIT_CONTOUR;
    p->contour = NULL;
})
MUT(m_init, p->init = (enum bk_sim_init)9)
MUT(m_h, p->h_fixed = -1.0)
MUT(m_meth, p->method = (enum bk_sim_method)5)
MUT(m_ok, (void)p)
#undef MUT

static void test_statuses(void)
{
    struct row {
        const char *what;
        void (*mut)(bk_sim_params *);
        enum bk_status want;
    };
    const struct row rows[] = {
        {"L = 0", m_L0, BK_EINVAL},        {"L = nan", m_Lnan, BK_EINVAL},
        {"M = 4", m_M, BK_EINVAL},         {"3 components", m_comp, BK_EINVAL},
        {"bad ends", m_ends, BK_EINVAL},   {"zeta = 0", m_zeta, BK_EINVAL},
        {"bad effect", m_eff, BK_EINVAL},  {"tol = 1e-14", m_tol, BK_EINVAL},
        {"N >= M", m_N, BK_EDOM},          {"eps0 = 0.2", m_eps0, BK_EDOM},
        {"eps0 < 0", m_eps0n, BK_EINVAL},  {"no contour", m_contour, BK_EINVAL},
        {"bad init", m_init, BK_EINVAL},   {"h_fixed < 0", m_h, BK_EINVAL},
        {"bad method", m_meth, BK_EINVAL}, {"defaults", m_ok, BK_OK},
    };
    size_t n = sizeof rows / sizeof rows[0];
    for (size_t i = 0; i < n; i++) {
        bk_sim_params p = bk_sim_params_default();
        rows[i].mut(&p);
        bk_error e;
        bk_error_clear(&e);
        bk_sim *s = bk_sim_alloc(&p, &e);
        enum bk_status got = s ? BK_OK : e.status;
        bkt_ok(got == rows[i].want, "alloc with %s: status %d, want %d (%s)", rows[i].what, got,
               rows[i].want, e.msg);
        bkt_ok(got == BK_OK || e.msg[0] != '\0', "alloc with %s says why", rows[i].what);
        bk_sim_free(s);
    }
    bkt_ok(n == 16, "status rows: %zu", n);
    /* times and realisations */
    bk_sim_params p = bk_sim_params_default();
    p.M = 32;
    bk_error e;
    bk_sim *s = bk_sim_alloc(&p, &e);
    double bad1[2] = {1e-3, 1e-3}, bad2[1] = {-1.0}, good[1] = {1e-4};
    bkt_ok(bk_sim_run(s, bad1, 2, 1, &e) == BK_EINVAL, "equal times: BK_EINVAL");
    bkt_ok(bk_sim_run(s, bad2, 1, 1, &e) == BK_EINVAL, "negative time: BK_EINVAL");
    bkt_ok(bk_sim_run(s, good, 1, 0, &e) == BK_EINVAL, "0 realisations: BK_EINVAL");
    bkt_ok(bk_sim_run(s, good, 0, 1, &e) == BK_EINVAL, "no times: BK_EINVAL");
    bk_value v;
    bkt_ok(bk_sim_scalar(s, 0, BK_SIM_PHI_MEAN, &v, &e) == BK_EINVAL, "no run yet: BK_EINVAL");
    p.max_steps = 3;
    bk_sim_free(s);
    s = bk_sim_alloc(&p, &e);
    bkt_ok(bk_sim_run(s, good, 1, 1, &e) == BK_EMAXITER, "3 steps: BK_EMAXITER (%s)", e.msg);
    bk_sim_free(s);
}

/* A fixed step that fails (505fb8d): h_fixed cannot shrink, so the run
 * must stop at the first failed attempt with BK_ETOL naming h_fixed, not
 * retry the same step until max_steps (BK_EMAXITER).  ARK's implicit
 * matrix W + gamma h (K - B(phi)) is not positive definite where
 * gamma h q^2 (phi - q^2) > 1: hinged flat N = 8 starts at phi ~ (8 pi)^2, so
 * its lowest mode breaks it from h ~ 1e-3 on; h_fixed = 1e-2 fails at once. */
static void test_fixed_step_fails(void)
{
    bk_sim_params p = bkt_sim_hinged(8, 64, 1e-6, 1e-6);
    p.method = BK_SIM_ARK;
    p.h_fixed = 1e-2;
    p.max_steps = 50;
    bk_error e;
    bk_error_clear(&e);
    bk_sim *s = bk_sim_alloc(&p, &e);
    double tau[1] = {1.0};
    enum bk_status st = bk_sim_run(s, tau, 1, 1, &e);
    bk_sim_stats stats;
    bk_sim_stats_get(s, &stats);
    bkt_ok(st == BK_ETOL, "failed fixed step: BK_ETOL, not a retry to max_steps (got %d: %s)", st,
           e.msg);
    bkt_ok(strcmp(e.param, "h_fixed") == 0, "failed fixed step names h_fixed (%s)", e.param);
    bkt_ok(stats.steps == 0 && stats.rejected == 0,
           "failed fixed step: stopped at the first attempt (%zu accepted, %zu rejected)",
           stats.steps, stats.rejected);
    p.h_fixed = 1e-5; /* the same rod at a step that works: the failure is the step's */
    bk_sim_free(s);
    s = bk_sim_alloc(&p, &e);
    tau[0] = 1e-4;
    bkt_ok(bk_sim_run(s, tau, 1, 1, &e) == BK_OK, "fixed h = 1e-5 runs (%s)", e.msg);
    bk_sim_free(s);
}

static void test_reproducible(void)
{
    bk_sim_params p = bk_sim_params_default();
    p.M = 64;
    p.components = 2;
    p.random = 1;
    p.modes.N = 12;
    p.seed = 42;
    double tau[2] = {1e-5, 1e-4};
    double a[2], b[2], c[2];
    bkt_ok(run_phi(&p, tau, 2, a, NULL) == BK_OK, "seeded run 1");
    bkt_ok(run_phi(&p, tau, 2, b, NULL) == BK_OK, "seeded run 2");
    p.seed = 43;
    bkt_ok(run_phi(&p, tau, 2, c, NULL) == BK_OK, "seeded run 3");
    bkt_ok(memcmp(a, b, sizeof a) == 0, "same seed, same bits (%.17g %.17g)", a[1], b[1]);
    bkt_ok(a[1] != c[1], "another seed, another result (%.17g %.17g)", a[1], c[1]);
}

/* walls: the stored length is conserved (its drift is the time error) */
static void test_conservation(void)
{
    bk_sim_params p = bkt_sim_hinged(16, 128, 1e-3, 1e-8);
    p.random = 1;
    p.components = 2;
    p.effects = BK_SIM_ANISOTROPY;
    bk_error e;
    bk_sim *s = bk_sim_alloc(&p, &e);
    double tau[3] = {1e-5, 1e-3, 1e-1};
    bkt_ok(bk_sim_run(s, tau, 3, 2, &e) == BK_OK, "hinged random run (%s)", e.msg);
    for (size_t i = 0; i < 3; i++) {
        bk_value st, dr;
        BKT_OK(bk_sim_scalar(s, i, BK_SIM_STORED, &st, NULL));
        BKT_OK(bk_sim_scalar(s, i, BK_SIM_DELTA_R, &dr, NULL));
        bkt_ok(fabs(dr.val) <= 100.0 * p.tol * st.val,
               "tau=%g: stored length %.6g conserved to 100 tol (released %.2e)", tau[i], st.val,
               dr.val);
    }
    bk_sim_free(s);
}

/* The anisotropy term's sign, from first principles (rotation invariance):
 * a straight free rod tilted by a uniform slope theta with a small bump
 * a(s) on it.  Exactly, the bump relaxes along the rod's normal and the
 * rod's axial friction never acts, so no tension arises at O(theta a).  In
 * the model (sim.h (2') with both effects), the lab-frame motion d_tau r =
 * cos(theta) d_tau a has d_tau r_par = sin(theta) d_tau a, and Eq.
 * parallel-eq-motion balances it only if the anisotropy term is
 * +(1 - zeta) r'.d_tau r: then phi' = sin cos a''''(1 - zeta)(1 - cos), of
 * O(theta^3 a).  The paper's sign, -(1 - zeta), leaves phi' = 2 (1 - zeta)
 * theta a'''' (docs/PAPER-ERRATA.md).  So the part of phi odd in theta,
 * (phi(theta) - phi(-theta))/2, must be small against S = 2 (1 - zeta)
 * theta max|a'''|, what the other sign gives. */
static void test_tilt(void)
{
    enum { M = 256 };
    const double th = 0.03, A = 2e-5, w = 0.05, tau[1] = {1e-8};
    double r[M + 1], ph[2][M], S = 0.0;
    bk_sim_params p = bk_sim_params_default();
    p.M = M;
    p.init = BK_SIM_INIT_CONTOUR;
    p.contour = r;
    p.effects = BK_SIM_ANISOTROPY | BK_SIM_LONG_BENDING;
    p.tol = 1e-9;
    for (int k = 0; k < 2; k++) {
        double t = k ? -th : th;
        for (size_t j = 0; j <= M; j++) {
            double x = ((double)j / M - 0.5) / w;
            r[j] = t * (double)j / M + A * exp(-0.5 * x * x);
            /* a''' of the Gaussian bump: A (3x - x^3) e^{-x^2/2} / w^3 */
            S = fmax(S, fabs(A * (3.0 * x - x * x * x) * exp(-0.5 * x * x) / (w * w * w)));
        }
        bk_error e;
        bk_sim *s = bk_sim_alloc(&p, &e);
        bkt_ok(s && bk_sim_run(s, tau, 1, 1, &e) == BK_OK, "tilt %+g: run (%s)", t, e.msg);
        bkt_ok(s && bk_sim_profile(s, 0, BK_SIM_PHI, ph[k], NULL, &e) == BK_OK, "tilt profile");
        bk_sim_free(s);
    }
    S *= 2.0 * (1.0 - p.zeta) * th;
    double odd = 0.0, even = 0.0;
    for (size_t i = 0; i < M; i++) {
        odd = fmax(odd, fabs(0.5 * (ph[0][i] - ph[1][i])));
        even = fmax(even, fabs(0.5 * (ph[0][i] + ph[1][i])));
    }
    bkt_ok(odd <= 0.02 * S,
           "tilt: the tension odd in theta %.3e <= 0.02 x %.3e (the paper's sign's); even %.3e",
           odd, S, even);
}

static const char *method_name(enum bk_sim_method k)
{
    return k == BK_SIM_ARK ? "ARK4(3)6L" : k == BK_SIM_ARK5 ? "ARK5(4)8Lb" : "extrapolation";
}

/* Exactness against /bulk on the quarter-decade grid tau = 1e-6 .. 1 (25
 * times): grids M0, 2 M0, 4 M0 (ARK, tol 1e-10, eps0 = 1e-8), their
 * largest relative errors, the grid order, and the Richardson limit in ds
 * of the two finer grids (order 2: (4 b - a)/3), which must lie within 1e-6
 * of bk_confined at every time, as must the limit of the two coarser grids
 * (so the extrapolation itself has converged). */
#define NQ 25
static void test_exactness(double N, size_t M0, enum bk_sim_method method)
{
    double tq[NQ], ref[NQ], v[3][NQ], r1[NQ], r2[NQ], err[3];
    for (int i = 0; i < NQ; i++)
        tq[i] = pow(10.0, -6.0 + 0.25 * i);
    confined_phi(N, tq, NQ, ref);
    size_t steps[3];
    for (int k = 0; k < 3; k++) {
        bk_sim_stats st;
        bk_sim_params p = bkt_sim_hinged(N, M0 << k, 1e-8, 1e-10);
        p.method = method;
        bkt_ok(run_phi(&p, tq, NQ, v[k], &st) == BK_OK, "N=%g M=%zu runs (%s)", N, M0 << k,
               method_name(method));
        err[k] = worst_rel(v[k], ref, NQ);
        steps[k] = st.steps;
    }
    double rmax = 0.0, dmax = 0.0;
    for (int i = 0; i < NQ; i++) {
        r1[i] = (4.0 * v[1][i] - v[0][i]) / 3.0;
        r2[i] = (4.0 * v[2][i] - v[1][i]) / 3.0;
        rmax = fmax(rmax, fabs(r2[i] / ref[i] - 1.0));
        dmax = fmax(dmax, fabs(r1[i] / ref[i] - 1.0));
    }
    printf("  | %-3g %s | %.3e (%zu) | %.3e (%zu) | %.3e (%zu) | %.2f %.2f | %.2e | %.2e |\n", N,
           method_name(method), err[0], steps[0], err[1], steps[1], err[2], steps[2],
           log2(err[0] / err[1]), log2(err[1] / err[2]), dmax, rmax);
    for (int k = 0; k < 2; k++) {
        double order = log2(err[k] / err[k + 1]);
        bkt_ok(order > 1.8 && order < 2.3, "N=%g: grid order %.2f between M=%zu and %zu (2)", N,
               order, M0 << k, M0 << (k + 1));
    }
    if (!BKT_SANITIZED) {
        bkt_ok(rmax <= 1e-6,
               "N=%g: the ds -> 0 limit (M = %zu, %zu) within 1e-6 of /bulk over "
               "tau in [1e-6, 1] (%.3e)",
               N, M0 << 1, M0 << 2, rmax);
        bkt_ok(dmax <= 1e-6, "N=%g: so is the limit from M = %zu, %zu (%.3e)", N, M0, M0 << 1,
               dmax);
    }
}

/* eps0 -> 0: the O(eps0) corrections of the spatially varying tension */
static void test_eps0(void)
{
    double ref[NTAU], v[3][NTAU];
    double eps[3] = {1e-4, 1e-5, 1e-6};
    bk_sim_params p = bkt_sim_hinged(8, BKT_SANITIZED ? 64 : 256, 1e-8, 1e-9);
    bkt_ok(run_phi(&p, taus, NTAU, ref, NULL) == BK_OK, "eps0 = 1e-8 reference");
    printf("  eps0 convergence (N=8, M=256, tol 1e-9; against eps0 = 1e-8 on the same grid):\n");
    double d[3];
    for (int k = 0; k < 3; k++) {
        p.eps0 = eps[k];
        bkt_ok(run_phi(&p, taus, NTAU, v[k], NULL) == BK_OK, "eps0 = %g runs", eps[k]);
        d[k] = worst_rel(v[k], ref, NTAU);
        printf("    eps0 = %-6g  max |phi/phi(1e-8) - 1| = %9.3e%s\n", eps[k], d[k], k ? "" : "");
    }
    for (int k = 1; k < 3; k++) {
        double order = log10(d[k - 1] / d[k]);
        bkt_ok(order > 0.85 && order < 1.15, "eps0 order %.3f between %g and %g (1 expected)",
               order, eps[k - 1], eps[k]);
    }
}

/* tol: the global error of phi against a tight run on the same grid */
static void test_tol(enum bk_sim_method method)
{
    double ref[NTAU], v[NTAU];
    bk_sim_params p =
        bkt_sim_hinged(8, BKT_SANITIZED ? 64 : 128, 1e-8, BKT_SANITIZED ? 1e-9 : 1e-11);
    p.method = BK_SIM_EXTRAPOLATION; /* the reference is the other method's for ARK */
    bkt_ok(run_phi(&p, taus, NTAU, ref, NULL) == BK_OK, "tol 1e-11 reference");
    p.method = method;
    printf("  tol, %s (N=8, M=128, eps0 = 1e-8; against extrapolation at tol = 1e-11):\n",
           method_name(method));
    double prev = 0.0;
    for (double tol = 1e-5; tol >= (BKT_SANITIZED ? 0.99e-7 : 0.99e-9); tol /= 10.0) {
        p.tol = tol;
        bk_sim_stats st;
        bkt_ok(run_phi(&p, taus, NTAU, v, &st) == BK_OK, "tol %g runs", tol);
        double d = worst_rel(v, ref, NTAU);
        printf("    tol = %-6g  max rel error %9.3e  steps %zu\n", tol, d, st.steps);
        bkt_ok(d <= 100.0 * tol, "tol %g: global error %.2e within 100 tol", tol, d);
        if (prev > 0.0)
            bkt_ok(d < prev, "tol %g: error decreases with tol", tol);
        prev = d;
    }
}

/* fixed steps h: order 4 of the extrapolation and ARK4, 5 of ARK5 (its
 * steps twice as long, so that its errors stay above the reference's).
 * The modes here are stiff (h q_4^4 ~ 0.1 .. 1) and both pairs have stage
 * order 2: the measured orders approach theirs from below as h shrinks
 * (ARK5, against itself at h/2: 4.04, 4.14, 4.71 from h = 2e-5 to
 * 2.5e-6), so ARK5's bound is 4.4 at the finest pair. */
static void test_time_order(enum bk_sim_method method)
{
    double tau[1] = {2e-3}, ref, v[3];
    bk_sim_params p = bkt_sim_hinged(4, 64, 1e-8, 1e-12);
    bkt_ok(run_phi(&p, tau, 1, &ref, NULL) == BK_OK, "tol 1e-12 reference");
    p.method = method;
    int five = method == BK_SIM_ARK5;
    double h[3] = {1e-5, 5e-6, 2.5e-6}, order = five ? 5.0 : 4.0;
    printf("  fixed-step order, %s (N=4, M=64, tau=2e-3):", method_name(method));
    for (int k = 0; k < 3; k++) {
        p.h_fixed = h[k] * (five ? 2.0 : 1.0);
        bkt_ok(run_phi(&p, tau, 1, &v[k], NULL) == BK_OK, "h = %g runs", p.h_fixed);
        v[k] = fabs(v[k] / ref - 1.0);
        printf(" h=%g: %.3e", p.h_fixed, v[k]);
    }
    double o1 = log2(v[0] / v[1]), o2 = log2(v[1] / v[2]);
    printf("  orders %.2f %.2f\n", o1, o2);
    bkt_ok(o2 > order - (five ? 0.6 : 0.5) && o2 < order + 0.6,
           "%s: integrator order in h: %.2f (%g expected)", method_name(method), o2, order);
}

/* interrupt hook that fires on its n-th poll */
static int polls_left;
static int polls;
static int fire_after(void *ctx)
{
    (void)ctx;
    polls++;
    return --polls_left < 0;
}
static int progress_stop(void *ctx, double f)
{
    (void)ctx;
    return f > 0.3;
}

/* the thread's interrupt hook and the progress callback cancel a run with
 * BK_ECANCELED and leave no results; a hook that never fires changes nothing */
static void test_cancel(void)
{
    bk_sim_params p = bkt_sim_hinged(8, 64, 1e-6, 1e-6);
    double tau[2] = {1e-4, 1e-2};
    struct {
        int after;
        size_t R;
        const char *what;
    } rows[] = {
        {0, 1, "before the first step"},
        {5, 1, "after 5 polls (mid-run)"},
        {40, 3, "in a later realisation"},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        bk_error e;
        bk_sim *s = bk_sim_alloc(&p, &e);
        polls_left = rows[i].after;
        polls = 0;
        bk_interrupt_set(fire_after, NULL);
        enum bk_status st = bk_sim_run(s, tau, 2, rows[i].R, &e);
        bk_interrupt_set(NULL, NULL);
        bkt_ok(st == BK_ECANCELED, "hook %s: BK_ECANCELED (%d, %s)", rows[i].what, st, e.msg);
        bkt_ok(polls == rows[i].after + 1, "hook %s: stopped at the first poll that fired (%d)",
               rows[i].what, polls);
        bk_value v;
        bkt_ok(bk_sim_scalar(s, 0, BK_SIM_PHI_MEAN, &v, NULL) == BK_EINVAL,
               "hook %s: no results kept", rows[i].what);
        bk_sim_free(s);
    }
    bk_error e;
    bk_sim *s = bk_sim_alloc(&p, &e);
    polls_left = 1 << 30;
    polls = 0;
    bk_interrupt_set(fire_after, NULL);
    enum bk_status st = bk_sim_run(s, tau, 2, 3, &e);
    bk_interrupt_set(NULL, NULL);
    bk_sim_stats ss;
    bk_sim_stats_get(s, &ss);
    bkt_ok(st == BK_OK, "a hook that does not fire: BK_OK");
    bkt_ok((size_t)polls >= ss.steps + ss.rejected + 3,
           "the hook is polled at every step and realisation (%d polls, %zu attempts)", polls,
           ss.steps + ss.rejected);
    p.progress = progress_stop;
    bk_sim_free(s);
    s = bk_sim_alloc(&p, &e);
    st = bk_sim_run(s, tau, 2, 3, &e);
    bkt_ok(st == BK_ECANCELED, "progress callback: BK_ECANCELED (%s)", e.msg);
    bk_sim_free(s);
}

/* bk_sim_cost_estimate: within a factor 2 of the steps taken, fits that fit.
 * ARK gets the extrapolation's step law (sim_step.c), an upper bound: its
 * rows (5 .. 7, rows 0 .. 2 with ARK) must not take more than twice the
 * estimate, and the estimate must stay within a factor 2 of what the
 * extrapolation took on the same rod (row i - 5).  A bound on how far the
 * law may over-estimate ARK would fail whenever ARK gets faster. */
static void test_cost(void)
{
    struct {
        double N;
        size_t M;
        double tol;
        double h;
        int free_rod;
        int ark;
    } rows[] = {
        {8, 128, 1e-5, 0, 0, 0},   {8, 128, 1e-9, 0, 0, 0},  {32, 512, 1e-7, 0, 0, 0},
        {4, 64, 1e-6, 1e-6, 0, 0}, {8, 256, 1e-6, 0, 1, 0},  {8, 128, 1e-5, 0, 0, 1},
        {8, 128, 1e-9, 0, 0, 1},   {32, 512, 1e-7, 0, 0, 1},
    };
    double took[8];
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        bk_sim_params p = bkt_sim_hinged(rows[i].N, rows[i].M, 1e-6, rows[i].tol);
        p.h_fixed = rows[i].h;
        p.method = rows[i].ark ? BK_SIM_ARK : BK_SIM_EXTRAPOLATION;
        if (rows[i].free_rod) {
            p.ends = BK_SIM_FREE;
            p.random = 1;
        }
        bk_sim_cost c;
        bk_error e;
        size_t n = rows[i].h > 0 ? 1 : NTAU;
        const double *tau = rows[i].h > 0 ? (const double[]){1e-4} : taus;
        bkt_ok(bk_sim_cost_estimate(&p, tau, n, 2, 0.0, &c, &e) == BK_OK, "estimate %zu", i);
        bk_sim *s = bk_sim_alloc(&p, &e);
        bkt_ok(bk_sim_run(s, tau, n, 2, &e) == BK_OK, "run %zu (%s)", i, e.msg);
        bk_sim_stats ss;
        bk_sim_stats_get(s, &ss);
        bk_sim_free(s);
        double got = (double)(ss.steps + ss.rejected) / 2.0, ratio = c.steps / got;
        took[i] = got;
        printf("  cost row %zu: estimated %.0f steps, took %.0f (ratio %.2f)\n", i, c.steps, got,
               ratio);
        if (!rows[i].ark)
            bkt_ok(ratio > 0.5 && ratio < 2.0,
                   "row %zu: step estimate %.0f within [0.5, 2] x %.0f", i, c.steps, got);
        else {
            double rx = c.steps / took[i - 5];
            bkt_ok(ratio > 0.5 && rx > 0.5 && rx < 2.0,
                   "row %zu: ARK took %.0f steps, at most 2 x the estimate %.0f, which is within "
                   "[0.5, 2] x the extrapolation's %.0f (ratio %.2f)",
                   i, got, c.steps, took[i - 5], rx);
        }
        bkt_ok(c.point_steps == c.steps * (double)(p.M + 1) * 2.0 && c.seconds > 0.0,
               "row %zu: point-steps = steps x grid x realisations", i);
    }
    bk_sim_params p = bkt_sim_hinged(8, 512, 1e-6, 1e-8);
    bk_sim_cost c, c1, c2;
    const double B = 30.0; /* seconds */
    bkt_ok(bk_sim_cost_estimate(&p, taus, NTAU, 100, B, &c, NULL) == BK_OK, "with a budget");
    bkt_ok(bk_sim_cost_estimate(&p, taus, NTAU, c.realisations_fit, 0, &c1, NULL) == BK_OK &&
               bk_sim_cost_estimate(&p, taus, NTAU, c.realisations_fit + 1, 0, &c2, NULL) ==
                   BK_OK,
           "estimates at the fit");
    bkt_ok(c.seconds > B && c1.seconds <= B && c2.seconds > B,
           "realisations_fit = %zu is the most within %g s (%.3g, %.3g s)", c.realisations_fit, B,
           c1.seconds, c2.seconds);
    bkt_ok(c.M_fit >= BK_SIM_M_MIN && c.M_fit < p.M, "M_fit = %zu below the M asked", c.M_fit);
    bk_sim_params q = p;
    q.M = c.M_fit;
    bkt_ok(bk_sim_cost_estimate(&q, taus, NTAU, 100, 0, &c1, NULL) == BK_OK && c1.seconds <= B,
           "M_fit fits (%.3g s)", c1.seconds);
    q.M = c.M_fit + 1;
    bkt_ok(bk_sim_cost_estimate(&q, taus, NTAU, 100, 0, &c1, NULL) == BK_OK && c1.seconds > B,
           "M_fit + 1 does not (%.3g s)", c1.seconds);
    bkt_ok(bk_sim_cost_estimate(&p, taus, NTAU, 100, 1e9, &c, NULL) == BK_OK && c.M_fit == p.M,
           "a large budget fits the M asked");
    bkt_ok(bk_sim_cost_estimate(&p, taus, NTAU, 100, 1e-9, &c, NULL) == BK_OK && c.M_fit == 0 &&
               c.realisations_fit == 0,
           "a tiny budget fits nothing");
    q = p;
    q.M = 2;
    double bad[2] = {1e-3, 1e-4};
    bkt_ok(bk_sim_cost_estimate(&q, taus, NTAU, 1, 0, &c, NULL) == BK_EINVAL, "bad M: BK_EINVAL");
    bkt_ok(bk_sim_cost_estimate(&p, bad, 2, 1, 0, &c, NULL) == BK_EINVAL, "bad times: BK_EINVAL");
    bkt_ok(bk_sim_cost_estimate(&p, taus, NTAU, 0, 0, &c, NULL) == BK_EINVAL,
           "0 realisations: BK_EINVAL");
    bkt_ok(bk_sim_cost_estimate(&p, taus, NTAU, 1, -1, &c, NULL) == BK_EINVAL,
           "negative budget: BK_EINVAL");
    bkt_ok(bk_sim_cost_estimate(NULL, taus, NTAU, 1, 0, &c, NULL) == BK_EINVAL,
           "NULL: BK_EINVAL");
}

/* the two integrators on a free rod with random modes: the same phi, Phi
 * and width within a few tol (their step sequences differ) */
static void test_methods_agree(void)
{
    bk_sim_params p = bkt_sim_free_beta2(60.0, 120, 0.2, 11);
    p.tol = 1e-7;
    double tau[3] = {1e-2, 1.0, 10.0};
    enum bk_sim_scalar ks[3] = {BK_SIM_PHI_MEAN, BK_SIM_PHI_INT_MID, BK_SIM_WIDTH};
    double v[2][3][3];
    for (int k = 0; k < 2; k++) {
        p.method = k ? BK_SIM_ARK : BK_SIM_EXTRAPOLATION;
        bk_error e;
        bk_sim *s = bk_sim_alloc(&p, &e);
        bkt_ok(s && bk_sim_run(s, tau, 3, 2, &e) == BK_OK, "free rod, %s (%s)",
               method_name(p.method), e.msg);
        for (int i = 0; i < 3; i++)
            for (int q = 0; q < 3; q++) {
                bk_value x = {NAN, 0};
                BKT_OK(bk_sim_scalar(s, (size_t)i, ks[q], &x, NULL));
                v[k][i][q] = x.val;
            }
        bk_sim_free(s);
    }
    for (int i = 0; i < 3; i++)
        for (int q = 0; q < 3; q++) {
            double d = fabs(v[1][i][q] / v[0][i][q] - 1.0);
            bkt_ok(d < 100.0 * p.tol, "free rod tau=%g %s: ARK and extrapolation agree (%.2e)",
                   tau[i], bk_sim_scalar_name(ks[q]), d);
        }
}

/* The step controller's retries (sim_step.c, retry_step) where the
 * explicit part's stability limits ARK5's step: hinged flat N = 8, M =
 * 512, tol 5.6e-6, tau to 1e-2 (bench_simulate's peer row).  Shrinking
 * every retry with the full order took 95 steps and 65 rejections (0.68
 * per step); with the order the retries show, 85 and 36 (0.42).  The step
 * sequence is deterministic. */
static void test_retries(void)
{
    if (BKT_SANITIZED)
        return; /* 14 ms here, seconds under the sanitizers; nothing memory-specific */
    bk_sim_params p = bkt_sim_hinged(8, 512, 1e-6, 5.6e-6);
    p.method = BK_SIM_ARK5;
    const double tau[5] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
    bk_error e;
    bk_sim *s = bk_sim_alloc(&p, &e);
    bkt_ok(s && bk_sim_run(s, tau, 5, 1, &e) == BK_OK, "ARK5, M = 512 (%s)", e.msg);
    bk_sim_stats ss;
    bk_sim_stats_get(s, &ss);
    bk_sim_free(s);
    bkt_ok((double)ss.rejected < 0.55 * (double)ss.steps,
           "ARK5 at its stability limit: %zu rejections in %zu steps, fewer than 0.55 per step",
           ss.rejected, ss.steps);
}

/* ARK's first step from the state's and the tension's rates (sim_ark.c,
 * bkp_sim_ark_first_step): hinged flat N = 8, eps0 = 1e-6, tol 1e-8, tau
 * to 1e-2.  The grid's rule, 1e-3 ds^4, started at 6e-11 (M = 64) and
 * 3.7e-12 (M = 128) and took 5 and 9 attempts of growth (177 attempts at
 * M = 128); from the rates the first step is about 4.6e-8 on both grids,
 * the run's smallest, and both take 169 + 2 attempts: the count is the
 * accuracy's, not the grid's. */
static void test_first_step(void)
{
    const double tau[5] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
    size_t att[2];
    for (int k = 0; k < 2; k++) {
        bk_sim_params p = bkt_sim_hinged(8, k ? 128 : 64, 1e-6, 1e-8);
        p.method = BK_SIM_ARK;
        bk_error e;
        bk_sim *s = bk_sim_alloc(&p, &e);
        bkt_ok(s && bk_sim_run(s, tau, 5, 1, &e) == BK_OK, "first step, M = %zu (%s)", p.M,
               e.msg);
        bk_sim_stats ss;
        bk_sim_stats_get(s, &ss);
        bk_sim_free(s);
        double rule = 1e-3 * pow(ss.ds, 4.0);
        att[k] = ss.steps + ss.rejected;
        bkt_ok(ss.h_min > 1e-8 && ss.h_min > 100.0 * rule,
               "M = %zu: the smallest step %.3g, from the rates (the grid's rule: %.3g)", p.M,
               ss.h_min, rule);
        bkt_ok(att[k] <= 174, "M = %zu: %zu attempts, at most 174 (the rule took 177 at 128)",
               p.M, att[k]);
    }
    bkt_ok(att[0] + 2 >= att[1] && att[1] + 2 >= att[0],
           "the attempts are the accuracy's: %zu at M = 64, %zu at 128", att[0], att[1]);
}

int main(void)
{
    bk_library_init();
    for (int i = 0; i < NTAU; i++)
        taus[i] = pow(10.0, -6.0 + 0.5 * i);
    test_statuses();
    test_fixed_step_fails();
    test_reproducible();
    test_conservation();
    test_tilt();
    test_cancel();
    test_cost();
    printf("exactness against bk_confined (ARK, eps0 = 1e-8, tol 1e-10), max relative error "
           "of phi over tau = 1e-6 .. 1 in quarter decades (steps):\n"
           "  | N | M0 | 2 M0 | 4 M0 | ds orders | limit (M0, 2 M0) | limit (2 M0, 4 M0) |\n");
    test_exactness(8, BKT_SANITIZED ? 64 : 256, BK_SIM_ARK);
    if (!BKT_SANITIZED)
        test_exactness(32, 256, BK_SIM_ARK);
    test_exactness(8, BKT_SANITIZED ? 64 : 256, BK_SIM_ARK5);
    test_eps0();
    test_tol(BK_SIM_EXTRAPOLATION);
    test_tol(BK_SIM_ARK);
    test_tol(BK_SIM_ARK5);
    test_time_order(BK_SIM_EXTRAPOLATION);
    test_time_order(BK_SIM_ARK);
    test_time_order(BK_SIM_ARK5);
    test_methods_agree();
    test_retries();
    test_first_step();
    return bkt_done("test_sim");
}
