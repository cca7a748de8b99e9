/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_similarity.c — F_beta series, alpha_beta and the exponent table.
 * References: tests/ref/alpha.tsv (mpmath, >= 30 digits; tests/ref/make_refs.py)
 * and, for F_beta itself, an independent GSL QAGIU quadrature of its integral. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>

#include "bk_test.h"
#include "buckle/similarity.h"

/* alpha_beta against the mpmath table: rel. error <= 1e-12 at tol = 1e-13 and
 * the error estimate is never below the true error. */
static void test_alpha_table(void)
{
    bkt_table t = bkt_read_table(BK_REF_DIR, "alpha.tsv");
    bkt_ok(t.nrow >= 40, "alpha.tsv has >= 40 rows (%d)", t.nrow);
    int near1 = 0, near3 = 0;
    double worst = 0.0;
    for (int r = 0; r < t.nrow; r++) {
        double beta = BKT_AT(t, r, 0), ref = BKT_AT(t, r, 1);
        bk_value a;
        bk_error err;
        enum bk_status st = bk_similarity_alpha(beta, 1e-13, &a, &err);
        bkt_ok(st == BK_OK, "alpha(beta=%.17g) status %d %s", beta, st, err.msg);
        if (st != BK_OK)
            continue;
        double e = fabs(a.val - ref);
        worst = fmax(worst, e / ref);
        bkt_ok(e <= 1e-12 * ref, "alpha(%.17g) = %.17g, ref %.17g, rel err %.3g <= 1e-12", beta,
               a.val, ref, e / ref);
        bkt_ok(a.err >= e, "alpha(%.17g): estimate %.3g >= true error %.3g", beta, a.err, e);
        near1 += beta - 1.0 <= 1e-3;
        near3 += 3.0 - beta <= 1e-3;
    }
    bkt_ok(near1 >= 3 && near3 >= 3, "table is dense near both ends (%d, %d)", near1, near3);
    printf("alpha_beta: worst relative error %.3g over %d betas\n", worst, t.nrow);
    free(t.v);
}

static void test_alpha_checks(void)
{
    /* DESIGN 1.3 check values */
    static const double ref[][2] = {
        {2.0, 0.1462874573800864}, {1.5, 0.4654597428107587}, {2.5, 0.02914929734570414}};
    for (int i = 0; i < 3; i++) {
        bk_value a;
        bkt_ok(bk_similarity_alpha(ref[i][0], 1e-13, &a, NULL) == BK_OK &&
                   fabs(a.val - ref[i][1]) <= 4e-16 * ref[i][1] + a.err,
               "alpha(%g) = %.17g vs %.16g", ref[i][0], a.val, ref[i][1]);
    }
    /* sqrt(alpha_2) = 0.3824754...: the paper's 0.386 is a misprint */
    bk_value a;
    BKT_OK(bk_similarity_alpha(2.0, 1e-12, &a, NULL));
    bkt_ok(fabs(sqrt(a.val) - 0.3824754) < 1e-7, "sqrt(alpha_2) = %.10g", sqrt(a.val));
}

/* The series against GSL QAGIU of the defining integral (independent). */
typedef struct {
    double beta, psi;
} fpar;

static double f_integrand(double q, void *p)
{
    const fpar *f = p;
    return pow(q, -f->beta) * expm1(2.0 * q * q * (f->psi - q * q));
}

static void test_fbeta_quadrature(void)
{
    static const double cases[][2] = {{1.5, 0.3}, {2.0, 0.7649}, {2.0, 1.9}, {2.385, 0.21},
                                      {1.2, 2.2}, {2.7, 0.05},   {2.0, -0.4}};
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fpar p = {cases[i][0], cases[i][1]};
        gsl_function F = {f_integrand, &p};
        double v0, e0, v1, e1;
        /* split at q = 1: QAGS on [0,1] (endpoint singularity), QAGIU above */
        gsl_integration_qags(&F, 0.0, 1.0, 0.0, 1e-13, 2000, w, &v0, &e0);
        gsl_integration_qagiu(&F, 1.0, 0.0, 1e-13, 2000, w, &v1, &e1);
        bk_value Fv, dF, H;
        enum bk_status st = bk_similarity_fbeta(p.beta, p.psi, 1e-12, &Fv, &dF, &H, NULL);
        double ref = v0 + v1, qerr = e0 + e1;
        bkt_ok(st == BK_OK && fabs(Fv.val - ref) <= 1e-10 * fabs(ref) + qerr + Fv.err,
               "F_%g(%g) = %.15g, quadrature %.15g +- %.2g", p.beta, p.psi, Fv.val, ref, qerr);
        /* F' and H by central differences of the series */
        double h = 1e-5;
        bk_value Fp, Fm, Hp, Hm;
        BKT_OK(bk_similarity_fbeta(p.beta, p.psi + h, 1e-12, &Fp, NULL, &Hp, NULL));
        BKT_OK(bk_similarity_fbeta(p.beta, p.psi - h, 1e-12, &Fm, NULL, &Hm, NULL));
        double dnum = (Fp.val - Fm.val) / (2 * h), hnum = (Hp.val - Hm.val) / (2 * h);
        bkt_ok(fabs(dnum - dF.val) <= 1e-8 * fmax(1.0, fabs(dF.val)),
               "F'_%g(%g) = %.12g vs difference %.12g", p.beta, p.psi, dF.val, dnum);
        bkt_ok(fabs(hnum - Fv.val) <= 1e-8 * fmax(1.0, fabs(Fv.val)),
               "H'_%g(%g) = %.12g vs F %.12g", p.beta, p.psi, hnum, Fv.val);
    }
    gsl_integration_workspace_free(w);
    bk_value H0;
    bkt_ok(bk_similarity_fbeta(2.0, 0.0, 1e-12, NULL, NULL, &H0, NULL) == BK_OK && H0.val == 0.0,
           "H(0) = 0");
}

/* The root: F_beta(psi_inf) = 0 within its error. */
static void test_root_residual(void)
{
    for (double beta = 1.05; beta < 3.0; beta += 0.1) {
        bk_value a, F;
        BKT_OK(bk_similarity_alpha(beta, 1e-13, &a, NULL));
        BKT_OK(bk_similarity_fbeta(beta, 2.0 * sqrt(a.val), 1e-12, &F, NULL, NULL, NULL));
        bkt_ok(fabs(F.val) <= 4.0 * F.err + 1e-300, "F_%g(psi_inf) = %.3g within %.3g", beta,
               F.val, F.err);
    }
}

/* Hard cases: beta within 1e-6 (and closer) of 1 and 3, every tol
 * 1e-2 .. 1e-14; each row pins the status at each tol (as GSL's TEST_SF
 * rows do): within 1e-15 of beta = 1 alpha overflows (BK_ERANGE), and near
 * beta = 3 tol = 1e-14 is out of reach (BK_ETOL). */
#define HARD_NTOL 13 /* tol = 1e-2, 1e-3, ..., 1e-14 */
static const struct {
    double beta;
    enum bk_status status[HARD_NTOL];
} hard_rows[] = {
#define OK13                                                                                     \
    {                                                                                            \
        BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK,      \
            BK_OK                                                                                \
    }
#define OK12_ETOL                                                                                \
    {                                                                                            \
        BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK, BK_OK,      \
            BK_ETOL                                                                              \
    }
#define ERANGE13                                                                                 \
    {                                                                                            \
        BK_ERANGE, BK_ERANGE, BK_ERANGE, BK_ERANGE, BK_ERANGE, BK_ERANGE, BK_ERANGE, BK_ERANGE,  \
            BK_ERANGE, BK_ERANGE, BK_ERANGE, BK_ERANGE, BK_ERANGE                                \
    }
    {.beta = 1.0 + 1e-6, .status = OK13},       {.beta = 1.0 + 1e-9, .status = OK13},
    {.beta = 1.0 + 1e-12, .status = OK13},      {.beta = 1.0 + 1e-15, .status = ERANGE13},
    {.beta = 3.0 - 1e-6, .status = OK12_ETOL},  {.beta = 3.0 - 1e-9, .status = OK12_ETOL},
    {.beta = 3.0 - 1e-12, .status = OK12_ETOL}, {.beta = 3.0 - 4e-16, .status = OK12_ETOL},
    {.beta = 1.0 + 3e-16, .status = ERANGE13},  {.beta = 2.9999999, .status = OK12_ETOL},
#undef OK13
#undef OK12_ETOL
#undef ERANGE13
};

static void test_hard_cases(void)
{
    size_t nrows = sizeof hard_rows / sizeof hard_rows[0], solved = 0, cases = 0;
    for (size_t i = 0; i < nrows; i++) {
        double beta = hard_rows[i].beta, tol = 1e-2;
        for (int j = 0; j < HARD_NTOL; j++, tol /= 10.0) {
            bk_value a = {-1.0, -1.0};
            bk_error err;
            bk_error_clear(&err);
            enum bk_status st = bk_similarity_alpha(beta, tol, &a, &err);
            enum bk_status want = hard_rows[i].status[j];
            cases++;
            bkt_ok(st == want, "alpha(%.17g, tol %g): status %s, expected %s (\"%s\")", beta, tol,
                   bk_strerror(st), bk_strerror(want), err.msg);
            if (st == BK_OK) {
                solved++;
                bkt_ok(isfinite(a.val) && a.val > 0.0 && isfinite(a.err) && a.err >= 0.0 &&
                           a.err <= tol * a.val,
                       "alpha(%.17g, tol %g) = %.17g +- %.3g", beta, tol, a.val, a.err);
            } else {
                bkt_ok(err.msg[0] != '\0' && err.status == st, "alpha(%.17g, tol %g): \"%s\"",
                       beta, tol, err.msg);
            }
        }
    }
    bkt_ok(cases == 130 && solved == 99, "hard cases: %zu of %zu solved (99 of 130 expected)",
           solved, cases);
    /* the two ends behave as the theory says: alpha ~ (3-beta)^2 c and
     * grows without bound (like log 1/(beta-1)) towards beta = 1 */
    bk_value a1, a2, b1, b2;
    BKT_OK(bk_similarity_alpha(3.0 - 1e-6, 1e-12, &a1, NULL));
    BKT_OK(bk_similarity_alpha(3.0 - 2e-6, 1e-12, &a2, NULL));
    bkt_ok(fabs(a2.val / a1.val - 4.0) < 1e-4, "alpha ~ (3-beta)^2 near 3: ratio %.8g",
           a2.val / a1.val);
    BKT_OK(bk_similarity_alpha(1.0 + 1e-6, 1e-12, &b1, NULL));
    BKT_OK(bk_similarity_alpha(1.0 + 1e-3, 1e-12, &b2, NULL));
    bkt_ok(b1.val > b2.val && b2.val > 2.7, "alpha grows towards beta = 1 (%g > %g)", b1.val,
           b2.val);
}

/* bk_regime_of: both sides of beta = 1 and 3, the infinities and NaN. */
static void test_regime_of(void)
{
    static const struct {
        double beta;
        enum bk_regime want;
    } rows[] = {
        {.beta = -INFINITY, .want = BK_REGIME_I},
        {.beta = -1e300, .want = BK_REGIME_I},
        {.beta = 1.0, .want = BK_REGIME_I},
        {.beta = 1.0 + DBL_EPSILON, .want = BK_REGIME_II}, /* the next double */
        {.beta = 2.0, .want = BK_REGIME_II},
        {.beta = 3.0 - 2.0 * DBL_EPSILON, .want = BK_REGIME_II}, /* the previous double */
        {.beta = 3.0, .want = BK_REGIME_GROUND},
        {.beta = INFINITY, .want = BK_REGIME_GROUND},
        {.beta = NAN, .want = BK_REGIME_GROUND},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
        bkt_ok(bk_regime_of(rows[i].beta) == rows[i].want, "regime of beta = %.17g: %s, want %s",
               rows[i].beta, bk_regime_name(bk_regime_of(rows[i].beta)),
               bk_regime_name(rows[i].want));
}

static void test_domain(void)
{
    bk_value a;
    bk_error err;
    enum bk_status st = bk_similarity_alpha(0.8, 1e-10, &a, &err);
    bkt_ok(st == BK_EDOM && strstr(err.msg, "type I") && strstr(err.msg, "cutoff") &&
               strcmp(err.param, "beta") == 0,
           "beta = 0.8: type I, needs a cutoff (\"%s\")", err.msg);
    st = bk_similarity_alpha(1.0, 1e-10, &a, &err);
    bkt_ok(st == BK_EDOM, "beta = 1: domain");
    st = bk_similarity_alpha(3.0, 1e-10, &a, &err);
    bkt_ok(st == BK_EDOM && strstr(err.msg, "ground"), "beta = 3: ground state (\"%s\")",
           err.msg);
    bkt_ok(bk_similarity_alpha(NAN, 1e-10, &a, &err) == BK_EINVAL, "beta = NaN: invalid");
    bkt_ok(bk_similarity_alpha(INFINITY, 1e-10, &a, &err) == BK_EINVAL, "beta = inf: invalid");
    bkt_ok(bk_similarity_alpha(2.0, 0.0, &a, &err) == BK_EINVAL, "tol = 0: invalid");
    bkt_ok(bk_similarity_alpha(2.0, 1e-16, &a, &err) == BK_EINVAL, "tol = 1e-16: invalid");
    bkt_ok(bk_similarity_alpha(2.0, NAN, &a, &err) == BK_EINVAL, "tol = NaN: invalid");
    bkt_ok(bk_similarity_alpha(2.0, 0.5, &a, &err) == BK_EINVAL, "tol = 0.5: invalid");
    bkt_ok(bk_similarity_fbeta(2.0, 13.0, 1e-10, NULL, NULL, NULL, &err) == BK_EDOM,
           "F at psi = 13: domain");
    bkt_ok(bk_similarity_fbeta(0.5, 1.0, 1e-10, NULL, NULL, NULL, &err) == BK_EDOM,
           "F at beta = 0.5: domain");
    /* psi far negative: alternating series, the estimate must say so */
    bk_value F;
    st = bk_similarity_fbeta(2.0, -9.0, 1e-12, &F, NULL, NULL, &err);
    bkt_ok(st == BK_ETOL || (st == BK_OK && F.err <= 1e-12 * fabs(F.val)),
           "F at psi = -9: status %d", st);
}

static void test_exponents(void)
{
    bk_exponents e;
    bkt_ok(bk_similarity_exponents(2.0, &e, NULL) == BK_OK && e.regime == BK_REGIME_II &&
               e.tension == -0.5 && e.boundary_layer == 0.125 && e.end_to_end_short == 0.375 &&
               e.end_to_end_long == 0.25,
           "beta = 2: II, -1/2, 1/8, 3/8, 1/4");
    bkt_ok(bk_similarity_exponents(0.5, &e, NULL) == BK_OK && e.regime == BK_REGIME_I &&
               e.boundary_layer == 0.25 && e.end_to_end_short == 0.25 && e.end_to_end_long == 0.0,
           "beta = 0.5: I, delta = rho< = 1/4, rho> = 0 (delta R saturates)");
    bkt_ok(bk_similarity_exponents(1.0, &e, NULL) == BK_OK && e.regime == BK_REGIME_I,
           "beta = 1: I");
    bkt_ok(bk_similarity_exponents(3.0, &e, NULL) == BK_OK && e.regime == BK_REGIME_GROUND &&
               !e.has_power_laws,
           "beta = 3: ground");
    bkt_ok(bk_similarity_exponents(2.385, &e, NULL) == BK_OK &&
               fabs(e.boundary_layer - (3 - 2.385) / 8) < 1e-16 &&
               fabs(e.end_to_end_long - (2.385 - 1) / 4) < 1e-16,
           "beta = 2.385: delta = (3-beta)/8, rho> = (beta-1)/4");
    bkt_ok(bk_similarity_exponents(NAN, &e, NULL) == BK_EINVAL, "NaN: invalid");
    bkt_ok(strcmp(bk_regime_name(BK_REGIME_GROUND), "ground") == 0, "regime names");
}

int main(void)
{
    bk_library_init();
    test_regime_of();
    test_alpha_table();
    test_alpha_checks();
    test_fbeta_quadrature();
    test_root_residual();
    test_hard_cases();
    test_domain();
    test_exponents();
    return bkt_done("test_similarity");
}
