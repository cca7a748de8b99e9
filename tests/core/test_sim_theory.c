/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_sim_theory.c — bk_sim_theory_get (buckle/sim.h, sim_theory.c): the
 * theory's prediction carried next to every simulated scalar.
 *
 *  - hinged rod, deterministic flat N = 8 modes, eps0 = 1e-8, L = 2 (so the
 *    rescaling from the confined solver's l = 1 is tested): the predicted
 *    phi, Phi are bk_confined's, the simulation meets them to its grid error
 *    (O(ds^2): 1.56e-4 at M/L = 256 for N = 8, docs/SIMULATION.md; the bound
 *    asked is 4 x that), width and delta_R are 0, stored = eps0;
 *  - free rod, beta = 2 with a lower cutoff, an ensemble of 24: the
 *    adiabatic solver's phi_mid, Phi_mid, width, delta_R and stored length
 *    within sqrt((3 sem)^2 + (eps th)^2 + err_th^2) of the simulation
 *    (eps = dropped, the theory's leading-order error), and z is exactly
 *    (sim - th)/sqrt(sem^2 + err^2 + ...);
 *  - hinged rod with eps0(q): the discrete bulk root;
 *  - no prediction for a contour, for free ends with mode spectra, for w2,
 *    each with a reason. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bk_test.h"
#include "bkt_sim_rods.h"
#include "buckle/confined.h"
#include "buckle/sim.h"

static bk_sim *run(const bk_sim_params *p, const double *tau, size_t n, size_t R)
{
    bk_error e;
    bk_sim *s = bk_sim_alloc(p, &e);
    bkt_ok(s != NULL, "alloc (%s)", s ? "" : e.msg);
    if (s && bk_sim_run(s, tau, n, R, &e) != BK_OK) {
        bkt_ok(0, "run (%s)", e.msg);
        bk_sim_free(s);
        return NULL;
    }
    return s;
}

static void hinged_modes(void)
{
    static const double tau[3] = {1e-5, 1e-3, 1e-1}; /* for L = 2: x 16 in the l = 1 units */
    bk_sim_params p = bk_sim_params_default();
    p.ends = BK_SIM_HINGED;
    p.L = 2.0;
    p.M = 512;
    p.eps0 = 1e-8;
    p.tol = 1e-9;
    bk_sim *s = run(&p, tau, 3, 1);
    if (s == NULL)
        return;
    bk_spectrum sp = {BK_SPECTRUM_FLAT, 8, 0, 0, 0};
    bk_confined *c = bk_confined_alloc(&sp, NULL);
    for (size_t i = 0; i < 3; i++) {
        bk_sim_theory th;
        bk_error e;
        enum bk_status st = bk_sim_theory_get(s, &p, tau, i, 1e-12, &th, &e);
        bkt_ok(st == BK_OK && strcmp(th.solver, "confined") == 0, "hinged tau=%g: confined (%s)",
               tau[i], st ? e.msg : th.why);
        bk_confined_point pt;
        bkt_ok(bk_confined_solve(c, tau[i] / 16.0, 1e-13, &pt, NULL) == BK_OK,
               "confined solves at tau'=%g", tau[i] / 16.0);
        const bk_sim_versus *v = &th.scalar[BK_SIM_PHI_MEAN];
        bkt_ok(v->available && fabs(v->theory.val - pt.phi.val / 4.0) <= 1e-12 * pt.phi.val,
               "hinged tau=%g: theory phi %.15g = confined phi'/L^2 %.15g", tau[i], v->theory.val,
               pt.phi.val / 4.0);
        bkt_ok(fabs(v->rel) <= 4 * 1.56e-4, "hinged tau=%g: phi_mean rel %.3g <= 6.2e-4", tau[i],
               v->rel);
        v = &th.scalar[BK_SIM_PHI_INT_MID];
        bkt_ok(fabs(v->theory.val - pt.Phi.val * 4.0) <= 1e-12 * pt.Phi.val &&
                   fabs(v->rel) <= 4 * 1.56e-4,
               "hinged tau=%g: Phi_mid theory %.10g = Phi' L^2, rel %.3g", tau[i], v->theory.val,
               v->rel);
        bkt_ok(th.scalar[BK_SIM_WIDTH].available && th.scalar[BK_SIM_WIDTH].theory.val == 0.0 &&
                   th.scalar[BK_SIM_DELTA_R].theory.val == 0.0,
               "hinged: width and delta_R predicted 0");
        v = &th.scalar[BK_SIM_STORED];
        bkt_ok(v->theory.val == 1e-8 && fabs(v->rel) < 1e-3, "hinged: stored %.6g vs eps0",
               v->sim.val);
        bkt_ok(!th.scalar[BK_SIM_DELTA_RG].available && th.scalar[BK_SIM_DELTA_RG].why &&
                   !th.scalar[BK_SIM_W2].available && th.scalar[BK_SIM_W2].why,
               "hinged: no delta_RG, no w2, each with a reason");
        bkt_ok(th.dropped == 1e-8, "hinged: dropped = eps0");
        printf("hinged L=2 tau=%-6g phi sim %.10g theory %.10g rel %+.2e\n", tau[i],
               th.scalar[BK_SIM_PHI_MEAN].sim.val, th.scalar[BK_SIM_PHI_MEAN].theory.val,
               th.scalar[BK_SIM_PHI_MEAN].rel);
    }
    bk_confined_free(c);
    bk_sim_free(s);
}

static void free_ensemble(void)
{
    static const double tau[2] = {1.0, 10.0};
    static const enum bk_sim_scalar ks[] = {BK_SIM_PHI_MID, BK_SIM_PHI_INT_MID, BK_SIM_WIDTH,
                                            BK_SIM_DELTA_R, BK_SIM_STORED,      BK_SIM_PHI_MEAN};
    bk_sim_params p = bkt_sim_free_beta2(200.0, 400, 0.02, 5);
    bk_sim *s = run(&p, tau, 2, 24);
    if (s == NULL)
        return;
    int compared = 0;
    for (size_t i = 0; i < 2; i++) {
        bk_sim_theory th;
        bk_error e;
        enum bk_status st = bk_sim_theory_get(s, &p, tau, i, 1e-7, &th, &e);
        bkt_ok(st == BK_OK && strcmp(th.solver, "adiabatic") == 0, "free tau=%g: adiabatic (%s)",
               tau[i], st ? e.msg : th.why);
        bkt_ok(th.dropped > 0.015 && th.dropped < 0.025, "free: dropped %.4g ~ 0.02 stored",
               th.dropped);
        for (size_t j = 0; j < sizeof ks / sizeof ks[0]; j++) {
            const bk_sim_versus *v = &th.scalar[ks[j]];
            double d = v->sim.val - v->theory.val;
            double tol = sqrt(9 * v->sim.err * v->sim.err + pow(th.dropped * v->theory.val, 2) +
                              v->theory.err * v->theory.err);
            double z = d / sqrt(v->sim.err * v->sim.err + v->theory.err * v->theory.err);
            printf("free tau=%-3g %-8s sim %.5g ± %.2g theory %.5g ± %.2g z %+.2f rel %+.3f\n",
                   tau[i], bk_sim_scalar_name(ks[j]), v->sim.val, v->sim.err, v->theory.val,
                   v->theory.err, v->z, v->rel);
            bkt_ok(v->available && fabs(d) <= tol, "free tau=%g %s: |%.4g| <= %.3g", tau[i],
                   bk_sim_scalar_name(ks[j]), d, tol);
            bkt_ok(fabs(v->z - z) <= 1e-9 * fabs(z) + 1e-12, "free: z %.6g is (sim-th)/se %.6g",
                   v->z, z);
            compared++;
        }
        bkt_ok(!th.scalar[BK_SIM_W2].available, "free: no w2 prediction");
        bkt_ok(th.scalar[BK_SIM_DELTA_RG].available, "free: delta_RG predicted");
    }
    bkt_ok(compared == 12, "free: %d comparisons", compared);
    bk_sim_free(s);
}

static void hinged_spectrum(void)
{
    static const double tau[1] = {10.0};
    bk_sim_params p = bk_sim_params_default();
    p.ends = BK_SIM_HINGED;
    p.L = 100.0;
    p.M = 200;
    p.init = BK_SIM_INIT_EPS0;
    p.spectrum = bk_eps0_power(2.0, 5000.0);
    p.spectrum.qmin = 0.05;
    p.tol = 1e-5;
    bk_sim *s = run(&p, tau, 1, 16);
    if (s == NULL)
        return;
    bk_sim_theory th;
    bk_error e;
    enum bk_status st = bk_sim_theory_get(s, &p, tau, 0, 1e-8, &th, &e);
    const bk_sim_versus *v = &th.scalar[BK_SIM_PHI_MEAN];
    bkt_ok(st == BK_OK && strcmp(th.solver, "discrete bulk") == 0, "hinged eps0(q): %s (%s)",
           th.solver, th.why);
    double tol = sqrt(9 * v->sim.err * v->sim.err + pow(th.dropped * v->theory.val, 2));
    printf("hinged eps0(q) tau=10 phi sim %.5g ± %.2g theory %.5g z %+.2f\n", v->sim.val,
           v->sim.err, v->theory.val, v->z);
    bkt_ok(v->available && fabs(v->sim.val - v->theory.val) <= tol,
           "hinged eps0(q): phi within %.3g", tol);
    bk_sim_free(s);
}

static void no_theory(void)
{
    static const double tau[1] = {1e-3};
    bk_sim_params p = bk_sim_params_default(); /* free ends, flat modes */
    p.M = 64;
    bk_sim *s = run(&p, tau, 1, 1);
    bk_sim_theory th;
    bk_error e;
    enum bk_status st = bk_sim_theory_get(s, &p, tau, 0, 1e-8, &th, &e);
    bkt_ok(st == BK_OK && strcmp(th.solver, "none") == 0 && th.why[0] != '\0',
           "free ends with modes: none (%s)", th.why);
    int any = 0;
    for (int k = 0; k < BK_SIM_NSCALAR; k++)
        any |= th.scalar[k].available || th.scalar[k].why == NULL || th.scalar[k].z != 0.0;
    bkt_ok(!any, "free ends with modes: no scalar predicted, each with a reason");
    p.M = 32;
    bkt_ok(bk_sim_theory_get(s, &p, tau, 0, 1e-8, &th, &e) == BK_EINVAL,
           "other parameters than the simulation's: BK_EINVAL");
    bkt_ok(bk_sim_theory_get(s, &p, tau, 1, 1e-8, &th, &e) == BK_EINVAL, "bad index: BK_EINVAL");
    bk_sim_free(s);
}

int main(void)
{
    hinged_modes();
    free_ensemble();
    hinged_spectrum();
    no_theory();
    return bkt_done("test_sim_theory");
}
