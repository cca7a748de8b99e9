/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_confined — the confined rod (issue 3): cost of a tension history
 * phi(tau) against the number of modes N, side by side with the
 * direct-summation SciPy baseline (../shared/peer/peer_scipy.py bulk).
 *
 *   bench_confined [--no-peer] [--quick] [PEER_DIR]
 *
 * PEER_DIR: the folder of peer_scipy.py; default $BK_PEER_DIR, else the
 * build-time ../shared/peer next to the source tree.
 *
 * Part 1: median wall time (alloc + bk_confined_history + free, flat
 * spectrum, tol = 1e-10) of a 400-point log-spaced history tau = 1e-12..1e3
 * for N = 100, 1e4, 1e6, 1e20, 1e300; the ratio N=1e20 / N=100 (goal <= 3)
 * and the N = 1e20 time (goal <= 5 ms).
 * Part 2: the baseline's own grid (200 points, tau = 1e-10..1e2) for
 * N = 100, 1e4 and 1e6 (the last with --max-seconds 20, extrapolated by the
 * baseline itself): its "# wall_time_s" (compute only, imports excluded)
 * against our median on the same grid, and the largest relative difference
 * of phi/phi_1 between the two, next to our own error estimate.
 * Not a test: the numbers vary with machine load; quote medians and ratios
 * of one run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "buckle/confined.h"
#include "peer.h"

static double *loggrid(double a, double b, int n)
{
    double *t = malloc((size_t)n * sizeof *t);
    for (int i = 0; i < n; i++)
        t[i] = pow(10.0, log10(a) + (log10(b) - log10(a)) * i / (n - 1.0));
    return t;
}

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* median over batches of the process CPU time of one call */
#define CPU_MEDIAN_TIME(batches, reps, stmt)                                                     \
    ({                                                                                           \
        double cs_[batches];                                                                     \
        for (int b_ = 0; b_ < (batches); b_++) {                                                 \
            double t0_ = cpu_now();                                                              \
            for (int r_ = 0; r_ < (reps); r_++) {                                                \
                stmt;                                                                            \
            }                                                                                    \
            cs_[b_] = (cpu_now() - t0_) / (reps);                                                \
        }                                                                                        \
        bkb_median(cs_, (batches));                                                              \
    })

static bk_confined_point *pts;
static size_t iters_total, exps_total;

/* one history: alloc, solve, free; returns the status */
static int history(double N, const double *tau, int n, double tol)
{
    bk_spectrum s = {BK_SPECTRUM_FLAT, N, 0.0, 0.0, 0.0};
    bk_error err;
    bk_confined *c = bk_confined_alloc(&s, &err);
    if (c == NULL)
        return -1;
    int st = bk_confined_history(c, tau, (size_t)n, tol, pts, &err);
    if (st != BK_OK)
        fprintf(stderr, "N=%g: %s\n", N, err.msg);
    bk_confined_counters(c, &iters_total, &exps_total);
    bk_confined_free(c);
    return st;
}

/* the baseline's rows "tau phi/phi_1 Phi" */
static int peer_rows(const char *out, double *tau, double *ratio, int max)
{
    int n = 0;
    for (const char *p = out; p && *p && n < max;) {
        if (*p != '#') {
            char *e1, *e2;
            double t = strtod(p, &e1), r = strtod(e1, &e2);
            if (e1 != p && e2 != e1) {
                tau[n] = t;
                ratio[n] = r;
                n++;
            }
        }
        p = strchr(p, '\n');
        if (p)
            p++;
    }
    return n;
}

int main(int argc, char **argv)
{
    bk_library_init();
    int quick = 0;
    bkb_peer_dir = getenv("BK_PEER_DIR") ? getenv("BK_PEER_DIR") : BK_PEER_DIR;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--no-peer") == 0)
            bkb_use_peer = 0;
        else if (strcmp(argv[i], "--quick") == 0)
            quick = 1;
        else
            bkb_peer_dir = argv[i];
    }
    pts = malloc(400 * sizeof *pts);
    const double tol = 1e-10;

    printf("== 400-point history, flat spectrum, tau = 1e-12 .. 1e3 (log grid), tol = %g ==\n",
           tol);
    printf("%-8s %12s %12s %10s %10s %12s %10s\n", "N", "wall [ms]", "cpu [ms]", "iters/pt",
           "exps/pt", "max est.err", "methods");
    double *tau = loggrid(1e-12, 1e3, 400);
    static const double Ns[] = {100, 1e4, 1e6, 1e20, 1e300};
    double tmed[5], cmed[5];
    for (int k = 0; k < 5; k++) {
        if (quick) {
            tmed[k] = BKB_MEDIAN_TIME(5, 2, (void)history(Ns[k], tau, 400, tol));
            cmed[k] = CPU_MEDIAN_TIME(5, 2, (void)history(Ns[k], tau, 400, tol));
        } else {
            tmed[k] = BKB_MEDIAN_TIME(31, 3, (void)history(Ns[k], tau, 400, tol));
            cmed[k] = CPU_MEDIAN_TIME(31, 3, (void)history(Ns[k], tau, 400, tol));
        }
        int st = history(Ns[k], tau, 400, tol);
        double emax = 0.0;
        int ndir = 0, ncont = 0;
        for (int i = 0; i < 400; i++) {
            emax = fmax(emax, pts[i].rel_err);
            ndir += (pts[i].method & BK_CONFINED_DIRECT) != 0;
            ncont += (pts[i].method & BK_CONFINED_CONTINUUM) != 0;
        }
        char meth[32];
        snprintf(meth, sizeof meth, "%dd/%dc", ndir, ncont);
        printf("%-8g %12.3f %12.3f %10.1f %10.0f %12.2g %10s%s\n", Ns[k], 1e3 * tmed[k],
               1e3 * cmed[k], iters_total / 400.0, exps_total / 400.0, emax, meth,
               st ? "  (FAILED)" : "");
    }
    printf("ratio N=1e20 / N=100: wall %.2f, cpu %.2f (goal <= 3);  N=1e20: wall %.3f ms, "
           "cpu %.3f ms (goal <= 5 ms);  N=1e300 / N=100: cpu %.2f\n",
           tmed[3] / tmed[0], cmed[3] / cmed[0], 1e3 * tmed[3], 1e3 * cmed[3], cmed[4] / cmed[0]);
    printf(
        "(wall = CLOCK_MONOTONIC, cpu = CLOCK_PROCESS_CPUTIME_ID: on a loaded machine the\n"
        " wall time includes waiting for a core; methods = points using direct / continuum)\n");
    free(tau);

    printf("\n== side by side with the SciPy baseline (peer_scipy.py bulk, 200 points, "
           "tau = 1e-10 .. 1e2) ==\n");
    printf("baseline: %s/peer_scipy.py%s\n", bkb_peer_dir, bkb_use_peer ? "" : " (skipped)");
    printf("%-6s %12s %12s %10s %14s %12s\n", "N", "buckle [ms]", "scipy [s]", "speed-up",
           "max|diff| rel", "buckle est.");
    tau = loggrid(1e-10, 1e2, 200);
    static const double Np[] = {100, 1e4, 1e6};
    for (int k = 0; k < 3; k++) {
        double tm = quick ? BKB_MEDIAN_TIME(5, 2, (void)history(Np[k], tau, 200, tol))
                          : BKB_MEDIAN_TIME(11, 3, (void)history(Np[k], tau, 200, tol));
        (void)history(Np[k], tau, 200, tol);
        double emax = 0.0;
        for (int i = 0; i < 200; i++)
            emax = fmax(emax, pts[i].rel_err);
        char args[160];
        snprintf(args, sizeof args, "bulk %g --tau-min 1e-10 --tau-max 1e2 --n 200%s", Np[k],
                 k == 2 ? " --max-seconds 20" : "");
        double wall = NAN, dmax = NAN;
        int done = 0;
        char *out = (quick && k == 2) ? NULL : bkb_run_peer(args);
        const char *note = "";
        if (out) {
            bkb_peer_value(out, "wall_time_s", &wall);
            const char *ex = strstr(out, "extrapolated wall time for all");
            if (ex) {
                const char *q = strstr(ex, "points");
                if (q) {
                    wall = strtod(q + 6, NULL);
                    note = " (extrapolated by the baseline)";
                }
            }
            double pt_[200], pr[200];
            done = peer_rows(out, pt_, pr, 200);
            dmax = 0.0;
            for (int i = 0; i < done; i++) {
                /* same grid: match by index (both log-spaced from 1e-10 to 1e2) */
                double ours = pts[i].phi_over_phi1.val;
                if (fabs(pt_[i] - tau[i]) > 1e-5 * tau[i])
                    continue;
                dmax = fmax(dmax, fabs(pr[i] - ours) / ours);
            }
            free(out);
        }
        printf("%-6g %12.3f %12.4g %10.0f %14.2g %12.2g  (%d/200 baseline points)%s\n", Np[k],
               1e3 * tm, wall, wall / tm, dmax, emax, done, note);
    }
    free(tau);
    printf("\nspeed-up = baseline compute time / buckle median (same points); max|diff| rel =\n"
           "largest |phi/phi1(scipy) - phi/phi1(buckle)| / phi/phi1(buckle) over the baseline's\n"
           "points; buckle est. = largest relative error estimate buckle reports.  The baseline\n"
           "cannot do N = 1e20 (it refuses N > 1e8).\n");
    free(pts);
    return 0;
}
