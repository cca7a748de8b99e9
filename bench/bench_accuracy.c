/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_accuracy — what accuracy costs in time (issue 5).
 *
 *   bench_accuracy [--no-peer] [--out DIR]
 *
 * For every solver case of tests/common/accuracy_cases.h and tol = 1e-2 ...
 * 1e-14 (one per decade): the true error against the mpmath tables, the
 * solver's own error estimate, the median wall time of what a user runs
 * (alpha_beta at one beta; a 201-point profile; a 400-point confined-rod
 * history, tau = 1e-12 ... 1e3, alloc included), the function evaluations
 * (exponentials per tau point for the confined rod) and the status.  Writes DIR/accuracy.csv (default bench/results), the
 * Markdown tables DIR/accuracy_table.md and DIR/peer_matched.md (the SciPy
 * baseline at matched accuracy: the least time to reach 1e-6 and 1e-10;
 * for the confined rod the baseline has one fixed tolerance, so its one
 * run either reaches the target or cannot).
 * Not a test: times vary with load; quote one run's medians and ratios. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accuracy_cases.h"
#include "peer.h"

/* median over 15 batches, each batch at least ~2 ms of calls */
static double median_time(const bka_case *c, double tol)
{
    double t0 = bkb_now();
    c->timed_work(c, tol);
    double one = bkb_now() - t0;
    int reps = one >= 2e-3 ? 1 : (int)(2e-3 / fmax(one, 1e-8)) + 1;
    double ts[15];
    for (int b = 0; b < 15; b++) {
        t0 = bkb_now();
        for (int r = 0; r < reps; r++)
            c->timed_work(c, tol);
        ts[b] = (bkb_now() - t0) / reps;
    }
    return bkb_median(ts, 15);
}

typedef struct {
    double tol, err, t;
} point;

/* least time among the points whose error reaches target; -1: cannot */
static double time_to_reach(const point *p, int n, double target)
{
    double best = -1.0;
    for (int i = 0; i < n; i++)
        if (p[i].err <= target && (best < 0 || p[i].t < best))
            best = p[i].t;
    return best;
}

static void fmt_time(char *buf, size_t len, double t)
{
    if (t < 0)
        snprintf(buf, len, "cannot");
    else if (t < 1e-3)
        snprintf(buf, len, "%.3g us", t * 1e6);
    else
        snprintf(buf, len, "%.3g ms", t * 1e3);
}

/* the baseline at several of its tolerances: true error and compute time */
static int peer_sweep(const char *kind, double beta, double ainf, point *out)
{
    static const double tols[] = {1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
    int n = 0;
    for (size_t i = 0; i < sizeof tols / sizeof tols[0]; i++) {
        char args[256];
        if (strcmp(kind, "alpha") == 0)
            snprintf(args, sizeof args, "alpha %.17g --tol %g --repeat 3", beta, tols[i]);
        else if (strcmp(kind, "type II") == 0)
            snprintf(args, sizeof args,
                     "profile2 %.17g --xi-max 8 --n 201 --at 0.5,1,2 --bvp-tol %g --tol %g", beta,
                     tols[i], fmax(tols[i] * 1e-2, 1e-14));
        else
            snprintf(args, sizeof args,
                     "profile1 %.17g %.17g --xi-max 12 --n 201 --at 0.5,1,2 --bvp-tol %g", beta,
                     ainf, tols[i]);
        char *o = bkb_run_peer(args);
        if (o == NULL)
            continue;
        double t = NAN, err = 0.0;
        if (strcmp(kind, "alpha") == 0) {
            double a = NAN;
            bkb_peer_value(o, "alpha", &a);
            bkb_peer_value(o, "time_per_eval_s", &t);
            double ref = NAN;
            for (int r = 0; r < bka_alpha.nrow; r++)
                if (BKT_AT(bka_alpha, r, 0) == beta)
                    ref = BKT_AT(bka_alpha, r, 1);
            err = fabs(a - ref) / ref;
        } else {
            bkb_peer_value(o, "wall_time_s", &t);
            const bkt_table *tb = strcmp(kind, "type I") == 0 ? &bka_p1 : &bka_p2;
            int nkey = strcmp(kind, "type I") == 0 ? 2 : 1;
            double key[2] = {beta, ainf};
            static const double at[] = {0.5, 1.0, 2.0};
            for (int k = 0; k < 3; k++) {
                double chi, ref = NAN;
                for (int r = 0; r < tb->nrow; r++) {
                    int ok = BKT_AT(*tb, r, nkey) == at[k];
                    for (int j = 0; j < nkey; j++)
                        ok &= BKT_AT(*tb, r, j) == key[j];
                    if (ok)
                        ref = BKT_AT(*tb, r, nkey + 3);
                }
                if (bkb_peer_chi_at(o, at[k], &chi) == 0)
                    err = fmax(err, fabs(chi - ref));
                else
                    err = INFINITY;
            }
        }
        free(o);
        if (isfinite(t) && !isnan(err)) {
            out[n].tol = tols[i];
            out[n].err = err;
            out[n].t = t;
            n++;
        }
    }
    return n;
}

/* The baseline's confined rod (peer_scipy.py bulk: flat spectrum, direct
 * sums, one fixed tolerance): its true error at the table's decade taus
 * (phi/phi_1 and Phi), and its compute time for the 400-point history we
 * time (its own extrapolation when it stops after --max-seconds).  One
 * point, or none when it does not attempt N ("cannot"). */
static int peer_confined(double N, point *out)
{
    char args[256];
    snprintf(args, sizeof args, "bulk %.17g --tau-min 1e-10 --tau-max 100 --n 13", N);
    char *o = bkb_run_peer(args);
    if (o == NULL)
        return 0;
    double err = 0.0;
    int cmp = 0;
    for (const char *p = o; p != NULL && *p != '\0'; p = strchr(p, '\n'), p = p ? p + 1 : NULL) {
        double tau, ratio, Phi;
        if (*p == '#' || sscanf(p, "%lf %lf %lf", &tau, &ratio, &Phi) != 3)
            continue;
        for (int r = 0; r < bka_cflat.nrow; r++)
            if (BKT_AT(bka_cflat, r, 0) == N &&
                fabs(BKT_AT(bka_cflat, r, 1) / tau - 1.0) < 1e-12) {
                err = fmax(err, fabs(ratio - BKT_AT(bka_cflat, r, 4)) / BKT_AT(bka_cflat, r, 4));
                err = fmax(err, fabs(Phi - BKT_AT(bka_cflat, r, 2)) / BKT_AT(bka_cflat, r, 2));
                cmp++;
            }
    }
    free(o);
    if (cmp == 0)
        return 0;
    snprintf(args, sizeof args,
             "bulk %.17g --tau-min 1e-12 --tau-max 1e3 --n 400 --max-seconds 10", N);
    if ((o = bkb_run_peer(args)) == NULL)
        return 0;
    double t = NAN;
    const char *x = strstr(o, "extrapolated wall time for all");
    if (x != NULL && (x = strstr(x, "points ")) != NULL)
        t = strtod(x + 7, NULL);
    else
        bkb_peer_value(o, "wall_time_s", &t);
    free(o);
    if (!isfinite(t))
        return 0;
    out[0].tol = NAN;
    out[0].err = err;
    out[0].t = t;
    return 1;
}

int main(int argc, char **argv)
{
    const char *outdir = BK_SOURCE_DIR "/bench/results";
    bkb_peer_dir = BK_PEER_DIR;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--no-peer") == 0)
            bkb_use_peer = 0;
        else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc)
            outdir = argv[++i];
    }
    bk_library_init();
    bka_load();
    char path[1024];
    snprintf(path, sizeof path, "%s/accuracy.csv", outdir);
    FILE *csv = fopen(path, "w");
    snprintf(path, sizeof path, "%s/accuracy_table.md", outdir);
    FILE *md = fopen(path, "w");
    if (csv == NULL || md == NULL) {
        fprintf(stderr, "bench_accuracy: cannot write into %s\n", outdir);
        return 1;
    }
    fprintf(csv, "solver,case,tol,true_error,error_estimate,time_s,evals,status,methods\n");
    fprintf(md, "| solver | case | tol | true error | estimate | median time | evals | status | "
                "methods |\n|---|---|---|---|---|---|---|---|---|\n");
    static point ours[BKA_NCASES][13];
    for (size_t c = 0; c < BKA_NCASES; c++) {
        const bka_case *k = &bka_cases[c];
        for (int d = 2; d <= 14; d++) {
            double tol = pow(10.0, -d);
            bka_result r;
            k->run(k, tol, &r);
            double t = median_time(k, tol);
            char methods[64] = "";
            if (k->run == run_confined)
                bka_history_methods(k, tol, methods, sizeof methods);
            const char *st = r.status == BK_OK ? "ok" : r.status == BK_ETOL ? "etol" : "error";
            fprintf(csv, "%s,%s,%g,%.3e,%.3e,%.4e,%zu,%s,%s\n", k->solver, k->name, tol,
                    r.true_err, r.est, t, r.evals, st, methods);
            char ts[32];
            fmt_time(ts, sizeof ts, t);
            fprintf(md, "| %s | %s | 1e-%d | %.2g | %.2g | %s | %zu | %s | %s |\n", k->solver,
                    k->name, d, r.true_err, r.est, ts, r.evals, st, methods[0] ? methods : "-");
            printf("%-8s %-24s tol=1e-%-2d true=%-9.2g est=%-9.2g time=%-10s evals=%-6zu %s\n",
                   k->solver, k->name, d, r.true_err, r.est, ts, r.evals, st);
            fflush(stdout);
            ours[c][d - 2].tol = tol;
            ours[c][d - 2].err = r.status == BK_OK || r.status == BK_ETOL ? r.true_err : INFINITY;
            ours[c][d - 2].t = t;
        }
    }
    fclose(csv);
    fclose(md);

    /* matched accuracy against the baseline */
    snprintf(path, sizeof path, "%s/peer_matched.md", outdir);
    FILE *pm = fopen(path, "w");
    if (pm == NULL)
        return 1;
    fprintf(pm, "| case | buckle to 1e-6 | SciPy to 1e-6 | ratio | buckle to 1e-10 | SciPy to "
                "1e-10 | ratio |\n|---|---|---|---|---|---|---|\n");
    static const struct {
        const char *kind, *name;
        double beta, ainf; /* confined: N */
        const char *ours;  /* the case's name in bka_cases */
    } m[] = {{"alpha", "alpha beta=2.95", 2.95, 0, "60 betas from 1+1e-6 to 3-1e-6"},
             {"type II", "type II beta=2", 2.0, 0, "beta=2"},
             {"type II", "type II beta=2.95", 2.95, 0, "beta=2.95"},
             {"type I", "type I beta=0 alpha_inf=1", 0.0, 1.0, "beta=0 alpha_inf=1"},
             {"confined", "confined flat N=100, 400-point history", 100.0, 0, "flat N=100"},
             {"confined", "confined flat N=1e6, 400-point history", 1e6, 0, "flat N=1e6"},
             {"confined", "confined flat N=1e20, 400-point history", 1e20, 0, "flat N=1e20"}};
    for (size_t i = 0; i < sizeof m / sizeof m[0]; i++) {
        size_t oc = 0;
        while (oc < BKA_NCASES && !(strcmp(bka_cases[oc].solver, m[i].kind) == 0 &&
                                    strcmp(bka_cases[oc].name, m[i].ours) == 0))
            oc++;
        if (oc == BKA_NCASES)
            continue;
        point o[13];
        memcpy(o, ours[oc], sizeof o);
        if (strcmp(m[i].kind, "alpha") == 0) {
            /* our alpha case spans 48 betas; time and error at this beta */
            bka_case one = bka_cases[0];
            one.p[0] = m[i].beta;
            for (int d = 0; d < 13; d++) {
                bk_value a;
                enum bk_status ast = bk_similarity_alpha(m[i].beta, o[d].tol, &a, NULL);
                double ref = NAN;
                for (int r = 0; r < bka_alpha.nrow; r++)
                    if (BKT_AT(bka_alpha, r, 0) == m[i].beta)
                        ref = BKT_AT(bka_alpha, r, 1);
                /* a refused tolerance has no error to show */
                o[d].err = ast == BK_OK || ast == BK_ETOL ? fabs(a.val - ref) / ref : NAN;
                o[d].t = median_time(&one, o[d].tol);
            }
        }
        point p[8];
        int np = 0;
        if (bkb_use_peer && strcmp(m[i].kind, "confined") == 0)
            np = peer_confined(m[i].beta, p);
        else if (bkb_use_peer)
            np = peer_sweep(m[i].kind, m[i].beta, m[i].ainf, p);
        char a6[32], b6[32], a10[32], b10[32], r6[32] = "-", r10[32] = "-";
        double o6 = time_to_reach(o, 13, 1e-6), p6 = time_to_reach(p, np, 1e-6);
        double o10 = time_to_reach(o, 13, 1e-10), p10 = time_to_reach(p, np, 1e-10);
        fmt_time(a6, sizeof a6, o6);
        fmt_time(b6, sizeof b6, p6);
        fmt_time(a10, sizeof a10, o10);
        fmt_time(b10, sizeof b10, p10);
        if (o6 > 0 && p6 > 0)
            snprintf(r6, sizeof r6, "%.0f", p6 / o6);
        if (o10 > 0 && p10 > 0)
            snprintf(r10, sizeof r10, "%.0f", p10 / o10);
        fprintf(pm, "| %s | %s | %s | %s | %s | %s | %s |\n", m[i].name, a6, b6, r6, a10, b10,
                r10);
        printf("matched %-28s 1e-6: %s vs %s (x%s)   1e-10: %s vs %s (x%s)\n", m[i].name, a6, b6,
               r6, a10, b10, r10);
        for (int j = 0; j < np; j++)
            printf("   scipy tol %-6g err %-9.2g time %.3g s\n", p[j].tol, p[j].err, p[j].t);
    }
    fclose(pm);
    return 0;
}
