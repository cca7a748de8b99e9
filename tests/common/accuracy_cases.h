/* accuracy_cases.h — the solver cases of the accuracy/time sweep (issue 5),
 * shared by the test (tests/core/test_accuracy.c) and the benchmark
 * (bench/bench_accuracy.c) so both judge the same computations.
 *
 * A case runs one solver at one tol and reports the true error against the
 * committed mpmath tables (tests/ref), the error estimate the solver
 * returned, its status and the number of function evaluations.  Errors are
 * relative for alpha_beta (as its tol) and absolute for the profiles. */
#ifndef BK_ACCURACY_CASES_H
#define BK_ACCURACY_CASES_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bk_test.h"
#include "buckle/buckle.h"

typedef struct {
    double true_err, est;
    size_t evals;
    int status; /* worst status over the case's sub-cases */
} bka_result;

typedef struct bka_case {
    const char *solver; /* "alpha", "type II", "type I" ... */
    const char *name;   /* "beta=2" ...                      */
    double p[2];        /* parameters                        */
    /* runs at tol; fills r; timed_work() is the part that the benchmark times */
    void (*run)(const struct bka_case *c, double tol, bka_result *r);
    void (*timed_work)(const struct bka_case *c, double tol);
} bka_case;

static bkt_table bka_alpha, bka_p2, bka_p1;

static void bka_load(void)
{
    bka_alpha = bkt_read_table(BK_REF_DIR, "alpha.tsv");
    bka_p2 = bkt_read_table(BK_REF_DIR, "profile2.tsv");
    bka_p1 = bkt_read_table(BK_REF_DIR, "profile1.tsv");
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
        r->evals += ev;
    }
    if (bka_alpha.nrow)
        r->evals /= (size_t)bka_alpha.nrow;
}

static void time_alpha(const bka_case *c, double tol)
{
    bk_value a;
    (void)bk_similarity_alpha(c->p[0], tol, &a, NULL);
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
}

/* what a user runs: a 201-point profile */
static void time_profile(const bka_case *c, double tol)
{
    static double xi[201], chi[201];
    for (int i = 0; i < 201; i++)
        xi[i] = 10.0 * i / 200.0;
    if (strcmp(c->solver, "type I") == 0)
        (void)bk_boundary_type1(c->p[0], c->p[1], xi, 201, tol, NULL, NULL, chi, NULL, NULL);
    else
        (void)bk_boundary_type2(c->p[0], xi, 201, tol, NULL, NULL, chi, NULL, NULL);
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
};
#define BKA_NCASES (sizeof bka_cases / sizeof bka_cases[0])

#endif
