/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_sim_modes.c — the rod's own modes in buckle/sim.h: the free rod's
 * bending-mode initial state (BK_SIM_BENDING_MODES) and the mode spectrum
 * (BK_SIM_MODES), checked from first principles.
 *
 *  A  thermal free rod (lp = 2, L = 1, two components, M = 256), an ensemble
 *     of 160 at tau = 1e-14 (the initial state):
 *     - equipartition per mode: <eps_n> = d kB T/(2 kappa k_n^2 L) =
 *       1/(lp L k_n^2), k_n from cos(k L) cosh(k L) = 1, for every mode of
 *       the spectrum (n <= M/2), |z| <= 4.5 each and at most 2 of 128 beyond
 *       3 (a Gaussian puts 0.35 there);
 *     - the stored length per length: sum_n eps_n g_n with g_n = int W_n'^2 /
 *       (k_n^2 L) from mpmath (tests/core/ref_free_modes.py; 1 + 6/(k_n L)
 *       beyond n = 8), within 3 se: the free rod's ends store more than the
 *       theory's sum over the same modes, sum eps_n (printed, with z);
 *     - w^2 against the adiabatic solver's (Eq. golubo1, the same modes),
 *       within 3 se;
 *  B  hinged rod, deterministic flat N = 8 modes: the spectrum is eps0/8 on
 *     n <= 8 and 0 beyond, to rounding (the sines are exact on the grid);
 *  C  an unknown free_field is BK_EINVAL;
 *  D  the longitudinal bending terms (BK_SIM_LONG_BENDING) change the
 *     tension by O(eps), as Eq. tension-integral-eq says: the largest
 *     relative change of phi_mean over three times (hinged, flat N = 8,
 *     where eps0 scales out of the leading order) grows by 10 (7 .. 13)
 *     from eps0 = 1e-4 to 1e-3 (measured 1.50 eps0 both); on a free rod
 *     (beta = 2, one realisation; its boundary layer depends on Lambda, so
 *     no exact scaling) the change of phi_mid stays below 10 eps (measured
 *     3.4 eps and 1.0 eps at eps = 1.7e-4 and 1.7e-3). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bk_test.h"
#include "buckle/adiabatic.h"
#include "buckle/sim.h"

/* mpmath, tests/core/ref_free_modes.py: int W_n'^2 du / x_n^2, n = 1 .. 8 */
static const double G_REF[8] = {2.2116028865202338, 1.7661684221146896, 1.5455870197432639,
                                1.4244167402590263, 1.3472470002367466, 1.2938245165732058,
                                1.2546479086819611, 1.2246893314351434};

static void thermal_free(void)
{
    static const double tau[1] = {1e-14};
    const size_t R = 160, M = 256;
    const double lp = 2.0, L = 1.0;
    bk_sim_params p = bk_sim_params_default();
    p.L = L;
    p.M = M;
    p.components = 2;
    p.init = BK_SIM_INIT_EPS0;
    p.spectrum = bk_eps0_thermal(lp);
    p.free_field = BK_SIM_BENDING_MODES;
    p.seed = 5;
    bk_error e;
    bk_sim *s = bk_sim_alloc(&p, &e);
    bkt_ok(s != NULL, "A: alloc (%s)", s ? "" : e.msg);
    if (s == NULL)
        return;
    enum bk_status st = bk_sim_run(s, tau, 1, R, &e);
    bkt_ok(st == BK_OK, "A: run (%s)", st ? e.msg : "");
    size_t nm = bk_sim_modes(s);
    bkt_ok(nm == M / 2, "A: the spectrum holds M/2 = %zu modes (%zu)", M / 2, nm);
    static double mean[4096], sem[4096];
    st = bk_sim_profile(s, 0, BK_SIM_MODES, mean, sem, &e);
    bkt_ok(st == BK_OK, "A: the mode spectrum (%s)", st ? e.msg : "");
    /* equipartition, mode by mode */
    int over3 = 0, over45 = 0;
    double zmax = 0.0;
    for (size_t i = 0; i < nm; i++) {
        double x = bk_free_mode_x((double)(i + 1)), k = x / L;
        double expect = 1.0 / (lp * L * k * k), z = (mean[i] - expect) / sem[i];
        bkt_ok(fabs(bk_sim_mode_k(s, i) - k) <= 1e-15 * k, "A: k_%zu = x_n/L", i + 1);
        over3 += fabs(z) > 3.0;
        over45 += fabs(z) > 4.5;
        zmax = fmax(zmax, fabs(z));
        if (i < 4 || i + 1 == nm)
            printf("A mode %3zu k %8.3f <eps_n> %.5g ± %.2g, equipartition %.5g (z %+.2f)\n",
                   i + 1, k, mean[i], sem[i], expect, z);
    }
    bkt_ok(over45 == 0 && over3 <= 2,
           "A: equipartition in all %zu modes (%d beyond 3 se, %d beyond 4.5; max |z| %.2f)", nm,
           over3, over45, zmax);
    for (size_t i = nm; i < M; i++)
        bkt_ok(mean[i] == 0.0, "A: nothing beyond the spectrum's modes (%zu)", i + 1);
    /* the stored length: the ends' share included */
    double bulk = 0.0, full = 0.0;
    for (size_t n = 1; n + 2 <= M; n++) {
        double x = bk_free_mode_x((double)n),
               eps_n = bk_eps0_eval(&p.spectrum, x / L) * 3.14159265358979323846 / L;
        bulk += eps_n;
        full += eps_n * (n <= 8 ? G_REF[n - 1] : 1.0 + 6.0 / x);
    }
    bk_value sv;
    st = bk_sim_scalar(s, 0, BK_SIM_STORED, &sv, &e);
    printf("A stored %.5g ± %.2g: free modes with their ends %.5g (z %+.2f), the theory's sum "
           "%.5g (z %+.2f)\n",
           sv.val, sv.err, full, (sv.val - full) / sv.err, bulk, (sv.val - bulk) / sv.err);
    bkt_ok(st == BK_OK && fabs(sv.val - full) <= 3.0 * sv.err,
           "A: stored length %.5g within 3 se of sum eps_n g_n = %.5g", sv.val, full);
    bkt_ok(fabs(sv.val - bulk) > 3.0 * sv.err,
           "A: and not the theory's sum %.5g: the ends store more", bulk);
    /* w^2 against the adiabatic solver over the same modes */
    bk_sim_theory th;
    st = bk_sim_theory_get(s, &p, tau, 0, 1e-8, &th, &e);
    const bk_sim_versus *w = &th.scalar[BK_SIM_W2];
    bkt_ok(st == BK_OK && w->available && strcmp(th.solver, "adiabatic (free modes)") == 0,
           "A: a w2 prediction from the adiabatic solver over the free modes (%s, %s)", th.solver,
           w->why ? w->why : "");
    printf("A w2 %.5g ± %.2g theory %.5g (z %+.2f)\n", w->sim.val, w->sim.err, w->theory.val,
           w->z);
    bkt_ok(fabs(w->z) <= 3.0, "A: w2 within 3 se of the theory (z %+.2f)", w->z);
    bk_sim_free(s);
}

static void hinged_exact(void)
{
    static const double tau[1] = {1e-18}; /* the modes change by 2 q^4 tau < 1e-12 */
    bk_sim_params p = bk_sim_params_default();
    p.ends = BK_SIM_HINGED;
    p.M = 128;
    p.eps0 = 1e-4;
    bk_error e;
    bk_sim *s = bk_sim_alloc(&p, &e);
    bkt_ok(s != NULL && bk_sim_run(s, tau, 1, 1, &e) == BK_OK, "B: run (%s)", e.msg);
    if (s == NULL)
        return;
    static double mean[128];
    bkt_ok(bk_sim_profile(s, 0, BK_SIM_MODES, mean, NULL, &e) == BK_OK, "B: spectrum");
    double worst = 0.0, rest = 0.0;
    for (size_t i = 0; i < bk_sim_modes(s); i++) {
        if (i < 8)
            worst = fmax(worst, fabs(mean[i] / (p.eps0 / 8.0) - 1.0));
        else
            rest = fmax(rest, fabs(mean[i]));
    }
    bkt_ok(bk_sim_modes(s) == 127 && worst <= 1e-9 && rest <= 1e-20,
           "B: eps_n = eps0/8 on n <= 8 (rel %.2g), 0 beyond (%.2g), %zu sines", worst, rest,
           bk_sim_modes(s));
    bk_sim_free(s);
}

static void bad_field(void)
{
    bk_sim_params p = bk_sim_params_default();
    p.free_field = (enum bk_sim_free_field)7;
    bk_error e;
    bk_sim *s = bk_sim_alloc(&p, &e);
    bkt_ok(s == NULL && e.status == BK_EINVAL && strcmp(e.param, "free_field") == 0,
           "C: free_field = 7: BK_EINVAL naming it (%s)", e.msg);
    bk_sim_free(s);
}

/* the largest relative change of scalar k over the times when the
 * longitudinal bending terms are added, for parameters p */
static double lbend_change(bk_sim_params p, enum bk_sim_scalar k)
{
    static const double tau[3] = {1e-4, 1e-3, 1e-2};
    double v[2][3], worst = 0.0;
    for (int on = 0; on < 2; on++) {
        p.effects = on ? BK_SIM_LONG_BENDING : 0u;
        bk_error e;
        bk_sim *s = bk_sim_alloc(&p, &e);
        enum bk_status st = s ? bk_sim_run(s, tau, 3, 1, &e) : e.status;
        bkt_ok(st == BK_OK, "D: run (%s)", st ? e.msg : "");
        for (size_t i = 0; i < 3; i++) {
            bk_value x = {NAN, 0};
            if (st == BK_OK && bk_sim_scalar(s, i, k, &x, NULL) != BK_OK)
                x.val = NAN;
            v[on][i] = x.val;
        }
        bk_sim_free(s);
    }
    for (size_t i = 0; i < 3; i++)
        worst = fmax(worst, fabs(v[1][i] - v[0][i]) / fabs(v[0][i]));
    return worst;
}

static void long_bending(void)
{
    bk_sim_params p = bk_sim_params_default();
    p.ends = BK_SIM_HINGED;
    p.M = 128;
    p.tol = 1e-10;
    double d[2];
    for (int i = 0; i < 2; i++) {
        p.eps0 = i ? 1e-3 : 1e-4;
        d[i] = lbend_change(p, BK_SIM_PHI_MEAN);
    }
    printf("D hinged: |dphi/phi| = %.3g (eps 1e-4), %.3g (1e-3): ratio %.2f\n", d[0], d[1],
           d[1] / d[0]);
    bkt_ok(d[1] / d[0] >= 7.0 && d[1] / d[0] <= 13.0 && d[1] <= 1e-2 && d[0] > 0.0,
           "D hinged: the longitudinal bending terms are O(eps) (ratio %.2f, %.3g)", d[1] / d[0],
           d[1]);
    bk_sim_params f = bk_sim_params_default();
    f.L = 40.0;
    f.M = 160;
    f.init = BK_SIM_INIT_EPS0;
    f.tol = 1e-9;
    double st[2];
    for (int i = 0; i < 2; i++) {
        f.spectrum = bk_eps0_power(2.0, i ? 2000.0 : 20000.0); /* eps ~ 1/Lambda */
        f.spectrum.qmin = 0.2;
        d[i] = lbend_change(f, BK_SIM_PHI_MID);
        bk_error e;
        bk_sim *s = bk_sim_alloc(&f, &e);
        static const double t0[1] = {1e-12};
        bk_value x = {0, 0};
        if (s && bk_sim_run(s, t0, 1, 1, &e) == BK_OK)
            (void)!bk_sim_scalar(s, 0, BK_SIM_STORED, &x, NULL);
        st[i] = x.val;
        bk_sim_free(s);
    }
    printf("D free: stored %.3g, %.3g; |dphi_mid/phi_mid| = %.3g, %.3g: ratio %.2f\n", st[0],
           st[1], d[0], d[1], d[1] / d[0]);
    bkt_ok(d[0] > 0.0 && d[0] <= 10.0 * st[0] && d[1] <= 10.0 * st[1],
           "D free: the longitudinal bending terms are O(eps): %.3g <= 10 x %.3g, %.3g <= 10 x "
           "%.3g",
           d[0], st[0], d[1], st[1]);
}

int main(void)
{
    bk_library_init();
    thermal_free();
    hinged_exact();
    bad_field();
    long_bending();
    return bkt_done("test_sim_modes");
}
