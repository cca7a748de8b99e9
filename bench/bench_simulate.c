/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_simulate.c — the rod simulator (buckle/sim.h): cost per step against
 * the grid size (O(M)), time to reach each check of tests/core/test_sim*.c,
 * and the ratio against the SciPy method-of-lines peer (bench/peer/
 * sim_peer.py, solve_ivp BDF on the same discrete equations) at equal
 * accuracy.  Medians of repeated runs; wall-clock times on this machine.
 * Usage: bench_simulate [--no-peer] [--quick] | --dump DIR (the data of
 * docs/simulation.png, see bench/simulate.sh) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bkt_sim_rods.h"
#include "buckle/adiabatic.h"
#include "buckle/confined.h"
#include "buckle/sim.h"
#include "peer.h"

#ifndef BK_SOURCE_DIR
#define BK_SOURCE_DIR "."
#endif

/* CPU seconds of this process (the peer reports its own, time.process_time):
 * on a machine shared with other jobs it is steadier than the wall clock */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* one run; mean tension at the times into phi (may be NULL); wall seconds
 * (CPU seconds into *cpu if not NULL) */
static double run_cpu(const bk_sim_params *p, const double *tau, size_t n, size_t R, double *phi,
                      bk_sim_stats *st, bk_sim **keep, double *cpu);
static double run(const bk_sim_params *p, const double *tau, size_t n, size_t R, double *phi,
                  bk_sim_stats *st, bk_sim **keep)
{
    return run_cpu(p, tau, n, R, phi, st, keep, NULL);
}

static double run_cpu(const bk_sim_params *p, const double *tau, size_t n, size_t R, double *phi,
                      bk_sim_stats *st, bk_sim **keep, double *cpu)
{
    bk_error e;
    bk_sim *s = bk_sim_alloc(p, &e);
    if (s == NULL) {
        fprintf(stderr, "alloc: %s\n", e.msg);
        exit(1);
    }
    double t0 = bkb_now(), c0 = cpu_now();
    if (bk_sim_run(s, tau, n, R, &e) != BK_OK) {
        fprintf(stderr, "run: %s\n", e.msg);
        exit(1);
    }
    double t = bkb_now() - t0;
    if (cpu)
        *cpu = cpu_now() - c0;
    for (size_t i = 0; phi && i < n; i++) {
        bk_value v;
        if (bk_sim_scalar(s, i, BK_SIM_PHI_MEAN, &v, NULL) != BK_OK)
            exit(1);
        phi[i] = v.val;
    }
    if (st)
        bk_sim_stats_get(s, st);
    if (keep)
        *keep = s;
    else
        bk_sim_free(s);
    return t;
}

static void cost_per_step(int quick)
{
    printf(
        "## Cost per step against the grid (hinged, flat N = 8, fixed h = 1e-7, 40 steps)\n\n");
    printf("CPU time (CLOCK_PROCESS_CPUTIME_ID), median of 3; extrapolation (the default) and "
           "ARK.\n\n");
    printf("| M | method | s per step | ns per step and grid point |\n|---|---|---|---|\n");
    size_t Ms[4] = {256, 1024, 4096, 16384};
    for (int k = 0; k < (quick ? 3 : 4); k++) {
        for (int mth = 0; mth < 2; mth++) {
            bk_sim_params p = bkt_sim_hinged(8, Ms[k], 1e-6, 1e-6);
            p.h_fixed = 1e-7;
            p.method = mth ? BK_SIM_ARK : BK_SIM_EXTRAPOLATION;
            double tau[1] = {4e-6}, ts[3];
            bk_sim_stats st;
            if (mth && Ms[k] > 4096) { /* ARK's explicit part: unstable at h = 1e-7 here */
                printf("| %zu | ARK | unstable at this fixed h | |\n", Ms[k]);
                continue;
            }
            for (int r = 0; r < 3; r++)
                run_cpu(&p, tau, 1, 1, NULL, &st, NULL, &ts[r]);
            double t = bkb_median(ts, 3) / (double)st.steps;
            printf("| %zu | %s | %.3e | %.1f |\n", Ms[k], mth ? "ARK" : "extrapolation", t,
                   1e9 * t / (double)Ms[k]);
        }
    }
    printf("\n");
}

/* the peer's JSON line: phi[] and seconds */
static int peer(int M, int N, double eps0, double rtol, const double *tau, size_t n, double *phi,
                double *sec, const char *jac)
{
    char cmd[2048], list[512] = "";
    for (size_t i = 0; i < n; i++)
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%.17g", i ? "," : "",
                 tau[i]);
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/bench/peer/sim_peer.py %d %d %g %g %s %s",
             BK_SOURCE_DIR, M, N, eps0, rtol, list, jac);
    FILE *f = popen(cmd, "r");
    if (f == NULL)
        return -1;
    char buf[8192];
    size_t len = fread(buf, 1, sizeof buf - 1, f);
    buf[len] = '\0';
    if (pclose(f) != 0)
        return -1;
    char *q = strstr(buf, "\"phi\": [");
    char *ss = strstr(buf, "\"seconds\": ");
    if (!q || !ss)
        return -1;
    q += 8;
    for (size_t i = 0; i < n; i++)
        phi[i] = strtod(q, &q), q += (*q == ',') ? 1 : 0;
    *sec = strtod(ss + 11, NULL);
    return 0;
}

/* the peer's median CPU time of runs (<= 3) runs (its phi: the last run's;
 * the runs are deterministic) */
static int peer_median(int M, int N, double eps0, double rtol, const double *tau, size_t n,
                       double *phi, double *sec, const char *jac, int runs)
{
    double t[3];
    for (int r = 0; r < runs; r++)
        if (peer(M, N, eps0, rtol, tau, n, phi, &t[r], jac) != 0)
            return -1;
    *sec = bkb_median(t, runs);
    return 0;
}

static double worst(const double *a, const double *b, size_t n)
{
    double w = 0;
    for (size_t i = 0; i < n; i++)
        w = fmax(w, fabs(a[i] / b[i] - 1.0));
    return w;
}

/* the loosest tol (quarter decades from 1e-4) at which method reaches error <= target
 * against ref; its median CPU time of 5 runs, error and steps */
static double buckle_at(bk_sim_params *p, const double *tau, size_t n, const double *ref,
                        double target, double *err, size_t *steps)
{
    double v[8];
    bk_sim_stats st;
    for (p->tol = 1e-4; p->tol >= 1e-11; p->tol /= 1.7782794100389228) { /* quarter decades */
        run(p, tau, n, 1, v, NULL, NULL);
        if ((*err = worst(v, ref, n)) <= target)
            break;
    }
    double ts[5];
    for (int r = 0; r < 5; r++)
        run_cpu(p, tau, n, 1, v, &st, NULL, &ts[r]);
    *steps = st.steps;
    return bkb_median(ts, 5);
}

static void versus_peer(void)
{
    enum { NT = 5 };
    const double tau[NT] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
    const int N = 8, Ms[3] = {128, 512, 1024};
    const double eps0 = 1e-6;
    printf("## Against the SciPy peer (solve_ivp BDF, the same discrete equations; hinged flat "
           "N = 8, eps0 = 1e-6, tau = 1e-6 .. 1e-2)\n\n"
           "Error: the largest relative error of phi at the five times against buckle's "
           "extrapolation at tol 1e-11 on the same grid.  Seconds: CPU time of the integration "
           "(the peer's time.process_time of solve_ivp, median of 3 runs; buckle's median of 5 "
           "runs, CLOCK_PROCESS_CPUTIME_ID), so the load of the shared machine does not enter.  "
           "Jacobian: the peer's finite-difference Jacobian, dense or with jac_sparsity the "
           "pentadiagonal band.  buckle runs at the loosest tol (quarter decades) that is at "
           "least as "
           "accurate as the peer; the ratio is against the faster of the two peers.  ARK: "
           "ARK4(3)6L[2]SA (BK_SIM_ARK), ARK5: ARK5(4)8L[2]SAb (BK_SIM_ARK5); steps: "
           "accepted.  M = 1024: rtol 1e-6 only and one peer run, which takes over a "
           "minute (its Newton iteration, with the band as Jacobian, stops converging "
           "on this grid: some 10^5 right-hand sides against 10^3 at M = 512).\n\n");
    printf(
        "| M | peer rtol | peer dense s | peer band s | peer error (band) | buckle method | tol "
        "| buckle s | buckle error | steps | ratio "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    const double rtols[2] = {1e-6, 1e-8};
    for (int g = 0; g < 3; g++) {
        double ref[NT];
        bk_sim_params p = bkt_sim_hinged(N, (size_t)Ms[g], eps0, 1e-11);
        run(&p, tau, NT, 1, ref, NULL, NULL);
        for (int k = 0; k < (Ms[g] > 512 ? 1 : 2); k++) {
            double pd[NT], pb[NT], sd = NAN, sb = NAN;
            int runs = Ms[g] > 512 ? 1 : 3;
            int okd = Ms[g] <= 128 &&
                      peer_median(Ms[g], N, eps0, rtols[k], tau, NT, pd, &sd, "dense", runs) == 0;
            int okb = peer_median(Ms[g], N, eps0, rtols[k], tau, NT, pb, &sb, "band", runs) == 0;
            if (!okb) {
                printf("| %d | %g | peer failed | | | | | | | | |\n", Ms[g], rtols[k]);
                continue;
            }
            double pe = worst(pb, ref, NT), best = okd ? fmin(sd, sb) : sb;
            if (okd)
                pe = fmax(pe, worst(pd, ref, NT));
            const enum bk_sim_method ms[3] = {BK_SIM_EXTRAPOLATION, BK_SIM_ARK, BK_SIM_ARK5};
            const char *mn[3] = {"extrapolation", "ARK", "ARK5"};
            for (int mth = 0; mth < 3; mth++) {
                p.method = ms[mth];
                double be;
                size_t steps;
                double bs = buckle_at(&p, tau, NT, ref, pe, &be, &steps);
                char dense[32];
                snprintf(dense, sizeof dense, okd ? "%.3f" : "(not run)", sd);
                printf("| %d | %g | %s | %.3f | %.2e | %s | %.2g | %.4f | %.2e | %zu | %.0fx |\n",
                       Ms[g], rtols[k], dense, sb, pe, mn[mth], p.tol, bs, be, steps, best / bs);
            }
        }
    }
    printf("\n");
}

static double jack_slope(const bk_sim *s, size_t R, const double *tau, size_t n, size_t skip)
{
    double mx = 0, my = 0, sxx = 0, sxy = 0, x[8], y[8];
    for (size_t i = 0; i < n; i++) {
        double m = 0;
        size_t c = 0;
        for (size_t r = 0; r < R; r++)
            if (r != skip)
                m += bk_sim_sample(s, r, i, BK_SIM_WIDTH), c++;
        x[i] = log(tau[i]);
        y[i] = log(m / (double)c);
        mx += x[i] / (double)n;
        my += y[i] / (double)n;
    }
    for (size_t i = 0; i < n; i++)
        sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
    return sxy / sxx;
}

static void checks(int quick)
{
    enum { NT = 25 };
    double tau[NT];
    for (int i = 0; i < NT; i++)
        tau[i] = pow(10.0, -6.0 + 0.25 * i);
    printf("## Time to reach each check\n\nWall and CPU seconds of one run each (the machine "
           "is shared: the CPU time is the cost, the wall time includes waiting).\n\n"
           "| check | runs | wall s | CPU s |\n|---|---|---|---|\n");
    for (int n = 0; n < 2; n++) {
        double t = 0, c = 0, ci;
        for (int k = 0; k < 3; k++) { /* the grids of test_sim's exactness check */
            bk_sim_params p = bkt_sim_hinged(n ? 32 : 8, 256 << k, 1e-8, 1e-10);
            p.method = BK_SIM_ARK;
            t += run_cpu(&p, tau, NT, 1, NULL, NULL, NULL, &ci);
            c += ci;
        }
        printf("| exactness, N = %d (ARK, M = 256, 512, 1024) | 3 | %.2f | %.2f |\n", n ? 32 : 8,
               t, c);
    }
    const double tt[5] = {1.0, 3.1622776601683795, 10.0, 31.622776601683793, 100.0};
    size_t Rs[3] = {48, 130, 130}; /* 130: the +-0.01 exponent */
    for (int k = 0; k < (quick ? 2 : 3); k++) {
        bk_sim_params p = bkt_sim_free_beta2(600.0, 1200, 0.02, 11);
        p.method = k == 2 ? BK_SIM_ARK : BK_SIM_EXTRAPOLATION;
        bk_sim *s;
        double cs, ts = run_cpu(&p, tt, 5, Rs[k], NULL, NULL, &s, &cs);
        double v = jack_slope(s, Rs[k], tt, 5, (size_t)-1), m = 0, var = 0,
               *jk = malloc(Rs[k] * 8);
        for (size_t r = 0; r < Rs[k]; r++)
            m += (jk[r] = jack_slope(s, Rs[k], tt, 5, r)) / (double)Rs[k];
        for (size_t r = 0; r < Rs[k]; r++)
            var += (jk[r] - m) * (jk[r] - m);
        double se = sqrt(var * (double)(Rs[k] - 1) / (double)Rs[k]);
        printf("| beta = 2 ensemble (%s), lambda exponent over 2 decades: %.4f +- %.4f | %zu | "
               "%.2f | %.2f |\n",
               k == 2 ? "ARK" : "extrapolation", v, se, Rs[k], ts, cs);
        free(jk);
        bk_sim_free(s);
    }
    printf("\n");
}

/* ---- data for docs/simulation.png (bench/simulate.sh) ---------------------- */

static void dump_exactness(const char *dir)
{
    enum { NT = 25 };
    double tau[NT], a[NT], b[NT], ref[NT];
    for (int i = 0; i < NT; i++)
        tau[i] = pow(10.0, -6.0 + 0.25 * i);
    char path[1024];
    snprintf(path, sizeof path, "%s/sim_exact.dat", dir);
    FILE *f = fopen(path, "w");
    for (int k = 0; k < 2; k++) {
        double N = k ? 32 : 8;
        bk_spectrum sp = {BK_SPECTRUM_FLAT, N, 0, 0, 0};
        bk_error e;
        bk_confined *c = bk_confined_alloc(&sp, &e);
        for (int i = 0; i < NT; i++) {
            bk_confined_point pt;
            if (bk_confined_solve(c, tau[i], 1e-13, &pt, &e) != BK_OK)
                exit(1);
            ref[i] = pt.phi.val;
        }
        bk_confined_free(c);
        bk_sim_params p = bkt_sim_hinged(N, 512, 1e-8, 1e-9);
        run(&p, tau, NT, 1, a, NULL, NULL);
        p.M = 1024;
        run(&p, tau, NT, 1, b, NULL, NULL);
        fprintf(f, "%s\"flat N = %g\"\n", k ? "\n\n" : "", N);
        for (int i = 0; i < NT; i++)
            fprintf(f, "%.6e %.6e %.6e %.6e %.10g\n", tau[i], fabs(a[i] / ref[i] - 1),
                    fabs(b[i] / ref[i] - 1),
                    fmax(fabs((4 * b[i] - a[i]) / 3 / ref[i] - 1), 1e-12), ref[i]);
    }
    fclose(f);
}

static void dump_free(const char *dir)
{
    enum { NT = 5 };
    const double tt[NT] = {1.0, 3.1622776601683795, 10.0, 31.622776601683793, 100.0};
    const double L = 600.0;
    bk_sim_params p = bkt_sim_free_beta2(L, 1200, 0.02, 11);
    bk_sim *s;
    run(&p, tt, NT, 48, NULL, NULL, &s);
    bk_eps0 sp = p.spectrum;
    sp.qmax = 3.14159265358979323846 * (double)(p.M - 1) / L;
    bk_adiabatic *a = bk_adiabatic_alloc();
    size_t M = bk_sim_edges(s);
    double *mean = malloc(M * 8), *sem = malloc(M * 8), *sg = malloc(M * 8), *pa = malloc(M * 8);
    for (size_t e = 0; e < M; e++)
        sg[e] = bk_sim_edge_s(s, e);
    char path[1024];
    snprintf(path, sizeof path, "%s/sim_profile.dat", dir);
    FILE *f = fopen(path, "w"), *g;
    snprintf(path, sizeof path, "%s/sim_scalars.dat", dir);
    g = fopen(path, "w");
    bk_error e;
    for (int i = 0; i < NT; i++) {
        if (bk_adiabatic_solve(a, &sp, L, tt[i], 1e-7, &e) != BK_OK ||
            bk_adiabatic_profile(a, sg, M, NULL, pa, NULL, NULL, &e) != BK_OK)
            exit(1);
        if (bk_sim_profile(s, (size_t)i, BK_SIM_PHI, mean, sem, NULL) != BK_OK)
            exit(1);
        if (i % 2 == 0) {
            fprintf(f, "%s\"tau = %g\"\n", i ? "\n\n" : "", tt[i]);
            for (size_t k = 0; k < M / 2; k += 2) /* the left half, every second edge */
                fprintf(f, "%.6g %.6g %.6g %.6g\n", sg[k], sqrt(tt[i]) * mean[k],
                        sqrt(tt[i]) * sem[k], sqrt(tt[i]) * pa[k]);
        }
        bk_adiabatic_result r;
        bkb_check(bk_adiabatic_get(a, &r, NULL), BK_OK, "bk_adiabatic_get");
        bk_value w, dr, rg, th_rg;
        if (bk_sim_scalar(s, (size_t)i, BK_SIM_WIDTH, &w, NULL) != BK_OK)
            exit(1);
        if (bk_sim_scalar(s, (size_t)i, BK_SIM_DELTA_R, &dr, NULL) != BK_OK)
            exit(1);
        if (bk_sim_scalar(s, (size_t)i, BK_SIM_DELTA_RG, &rg, NULL) != BK_OK)
            exit(1);
        bkb_check(bk_adiabatic_delta_RG(a, &th_rg, NULL), BK_OK, "bk_adiabatic_delta_RG");
        fprintf(g, "%g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", tt[i], w.val, w.err, dr.val,
                dr.err, r.delta_R.val, rg.val, rg.err, th_rg.val);
    }
    fclose(f);
    fclose(g);
    free(mean), free(sem), free(sg), free(pa);
    bk_adiabatic_free(a);
    bk_sim_free(s);
}

static void print_load(const char *when)
{
    double load[3] = {NAN, NAN, NAN};
    FILE *la = fopen("/proc/loadavg", "r");
    if (la) {
        if (fscanf(la, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3)
            load[0] = load[1] = load[2] = NAN;
        fclose(la);
    }
    printf("Load average %s (1, 5, 15 min): %.2f %.2f %.2f on %ld cores.\n\n", when, load[0],
           load[1], load[2], sysconf(_SC_NPROCESSORS_ONLN));
}

int main(int argc, char **argv)
{
    int use_peer = 1, quick = 0;
    const char *dump = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--dump") && i + 1 < argc)
            dump = argv[++i];
        if (!strcmp(argv[i], "--no-peer"))
            use_peer = 0;
        if (!strcmp(argv[i], "--quick"))
            quick = 1;
    }
    bk_library_init();
    if (dump) {
        dump_exactness(dump);
        dump_free(dump);
        return 0;
    }
    printf("# bench_simulate\n\n");
    print_load("at the start");
    cost_per_step(quick);
    if (use_peer)
        versus_peer();
    checks(quick);
    print_load("at the end");
    return 0;
}
