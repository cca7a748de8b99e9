/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_core — median times of the solver-core I computations (issue 2),
 * side by side with the SciPy baseline ../shared/peer/peer_scipy.py.
 *
 *   bench_core [--no-peer] [PEER_DIR]
 *
 * Prints, per case: our median time, the error against the committed mpmath
 * reference tables (tests/ref), the baseline's compute time (its own
 * time.perf_counter around the computation, imports excluded) and error,
 * and the speed ratio baseline/ours.  Not a test: numbers vary with load;
 * quote the medians and ratios of one run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bk_test.h"
#include "buckle/buckle.h"
#include "peer.h"

static double ref_alpha(const bkt_table *t, double beta)
{
    for (int r = 0; r < t->nrow; r++)
        if (BKT_AT(*t, r, 0) == beta)
            return BKT_AT(*t, r, 1);
    return NAN;
}

/* reference chi at (key columns..., xi) */
static double ref_chi(const bkt_table *t, int nkey, const double *key, double xi, int chi_col)
{
    for (int r = 0; r < t->nrow; r++) {
        int ok = BKT_AT(*t, r, nkey) == xi;
        for (int k = 0; k < nkey; k++)
            ok &= BKT_AT(*t, r, k) == key[k];
        if (ok)
            return BKT_AT(*t, r, chi_col);
    }
    return NAN;
}

/* The baseline's profile run: its compute time (*pt) and its largest chi
 * error at the three points at[] against the table (NAN if it did not run). */
static double peer_profile(const char *args, const bkt_table *t, int nkey, const double *key,
                           int chi_col, const double *at, double *pt)
{
    char *out = bkb_run_peer(args);
    double perr = NAN;
    *pt = NAN;
    if (out) {
        bkb_peer_value(out, "wall_time_s", pt);
        perr = 0.0;
        for (int k = 0; k < 3; k++) {
            double c;
            if (bkb_peer_chi_at(out, at[k], &c) == 0)
                perr = fmax(perr, fabs(c - ref_chi(t, nkey, key, at[k], chi_col)));
        }
        free(out);
    }
    return perr;
}

static void bench_alpha(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "alpha.tsv");
    static const double betas[] = {1.01, 1.05, 1.5, 2.0, 2.5, 2.95, 2.99};
    printf("\n== alpha_beta (tol = 1e-13 here; baseline: quad default 1.49e-8) ==\n");
    printf("%-6s %12s %10s | %12s %10s | %8s\n", "beta", "buckle [us]", "rel.err", "scipy [us]",
           "rel.err", "ratio");
    for (size_t i = 0; i < sizeof betas / sizeof betas[0]; i++) {
        bk_value a;
        enum bk_status st = BK_OK;
        double tm = BKB_MEDIAN_TIME(31, 200, st = bk_similarity_alpha(betas[i], 1e-13, &a, NULL));
        bkb_check(st, BK_OK, "alpha");
        double ref = ref_alpha(&t, betas[i]);
        double e = fabs(a.val - ref) / ref;
        char args[128];
        snprintf(args, sizeof args, "alpha %.17g --repeat 5", betas[i]);
        char *out = bkb_run_peer(args);
        double pa = NAN, pt = NAN;
        if (out) {
            bkb_peer_value(out, "alpha", &pa);
            bkb_peer_value(out, "time_per_eval_s", &pt);
            free(out);
        }
        printf("%-6g %12.3f %10.2g | %12.1f %10.2g | %8.0f\n", betas[i], tm * 1e6, e, pt * 1e6,
               fabs(pa - ref) / ref, pt / tm);
    }
    free(t.v);
}

static void bench_profiles(void)
{
    bkt_table t2 = bkt_read_table(BK_REF_DIR, "profile2.tsv");
    bkt_table t1 = bkt_read_table(BK_REF_DIR, "profile1.tsv");
    static const double at[] = {0.5, 1.0, 2.0};
    double xi[201], psi[201], chi[201];
    printf("\n== 201-point profiles at tol = 1e-10 (baseline: solve_bvp tol 1e-6) ==\n");
    printf("max |chi - ref| over xi = 0.5, 1, 2 (mpmath tables)\n");
    printf("%-22s %12s %10s | %12s %10s | %8s\n", "case", "buckle [ms]", "chi err", "scipy [ms]",
           "chi err", "ratio");
    static const double b2[] = {1.05, 1.5, 2.0, 2.5, 2.95};
    for (size_t i = 0; i < sizeof b2 / sizeof b2[0]; i++) {
        for (int k = 0; k < 201; k++)
            xi[k] = 8.0 * k / 200.0;
        enum bk_status st = BK_OK;
        double tm = BKB_MEDIAN_TIME(
            21, 5, st = bk_boundary_type2(b2[i], xi, 201, 1e-10, psi, NULL, chi, NULL, NULL));
        bkb_check(st, BK_OK, "type II profile");
        double c3[3], err = 0.0;
        bkb_check(bk_boundary_type2(b2[i], at, 3, 1e-10, NULL, NULL, c3, NULL, NULL), BK_OK,
                  "type II profile");
        for (int k = 0; k < 3; k++)
            err = fmax(err, fabs(c3[k] - ref_chi(&t2, 1, &b2[i], at[k], 4)));
        char args[128];
        snprintf(args, sizeof args, "profile2 %.17g --xi-max 8 --n 201 --at 0.5,1,2", b2[i]);
        double pt, perr = peer_profile(args, &t2, 1, &b2[i], 4, at, &pt);
        char name[64];
        snprintf(name, sizeof name, "type II beta=%g", b2[i]);
        printf("%-22s %12.4f %10.2g | %12.1f %10.2g | %8.0f\n", name, tm * 1e3, err, pt * 1e3,
               perr, pt / tm);
    }
    static const double c1[][2] = {{0.0, 1.0}, {0.5, 3.0}, {-1.0, 1.0}, {-5.0, 10.0}};
    for (size_t i = 0; i < sizeof c1 / sizeof c1[0]; i++) {
        for (int k = 0; k < 201; k++)
            xi[k] = 12.0 * k / 200.0;
        enum bk_status st = BK_OK;
        double tm = BKB_MEDIAN_TIME(21, 5,
                                    st = bk_boundary_type1(c1[i][0], c1[i][1], xi, 201, 1e-10,
                                                           psi, NULL, chi, NULL, NULL));
        bkb_check(st, BK_OK, "type I profile");
        double c3[3], err = 0.0;
        bkb_check(bk_boundary_type1(c1[i][0], c1[i][1], at, 3, 1e-10, NULL, NULL, c3, NULL, NULL),
                  BK_OK, "type I profile");
        for (int k = 0; k < 3; k++)
            err = fmax(err, fabs(c3[k] - ref_chi(&t1, 2, c1[i], at[k], 5)));
        char args[128];
        snprintf(args, sizeof args, "profile1 %.17g %.17g --xi-max 12 --n 201 --at 0.5,1,2",
                 c1[i][0], c1[i][1]);
        double pt, perr = peer_profile(args, &t1, 2, c1[i], 5, at, &pt);
        char name[64];
        snprintf(name, sizeof name, "type I b=%g a_inf=%g", c1[i][0], c1[i][1]);
        printf("%-22s %12.4f %10.2g | %12.1f %10.2g | %8.0f\n", name, tm * 1e3, err, pt * 1e3,
               perr, pt / tm);
    }
    free(t1.v);
    free(t2.v);
}

int main(int argc, char **argv)
{
    bk_library_init();
    bkb_peer_dir = BK_PEER_DIR;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--no-peer") == 0)
            bkb_use_peer = 0;
        else
            bkb_peer_dir = argv[i];
    }
    printf("bench_core: medians of repeated runs; baseline %s\n",
           bkb_use_peer ? bkb_peer_dir : "(skipped)");
    bench_alpha();
    bench_profiles();
    return 0;
}
