/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_confined — the confined rod (buckle/confined.h, issue 3).
 *
 * 1. Reference tables tests/ref/confined_{flat,power,peaked}.tsv (mpmath,
 *    tests/ref/make_confined_refs.py): phi/phi_1 within 1e-10 at tol = 1e-12
 *    over tau_N/100 .. 100 tau_0 for flat N = 100, 1e6, 1e20 and the power
 *    laws; Phi, w2 and the dominant mode too; every true error within
 *    max(tol, estimate); the hard rows (N = 1e300, beta = -10 and 10) give a
 *    correct value or a clear status.
 * 2. An independent cross-check: the mode equations
 *    d ln eps_n / d tau = 2 (-q_n^4 + phi q_n^2), phi = sum q^4 eps / sum q^2 eps,
 *    integrated by GSL odeiv2 (rk8pd) from tau = 0 for N <= 200, and
 *    sum eps_n kept equal to sum eps0_n along the way.
 * 3. The physics of Fig. force-time: the -1/2 slope for N = 100, plateaus at
 *    n^2 phi_1, phi -> phi_1, stored length conserved in the /modes spectrum.
 * 4. Hard cases and statuses; the method choice (continuum vs direct agree).
 * 5. The /bulk and /modes endpoints (bkapi): fields, CSV, 400 and 422.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <jansson.h>

#include "api.h"
#include "bk_test.h"
#include "buckle/confined.h"

#define PI2 9.86960440108935861883
#define TOL 1e-12

static double relerr(double a, double b)
{
    return b == 0.0 ? fabs(a) : fabs(a - b) / fabs(b);
}

static int finite_point(const bk_confined_point *p)
{
    const double v[] = {p->Phi.val,           p->Phi.err,           p->phi.val,     p->phi.err,
                        p->phi_over_phi1.val, p->phi_over_phi1.err, p->Q.val,       p->Q.err,
                        p->alpha.val,         p->alpha.err,         p->w2.val,      p->w2.err,
                        p->rel_err,           p->dominant_mode,     p->dominant_err};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* ---- 1. reference tables ------------------------------------------------ */
typedef struct {
    const char *name;
    double maxerr, maxPhi, maxw2, worst_ratio;
    int rows, ok, status_rows;
} case_stat;

static case_stat stats[32];
static int nstats;

static case_stat *stat_for(const char *name)
{
    for (int i = 0; i < nstats; i++)
        if (strcmp(stats[i].name, name) == 0)
            return &stats[i];
    stats[nstats].name = strdup(name);
    return &stats[nstats++];
}

/* a row the issue requires to succeed: flat N = 100, 1e6, 1e20 and the power
 * laws of moderate N over tau_N/100 .. 100 */
static int required_row(const bk_spectrum *s, double tau)
{
    if (s->N > 1e20)
        return 0;
    if (s->kind == BK_SPECTRUM_POWER && fabs(s->beta) >= 10.0)
        return 0;
    double tN = pow(s->N, -4.0);
    return tau >= 0.999 * tN / 100.0 && tau <= 100.0;
}

static void check_row(const bk_spectrum *s, double tau, double Phi, double D, double ratio,
                      double w2, double dom, const char *label)
{
    bk_error err;
    bk_confined *c = bk_confined_alloc(s, &err);
    if (c == NULL) {
        bkt_ok(0, "%s tau=%g: alloc failed: %s", label, tau, err.msg);
        return;
    }
    bk_confined_point p;
    enum bk_status st = bk_confined_solve(c, tau, TOL, &p, &err);
    case_stat *cs = stat_for(label);
    cs->rows++;
    bkt_ok(finite_point(&p), "%s tau=%g: all fields finite", label, tau);
    if (st != BK_OK) {
        /* a clear status is acceptable for the hard rows only */
        cs->status_rows++;
        bkt_ok(!required_row(s, tau) && (st == BK_ETOL || st == BK_EDOM) && err.msg[0],
               "%s tau=%g: status %d (%s)", label, tau, (int)st, err.msg);
        if (st == BK_ETOL) {
            /* the value is filled in; it must lie within its own estimate */
            double e = relerr(p.phi_over_phi1.val, ratio);
            bkt_ok(e <= fmax(p.rel_err, 4.0 * DBL_EPSILON),
                   "%s tau=%g: ETOL value %.3g within "
                   "its estimate %.3g",
                   label, tau, e, p.rel_err);
        }
        bk_confined_free(c);
        return;
    }
    cs->ok++;
    double e = relerr(p.phi_over_phi1.val, ratio);
    double eP = relerr(p.Phi.val, Phi);
    double eD = D > 0.0 ? fabs((p.Phi.val - PI2 * tau) - D) / D : 0.0;
    double ew = relerr(p.w2.val, w2);
    cs->maxerr = fmax(cs->maxerr, e);
    cs->maxPhi = fmax(cs->maxPhi, eP);
    cs->maxw2 = fmax(cs->maxw2, ew);
    if (p.rel_err > 0.0)
        cs->worst_ratio = fmax(cs->worst_ratio, e / p.rel_err);
    bkt_ok(e <= 1e-10, "%s tau=%g: phi/phi1 %.17g vs %.17g (rel %.2g)", label, tau,
           p.phi_over_phi1.val, ratio, e);
    /* honesty: the true error within max(tol, estimate), for every field */
    bkt_ok(e <= fmax(TOL, p.phi_over_phi1.err / p.phi_over_phi1.val),
           "%s tau=%g: phi error %.2g within max(tol, est %.2g)", label, tau, e,
           p.phi_over_phi1.err / p.phi_over_phi1.val);
    bkt_ok(eP <= fmax(TOL, p.Phi.err / p.Phi.val),
           "%s tau=%g: Phi %.17g vs %.17g (%.2g, est %.2g)", label, tau, p.Phi.val, Phi, eP,
           p.Phi.err / p.Phi.val);
    bkt_ok(ew <= fmax(TOL, p.w2.err / p.w2.val), "%s tau=%g: w2 %.17g vs %.17g (%.2g, est %.2g)",
           label, tau, p.w2.val, w2, ew, p.w2.err / p.w2.val);
    /* Phi - pi^2 tau itself where it is well defined (not lost to pi^2 tau) */
    if (D > 1e-10 * PI2 * tau)
        bkt_ok(eD <= fmax(1e-10, 4.0 * DBL_EPSILON * PI2 * tau / D),
               "%s tau=%g: Phi - pi^2 tau "
               "rel %.2g",
               label, tau, eD);
    /* dominant mode: exact, or within the reported tie / resolution */
    double dd = fabs(p.dominant_mode - dom);
    bkt_ok(dd <= p.dominant_err + fmax(1e-15 * dom, 0.0) || dd == 0.0,
           "%s tau=%g: dominant mode %.17g vs %.17g (+- %g)", label, tau, p.dominant_mode, dom,
           p.dominant_err);
    bk_confined_free(c);
}

static void test_tables(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "confined_flat.tsv");
    bkt_ok(t.nrow >= 60, "confined_flat.tsv has %d rows", t.nrow);
    for (int r = 0; r < t.nrow; r++) {
        bk_spectrum s = {.kind = BK_SPECTRUM_FLAT, .N = BKT_AT(t, r, 0)};
        char label[64];
        snprintf(label, sizeof label, "flat N=%g", s.N);
        check_row(&s, BKT_AT(t, r, 1), BKT_AT(t, r, 2), BKT_AT(t, r, 3), BKT_AT(t, r, 4),
                  BKT_AT(t, r, 5), BKT_AT(t, r, 6), label);
    }
    free(t.v);
    t = bkt_read_table(BK_REF_DIR, "confined_power.tsv");
    bkt_ok(t.nrow >= 60, "confined_power.tsv has %d rows", t.nrow);
    for (int r = 0; r < t.nrow; r++) {
        bk_spectrum s = {
            .kind = BK_SPECTRUM_POWER, .N = BKT_AT(t, r, 1), .beta = BKT_AT(t, r, 0)};
        char label[64];
        snprintf(label, sizeof label, "power beta=%g N=%g", s.beta, s.N);
        check_row(&s, BKT_AT(t, r, 2), BKT_AT(t, r, 3), BKT_AT(t, r, 4), BKT_AT(t, r, 5),
                  BKT_AT(t, r, 6), BKT_AT(t, r, 7), label);
    }
    free(t.v);
    t = bkt_read_table(BK_REF_DIR, "confined_peaked.tsv");
    bkt_ok(t.nrow >= 10, "confined_peaked.tsv has %d rows", t.nrow);
    for (int r = 0; r < t.nrow; r++) {
        bk_spectrum s = {.kind = BK_SPECTRUM_PEAKED,
                         .N = BKT_AT(t, r, 2),
                         .n0 = BKT_AT(t, r, 0),
                         .w = BKT_AT(t, r, 1)};
        char label[64];
        snprintf(label, sizeof label, "peaked n0=%g w=%g N=%g", s.n0, s.w, s.N);
        check_row(&s, BKT_AT(t, r, 3), BKT_AT(t, r, 4), BKT_AT(t, r, 5), BKT_AT(t, r, 6),
                  BKT_AT(t, r, 7), BKT_AT(t, r, 8), label);
    }
    free(t.v);
    /* the totals sum eps0_n: closed forms against mpmath */
    t = bkt_read_table(BK_REF_DIR, "confined_totals.tsv");
    bkt_ok(t.nrow >= 10, "confined_totals.tsv has %d rows", t.nrow);
    double etot = 0.0;
    for (int r = 0; r < t.nrow; r++) {
        int kind = (int)BKT_AT(t, r, 0);
        bk_spectrum s = {(enum bk_spectrum_kind)kind, BKT_AT(t, r, 1), BKT_AT(t, r, 2),
                         BKT_AT(t, r, 3), BKT_AT(t, r, 4)};
        bk_error err;
        bk_confined *c = bk_confined_alloc(&s, &err);
        if (c == NULL) {
            bkt_ok(err.status == BK_EDOM && kind == BK_SPECTRUM_PEAKED &&
                       s.n0 > BK_CONFINED_EXACT_INDEX,
                   "totals row %d refused: %s", r, err.msg);
            continue;
        }
        double ref = BKT_AT(t, r, 5), v = bk_confined_log_total(c);
        double e = fabs(v - ref) / fmax(1.0, fabs(ref));
        etot = fmax(etot, e);
        bkt_ok(e <= 4e-15, "ln sum eps0 (kind %d, N=%g, beta=%g, n0=%g, w=%g) = %.17g vs %.17g",
               kind, s.N, s.beta, s.n0, s.w, v, ref);
        bk_confined_free(c);
    }
    free(t.v);
    printf(
        "\nreference tables (tol = %g): max relative error of phi/phi1, Phi, w2; true/estimate\n",
        TOL);
    for (int i = 0; i < nstats; i++)
        printf("  %-28s rows %3d (ok %3d, status %2d)  phi/phi1 %.2g  Phi %.2g  w2 %.2g  "
               "max true/est %.2g\n",
               stats[i].name, stats[i].rows, stats[i].ok, stats[i].status_rows, stats[i].maxerr,
               stats[i].maxPhi, stats[i].maxw2, stats[i].worst_ratio);
    printf("  ln sum eps0: max error %.2g\n", etot);
}

/* ---- 2. the mode equations by GSL odeiv2 -------------------------------- */
typedef struct {
    int N;
    double *q2;
} ode_ctx;

/* y[0..N-1] = ln eps_n (normalised), y[N] = Phi */
static double ode_phi(const ode_ctx *o, const double *y, double *sum_eps)
{
    double m = -INFINITY;
    for (int n = 0; n < o->N; n++)
        m = fmax(m, y[n]);
    double s0 = 0.0, s2 = 0.0, s4 = 0.0;
    for (int n = 0; n < o->N; n++) {
        double e = exp(y[n] - m);
        s0 += e;
        s2 += e * o->q2[n];
        s4 += e * o->q2[n] * o->q2[n];
    }
    if (sum_eps)
        *sum_eps = s0 * exp(m);
    return s4 / s2;
}

static int ode_rhs(double t, const double y[], double f[], void *params)
{
    (void)t;
    const ode_ctx *o = params;
    double phi = ode_phi(o, y, NULL);
    for (int n = 0; n < o->N; n++)
        f[n] = 2.0 * o->q2[n] * (phi - o->q2[n]);
    f[o->N] = phi;
    return GSL_SUCCESS;
}

static void ode_case(const bk_spectrum *s, const char *label)
{
    int N = (int)floor(s->N);
    ode_ctx o = {N, malloc((size_t)N * sizeof(double))};
    double *y = malloc((size_t)(N + 1) * sizeof *y);
    double lw[1024], ls = -INFINITY;
    for (int n = 1; n <= N; n++) {
        o.q2[n - 1] = PI2 * n * n;
        lw[n - 1] = s->kind == BK_SPECTRUM_POWER    ? -s->beta * log((double)n)
                    : s->kind == BK_SPECTRUM_PEAKED ? -0.5 * pow((n - s->n0) / s->w, 2.0)
                                                    : 0.0;
        ls = ls > lw[n - 1] ? ls + log1p(exp(lw[n - 1] - ls))
                            : lw[n - 1] + log1p(exp(ls - lw[n - 1]));
    }
    for (int n = 0; n < N; n++)
        y[n] = lw[n] - ls;
    y[N] = 0.0;
    gsl_odeiv2_system sys = {ode_rhs, NULL, (size_t)N + 1, &o};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_standard_new(&sys, gsl_odeiv2_step_rk8pd,
                                                                1e-16, 1e-12, 1e-13, 1.0, 0.0);
    gsl_odeiv2_driver_set_nmax(d, 2000000);
    bk_error err;
    bk_confined *c = bk_confined_alloc(s, &err);
    static const double taus[] = {1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3,
                                  3e-3,  1e-2,  3e-2, 0.1,  0.3,  1.0,  10.0, 100.0};
    double t = 0.0, emax = 0.0, ePhi = 0.0, econs = 0.0;
    for (size_t i = 0; i < sizeof taus / sizeof taus[0]; i++) {
        int rc = gsl_odeiv2_driver_apply(d, &t, taus[i], y);
        if (rc != GSL_SUCCESS) {
            bkt_ok(0, "%s: odeiv2 failed at tau = %g (%d)", label, taus[i], rc);
            break;
        }
        double se, phi = ode_phi(&o, y, &se);
        bk_confined_point p;
        enum bk_status st = bk_confined_solve(c, taus[i], TOL, &p, &err);
        bkt_ok(st == BK_OK, "%s: solve at tau = %g (%s)", label, taus[i], st ? err.msg : "ok");
        double e = relerr(p.phi.val, phi), eP = relerr(p.Phi.val, y[N]);
        emax = fmax(emax, e);
        ePhi = fmax(ePhi, eP);
        econs = fmax(econs, fabs(se - 1.0));
        bkt_ok(e <= 1e-8, "%s tau=%g: phi ODE %.15g vs %.15g (%.2g)", label, taus[i], phi,
               p.phi.val, e);
        bkt_ok(eP <= 1e-8, "%s tau=%g: Phi ODE %.15g vs %.15g (%.2g)", label, taus[i], y[N],
               p.Phi.val, eP);
        bkt_ok(fabs(se - 1.0) <= 1e-9, "%s tau=%g: ODE keeps sum eps = %.15g", label, taus[i],
               se);
    }
    printf("  ODE cross-check %-24s max rel diff phi %.2g, Phi %.2g; |sum eps - 1| %.2g\n", label,
           emax, ePhi, econs);
    gsl_odeiv2_driver_free(d);
    bk_confined_free(c);
    free(o.q2);
    free(y);
}

static void test_ode(void)
{
    printf("\nGSL odeiv2 (rk8pd, rel 1e-13) on d ln eps_n/dtau = 2 q^2 (phi - q^2):\n");
    bk_spectrum s1 = {.kind = BK_SPECTRUM_FLAT, .N = 100};
    ode_case(&s1, "flat N=100");
    bk_spectrum s2 = {.kind = BK_SPECTRUM_FLAT, .N = 200};
    ode_case(&s2, "flat N=200");
    bk_spectrum s3 = {.kind = BK_SPECTRUM_POWER, .N = 150, .beta = 2.0};
    ode_case(&s3, "power beta=2 N=150");
    bk_spectrum s4 = {.kind = BK_SPECTRUM_POWER, .N = 60, .beta = -1.5};
    ode_case(&s4, "power beta=-1.5 N=60");
    bk_spectrum s5 = {.kind = BK_SPECTRUM_PEAKED, .N = 120, .n0 = 40.0, .w = 6.0};
    ode_case(&s5, "peaked n0=40 w=6 N=120");
}

/* ---- 3. physics ------------------------------------------------------------ */
static void test_physics(void)
{
    bk_spectrum s = {.kind = BK_SPECTRUM_FLAT, .N = 100};
    bk_error err;
    bk_confined *c = bk_confined_alloc(&s, &err);
    enum { NT = 481 };
    double tau[NT];
    bk_confined_point *p = malloc(NT * sizeof *p);
    for (int i = 0; i < NT; i++)
        tau[i] = pow(10.0, -12.0 + 15.0 * i / (NT - 1.0));
    enum bk_status st = bk_confined_history(c, tau, NT, TOL, p, &err);
    bkt_ok(st == BK_OK, "N=100 history of %d points (%s)", NT, st ? err.msg : "ok");
    /* the intermediate power law phi ~ tau^-1/2 in tau_N << tau << tau_0 */
    double best = 1e9, at = 0.0;
    for (int i = 1; i + 1 < NT; i++) {
        if (tau[i] < 1e2 * 1e-8 || tau[i] > 1e-2)
            continue;
        double sl = log(p[i + 1].phi.val / p[i - 1].phi.val) / log(tau[i + 1] / tau[i - 1]);
        if (fabs(sl + 0.5) < fabs(best + 0.5)) {
            best = sl;
            at = tau[i];
        }
    }
    bkt_ok(fabs(best + 0.5) <= 0.1,
           "N=100: local slope d ln phi / d ln tau = %.4f at tau = %.3g "
           "(-1/2 +- 0.1 in 1e-6 .. 1e-2)",
           best, at);
    printf("\nphysics: N = 100 slope %.4f at tau = %.3g\n", best, at);
    /* staircase: plateaus at n^2 phi_1 (a finer grid over the late times) */
    enum { NS = 1801 };
    double *ts = malloc(NS * sizeof *ts);
    bk_confined_point *ps = malloc(NS * sizeof *ps);
    for (int i = 0; i < NS; i++)
        ts[i] = pow(10.0, -7.0 + 6.0 * i / (NS - 1.0));
    st = bk_confined_history(c, ts, NS, TOL, ps, &err);
    bkt_ok(st == BK_OK, "N=100 late history (%s)", st ? err.msg : "ok");
    for (int n = 1; n <= 6; n++) {
        double closest = 1e9, tn = 0.0;
        for (int i = 0; i < NS; i++) {
            if (ps[i].dominant_mode != n)
                continue;
            double d = fabs(ps[i].phi_over_phi1.val / (n * n) - 1.0);
            if (d < closest) {
                closest = d;
                tn = ts[i];
            }
        }
        bkt_ok(closest <= 0.01, "N=100: plateau phi = %d^2 phi_1 to %.2g%% at tau = %.3g", n,
               100.0 * closest, tn);
        printf("  plateau n = %d: phi/(n^2 phi_1) - 1 = %.2g at tau = %.3g\n", n, closest, tn);
    }
    free(ts);
    free(ps);
    /* phi -> phi_1 */
    bkt_ok(fabs(p[NT - 1].phi_over_phi1.val - 1.0) <= 1e-12 && p[NT - 1].dominant_mode == 1,
           "N=100: phi/phi_1 = %.17g at tau = 1e3", p[NT - 1].phi_over_phi1.val);
    double prev = INFINITY;
    int mono = 1;
    for (int i = 0; i < NT; i++) {
        mono &= p[i].phi.val <= prev * (1.0 + 1e-12);
        prev = p[i].phi.val;
    }
    bkt_ok(mono, "N=100: phi decreases monotonically");
    free(p);
    bk_confined_point q;
    st = bk_confined_solve(c, 1e300, TOL, &q, &err);
    bkt_ok(st == BK_OK && q.phi_over_phi1.val == 1.0, "N=100: phi/phi_1 = %.17g at tau = 1e300",
           q.phi_over_phi1.val);
    /* sum eps_n(tau) = sum eps0_n over the listed modes (all that carry any) */
    static const double tm[] = {1e-12, 1e-8, 1e-6, 1e-4, 1e-2, 1.0};
    double *eps = malloc(200 * sizeof *eps);
    for (size_t i = 0; i < sizeof tm / sizeof tm[0]; i++) {
        bk_confined_modes_info info;
        st = bk_confined_modes(c, tm[i], TOL, 1e-300, 200, NULL, NULL, eps, NULL, NULL, &info,
                               &err);
        double se = 0.0;
        for (size_t r = 0; r < info.rows; r++)
            se += eps[r];
        bkt_ok(st == BK_OK && info.stride == 1.0 && fabs(se - 1.0) <= 1e-13,
               "N=100 tau=%g: sum eps_n / eps0 = %.17g over %zu modes", tm[i], se, info.rows);
    }
    free(eps);
    bk_confined_free(c);
    /* the bow wave: /modes caps its rows and samples with a stride */
    bk_spectrum sb = {.kind = BK_SPECTRUM_FLAT, .N = 1e20};
    c = bk_confined_alloc(&sb, &err);
    double nn[100], ee[100];
    bk_confined_modes_info info;
    st = bk_confined_modes(c, 1e-12, TOL, 1e-16, 100, nn, NULL, ee, NULL, NULL, &info, &err);
    bkt_ok(st == BK_OK && info.rows == 100 && info.stride > 1.0 && info.carrying > 100.0,
           "N=1e20 tau=1e-12: %zu of %.6g carrying modes listed, stride %g", info.rows,
           info.carrying, info.stride);
    int incr = 1;
    for (size_t r = 1; r < info.rows; r++)
        incr &= nn[r] > nn[r - 1];
    bkt_ok(incr && nn[0] >= 1.0, "N=1e20: sampled modes increase");
    bk_confined_free(c);
}

/* ---- 4. hard cases, statuses, methods -------------------------------------- */
static void test_hard(void)
{
    bk_error err;
    bk_confined_point p;
    /* a single mode: Phi = pi^2 tau, phi = pi^2 exactly */
    static const double ts[] = {1e-300, 1e-12, 1.0, 1e300};
    for (int k = 0; k < 2; k++) {
        bk_spectrum s = {.kind = BK_SPECTRUM_FLAT, .N = k ? 1.9 : 1.0};
        bk_confined *c = bk_confined_alloc(&s, &err);
        for (size_t i = 0; i < 4; i++) {
            enum bk_status st = bk_confined_solve(c, ts[i], TOL, &p, &err);
            bkt_ok(st == BK_OK && p.phi.val == PI2 && p.Phi.val == PI2 * ts[i] &&
                       p.phi_over_phi1.val == 1.0 && p.dominant_mode == 1.0,
                   "N=%g tau=%g: single mode, phi = %.17g, Phi/(pi^2 tau) = %.17g", s.N, ts[i],
                   p.phi.val, p.Phi.val / (PI2 * ts[i]));
        }
        bk_confined_free(c);
    }
    /* extremes: every spectrum at tau = 1e-300 .. 1e300, N up to 1e300; each
     * row pins the status of bk_confined_alloc and, per tau, of the solve */
    static const double th[] = {1e-300, 1e-200, 1e-100, 1e-40, 1e-12, 1e-3, 1.0, 1e10, 1e300};
#define NTH (sizeof th / sizeof th[0])
#define ALL_OK                                                                                   \
    {                                                                                            \
        BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK                            \
    }
    static const struct {
        bk_spectrum s;
        enum bk_status alloc;     /* of bk_confined_alloc */
        enum bk_status status[9]; /* of bk_confined_solve at th[j], tol = TOL */
    } hard[] = {
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 1e300}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 1e300, .beta = -10}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 1e300, .beta = 10}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 1e300, .beta = 1.0}, .status = ALL_OK},
        /* the continuum's best design at tau = 1e-300 is 1e-12 relative */
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 1e300, .beta = 0.5},
         .status = {BK_ETOL, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK}},
        /* beta = 3 at tau <= 1e-200: 1e-2 relative only */
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 1e300, .beta = 3.0},
         .status = {BK_ETOL, BK_ETOL, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK}},
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 100, .beta = -10}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 100, .beta = 10}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_PEAKED, .N = 1e300, .n0 = 1e6, .w = 50}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_PEAKED, .N = 1000, .n0 = 7.3, .w = 0.2}, .status = ALL_OK},
        /* a peak beyond 2^53 narrower than the spacing of doubles */
        {.s = {.kind = BK_SPECTRUM_PEAKED, .N = 1e300, .n0 = 1e20, .w = 3}, .alloc = BK_EDOM},
        {.s = {.kind = BK_SPECTRUM_PEAKED, .N = 1e300, .n0 = -1e3, .w = 10}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 1e20}, .status = ALL_OK},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 2}, .status = ALL_OK},
    };
#undef ALL_OK
    int okc = 0, nc = 0;
    for (size_t i = 0; i < sizeof hard / sizeof hard[0]; i++) {
        const bk_spectrum *hs = &hard[i].s;
        bk_error_clear(&err);
        bk_confined *c = bk_confined_alloc(hs, &err);
        bkt_ok((c ? BK_OK : err.status) == hard[i].alloc && (c || err.msg[0]),
               "hard %zu: alloc status %s, expected %s (%s)", i,
               bk_strerror(c ? BK_OK : err.status), bk_strerror(hard[i].alloc), err.msg);
        if (c == NULL)
            continue;
        double prevphi = INFINITY;
        for (size_t j = 0; j < NTH; j++) {
            bk_error_clear(&err);
            enum bk_status st = bk_confined_solve(c, th[j], TOL, &p, &err);
            enum bk_status want = hard[i].status[j];
            nc++;
            bkt_ok(finite_point(&p), "hard %zu tau=%g: finite fields", i, th[j]);
            bkt_ok(st == want, "hard %zu tau=%g: status %s, expected %s (%s)", i, th[j],
                   bk_strerror(st), bk_strerror(want), err.msg);
            if (st == BK_OK) {
                okc++;
                bkt_ok(p.phi.val > 0.0 && p.Phi.val >= PI2 * th[j] * (1.0 - 1e-15) &&
                           p.phi.val <= prevphi * (1.0 + 1e-9) &&
                           p.phi_over_phi1.val >= 1.0 - 1e-13,
                       "hard %zu (kind %d N=%g beta=%g n0=%g) tau=%g: phi/phi1 = %.6g, Phi >= "
                       "pi^2 tau, "
                       "phi not increasing",
                       i, hs->kind, hs->N, hs->beta, hs->n0, th[j], p.phi_over_phi1.val);
                prevphi = p.phi.val;
            } else {
                bkt_ok(err.msg[0] != '\0' && err.status == st, "hard %zu tau=%g: %s", i, th[j],
                       err.msg);
            }
        }
        bk_confined_free(c);
    }
#undef NTH
    bkt_ok(okc == 114 && nc == 117,
           "hard cases: %d of %d solved at tol = %g (114 of 117 expected)", okc, nc, TOL);
    /* tau = 1e300: phi = phi_1 to the last digit */
    bk_spectrum sf = {.kind = BK_SPECTRUM_FLAT, .N = 1e300};
    bk_confined *c = bk_confined_alloc(&sf, &err);
    bkt_ok(bk_confined_solve(c, 1e300, TOL, &p, &err) == BK_OK && p.phi_over_phi1.val == 1.0 &&
               p.Phi.val == PI2 * 1e300 + 0.0,
           "N=1e300 tau=1e300: phi/phi1 = %.17g", p.phi_over_phi1.val);
    bk_confined_free(c);

    /* statuses */
    struct {
        bk_spectrum s;
        double tau, tol;
        enum bk_status want;
        const char *param;
    } bad[] = {
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 0.5},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "N"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = NAN},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "N"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 1e301},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EDOM,
         .param = "N"},
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 100, .beta = NAN},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "beta"},
        {.s = {.kind = BK_SPECTRUM_POWER, .N = 100, .beta = 2e4},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EDOM,
         .param = "beta"},
        {.s = {.kind = BK_SPECTRUM_PEAKED, .N = 100, .n0 = 10},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "w"},
        {.s = {.kind = BK_SPECTRUM_PEAKED, .N = 100, .n0 = INFINITY, .w = 1},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "n0"},
        {.s = {.kind = (enum bk_spectrum_kind)7, .N = 100},
         .tau = 1e-3,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "spectrum"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = 0.0,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "tau"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = -1.0,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "tau"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = NAN,
         .tol = 1e-10,
         .want = BK_EINVAL,
         .param = "tau"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = 1e-301,
         .tol = 1e-10,
         .want = BK_EDOM,
         .param = "tau"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = 1e301,
         .tol = 1e-10,
         .want = BK_EDOM,
         .param = "tau"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = 1.0,
         .tol = 0.0,
         .want = BK_EINVAL,
         .param = "tol"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = 1.0,
         .tol = 1.0,
         .want = BK_EINVAL,
         .param = "tol"},
        {.s = {.kind = BK_SPECTRUM_FLAT, .N = 100},
         .tau = 1.0,
         .tol = NAN,
         .want = BK_EINVAL,
         .param = "tol"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        bk_error_clear(&err);
        c = bk_confined_alloc(&bad[i].s, &err);
        enum bk_status st =
            c ? bk_confined_solve(c, bad[i].tau, bad[i].tol, &p, &err) : err.status;
        bkt_ok(st == bad[i].want && strcmp(err.param, bad[i].param) == 0 && err.msg[0],
               "status case %zu: %d (want %d), param \"%s\": %s", i, (int)st, (int)bad[i].want,
               err.param, err.msg);
        bk_confined_free(c);
    }
    bk_confined_free(NULL);

    /* the method is chosen per tau; where both are possible they agree */
    bk_spectrum s6 = {.kind = BK_SPECTRUM_FLAT, .N = 1e6};
    c = bk_confined_alloc(&s6, &err);
    static const double tw[] = {1e-25, 1e-22, 1e-18, 1e-14, 1e-10};
    for (size_t i = 0; i < sizeof tw / sizeof tw[0]; i++) {
        bk_confined_point pa, pd, pc;
        bk_confined_set_methods(c, 0);
        enum bk_status sa = bk_confined_solve(c, tw[i], TOL, &pa, &err);
        bk_confined_set_methods(c, BK_CONFINED_DIRECT);
        enum bk_status sd = bk_confined_solve(c, tw[i], TOL, &pd, &err);
        bk_confined_set_methods(c, BK_CONFINED_CONTINUUM);
        enum bk_status sc = bk_confined_solve(c, tw[i], TOL, &pc, &err);
        bk_confined_set_methods(c, 0);
        bkt_ok(sa == BK_OK && sd == BK_OK && sc == BK_OK &&
                   relerr(pc.phi.val, pd.phi.val) <= 1e-12 &&
                   relerr(pc.Phi.val, pd.Phi.val) <= 1e-12 &&
                   relerr(pc.w2.val, pd.w2.val) <= 1e-12,
               "N=1e6 tau=%g: direct (%.17g) and continuum (%.17g) agree; automatic method %u "
               "over %.0f modes",
               tw[i], pd.phi_over_phi1.val, pc.phi_over_phi1.val, pa.method, pa.live_modes);
        bkt_ok((pa.method & BK_CONFINED_CONTINUUM) || pa.live_modes < 300,
               "N=1e6 tau=%g: wide window (%.0f modes) summed in the continuum limit", tw[i],
               pa.live_modes);
    }
    /* the continuum limit refuses a window of a few modes (error bound) */
    bk_confined_set_methods(c, BK_CONFINED_CONTINUUM);
    enum bk_status st = bk_confined_solve(c, 1e-3, TOL, &p, &err);
    bkt_ok(st == BK_ETOL && err.msg[0], "N=1e6 tau=1e-3 continuum only: status %d (%s)", (int)st,
           err.msg);
    bk_confined_free(c);
}

/* ---- 5. endpoints ---------------------------------------------------------- */
static json_t *api(const char *ep, const char *const *words, int *status, char **body)
{
    bk_query *q = bk_query_new();
    for (; *words; words++)
        bk_query_add_word(q, *words);
    bk_response r;
    bk_api_handle(ep, q, &r);
    bk_query_free(q);
    *status = r.status;
    json_t *j = json_loads(r.body ? r.body : "", JSON_DECODE_ANY, NULL);
    if (body)
        *body = r.body ? strdup(r.body) : NULL;
    bk_response_clear(&r);
    return j;
}

static void test_api(void)
{
    int st;
    json_t *j = api("bulk",
                    (const char *[]){"spectrum=flat", "n_max=1e20", "tau_min=1e-12",
                                     "tau_max=1e3", "n=400", NULL},
                    &st, NULL);
    bkt_ok(st == 200 && j, "bulk N=1e20 n=400: status %d", st);
    static const char *const arrays[] = {"tau",   "Phi",   "tension", "tension_over_phi1",
                                         "Q",     "alpha", "w2",      "dominant_mode",
                                         "method"};
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
        bkt_ok(json_array_size(json_object_get(j, arrays[i])) == 400, "bulk: %s[] has 400 items",
               arrays[i]);
    json_t *acc = json_object_get(j, "accuracy");
    bkt_ok(json_is_real(json_object_get(acc, "tol")) &&
               json_real_value(json_object_get(acc, "error_estimate")) <= 1e-10,
           "bulk: accuracy{tol, error_estimate}");
    json_t *sp = json_object_get(j, "spectrum");
    bkt_ok(json_is_object(sp) &&
               strcmp(json_string_value(json_object_get(sp, "kind")), "flat") == 0,
           "bulk: spectrum{} echoed");
    json_t *dm = json_object_get(j, "dominant_mode");
    bkt_ok(json_is_integer(json_array_get(dm, 0)) &&
               json_integer_value(json_array_get(dm, 399)) == 1,
           "bulk: dominant_mode[] integers, 1 at the end");
    json_decref(j);
    /* dominant modes beyond 2^53 are reals */
    j = api("bulk", (const char *[]){"spectrum=flat", "n_max=1e300", "tau=1e-300", NULL}, &st,
            NULL);
    bkt_ok(st == 200 && json_is_real(json_array_get(json_object_get(j, "dominant_mode"), 0)),
           "bulk N=1e300 tau=1e-300: dominant_mode is a real (%d)", st);
    json_decref(j);
    char *body = NULL;
    j = api("bulk",
            (const char *[]){"spectrum=power", "n_max=100", "beta=2", "tau=1e-3,1", "format=csv",
                             NULL},
            &st, &body);
    static const char hdr[] = "\ntau,Phi,tension,tension_over_phi1,Q,alpha,w2,dominant_mode\n";
    bkt_ok(st == 200 && body && strncmp(body, "# buckle ", 9) == 0 && strstr(body, hdr),
           "bulk CSV header: %.60s", body ? body : "-");
    free(body);
    json_decref(j);
    j = api("modes", (const char *[]){"spectrum=flat", "n_max=100", "tau=1e-3", NULL}, &st, NULL);
    json_t *eps = json_object_get(j, "eps");
    double se = 0.0;
    for (size_t i = 0; i < json_array_size(eps); i++)
        se += json_real_value(json_array_get(eps, i));
    bkt_ok(st == 200 &&
               json_array_size(json_object_get(j, "mode_number")) == json_array_size(eps) &&
               fabs(se - 1.0) < 1e-12,
           "modes N=100 tau=1e-3: %zu rows, sum eps = %.17g", json_array_size(eps), se);
    json_decref(j);
    j = api("modes",
            (const char *[]){"spectrum=peaked", "n_max=1000", "n0=300", "w=20", "tau=1e-12",
                             "max_rows=50", NULL},
            &st, NULL);
    bkt_ok(st == 200 && json_array_size(json_object_get(j, "mode_number")) <= 50 &&
               json_real_value(json_object_get(j, "stride")) > 1.0,
           "modes max_rows=50: capped, stride %g", json_real_value(json_object_get(j, "stride")));
    json_decref(j);
    struct {
        const char *ep;
        const char *w[6];
        int want;
        const char *param;
    } bad[] = {
        {"bulk", {"spectrum=flat", "n_max=1e20", "beta=2", NULL}, 400, "beta"},
        {"bulk", {"spectrum=power", "n_max=100", NULL}, 400, "beta"},
        {"bulk", {"spectrum=peaked", "n_max=100", "n0=3", NULL}, 400, "w"},
        {"bulk", {"spectrum=flat", "n_max=100", "tau=1", "n=3", NULL}, 400, "tau"},
        {"bulk", {"spectrum=flat", "n_max=100", "tau=0", NULL}, 400, "tau"},
        {"bulk", {"spectrum=cosine", "n_max=100", NULL}, 400, "spectrum"},
        {"bulk", {"spectrum=flat", NULL}, 400, "n_max"},
        {"bulk", {"spectrum=flat", "n_max=0.5", NULL}, 400, "n_max"},
        {"bulk", {"spectrum=flat", "n_max=1e301", NULL}, 400, "n_max"}, /* the schema's bound */
        {"bulk", {"spectrum=flat", "n_max=100", "tau=1e-301", NULL}, 422, "tau"},
        {"bulk",
         {"spectrum=flat", "n_max=100", "tau_min=1", "tau_max=0.1", NULL},
         400,
         "tau_max"},
        {"bulk", {"spectrum=flat", "n_max=100", "n=100001", NULL}, 400, "n"},
        {"modes", {"spectrum=flat", "n_max=100", NULL}, 400, "tau"},
        {"modes",
         {"spectrum=flat", "n_max=100", "tau=1", "max_rows=10001", NULL},
         400,
         "max_rows"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        j = api(bad[i].ep, bad[i].w, &st, NULL);
        const char *param = json_string_value(json_object_get(j, "param"));
        bkt_ok(st == bad[i].want && param && strcmp(param, bad[i].param) == 0,
               "%s %s %s: status %d param %s", bad[i].ep, bad[i].w[0],
               bad[i].w[1] ? bad[i].w[1] : "", st, param ? param : "-");
        json_decref(j);
    }
}

/* ---- 5. wide peaks beyond 2^53 (issue 11, item 1) -------------------------
 * These froze gauss_sum: more than 2^53 significant terms summed one by one
 * with j += 1.0, which stops advancing.  Each must now solve promptly (ctest's
 * TIMEOUT is the guard), and the total must be the closed form
 * w sqrt(pi/2) [erf((N - n0)/(sqrt2 w)) + erf((n0 - 1)/(sqrt2 w))], whose
 * Euler-Maclaurin correction is below 1/w relative (w >= 1e6 here). */
static void test_wide_peaks(void)
{
    static const struct {
        double N, n0, w;
    } wp[] = {
        {1e20, 1e16, 1e16},
        {1e300, 1e15, 1e15},
        {1e300, 9007199254740993.0, 1e6},
        {1e20, 1e19, 9007199254740992.0},
        {1e300, 1e290, 1e289},
        {1e300, 1e200, 1e200},
        {1e20, 9007199254740992.0, 9007199254740992.0},
    };
    static const double taus[] = {1e-65, 1e-12, 1.0};
    for (size_t i = 0; i < sizeof wp / sizeof wp[0]; i++) {
        bk_spectrum s = {.kind = BK_SPECTRUM_PEAKED, .N = wp[i].N, .n0 = wp[i].n0, .w = wp[i].w};
        bk_error err;
        bk_confined *c = bk_confined_alloc(&s, &err);
        bkt_ok(c != NULL, "wide peak %zu: alloc (%s)", i, c ? "" : err.msg);
        if (c == NULL)
            continue;
        double r2w = 1.0 / (1.41421356237309504880 * wp[i].w);
        double ref = log(wp[i].w * sqrt(0.5 * 3.14159265358979323846)) +
                     log(erf((wp[i].N - wp[i].n0) * r2w) + erf((wp[i].n0 - 1.0) * r2w));
        double lt = bk_confined_log_total(c);
        bkt_ok(fabs(lt - ref) <= 1e-13 * fabs(ref) + 1e-6 / wp[i].w * 10.0,
               "wide peak %zu: ln sum eps0 = %.17g, closed form %.17g", i, lt, ref);
        for (size_t k = 0; k < sizeof taus / sizeof taus[0]; k++) {
            bk_confined_point p;
            enum bk_status st = bk_confined_solve(c, taus[k], 1e-10, &p, &err);
            bkt_ok((st == BK_OK && finite_point(&p)) ||
                       ((st == BK_ETOL || st == BK_EDOM || st == BK_ERANGE) && err.msg[0]),
                   "wide peak %zu tau=%g: status %d %s", i, taus[k], (int)st,
                   st == BK_OK ? "" : err.msg);
            double n[8];
            bk_confined_modes_info info;
            st = bk_confined_modes(c, taus[k], 1e-10, 1e-16, 8, n, NULL, NULL, NULL, NULL, &info,
                                   &err);
            bkt_ok((st == BK_OK && info.rows >= 1 && info.rows <= 8) ||
                       ((st == BK_ETOL || st == BK_EDOM || st == BK_ERANGE) && err.msg[0]),
                   "wide peak %zu tau=%g: modes status %d rows %zu", i, taus[k], (int)st,
                   st == BK_OK ? info.rows : 0);
        }
        bk_confined_free(c);
    }
}

int main(void)
{
    bk_library_init();
    test_tables();
    test_ode();
    test_physics();
    test_hard();
    test_wide_peaks();
    test_api();
    return bkt_done("test_confined");
}
