/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_adiabatic — median times of the general adiabatic solver (issue 6).
 *
 *   bench_adiabatic [reps]
 *
 * A "whole-rod profile" is one bk_adiabatic_solve (bulk root, midpoint root,
 * the energy quadrature and the two tension quadratures) plus Phi and phi at
 * 201 points of [0, L].  Budget (issue 6): <= 5 ms for beta = 2.  Not a test:
 * quote the medians of one run; exit status 1 if the budget is exceeded. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "buckle/adiabatic.h"
#include "buckle/status.h"
#include "peer.h"

typedef struct {
    const char *name;
    bk_eps0 sp;
    double L, tau;
} bcase;

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 41;
    if (reps < 3)
        reps = 3;
    bk_library_init();
    static double q[6] = {0.1, 0.3, 1.0, 3.0, 10.0, 30.0}, e[6] = {100, 11, 1, 0.11, 0.01, 1e-3};
    bcase cases[] = {
        {"beta=2, L = 3 lambda", bk_eps0_power(2.0, 1.0), 3.0 * 1.41421356, 1.0},
        {"beta=2, L = 30 lambda", bk_eps0_power(2.0, 1.0), 30.0 * 1.41421356, 1.0},
        {"thermal, L = 0.5 lambda", bk_eps0_thermal(1.0), 0.5 * 1.7725, 1.0},
        {"beta=2, qmin = pi/L", bk_eps0_power(2.0, 1.0), 5.0, 1.0},
        {"beta=0, q_N = 100", bk_eps0_power(0.0, 1.0), 2.0, 0.01},
        {"beta=1.5, both cutoffs", bk_eps0_power(1.5, 1.0), 10.0, 0.3},
        {"table, 6 points", bk_eps0_table(q, e, 6), 6.0, 0.5},
        {"beta=2, hinged modes", bk_eps0_power(2.0, 1.0), 5.0, 1.0},
        {"beta=2, free-rod modes", bk_eps0_power(2.0, 1.0), 5.0, 1.0},
    };
    cases[3].sp.qmin = 3.14159265358979 / 5.0;
    cases[4].sp.qmax = 100.0;
    cases[5].sp.qmin = 0.3;
    cases[5].sp.qmax = 30.0;
    cases[7].sp.modes = BK_EPS0_DISCRETE;
    cases[8].sp.modes = BK_EPS0_FREE;
    bk_adiabatic *a = bk_adiabatic_alloc();
    double s[201], Phi[201], phi[201], Pe[201], fe[201];
    double *t = malloc(2 * (size_t)reps * sizeof *t), *to = t + reps;
    double k[41], ek[41], dr[201];
    int over = 0;
    printf("bench_adiabatic: median of %d runs, 201-point whole-rod profile (Phi and phi), "
           "tol 1e-10; +obs: the release on the same points, the 41-point mode spectrum, w^2, "
           "energy and dissipation (the rest of GET /tension)\n",
           reps);
    printf("%-26s %10s %10s %8s %10s %10s\n", "case", "median ms", "min ms", "evals",
           "rel err est", "+obs ms");
    for (int i = 0; i < 41; i++)
        k[i] = 0.1 * pow(1.2, i);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        bcase *bc = &cases[c];
        for (int i = 0; i < 201; i++)
            s[i] = bc->L * i / 200.0;
        bk_error err;
        enum bk_status st = BK_OK;
        for (int r = 0; r < reps; r++) {
            double t0 = bkb_now();
            st = bk_adiabatic_solve(a, &bc->sp, bc->L, bc->tau, 1e-10, &err);
            if (st == BK_OK)
                st = bk_adiabatic_profile(a, s, 201, Phi, phi, Pe, fe, &err);
            t[r] = bkb_now() - t0;
            t0 = bkb_now();
            bk_adiabatic_energetics en;
            if (st == BK_OK)
                st = bk_adiabatic_release(a, s, 201, dr, NULL, &err);
            if (st == BK_OK)
                st = bk_adiabatic_spectrum(a, 0.5 * bc->L, k, 41, ek, NULL, &err);
            if (st == BK_OK)
                st = bk_adiabatic_energetics_get(a, &en, &err);
            to[r] = bkb_now() - t0;
        }
        if (st != BK_OK) {
            printf("%-26s failed: %d %s\n", bc->name, st, err.msg);
            over = 1;
            continue;
        }
        bk_adiabatic_result res;
        bkb_check(bk_adiabatic_get(a, &res, &err), BK_OK, "bk_adiabatic_get");
        double worst = 0.0;
        for (int i = 0; i < 201; i++)
            worst = fmax(worst, fmax(Pe[i] / res.Phi_mid.val, fe[i] / res.phi_mid.val));
        double tmin = t[0];
        for (int r = 1; r < reps; r++)
            tmin = fmin(tmin, t[r]);
        double med = bkb_median(t, reps);
        printf("%-26s %10.3f %10.3f %8zu %10.2g %10.3f\n", bc->name, med * 1e3, tmin * 1e3,
               res.evals, worst, bkb_median(to, reps) * 1e3);
        if (c == 0 && med > 5e-3)
            over = 1;
    }
    printf("budget: the beta = 2 profile <= 5 ms: %s\n", over ? "EXCEEDED" : "met");
    free(t);
    bk_adiabatic_free(a);
    return over;
}
