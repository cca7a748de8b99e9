/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_boundary.c — type I and type II boundary-layer profiles.
 * References: tests/ref/profile2.tsv, profile1.tsv, alpha_c.tsv (mpmath, >= 30
 * digits, with ODE cross-checks; tests/ref/make_refs.py). */
#include <float.h>
#include <math.h>

#include "bk_test.h"
#include "buckle/boundary.h"
#include "buckle/similarity.h"

#define TOL 1e-11
#define CHI_ERR 1e-9

/* Rows of one (beta[, alpha_inf]) case are consecutive in the tables. */
static void test_type2_table(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "profile2.tsv");
    bkt_ok(t.nrow > 50, "profile2.tsv has rows (%d)", t.nrow);
    double worst = 0.0, bmin = 3, bmax = 1;
    for (int r0 = 0; r0 < t.nrow;) {
        double beta = BKT_AT(t, r0, 0);
        int r1 = r0;
        while (r1 < t.nrow && BKT_AT(t, r1, 0) == beta)
            r1++;
        int n = r1 - r0;
        double xi[64], psi[64], dpsi[64], chi[64];
        for (int i = 0; i < n && i < 64; i++)
            xi[i] = BKT_AT(t, r0 + i, 1);
        bk_profile_info info;
        bk_error err;
        enum bk_status st =
            bk_boundary_type2(beta, xi, (size_t)n, TOL, psi, dpsi, chi, &info, &err);
        bkt_ok(st == BK_OK, "type II beta=%g: status %d %s", beta, st, err.msg);
        for (int i = 0; i < n && st == BK_OK; i++) {
            double ep = fabs(psi[i] - BKT_AT(t, r0 + i, 2));
            double ed = fabs(dpsi[i] - BKT_AT(t, r0 + i, 3));
            double ec = fabs(chi[i] - BKT_AT(t, r0 + i, 4));
            worst = fmax(worst, ec);
            bkt_ok(ec <= CHI_ERR, "type II beta=%g xi=%g: chi %.17g ref %.17g err %.3g", beta,
                   xi[i], chi[i], BKT_AT(t, r0 + i, 4), ec);
            bkt_ok(ep <= CHI_ERR * fmax(1.0, info.psi_inf) && ed <= 1e-8 * fmax(1.0, dpsi[0]),
                   "type II beta=%g xi=%g: psi err %.3g, psi' err %.3g", beta, xi[i], ep, ed);
            bkt_ok(ec <= fmax(TOL, info.err_chi) && ep <= fmax(TOL, info.err_psi),
                   "type II beta=%g xi=%g: error within max(tol, estimate %.3g)", beta, xi[i],
                   info.err_chi);
            if (xi[i] == 0.0)
                bkt_ok(fabs(info.psi_prime_0 - BKT_AT(t, r0 + i, 3)) <=
                           fmax(1e-10 * info.psi_prime_0, info.psi_prime_0_err),
                       "type II beta=%g: psi'(0) %.17g ref %.17g", beta, info.psi_prime_0,
                       BKT_AT(t, r0 + i, 3));
        }
        bmin = fmin(bmin, beta);
        bmax = fmax(bmax, beta);
        r0 = r1;
    }
    bkt_ok(bmin <= 1.05 && bmax >= 2.95, "type II table spans beta %g .. %g", bmin, bmax);
    printf("type II: worst chi error %.3g at tol %g\n", worst, TOL);
    free(t.v);
}

static void test_type1_table(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "profile1.tsv");
    bkt_ok(t.nrow > 50, "profile1.tsv has rows (%d)", t.nrow);
    double worst = 0.0;
    int cases = 0;
    for (int r0 = 0; r0 < t.nrow;) {
        double beta = BKT_AT(t, r0, 0), ainf = BKT_AT(t, r0, 1);
        int r1 = r0;
        while (r1 < t.nrow && BKT_AT(t, r1, 0) == beta && BKT_AT(t, r1, 1) == ainf)
            r1++;
        int n = r1 - r0;
        double xi[64], psi[64], dpsi[64], chi[64];
        for (int i = 0; i < n && i < 64; i++)
            xi[i] = BKT_AT(t, r0 + i, 2);
        bk_profile_info info;
        bk_error err;
        enum bk_status st =
            bk_boundary_type1(beta, ainf, xi, (size_t)n, TOL, psi, dpsi, chi, &info, &err);
        bkt_ok(st == BK_OK, "type I beta=%g alpha_inf=%g: status %d %s", beta, ainf, st, err.msg);
        cases++;
        for (int i = 0; i < n && st == BK_OK; i++) {
            double ec = fabs(chi[i] - BKT_AT(t, r0 + i, 5));
            double ep = fabs(psi[i] - BKT_AT(t, r0 + i, 3));
            worst = fmax(worst, ec);
            bkt_ok(ec <= CHI_ERR && ep <= CHI_ERR,
                   "type I beta=%g alpha_inf=%g xi=%g: chi %.17g ref %.17g err %.3g, psi err "
                   "%.3g",
                   beta, ainf, xi[i], chi[i], BKT_AT(t, r0 + i, 5), ec, ep);
            bkt_ok(ec <= fmax(TOL, info.err_chi),
                   "type I beta=%g alpha_inf=%g xi=%g: error %.3g within max(tol, %.3g)", beta,
                   ainf, xi[i], ec, info.err_chi);
            if (xi[i] == 0.0)
                bkt_ok(fabs(info.psi_prime_0 - BKT_AT(t, r0 + i, 4)) <=
                           fmax(1e-9 * info.psi_prime_0, info.psi_prime_0_err),
                       "type I beta=%g alpha_inf=%g: psi'(0) %.17g ref %.17g", beta, ainf,
                       info.psi_prime_0, BKT_AT(t, r0 + i, 4));
        }
        r0 = r1;
    }
    bkt_ok(cases >= 20, "type I table has %d cases", cases);
    printf("type I: worst chi error %.3g at tol %g over %d cases\n", worst, TOL, cases);
    free(t.v);
}

static void test_bound_table(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "alpha_c.tsv");
    bkt_ok(t.nrow >= 5, "alpha_c.tsv rows (%d)", t.nrow);
    for (int r = 0; r < t.nrow; r++) {
        double beta = BKT_AT(t, r, 0), ref = BKT_AT(t, r, 1);
        bk_value ac;
        bk_error err;
        enum bk_status st = bk_boundary_type1_bound(beta, 1e-12, &ac, &err);
        bkt_ok(st == BK_OK && fabs(ac.val - ref) <= 1e-12 * ref &&
                   fabs(ac.val - ref) <= ac.err + 1e-15 * ref,
               "alpha_c(%g) = %.17g ref %.17g (est %.3g)", beta, ac.val, ref, ac.err);
    }
    bk_value ac;
    bkt_ok(bk_boundary_type1_bound(-1.5, 1e-10, &ac, NULL) == BK_OK && ac.val == 0.0,
           "beta <= -1: no bound");
    free(t.v);
}

/* Properties on a fine grid: chi(0) = 0, chi monotone, chi -> 1, psi -> psi_inf. */
static void check_properties(const char *what, const double *xi, const double *psi,
                             const double *chi, size_t n, double psi_inf, double err)
{
    bkt_ok(chi[0] == 0.0 && psi[0] == 0.0, "%s: chi(0) = psi(0) = 0", what);
    size_t bad = 0;
    for (size_t i = 1; i < n; i++)
        bad += chi[i] < chi[i - 1] - 2.0 * err;
    bkt_ok(bad == 0, "%s: chi monotone (%zu decreases)", what, bad);
    bkt_ok(fabs(chi[n - 1] - 1.0) <= 1e-9 && fabs(psi[n - 1] - psi_inf) <= 1e-9 * psi_inf,
           "%s: chi(%g) = %.17g -> 1, psi -> psi_inf", what, xi[n - 1], chi[n - 1]);
    for (size_t i = 0; i < n; i++)
        if (!(isfinite(chi[i]) && isfinite(psi[i]) && chi[i] >= -err && chi[i] <= 1.0 + err)) {
            bkt_ok(0, "%s: chi(%g) = %g in [0, 1]", what, xi[i], chi[i]);
            return;
        }
}

#define NG 400
static void test_properties(void)
{
    static double xi[NG], psi[NG], dpsi[NG], chi[NG];
    for (int i = 0; i < NG - 1; i++)
        xi[i] = 40.0 * i / (NG - 2.0) * (i / (NG - 2.0)); /* denser near the wall */
    xi[NG - 1] = 1e6;
    char what[96];
    bk_profile_info info;
    for (double beta = 1.05; beta <= 2.951; beta += 0.1) {
        bk_error err;
        enum bk_status st = bk_boundary_type2(beta, xi, NG, TOL, psi, dpsi, chi, &info, &err);
        snprintf(what, sizeof what, "type II beta=%.3g", beta);
        bkt_ok(st == BK_OK, "%s: status %d %s", what, st, err.msg);
        if (st == BK_OK)
            check_properties(what, xi, psi, chi, NG, info.psi_inf, info.err_chi);
    }
    static const double b1[] = {-5, -1, 0, 0.5};
    static const double a1[] = {-1.01, 1, 3, 10, 100, 1000}; /* -x: x times the bound */
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 6; j++) {
            double ainf = a1[j];
            if (ainf < 0.0) {
                bk_value ac;
                if (bk_boundary_type1_bound(b1[i], 1e-12, &ac, NULL) != BK_OK || ac.val == 0.0)
                    continue;
                ainf = -ainf * ac.val;
            }
            bk_error err;
            enum bk_status st =
                bk_boundary_type1(b1[i], ainf, xi, NG, TOL, psi, dpsi, chi, &info, &err);
            snprintf(what, sizeof what, "type I beta=%g alpha_inf=%.6g", b1[i], ainf);
            bkt_ok(st == BK_OK, "%s: status %d %s", what, st, err.msg);
            if (st == BK_OK)
                check_properties(what, xi, psi, chi, NG, 1.0, info.err_chi);
        }
}

/* Type I tends to min(xi, 1) as alpha_inf grows, from below. */
static void test_type1_limit(void)
{
    double xi[41], psi[41], chi[41];
    for (int i = 0; i < 41; i++)
        xi[i] = 0.05 * i;
    for (int b = 0; b < 2; b++) {
        double beta = b ? 0.5 : -1.0, prev = INFINITY;
        for (double a = 1.0; a <= 1000.0; a *= 10.0) {
            bk_profile_info info;
            BKT_OK(bk_boundary_type1(beta, a, xi, 41, 1e-10, psi, NULL, chi, &info, NULL));
            double dev = 0.0;
            int below = 1;
            for (int i = 0; i < 41; i++) {
                double lim = fmin(xi[i], 1.0);
                dev = fmax(dev, fabs(chi[i] - lim));
                below &= chi[i] <= lim + 1e-12;
            }
            bkt_ok(dev < prev && below,
                   "beta=%g alpha_inf=%g: max |chi - min(xi,1)| = %.3g "
                   "decreases, from below",
                   beta, a, dev);
            prev = dev;
        }
        bkt_ok(prev < 0.03, "beta=%g alpha_inf=1e3: chi within %.3g of min(xi,1)", beta, prev);
    }
}

/* Hard cases: beta within 1e-6 of 1 and 3, alpha_inf at its bound x(1 +- 1e-6),
 * xi up to 1e6, tol 1e-2 .. 1e-14: a correct answer within its estimate or
 * the status the row pins (as GSL's TEST_SF rows do), never NaN. */
#define T2_NTOL 13 /* tol = 1e-2, 1e-3, ..., 1e-14 */
#define T1_NTOL 7  /* tol = 1e-2, 1e-4, ..., 1e-14 */
#define OK12_ETOL                                                                                \
    {                                                                                            \
        BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK,      \
            BK_ETOL                                                                              \
    }
static const struct {
    double beta;
    enum bk_status status[T2_NTOL];
} t2_rows[] = {
    {.beta = 1.0 + 1e-6, .status = OK12_ETOL},
    {.beta = 1.0 + 1e-4,
     .status = {BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK,
                BK_OK, BK_OK}},
    {.beta = 3.0 - 1e-4, .status = OK12_ETOL},
    {.beta = 3.0 - 1e-6, .status = OK12_ETOL},
};
#undef OK12_ETOL
/* type I at alpha_inf = alpha_c (1 + side 1e-6): below the bound no
 * solution at any tol, above it every tol but 1e-14 */
static const struct {
    double beta;
    int side;
    enum bk_status status[T1_NTOL];
} t1_rows[] = {
#define NOSOL7                                                                                   \
    {                                                                                            \
        BK_ENOSOL, BK_ENOSOL, BK_ENOSOL, BK_ENOSOL, BK_ENOSOL, BK_ENOSOL, BK_ENOSOL              \
    }
#define OK6_ETOL                                                                                 \
    {                                                                                            \
        BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_ETOL                                        \
    }
    {.beta = 0.0, .side = -1, .status = NOSOL7},  {.beta = 0.0, .side = 1, .status = OK6_ETOL},
    {.beta = 0.5, .side = -1, .status = NOSOL7},  {.beta = 0.5, .side = 1, .status = OK6_ETOL},
    {.beta = -0.5, .side = -1, .status = NOSOL7}, {.beta = -0.5, .side = 1, .status = OK6_ETOL},
#undef NOSOL7
#undef OK6_ETOL
};

static void test_hard_cases(void)
{
    double xi[] = {0.0, 1e-3, 0.3, 1.0, 3.0, 30.0, 1e3, 1e6};
    size_t n = sizeof xi / sizeof xi[0];
    double psi[8], dpsi[8], chi[8];
    size_t cases = 0, solved = 0;
    for (size_t b = 0; b < sizeof t2_rows / sizeof t2_rows[0]; b++) {
        double beta = t2_rows[b].beta, tol = 1e-2;
        for (int j = 0; j < T2_NTOL; j++, tol /= 10.0) {
            bk_profile_info info;
            bk_error err;
            bk_error_clear(&err);
            enum bk_status st = bk_boundary_type2(beta, xi, n, tol, psi, dpsi, chi, &info, &err);
            enum bk_status want = t2_rows[b].status[j];
            cases++;
            bkt_ok(st == want, "type II beta=%.17g tol=%g: status %s, expected %s (%s)", beta,
                   tol, bk_strerror(st), bk_strerror(want), err.msg);
            int finite = 1;
            for (size_t i = 0; i < n; i++)
                finite &= isfinite(psi[i]) && isfinite(chi[i]) && isfinite(dpsi[i]);
            if (st == BK_OK) {
                solved++;
                bkt_ok(finite && info.err_chi <= tol && chi[0] == 0.0 &&
                           fabs(chi[n - 1] - 1.0) <= tol,
                       "type II beta=%.17g tol=%g: ok, est %.3g", beta, tol, info.err_chi);
            } else {
                bkt_ok(err.msg[0] && err.status == st, "type II beta=%.17g tol=%g: %s", beta, tol,
                       err.msg);
            }
        }
    }
    for (size_t b = 0; b < sizeof t1_rows / sizeof t1_rows[0]; b++) {
        double beta = t1_rows[b].beta, tol = 1e-2;
        bk_value ac;
        bkt_ok(bk_boundary_type1_bound(beta, 1e-13, &ac, NULL) == BK_OK, "bound at beta=%g",
               beta);
        double ainf = ac.val * (1.0 + t1_rows[b].side * 1e-6);
        for (int j = 0; j < T1_NTOL; j++, tol /= 100.0) {
            bk_profile_info info;
            bk_error err;
            bk_error_clear(&err);
            enum bk_status st =
                bk_boundary_type1(beta, ainf, xi, n, tol, psi, dpsi, chi, &info, &err);
            enum bk_status want = t1_rows[b].status[j];
            cases++;
            bkt_ok(st == want,
                   "type I beta=%g alpha_inf=bound(1%+de-6) tol=%g: status %s, "
                   "expected %s (%s)",
                   beta, t1_rows[b].side, tol, bk_strerror(st), bk_strerror(want), err.msg);
            if (st == BK_ENOSOL) {
                bkt_ok(strstr(err.msg, "alpha_c") != NULL, "type I no solution: \"%s\"", err.msg);
            } else if (st == BK_OK) {
                solved++;
                int finite = 1;
                for (size_t i = 0; i < n; i++)
                    finite &= isfinite(psi[i]) && isfinite(chi[i]);
                bkt_ok(finite && info.err_chi <= tol && info.psi_prime_0 > 0.0 &&
                           info.psi_prime_0 < 0.05,
                       "type I beta=%g alpha_inf=bound(1+1e-6) tol=%g: psi'(0) = %.3g, est "
                       "%.3g",
                       beta, tol, info.psi_prime_0, info.err_chi);
            } else {
                bkt_ok(err.msg[0] && err.status == st, "type I beta=%g near bound tol=%g: %s",
                       beta, tol, err.msg);
            }
        }
    }
    bkt_ok(cases == 94 && solved == 67, "hard cases: %zu of %zu solved (67 of 94 expected)",
           solved, cases);
    /* near beta = 3 the layer is thin, chi ~ 1 - exp(-k xi) with k = sqrt(F'(psi_inf));
     * compare with the profile of a slightly different beta: continuity */
    bk_profile_info i1, i2;
    double x1[] = {1e-4}, c1, c2;
    BKT_OK(bk_boundary_type2(3.0 - 1e-6, x1, 1, 1e-10, NULL, NULL, &c1, &i1, NULL));
    BKT_OK(bk_boundary_type2(3.0 - 1.001e-6, x1, 1, 1e-10, NULL, NULL, &c2, &i2, NULL));
    bkt_ok(fabs(c1 - c2) < 1e-3, "type II continuous near beta = 3 (%g vs %g)", c1, c2);

    /* the near-bound profile against an independent check: psi'(0) = 2 sqrt(K0)
     * with K0 ~ (dK0/dalpha) 1e-6 alpha_c > 0, vanishing at the bound */
    bk_value ac;
    BKT_OK(bk_boundary_type1_bound(0.0, 1e-13, &ac, NULL));
    bk_profile_info a, b;
    double x0[] = {0.0};
    BKT_OK(bk_boundary_type1(0.0, ac.val * (1 + 1e-6), x0, 1, 1e-8, NULL, NULL, NULL, &a, NULL));
    BKT_OK(bk_boundary_type1(0.0, ac.val * (1 + 4e-6), x0, 1, 1e-8, NULL, NULL, NULL, &b, NULL));
    bkt_ok(fabs(b.psi_prime_0 / a.psi_prime_0 - 2.0) < 1e-3,
           "psi'(0) ~ sqrt(alpha_inf - alpha_c): ratio %.6g", b.psi_prime_0 / a.psi_prime_0);
}

static void test_domain(void)
{
    double xi[] = {0.0, 1.0}, psi[2], chi[2];
    bk_error err;
    bkt_ok(bk_boundary_type2(0.8, xi, 2, 1e-10, psi, NULL, chi, NULL, &err) == BK_EDOM &&
               strstr(err.msg, "type I"),
           "type II at beta = 0.8: use type I (\"%s\")", err.msg);
    bkt_ok(bk_boundary_type2(3.2, xi, 2, 1e-10, psi, NULL, chi, NULL, &err) == BK_EDOM,
           "type II at beta = 3.2: domain");
    bkt_ok(bk_boundary_type1(1.5, 1.0, xi, 2, 1e-10, psi, NULL, chi, NULL, &err) == BK_EDOM &&
               strstr(err.msg, "type II"),
           "type I at beta = 1.5: use type II (\"%s\")", err.msg);
    bkt_ok(bk_boundary_type1(0.0, -1.0, xi, 2, 1e-10, psi, NULL, chi, NULL, &err) == BK_EINVAL,
           "alpha_inf < 0: invalid");
    bkt_ok(bk_boundary_type1(0.0, 0.2, xi, 2, 1e-10, psi, NULL, chi, NULL, &err) == BK_ENOSOL,
           "alpha_inf below the bound: no solution");
    double bad[] = {-1.0};
    bkt_ok(bk_boundary_type2(2.0, bad, 1, 1e-10, psi, NULL, chi, NULL, &err) == BK_EINVAL,
           "xi < 0: invalid");
    double nan[] = {NAN};
    bkt_ok(bk_boundary_type1(0.0, 1.0, nan, 1, 1e-10, psi, NULL, chi, NULL, &err) == BK_EINVAL,
           "xi = NaN: invalid");
    bkt_ok(bk_boundary_type2(2.0, xi, 0, 1e-10, psi, NULL, chi, NULL, &err) == BK_EINVAL,
           "n = 0: invalid");
    bkt_ok(bk_boundary_type2(2.0, xi, 2, 1e-17, psi, NULL, chi, NULL, &err) == BK_EINVAL,
           "tol = 1e-17: invalid");
    bkt_ok(bk_boundary_type1(0.0, 1e5, xi, 2, 1e-10, psi, NULL, chi, NULL, &err) == BK_EDOM,
           "alpha_inf = 1e5: domain, says what to ask");
    /* beta <= -1: any alpha_inf > 0 works */
    bkt_ok(bk_boundary_type1(-5.0, 0.01, xi, 2, 1e-10, psi, NULL, chi, NULL, &err) == BK_OK,
           "beta = -5, alpha_inf = 0.01: exists (%s)", err.msg);
}

int main(void)
{
    bk_library_init();
    test_type2_table();
    test_type1_table();
    test_bound_table();
    test_properties();
    test_type1_limit();
    test_hard_cases();
    test_domain();
    return bkt_done("test_boundary");
}
