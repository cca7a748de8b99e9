/* SPDX-License-Identifier: GPL-3.0-or-later */
/* accuracy_cases.h — the solver cases of the accuracy/time sweep (issue 5),
 * shared by the test (tests/core/test_accuracy.c) and the benchmark
 * (bench/bench_accuracy.c) so both judge the same computations.
 *
 * A case runs one solver at one tol and reports the true error against the
 * committed mpmath tables (tests/ref), the error estimate the solver
 * returned, its status and the number of function evaluations.  Errors are
 * relative for alpha_beta and the confined rod's tension (as their tol) and
 * absolute for the profiles (chi, as theirs). */
#ifndef BK_ACCURACY_CASES_H
#define BK_ACCURACY_CASES_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bk_test.h"
#include "buckle/buckle.h"
#include "buckle/confined.h"

/* What a case reports.  true_err and est are the case's result as a user
 * gets it: for alpha_beta the worst over the betas, for a profile its
 * err_chi, for a confined-rod history the worst relative error over its
 * points and fields (Phi, phi/phi_1, w^2, Q, alpha) and the largest
 * rel_err (as /bulk's accuracy.error_estimate).  lie is checked per solver
 * call and per number against that number's own estimate. */
typedef struct {
    double true_err, est;
    size_t evals;
    int status; /* worst status over the case's sub-cases */
    double lie; /* max over calls and numbers of true / max(tol, estimate) */
} bka_result;

/* one number's error and estimate into the lie figure */
static void bka_judge(bka_result *r, double tol, double true_err, double est)
{
    r->lie = fmax(r->lie, true_err / fmax(tol, est));
}

typedef struct bka_case {
    const char *solver; /* "alpha", "type II", "type I", "confined" */
    const char *name;   /* "beta=2" ...                                */
    double p[2];        /* parameters: beta[, alpha_inf]; confined: N, beta
                         * (beta NAN: the flat spectrum)               */
    /* runs at tol; fills r; timed_work() is the part that the benchmark times */
    void (*run)(const struct bka_case *c, double tol, bka_result *r);
    void (*timed_work)(const struct bka_case *c, double tol);
} bka_case;

static bkt_table bka_alpha, bka_p2, bka_p1, bka_cflat, bka_cpow;

static void bka_load(void)
{
    bka_alpha = bkt_read_table(BK_REF_DIR, "alpha.tsv");
    bka_p2 = bkt_read_table(BK_REF_DIR, "profile2.tsv");
    bka_p1 = bkt_read_table(BK_REF_DIR, "profile1.tsv");
    bka_cflat = bkt_read_table(BK_REF_DIR, "confined_flat.tsv"); /* N tau Phi D ratio w2 dom */
    bka_cpow = bkt_read_table(BK_REF_DIR, "confined_power.tsv"); /* beta N tau Phi D ratio .. */
}

static void bka_merge(bka_result *r, enum bk_status st)
{
    if (st != BK_OK && r->status == BK_OK)
        r->status = st;
}

/* alpha_beta over every beta of the table: max relative error and estimate */
static void run_alpha(const bka_case *c, double tol, bka_result *r)
{
    (void)c;
    memset(r, 0, sizeof *r);
    for (int i = 0; i < bka_alpha.nrow; i++) {
        double beta = BKT_AT(bka_alpha, i, 0), ref = BKT_AT(bka_alpha, i, 1);
        bk_value a = {0, 0};
        size_t ev = 0;
        enum bk_status st = bk_similarity_alpha_ex(beta, tol, &a, &ev, NULL);
        bka_merge(r, st);
        r->true_err = fmax(r->true_err, fabs(a.val - ref) / ref);
        r->est = fmax(r->est, a.err / a.val);
        bka_judge(r, tol, fabs(a.val - ref) / ref, a.err / a.val);
        r->evals += ev;
    }
    if (bka_alpha.nrow)
        r->evals /= (size_t)bka_alpha.nrow;
}

/* The timed calls' statuses: the run_* functions judge them; here they are
 * only kept from being dropped (BK_WUR). */
static volatile enum bk_status bka_timed_status;

static void time_alpha(const bka_case *c, double tol)
{
    bk_value a;
    bka_timed_status = bk_similarity_alpha(c->p[0], tol, &a, NULL);
}

/* a profile at the table's xi values of one (beta[, alpha_inf]) */
static void run_profile(const bka_case *c, double tol, bka_result *r)
{
    memset(r, 0, sizeof *r);
    int type1 = strcmp(c->solver, "type I") == 0;
    const bkt_table *t = type1 ? &bka_p1 : &bka_p2;
    int nkey = type1 ? 2 : 1, chi_col = type1 ? 5 : 4;
    double xi[64], ref[64], chi[64];
    int n = 0;
    for (int i = 0; i < t->nrow && n < 64; i++) {
        int ok = 1;
        for (int k = 0; k < nkey; k++)
            ok &= BKT_AT(*t, i, k) == c->p[k];
        if (ok) {
            xi[n] = BKT_AT(*t, i, nkey);
            ref[n++] = BKT_AT(*t, i, chi_col);
        }
    }
    if (n == 0) {
        r->status = -1;
        return;
    }
    bk_profile_info info;
    memset(&info, 0, sizeof info);
    enum bk_status st =
        type1 ? bk_boundary_type1(c->p[0], c->p[1], xi, (size_t)n, tol, NULL, NULL, chi, &info,
                                  NULL)
              : bk_boundary_type2(c->p[0], xi, (size_t)n, tol, NULL, NULL, chi, &info, NULL);
    bka_merge(r, st);
    for (int i = 0; i < n; i++)
        r->true_err = fmax(r->true_err, fabs(chi[i] - ref[i]));
    r->est = info.err_chi;
    r->evals = info.evals;
    bka_judge(r, tol, r->true_err, r->est); /* one call, one estimate */
}

/* what a user runs: a 201-point profile */
static void time_profile(const bka_case *c, double tol)
{
    static double xi[201], chi[201];
    for (int i = 0; i < 201; i++)
        xi[i] = 10.0 * i / 200.0;
    if (strcmp(c->solver, "type I") == 0)
        bka_timed_status =
            bk_boundary_type1(c->p[0], c->p[1], xi, 201, tol, NULL, NULL, chi, NULL, NULL);
    else
        bka_timed_status = bk_boundary_type2(c->p[0], xi, 201, tol, NULL, NULL, chi, NULL, NULL);
}

/* The confined rod (issue 3): every field of a solved point -- Phi,
 * phi/phi_1, w^2, Q and alpha -- at every tau of the mpmath table of one
 * spectrum (flat or power, N modes); max relative error and estimate.
 * evals: exponentials per tau point (bk_confined_counters). */
static bk_confined *bka_confined_alloc(const bka_case *c)
{
    bk_spectrum sp;
    memset(&sp, 0, sizeof sp);
    sp.N = c->p[0];
    if (isnan(c->p[1])) {
        sp.kind = BK_SPECTRUM_FLAT;
    } else {
        sp.kind = BK_SPECTRUM_POWER;
        sp.beta = c->p[1];
    }
    return bk_confined_alloc(&sp, NULL);
}

static void run_confined(const bka_case *c, double tol, bka_result *r)
{
    memset(r, 0, sizeof *r);
    int flat = isnan(c->p[1]);
    const bkt_table *t = flat ? &bka_cflat : &bka_cpow;
    int k = flat ? 0 : 1; /* column of N; tau follows, phi/phi_1 is 2 further */
    bk_confined *w = bka_confined_alloc(c);
    if (w == NULL) {
        r->status = -1;
        return;
    }
    size_t rows = 0, it0, ex0, it1, ex1;
    bk_confined_counters(w, &it0, &ex0);
    for (int i = 0; i < t->nrow; i++) {
        if (BKT_AT(*t, i, k) != c->p[0] || (!flat && BKT_AT(*t, i, 0) != c->p[1]))
            continue;
        double tau = BKT_AT(*t, i, k + 1), Phi = BKT_AT(*t, i, k + 2);
        /* the fields of a point and their references: Q and alpha follow
         * from Phi (rounding of the reference itself is below 1e-16) */
        double ref[5] = {Phi, BKT_AT(*t, i, k + 4), BKT_AT(*t, i, k + 5), sqrt(Phi / (2.0 * tau)),
                         Phi * Phi / (4.0 * tau)};
        bk_confined_point pt;
        memset(&pt, 0, sizeof pt);
        enum bk_status st = bk_confined_solve(w, tau, tol, &pt, NULL);
        if (st != BK_OK && st != BK_ETOL) {
            r->status = st;
            r->true_err = INFINITY;
            break;
        }
        bka_merge(r, st);
        const bk_value *v[5] = {&pt.Phi, &pt.phi_over_phi1, &pt.w2, &pt.Q, &pt.alpha};
        for (int j = 0; j < 5; j++) { /* each number against its own estimate */
            double tj = fabs(v[j]->val - ref[j]) / ref[j];
            bka_judge(r, tol, tj, v[j]->err / v[j]->val);
            r->true_err = fmax(r->true_err, tj);
        }
        r->est = fmax(r->est, pt.rel_err);
        rows++;
    }
    bk_confined_counters(w, &it1, &ex1);
    bk_confined_free(w);
    if (rows == 0)
        r->status = -1;
    else
        r->evals = (ex1 - ex0) / rows;
}

/* what a user runs: a 400-point history over tau = 1e-12 ... 1e3, every
 * point solved (bk_confined_history would stop at the first BK_ETOL) */
static void bka_history(const bka_case *c, double tol, bk_confined_point *out)
{
    bk_confined *w = bka_confined_alloc(c);
    if (w == NULL)
        return;
    for (int i = 0; i < 400; i++)
        if (bk_confined_solve(w, pow(10.0, -12.0 + 15.0 * i / 399.0), tol, &out[i], NULL) !=
            BK_OK)
            out[i].method |= 8u; /* not met: failures show in run_confined */
    bk_confined_free(w);
}

static void time_confined(const bka_case *c, double tol)
{
    static bk_confined_point out[400];
    bka_history(c, tol, out);
}

/* "direct 352 / continuum 48 / linear 0 / etol 0" over the timed history
 * (for the benchmark's table) */
__attribute__((unused)) static void bka_history_methods(const bka_case *c, double tol, char *buf,
                                                        size_t len)
{
    static bk_confined_point out[400];
    memset(out, 0, sizeof out);
    bka_history(c, tol, out);
    int n[4] = {0, 0, 0, 0};
    for (int i = 0; i < 400; i++)
        for (int b = 0; b < 4; b++)
            n[b] += (out[i].method >> b) & 1u;
    snprintf(buf, len, "direct %d / continuum %d / linear %d / etol %d", n[0], n[1], n[2], n[3]);
}

static const bka_case bka_cases[] = {
    {"alpha", "60 betas from 1+1e-6 to 3-1e-6", {2.0, 0}, run_alpha, time_alpha},
    {"type II", "beta=1.05", {1.05, 0}, run_profile, time_profile},
    {"type II", "beta=2", {2.0, 0}, run_profile, time_profile},
    {"type II", "beta=2.95", {2.95, 0}, run_profile, time_profile},
    {"type I", "beta=0 alpha_inf=1", {0.0, 1.0}, run_profile, time_profile},
    {"type I", "beta=0.5 alpha_inf=3", {0.5, 3.0}, run_profile, time_profile},
    {"type I", "beta=-5 alpha_inf=10", {-5.0, 10.0}, run_profile, time_profile},
    {"type I", "beta=0 alpha_inf=1000", {0.0, 1000.0}, run_profile, time_profile},
    {"confined", "flat N=100", {100.0, NAN}, run_confined, time_confined},
    {"confined", "flat N=1e6", {1e6, NAN}, run_confined, time_confined},
    {"confined", "flat N=1e20", {1e20, NAN}, run_confined, time_confined},
    {"confined", "power beta=0.5 N=1e4", {1e4, 0.5}, run_confined, time_confined},
    {"confined", "power beta=2 N=1e6", {1e6, 2.0}, run_confined, time_confined},
};
#define BKA_NCASES (sizeof bka_cases / sizeof bka_cases[0])

#endif
