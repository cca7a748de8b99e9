/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_physics.c — the physics a real filament puts in (issue 10), against
 * independent numbers: tests/ref/physics_*.tsv (mpmath, 50 digits, made by
 * tests/ref/make_physics_refs.py) and closed forms.
 *
 *   thermal amplitude   the stored length of the equipartition spectrum summed
 *                       over hinged modes, 3D and 2D, against L^2/(6 lp) and
 *                       L^2 kB T/(12 kappa) and their partial sums;
 *   friction            slender-body zeta_perp, zeta_par, zeta_hat against the
 *                       tables, and the orientation-averaged diffusion against
 *                       the published D_t of Tirado et al. (1984);
 *   free-free modes     k_n L, n = 1..20, to 2 ulp;
 *   actin               the slowest free-rod relaxation time of a 10 um filament,
 *                       zeta_perp L^4 / (kappa (4.7300)^4), from the units;
 *   solver              tau_f = null when lambda > L at every tau (the clamp),
 *                       the type I saturation of delta R, the zeta_hat scaling,
 *                       and the new observables (release, spectrum, w^2, energy,
 *                       dissipation) against independent evaluations. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_integration.h>

#include "bk_test.h"
#include "buckle/adiabatic.h"
#include "buckle/similarity.h"
#include "buckle/units.h"

#define PI 3.14159265358979323846

static double relerr(double a, double b)
{
    return fabs(a - b) / fmax(fabs(b), DBL_MIN);
}

/* ---- thermal amplitude ---------------------------------------------------- */
static void test_thermal_stored_length(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "physics_stored_length.tsv");
    double worst = 0.0;
    int n = 0;
    for (int r = 0; r < t.nrow; r++) {
        int dims = (int)BKT_AT(t, r, 0);
        double L = BKT_AT(t, r, 1), N = BKT_AT(t, r, 2), want = BKT_AT(t, r, 4);
        bk_eps0 sp = bk_eps0_thermal_dims(1.0, dims); /* lp = 1 */
        sp.modes = BK_EPS0_DISCRETE;                  /* hinged q_n = n pi/L */
        if (N > 0)
            sp.qmax = (N + 0.5) * PI / L;
        double got;
        int fin;
        enum bk_status st = bk_eps0_stored_length(&sp, L, &got, &fin, NULL);
        double e = relerr(got, want);
        bkt_ok(st == BK_OK && fin && e <= 1e-14,
               "thermal %dD, L = %g, N = %g: sum eps0_n = %.17g (ref %.17g, rel %.1e)", dims, L,
               N, got, want, e);
        worst = fmax(worst, e);
        n++;
    }
    bkt_ok(n == 56, "thermal stored length: %d rows checked (56 expected), worst %.1e", n, worst);
    /* the closed forms: <L - R> = L^2/(6 lp) in 3D, L^2/(12 lp) in 2D (lp = kappa/(kB T)) */
    for (int dims = 2; dims <= 3; dims++) {
        bk_eps0 sp = bk_eps0_thermal_dims(2.5e-6, dims);
        sp.modes = BK_EPS0_DISCRETE;
        double L = 1e-6, e;
        int fin;
        BKT_OK(bk_eps0_stored_length(&sp, L, &e, &fin, NULL));
        double want = L / ((dims == 3 ? 6.0 : 12.0) * 2.5e-6);
        bkt_ok(relerr(e, want) <= 1e-14, "%dD: <L - R>/L = L/(%d lp) = %.17g (got %.17g)", dims,
               dims == 3 ? 6 : 12, want, e);
    }
    free(t.v);
}

/* ---- friction --------------------------------------------------------------- */
static void test_friction(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "physics_friction.tsv");
    int n = 0;
    for (int r = 0; r < t.nrow; r++) {
        double p = BKT_AT(t, r, 0), d = 1e-8, zp, zl;
        enum bk_status st = bk_slender_body_friction(p * d, d, 1e-3, &zp, &zl, NULL);
        double ep = relerr(zp, BKT_AT(t, r, 4)), el = relerr(zl, BKT_AT(t, r, 5));
        double eh = relerr(zl / zp, BKT_AT(t, r, 6));
        bkt_ok(st == BK_OK && ep <= 1e-14 && el <= 1e-14 && eh <= 1e-14,
               "L/d = %g: zeta_perp %.10g, zeta_par %.10g, zeta_hat %.10g (rel %.1e %.1e %.1e)",
               p, zp, zl, zl / zp, ep, el, eh);
        n++;
    }
    bkt_ok(n == 5, "friction: %d aspect ratios (5 expected)", n);
    free(t.v);
    /* the orientation average (1/zeta_par + 2/zeta_perp)/3 against the
     * published, separately fitted D_t = kB T (ln p + nu)/(3 pi eta L) */
    bkt_table D = bkt_read_table(BK_REF_DIR, "physics_diffusion.tsv");
    n = 0;
    for (int r = 0; r < D.nrow; r++) {
        double p = BKT_AT(D, r, 0), L = 10e-6, zp, zl;
        BKT_OK(bk_slender_body_friction(L, L / p, 1e-3, &zp, &zl, NULL));
        double Dsum = BK_BOLTZMANN * 293.0 * (1.0 / zl + 2.0 / zp) / (3.0 * L);
        double nu = 0.312 + 0.565 / p - 0.100 / (p * p);
        double Dt = BK_BOLTZMANN * 293.0 * (log(p) + nu) / (3.0 * PI * 1e-3 * L);
        bkt_ok(relerr(Dsum, BKT_AT(D, r, 1)) <= 1e-13 && fabs(Dsum / Dt - 1.0) <= 3e-3,
               "L/d = %g: D from zeta_perp, zeta_par = %.6g m^2/s, published D_t %.6g (%.2g)", p,
               Dsum, Dt, Dsum / Dt - 1.0);
        n++;
    }
    bkt_ok(n == 5, "diffusion: %d aspect ratios (5 expected)", n);
    free(D.v);
    /* the units pick the slender-body friction from the diameter; a given
     * zeta_perp or zeta_hat wins; no diameter: 4 pi eta, flagged */
    bk_rod rod = {.L = 10e-6, .lp = 17e-6, .d = 7e-9};
    bk_solvent sol = {.eta = 1e-3, .T = 293.0};
    bk_units u;
    double zp, zl;
    BKT_OK(bk_slender_body_friction(10e-6, 7e-9, 1e-3, &zp, &zl, NULL));
    bkt_ok(bk_units_init(&u, &rod, &sol, NULL) == BK_OK &&
               u.friction == BK_FRICTION_SLENDER_BODY && u.zeta_perp == zp &&
               u.zeta_par == zl / zp * zp && fabs(u.zeta_hat - 0.57405968221364182) < 1e-15,
           "actin: slender-body zeta_perp = %.6g Pa s, zeta_hat = %.6f", u.zeta_perp, u.zeta_hat);
    sol.zeta_hat = 0.5;
    bkt_ok(bk_units_init(&u, &rod, &sol, NULL) == BK_OK && u.zeta_hat == 0.5 && u.zeta_perp == zp,
           "a given zeta_hat wins");
    rod.d = 0.0;
    sol.zeta_hat = 0.0;
    bkt_ok(bk_units_init(&u, &rod, &sol, NULL) == BK_OK &&
               u.friction == BK_FRICTION_FREE_DRAINING &&
               relerr(u.zeta_perp, 4.0 * PI * 1e-3) <= 2 * DBL_EPSILON && u.zeta_hat == 0.5,
           "no diameter: the free-draining 4 pi eta, zeta_hat = 1/2");
    bk_error err;
    bkt_ok(bk_slender_body_friction(1e-6, 2e-7, 1e-3, NULL, NULL, &err) == BK_EINVAL &&
               strcmp(err.param, "d") == 0,
           "L/d = 5 is no slender rod: BK_EINVAL naming d");
}

/* ---- free-free modes ------------------------------------------------------- */
static void test_free_modes(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "physics_freefree.tsv");
    double worst = 0.0;
    int n = 0;
    for (int r = 0; r < t.nrow; r++) {
        double k = BKT_AT(t, r, 0), want = BKT_AT(t, r, 1), got = bk_free_mode_x(k);
        double e = relerr(got, want);
        worst = fmax(worst, e);
        bkt_ok(e <= 2 * DBL_EPSILON, "k_%g L = %.17g (ref %.17g, %.1e)", k, got, want, e);
        n++;
    }
    bkt_ok(n == 20, "free-free eigenvalues: %d checked (20 expected), worst %.1e <= 1e-12", n,
           worst);
    bkt_ok(bk_free_mode_x(0.0) == 0.0 && bk_free_mode_x(-3.0) == 0.0 &&
               bk_free_mode_x(NAN) == 0.0,
           "no mode below n = 1");
    free(t.v);
}

/* ---- actin: the slowest free-rod relaxation time ---------------------------- */
static void test_actin_time(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "physics_actin.tsv");
    double want = t.nrow >= 8 ? BKT_AT(t, 7, 1) : 0.0; /* id 8: tau1_amplitude */
    bk_rod rod = {.L = 10e-6, .lp = 17e-6, .d = 7e-9};
    bk_solvent sol = {.eta = 1e-3, .T = 293.0};
    bk_units u;
    BKT_OK(bk_units_init(&u, &rod, &sol, NULL));
    double x1 = bk_free_mode_x(1.0);
    /* tau_1 = zeta_perp L^4/(kappa (k_1 L)^4): one reduced time L^4/x1^4 in seconds */
    double t1 = bk_units_seconds(&u, pow(rod.L / x1, 4.0) * 1.0);
    bkt_ok(relerr(t1, want) <= 1e-13,
           "actin 10 um: slowest free-free mode relaxes in %.6g s (ref %.6g s; 4 pi eta would "
           "give %.4g s)",
           t1, want, t.nrow >= 11 ? BKT_AT(t, 10, 1) : 0.0);
    free(t.v);
}

/* ---- the solver ------------------------------------------------------------ */
static void test_tau_f_clamp(void)
{
    /* lambda > L at every tau: the secant used to walk to tau = 1e-300 and
     * return the clamp as a root */
    bk_eps0 sp = bk_eps0_power(3.5, 100.0);
    sp.qmin = PI;
    bk_value tf = {0.0, 0.0};
    bk_error err;
    enum bk_status st = bk_adiabatic_tau_f(&sp, 1.0, 1e-10, &tf, &err);
    bkt_ok(st == BK_ENOSOL && strstr(err.msg, "no crossover") != NULL,
           "beta = 3.5, Lambda = 100, qmin = pi, L = 1: no tau_f (%d: %s; got %g)", st, err.msg,
           tf.val);
    /* a regular case still finds its root */
    sp = bk_eps0_power(3.5, 0.1);
    sp.qmin = PI;
    st = bk_adiabatic_tau_f(&sp, 1.0, 1e-10, &tf, &err);
    bk_value lam;
    BKT_OK(bk_adiabatic_lambda(&sp, 1.0, tf.val, 1e-10, &lam, NULL, &err));
    bkt_ok(st == BK_OK && tf.val > 1e-290 && fabs(lam.val - 1.0) < 1e-9,
           "beta = 3.5, Lambda = 0.1: tau_f = %g with lambda(tau_f) = %.12g L (%d)", tf.val,
           lam.val, st);
}

/* delta R for type I saturates at eps0 L after tau_f: exponent 0 */
static void test_type1_saturation(void)
{
    bk_eps0 sp = bk_eps0_power(0.0, 1e-5);
    sp.qmax = 1000.0;
    double L = 100.0, eps0 = 0.0;
    int fin;
    BKT_OK(bk_eps0_stored_length(&sp, L, &eps0, &fin, NULL));
    bk_adiabatic *a = bk_adiabatic_alloc();
    double prev = 0.0, ptau = 0.0, slope = 1.0, frac = 0.0;
    int ok = 1;
    for (double tau = 10.0; tau <= 1e6 * 1.0001; tau *= 10.0) {
        bk_error err;
        bk_adiabatic_result r;
        if (bk_adiabatic_solve(a, &sp, L, tau, 1e-10, &err) != BK_OK ||
            bk_adiabatic_get(a, &r, &err) != BK_OK) {
            ok = 0;
            break;
        }
        if (prev > 0.0)
            slope = log(r.delta_R.val / prev) / log(tau / ptau);
        prev = r.delta_R.val;
        ptau = tau;
        frac = r.delta_R.val / (eps0 * L);
    }
    bk_exponents ex;
    BKT_OK(bk_similarity_exponents(0.0, &ex, NULL));
    bkt_ok(ok && frac > 0.9999 && frac < 1.0 && fabs(slope - ex.end_to_end_long) < 1e-4,
           "type I: delta R -> eps0 L (%.6f of it at tau = 1e6), local exponent %.2g = "
           "/exponents' end_to_end_long %g",
           frac, slope, ex.end_to_end_long);
    bk_adiabatic_free(a);
}

/* Phi'' = zeta I: the rod of length L at zeta is the rod of length
 * L sqrt(zeta'/zeta) at zeta' with s scaled alike (continuum) */
static void test_zeta_scaling(void)
{
    bk_eps0 s1 = bk_eps0_thermal(1.0), s2 = s1;
    s1.zeta_hat = 0.5;
    s2.zeta_hat = 0.3;
    double L1 = 7.0, L2 = L1 * sqrt(0.5 / 0.3), tau = 0.37;
    bk_adiabatic *a = bk_adiabatic_alloc(), *b = bk_adiabatic_alloc();
    bk_adiabatic_result r1, r2;
    bk_error err;
    int ok = bk_adiabatic_solve(a, &s1, L1, tau, 1e-12, &err) == BK_OK &&
             bk_adiabatic_solve(b, &s2, L2, tau, 1e-12, &err) == BK_OK &&
             bk_adiabatic_get(a, &r1, &err) == BK_OK && bk_adiabatic_get(b, &r2, &err) == BK_OK;
    bkt_ok(
        ok && relerr(r2.phi_mid.val, r1.phi_mid.val) < 1e-10 &&
            relerr(r2.lambda.val, r1.lambda.val * sqrt(0.5 / 0.3)) < 1e-12 &&
            relerr(r2.delta_R.val * 0.3 / sqrt(0.3), r1.delta_R.val * 0.5 / sqrt(0.5)) < 1e-10,
        "zeta_hat 0.3 vs 0.5: phi_mid %.12g = %.12g, lambda ~ zeta^-1/2, delta R zeta^1/2 fixed",
        r2.phi_mid.val, r1.phi_mid.val);
    bk_value t1, t2;
    ok = bk_adiabatic_tau_f(&s1, 1.0, 1e-12, &t1, &err) == BK_OK &&
         bk_adiabatic_tau_f(&s2, 1.0, 1e-12, &t2, &err) == BK_OK;
    bkt_ok(ok && relerr(t2.val, t1.val * pow(0.3 / 0.5, 4.0)) < 1e-12,
           "tau_f ~ zeta^4 for beta = 2 (Eq. lambda-2): %.10g", t2.val / t1.val);
    bk_adiabatic_free(a);
    bk_adiabatic_free(b);
}

/* ---- the new observables ------------------------------------------------------ */

typedef struct {
    double Phi, tau, Lambda, beta;
    int k; /* moment: int q^(2k) eps0 A dq */
} mom_t;

static double mom_f(double q, void *p)
{
    const mom_t *m = p;
    double lA = 2.0 * q * q * (m->Phi - q * q * m->tau);
    return pow(q, 2.0 * m->k - m->beta) * pow(m->Lambda, 1.0 - m->beta) * exp(lA);
}

/* int_0^inf q^(2k) eps0 e^(2 q^2 (Phi - q^2 tau)) dq by GSL QAGIU: no moment series */
static double moment(double Phi, double tau, double Lambda, double beta, int k)
{
    mom_t m = {Phi, tau, Lambda, beta, k};
    gsl_function f = {mom_f, &m};
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    double r = 0.0, e;
    gsl_integration_qagiu(&f, 0.0, 0.0, 1e-13, 1000, w, &r, &e);
    gsl_integration_workspace_free(w);
    return r;
}

static void test_observables_bulk(void)
{
    /* a long rod: mid-rod values are the bulk's; release 0 there, I(0, tau) at
     * the end; the bending energy per length tends to int q^2 eps dq */
    double beta = 2.0, Lambda = 3.0, tau = 0.2, L = 400.0;
    bk_eps0 sp = bk_eps0_power(beta, Lambda);
    bk_adiabatic *a = bk_adiabatic_alloc();
    bk_error err;
    bk_adiabatic_result r;
    bkt_ok(bk_adiabatic_solve(a, &sp, L, tau, 1e-10, &err) == BK_OK &&
               bk_adiabatic_get(a, &r, &err) == BK_OK,
           "bulk rod solved: %s", err.msg);
    double s[3] = {0.0, 0.5 * L, L}, d[3], de[3];
    bkt_ok(bk_adiabatic_release(a, s, 3, d, de, &err) == BK_OK, "release: %s", err.msg);
    double I0 = moment(0.0, tau, Lambda, beta, 0) - 0.0; /* int eps0 A at Phi = 0 ... */
    /* ... minus int eps0: I(0, tau) = int eps0 (e^(-2 q^4 tau) - 1), by the closed form
     * Lambda^(1-beta) tau^((beta-1)/4) 2^((beta-1)/4) Gamma((1-beta)/4)/4 */
    double c0 = pow(Lambda, 1.0 - beta) * pow(2.0 * tau, 0.25 * (beta - 1.0)) *
                tgamma(0.25 * (1.0 - beta)) / 4.0;
    (void)I0;
    bkt_ok(relerr(d[0], c0) < 1e-12 && relerr(d[2], c0) < 1e-12,
           "release at the free ends = I(0, tau) = %.15g (got %.15g)", c0, d[0]);
    bkt_ok(fabs(d[1]) < 1e-12 * fabs(c0), "release in the confined bulk = 0 (%.2g)", d[1]);
    bk_adiabatic_energetics en;
    bkt_ok(bk_adiabatic_energetics_get(a, &en, &err) == BK_OK, "energetics: %s", err.msg);
    double eb = moment(r.Phi_bulk.val, tau, Lambda, beta, 1);
    /* E = L e_b(Phi_b) + end corrections O(lambda): compare per length away from them */
    double perlen = en.energy.val / L;
    bkt_ok(relerr(perlen, eb) < 5.0 * r.lambda.val / L,
           "bending energy per length %.10g -> int q^2 eps dq = %.10g in the bulk (lambda/L = "
           "%.2g)",
           perlen, eb, r.lambda.val / L);
    /* the local spectrum at mid-rod is eps0 A(Phi_b) */
    double q[2] = {0.3, 2.0}, e[2];
    bkt_ok(bk_adiabatic_spectrum(a, 0.5 * L, q, 2, e, NULL, &err) == BK_OK, "spectrum: %s",
           err.msg);
    for (int i = 0; i < 2; i++) {
        double want = pow(Lambda, 1.0 - beta) * pow(q[i], -beta) *
                      exp(2.0 * q[i] * q[i] * (r.Phi_mid.val - q[i] * q[i] * tau));
        bkt_ok(relerr(e[i], want) < 1e-12, "eps(q = %g, tau) at L/2 = %.12g (%.12g)", q[i], e[i],
               want);
    }
    bk_adiabatic_free(a);
}

/* the dissipation rate is -dE/dtau: against a centred difference of the
 * energy from three solves; and it is > 0 (a free rod only loses energy) */
static void test_dissipation(void)
{
    struct {
        double beta, Lambda, qmin, qmax, L, tau;
        enum bk_eps0_modes modes;
    } rows[] = {
        {.beta = 2.0, .Lambda = 1.0, .L = 10.0, .tau = 1.0},
        {.beta = 2.0, .Lambda = 1.0, .L = 3.0, .tau = 0.05},
        {.beta = 1.5, .Lambda = 2.0, .qmin = 0.5, .qmax = 30.0, .L = 5.0, .tau = 0.01},
        {.beta = 0.0, .Lambda = 1e-2, .qmax = 50.0, .L = 20.0, .tau = 1e-3},
        {.beta = 2.0, .Lambda = 1.0, .L = 4.0, .tau = 2.0, .modes = BK_EPS0_FREE},
    };
    bk_adiabatic *a = bk_adiabatic_alloc();
    int n = 0;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        bk_eps0 sp = bk_eps0_power(rows[i].beta, rows[i].Lambda);
        sp.qmin = rows[i].qmin;
        sp.qmax = rows[i].qmax;
        sp.modes = rows[i].modes;
        double tau = rows[i].tau, h, E[2];
        bk_adiabatic_energetics en, ep;
        bk_error err;
        int ok = 1;
        for (int j = 0; j < 2 && ok; j++) {
            double tj = tau * exp(j ? 1e-3 : -1e-3);
            ok = bk_adiabatic_solve(a, &sp, rows[i].L, tj, 1e-10, &err) == BK_OK &&
                 bk_adiabatic_energetics_get(a, &ep, &err) == BK_OK;
            E[j] = ep.energy.val;
        }
        h = tau * (exp(1e-3) - exp(-1e-3));
        ok = ok && bk_adiabatic_solve(a, &sp, rows[i].L, tau, 1e-10, &err) == BK_OK &&
             bk_adiabatic_energetics_get(a, &en, &err) == BK_OK;
        double fd = -(E[1] - E[0]) / h;
        bkt_ok(ok && en.dissipation.val > 0.0 && relerr(en.dissipation.val, fd) < 1e-5,
               "row %zu: dissipation %.10g > 0 = -dE/dtau by differences %.10g (%s)", i,
               en.dissipation.val, fd, ok ? "" : err.msg);
        bkt_ok(ok && en.energy.err <= 1e-10 * en.energy.val &&
                   en.dissipation.err <= 1e-10 * en.dissipation.val,
               "row %zu: error estimates %.1e, %.1e within tol", i, en.energy.err / en.energy.val,
               en.dissipation.err / en.dissipation.val);
        n += ok;
    }
    bkt_ok(n == 5, "dissipation: %d of 5 rows solved", n);
    bk_adiabatic_free(a);
}

/* w^2 against the same sum done here directly: an adaptive integral over s
 * (GSL QAG) of the mode sum at the solver's Phi(s), every mode to n = 4000 */
typedef struct {
    bk_adiabatic *a;
    double L, Lambda, tau;
} w2_ctx;

static double w2_f(double s, void *p)
{
    const w2_ctx *c = p;
    double Phi;
    BKT_OK(bk_adiabatic_profile(c->a, &s, 1, &Phi, NULL, NULL, NULL, NULL));
    double sum = 0.0;
    for (int n = 4000; n >= 1; n--) {
        double k = bk_free_mode_x(n) / c->L, k2 = k * k;
        sum += 2.0 * (PI / c->L) / (c->Lambda * k2 * k2) * exp(2.0 * k2 * (Phi - k2 * c->tau));
    }
    return sum / c->L;
}

static void test_w2(void)
{
    double L = 2.0, Lambda = 5.0;
    double taus[3] = {1e-6, 1e-3, 0.05};
    bk_eps0 sp = bk_eps0_power(2.0, Lambda);
    bk_adiabatic *a = bk_adiabatic_alloc();
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
    double prev = INFINITY;
    for (int i = 0; i < 3; i++) {
        bk_error err;
        bk_adiabatic_energetics en;
        int ok = bk_adiabatic_solve(a, &sp, L, taus[i], 1e-10, &err) == BK_OK &&
                 bk_adiabatic_energetics_get(a, &en, &err) == BK_OK;
        w2_ctx c = {a, L, Lambda, taus[i]};
        gsl_function f = {w2_f, &c};
        double ref = 0.0, e;
        gsl_integration_qag(&f, 0.0, L, 0.0, 1e-12, 200, GSL_INTEG_GAUSS21, w, &ref, &e);
        /* the modes above n = 4000 add < sum_n>4000 2 (pi/L)(L/pi)^4/(Lambda n^4) e^(2 alpha) */
        bkt_ok(ok && relerr(en.w2.val, ref) < 1e-9 && en.w2.err <= 1e-10 * en.w2.val,
               "w^2 at tau = %g: %.15g = direct sum over modes and s %.15g (est %.1e) %s",
               taus[i], en.w2.val, ref, en.w2.err / en.w2.val, ok ? "" : err.msg);
        bkt_ok(ok && en.w2.val < prev, "w^2 decreases with tau (%.6g)", en.w2.val);
        prev = en.w2.val;
    }
    gsl_integration_workspace_free(w);
    bk_adiabatic_free(a);
}

int main(void)
{
    bk_library_init();
    test_thermal_stored_length();
    test_friction();
    test_free_modes();
    test_actin_time();
    test_tau_f_clamp();
    test_type1_saturation();
    test_zeta_scaling();
    test_observables_bulk();
    test_dissipation();
    test_w2();
    return bkt_done("test_physics");
}
