/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_api.c — the request layer shared by the CLI and the daemon:
 * normalised keys, every 400 class, 422 mapping, CSV, determinism, and a
 * bounded random-word robustness run (never a crash, never a 500). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "api.h"
#include "bk_test.h"
#include "buckle/buckle.h"

/* words: NULL-terminated "k=v" list */
static bk_query *mkq(const char *const *words)
{
    bk_query *q = bk_query_new();
    for (; *words; words++)
        if (bk_query_add_word(q, *words) != 0)
            bk_query_add(q, *words, NULL);
    return q;
}

static char *key_of(const char *ep, const char *const *words, int *status)
{
    bk_query *q = mkq(words);
    bk_request *r;
    bk_response resp;
    memset(&resp, 0, sizeof resp);
    char *key = NULL;
    if (bk_api_prepare(ep, q, &r, &resp) == 0) {
        key = strdup(bk_request_key(r));
        bk_request_free(r);
        *status = 200;
    } else {
        *status = resp.status;
    }
    bk_response_clear(&resp);
    bk_query_free(q);
    return key;
}

static void call(const char *ep, const char *const *words, bk_response *resp)
{
    bk_query *q = mkq(words);
    bk_api_handle(ep, q, resp);
    bk_query_free(q);
}

static void test_keys(void)
{
    int s1, s2, s3;
    char *a = key_of("alpha", (const char *[]){"beta=2", "tol=1e-10", NULL}, &s1);
    char *b = key_of("alpha", (const char *[]){"tol=0.0000000001", "beta=2.0", NULL}, &s2);
    char *c = key_of("alpha", (const char *[]){"beta=2e0", NULL}, &s3);
    bkt_ok(a && b && c && strcmp(a, b) == 0 && strcmp(a, c) == 0,
           "order, spelling and defaults give one key: %s | %s | %s", a ? a : "-", b ? b : "-",
           c ? c : "-");
    bkt_ok(a && strcmp(a, "alpha?beta=2&tol=1e-10") == 0, "key form: %s", a ? a : "-");
    free(a);
    free(b);
    free(c);
    a = key_of("profile", (const char *[]){"type=II", "beta=2", "xi=0.5,1.0,2", NULL}, &s1);
    b = key_of("profile", (const char *[]){"xi=.5,1,2e0", "beta=2", "type=II", NULL}, &s2);
    bkt_ok(a && b && strcmp(a, b) == 0, "list spelling normalised: %s", a ? a : "-");
    free(a);
    free(b);
    a = key_of("profile", (const char *[]){"type=II", "beta=2", NULL}, &s1);
    b = key_of("profile", (const char *[]){"type=II", "beta=2", "xi_max=10", "n=201", NULL}, &s2);
    bkt_ok(a && b && strcmp(a, b) == 0, "grid defaults filled in: %s", a ? a : "-");
    free(a);
    free(b);
    a = key_of("profile", (const char *[]){"type=II", "beta=2", "format=json", NULL}, &s1);
    b = key_of("profile", (const char *[]){"type=II", "beta=2", "format=csv", NULL}, &s2);
    bkt_ok(a && b && strcmp(a, b) != 0, "format is part of the key");
    free(a);
    free(b);
}

static void expect(const char *ep, const char *const *words, int status, const char *slug,
                   const char *param)
{
    bk_response r;
    call(ep, words, &r);
    json_t *j = json_loads(r.body ? r.body : "", 0, NULL);
    const char *type = json_string_value(json_object_get(j, "type"));
    const char *p = json_string_value(json_object_get(j, "param"));
    char want[96];
    snprintf(want, sizeof want, "/problems/%s", slug ? slug : "");
    int ok = r.status == status;
    if (status != 200) {
        ok = ok && r.content_type && strcmp(r.content_type, "application/problem+json") == 0 &&
             type && strcmp(type, want) == 0 &&
             json_integer_value(json_object_get(j, "status")) == status &&
             json_string_value(json_object_get(j, "detail")) &&
             json_string_value(json_object_get(j, "title"));
        if (param)
            ok = ok && p && strcmp(p, param) == 0;
    }
    bkt_ok(ok, "%s %s%s -> %d %s (got %d: %.200s)", ep, words[0] ? words[0] : "",
           words[0] && words[1] ? " ..." : "", status, slug ? slug : "", r.status,
           r.body ? r.body : "");
    json_decref(j);
    bk_response_clear(&r);
}

static void test_errors(void)
{
    expect("alpha", (const char *[]){"beta=2", NULL}, 200, NULL, NULL);
    expect("alpha", (const char *[]){NULL}, 400, "missing-parameter", "beta");
    expect("alpha", (const char *[]){"beta=abc", NULL}, 400, "invalid-parameter", "beta");
    expect("alpha", (const char *[]){"beta=", NULL}, 400, "invalid-parameter", "beta");
    expect("alpha", (const char *[]){"beta=nan", NULL}, 400, "invalid-parameter", "beta");
    expect("alpha", (const char *[]){"beta=inf", NULL}, 400, "invalid-parameter", "beta");
    /* a number no double holds: 422, never silently infinite or 0 (issue 13) */
    expect("alpha", (const char *[]){"beta=1e999", NULL}, 422, "out-of-range", "beta");
    expect("alpha", (const char *[]){"beta=1e-400", NULL}, 422, "out-of-range", "beta");
    /* an unknown name: the nearest known one is suggested, before "required" */
    expect("alpha", (const char *[]){"Beta=2", NULL}, 400, "unknown-parameter", "Beta");
    expect("bulk", (const char *[]){"spectrum=flat", "N=100", "tau=1", NULL}, 400,
           "unknown-parameter", "N");
    expect("alpha", (const char *[]){"beta=2 ", NULL}, 400, "invalid-parameter", "beta");
    expect("alpha", (const char *[]){"beta=2", "beta=2", NULL}, 400, "duplicate-parameter",
           "beta");
    expect("alpha", (const char *[]){"beta=2", "gamma=1", NULL}, 400, "unknown-parameter",
           "gamma");
    expect("alpha", (const char *[]){"beta=2", "flag", NULL}, 400, "unknown-parameter", "flag");
    expect("alpha", (const char *[]){"beta=2", "tol=0", NULL}, 400, "invalid-parameter", "tol");
    expect("alpha", (const char *[]){"beta=2", "tol=1", NULL}, 400, "invalid-parameter", "tol");
    expect("alpha", (const char *[]){"beta=2", "format=csv", NULL}, 400, "invalid-parameter",
           "format");
    expect("alpha", (const char *[]){"beta=0.8", NULL}, 422, "outside-domain", "beta");
    expect("alpha", (const char *[]){"beta=3", NULL}, 422, "outside-domain", "beta");
    expect("nope", (const char *[]){NULL}, 404, "not-found", NULL);
    /* outside the bounds of openapi.yaml: 400 naming what was sent (issue 13) */
    expect("alpha/curve", (const char *[]){"beta_min=0.5", NULL}, 400, "invalid-parameter",
           "beta_min");
    expect("alpha/curve", (const char *[]){"beta_min=2", "beta_max=3.5", NULL}, 400,
           "invalid-parameter", "beta_max");
    expect("alpha/curve", (const char *[]){"beta_min=2", "beta_max=1.5", NULL}, 400,
           "invalid-parameter", "beta_max");
    expect("alpha/curve", (const char *[]){"n=0", NULL}, 400, "invalid-parameter", "n");
    expect("alpha/curve", (const char *[]){"n=2.5", NULL}, 400, "invalid-parameter", "n");
    expect("alpha/curve", (const char *[]){"n=1e9", NULL}, 400, "invalid-parameter", "n");
    expect("exponents", (const char *[]){"beta=7", NULL}, 200, NULL, NULL);
    expect("profile", (const char *[]){"beta=2", NULL}, 400, "missing-parameter", "type");
    expect("profile", (const char *[]){"type=III", "beta=2", NULL}, 400, "invalid-parameter",
           "type");
    expect("profile", (const char *[]){"type=I", "beta=0", NULL}, 400, "missing-parameter",
           "alpha_inf");
    expect("profile", (const char *[]){"type=II", "beta=2", "alpha_inf=1", NULL}, 400,
           "invalid-parameter", "alpha_inf");
    expect("profile", (const char *[]){"type=II", "beta=2", "xi=1,,2", NULL}, 400,
           "invalid-parameter", "xi");
    expect("profile", (const char *[]){"type=II", "beta=2", "xi=-1", NULL}, 400,
           "invalid-parameter", "xi");
    expect("profile", (const char *[]){"type=II", "beta=2", "xi=1", "n=5", NULL}, 400,
           "invalid-parameter", "xi");
    expect("profile", (const char *[]){"type=II", "beta=2", "n=1", NULL}, 400,
           "invalid-parameter", "n");
    expect("profile", (const char *[]){"type=II", "beta=0.8", NULL}, 422, "outside-domain",
           "beta");
    expect("profile", (const char *[]){"type=I", "beta=0", "alpha_inf=0.3", NULL}, 422,
           "no-solution", "alpha_inf");
    expect("profile", (const char *[]){"type=I", "beta=1.5", "alpha_inf=1", NULL}, 422,
           "outside-domain", "beta");
    /* the advice names what this endpoint can take: a smaller u_max */
    expect("amplification", (const char *[]){"alpha=400", NULL}, 422, "out-of-range", "u_max");
    expect("amplification", (const char *[]){"alpha=400", "u_max=0.8", NULL}, 200, NULL, NULL);
    expect("amplification", (const char *[]){"alpha=-1", NULL}, 400, "invalid-parameter",
           "alpha");
    expect("amplification", (const char *[]){"alpha=2", "n=5", NULL}, 200, NULL, NULL);
}

static void test_bodies(void)
{
    bk_response r1, r2;
    call("alpha", (const char *[]){"beta=2", NULL}, &r1);
    call("alpha", (const char *[]){"tol=1e-10", "beta=2.0", NULL}, &r2);
    bkt_ok(r1.status == 200 && r2.status == 200 && strcmp(r1.body, r2.body) == 0,
           "same normalised query, same bytes");
    json_t *j = json_loads(r1.body, 0, NULL);
    bkt_ok(fabs(json_real_value(json_object_get(j, "alpha")) - 0.1462874573800864) < 1e-15 &&
               strcmp(json_string_value(json_object_get(j, "regime")), "II") == 0 &&
               json_is_object(json_object_get(j, "exponents")) &&
               json_is_object(json_object_get(j, "accuracy")),
           "alpha body fields: %s", r1.body);
    /* the shortest round-trip digits (16 here; %.17g would print 0.14628745738008631) */
    bkt_ok(strstr(r1.body, "\"alpha\":0.1462874573800863,") != NULL, "shortest digits");
    json_decref(j);
    bk_response_clear(&r1);
    bk_response_clear(&r2);

    call("profile", (const char *[]){"type=II", "beta=2", "xi=0,0.5,1", "format=csv", NULL}, &r1);
    bkt_ok(r1.status == 200 && strncmp(r1.content_type, "text/csv", 8) == 0 &&
               strncmp(r1.body, "# buckle " BK_VERSION ", API v1: GET /v1/profile?", 30) == 0 &&
               strstr(r1.body, "\nxi,psi,psi_prime,chi,sqrt_alpha_chi\n") != NULL,
           "CSV header: %.60s", r1.body);
    int rows = 0, comments = 0;
    for (const char *p = r1.body; *p; p++) {
        rows += *p == '\n';
        comments += *p == '#' && (p == r1.body || p[-1] == '\n');
    }
    bkt_ok(rows == 4 + 1 + 5 && comments == 6,
           "CSV: request and 5 column comments, header, 3 rows (%d lines, %d comments)", rows,
           comments);
    bk_response_clear(&r1);

    call("profile", (const char *[]){"type=I", "beta=0", "alpha_inf=1", "n=11", "xi_max=5", NULL},
         &r1);
    j = json_loads(r1.body, 0, NULL);
    bkt_ok(r1.status == 200 && json_array_size(json_object_get(j, "chi")) == 11 &&
               json_object_get(j, "alpha_c") && !json_object_get(j, "sqrt_alpha_chi"),
           "type I body: 11 points, alpha_c, no sqrt_alpha_chi");
    json_decref(j);
    bk_response_clear(&r1);

    call("exponents", (const char *[]){"beta=3.5", NULL}, &r1);
    bkt_ok(r1.status == 200 && strstr(r1.body, "\"regime\":\"ground\"") &&
               strstr(r1.body, "\"exponents\":null"),
           "ground state exponents: %s", r1.body);
    bk_response_clear(&r1);
    bkt_ok(bk_api_exit_code(200) == 0 && bk_api_exit_code(400) == 2 &&
               bk_api_exit_code(404) == 2 && bk_api_exit_code(422) == 3 &&
               bk_api_exit_code(503) == 4,
           "exit codes");
}

/* Random words from a small alphabet of keys and values: a bounded run in
 * which every answer is a 200, 400, 404 or 422 with a well-formed body. */
static void test_random_words(void)
{
    static const char *eps[] = {"alpha",   "alpha/curve",   "exponents",
                                "profile", "amplification", "zzz"};
    static const char *keys[] = {"beta",     "tol",    "type",  "alpha_inf", "xi",
                                 "xi_max",   "n",      "alpha", "u_max",     "beta_min",
                                 "beta_max", "format", "x"};
    static const char *vals[] = {"2", "0.8",       "-5",        "1e-12", "1e300", "-1e300", "0",
                                 "I", "II",        "csv",       "json",  "1,2,3", "nan",    "",
                                 "3", "1.0000001", "2.9999999", "1e-7",  "7",     "0.5,1e6"};
    unsigned seed = 2385;
    int bad = 0;
    for (int it = 0; it < 3000; it++) {
        bk_query *q = bk_query_new();
        seed = seed * 1103515245u + 12345u;
        const char *ep = eps[(seed >> 16) % 6];
        int nw = (int)((seed >> 8) % 5);
        for (int w = 0; w < nw; w++) {
            seed = seed * 1103515245u + 12345u;
            bk_query_add(q, keys[(seed >> 16) % 13], vals[(seed >> 4) % 20]);
        }
        bk_response r;
        bk_api_handle(ep, q, &r);
        int ok = (r.status == 200 || r.status == 400 || r.status == 404 || r.status == 422) &&
                 r.body && r.body_len == strlen(r.body);
        if (ok && strncmp(r.content_type, "text/csv", 8) != 0) {
            /* jansson refuses NaN and Inf: a body that parses holds none */
            json_t *j = json_loads(r.body, 0, NULL);
            ok = j != NULL && (r.status == 200 || json_is_string(json_object_get(j, "detail")));
            json_decref(j);
        } else if (ok) {
            ok = strstr(r.body, "nan") == NULL && strstr(r.body, "inf") == NULL;
        }
        if (!ok && bad++ < 5)
            printf("random words: /%s -> %d %.200s\n", ep, r.status, r.body);
        bk_response_clear(&r);
        bk_query_free(q);
    }
    bkt_ok(bad == 0, "3000 random requests: all well-formed 200/400/404/422 (%d bad)", bad);
}

/* The wire's number spelling (src/api/args.c): every double reads back as
 * itself, and its length is the shortest "%.Pg" that does (P = 1..17, by
 * brute force), except for rare doubles next to a power of two, counted. */
void bkp_format_double(char *buf, size_t len, double v);

static int shortest_len(double v)
{
    char b[48];
    for (int p = 1; p <= 17; p++) {
        snprintf(b, sizeof b, "%.*e", p - 1, v);
        if (strtod(b, NULL) == v)
            return p;
    }
    return 17;
}

static int digits_of(const char *s)
{
    int n = 0, lead = 1;
    for (; *s && *s != 'e'; s++) {
        if (*s < '0' || *s > '9')
            continue;
        if (lead && *s == '0')
            continue; /* leading zeros of 0.00123 */
        lead = 0;
        n++;
    }
    return n ? n : 1;
}

static void test_numbers(void)
{
    static const double edge[] = {0.0,
                                  1.0,
                                  0.1,
                                  1e-12,
                                  1e20,
                                  1e300,
                                  5e-324,
                                  2.2250738585072014e-308,
                                  1.7976931348623157e308,
                                  9007199254740993.0,
                                  0.3,
                                  2.0 / 3.0,
                                  -1.5e-7,
                                  123456789012345680.0};
    uint64_t x = 0x9e3779b97f4a7c15u;
    int bad = 0, longer = 0, n = 0;
    char buf[48];
    for (int i = 0; i < 200000 + (int)(sizeof edge / sizeof edge[0]); i++) {
        double v;
        if (i < (int)(sizeof edge / sizeof edge[0])) {
            v = edge[i];
        } else {
            x ^= x << 13, x ^= x >> 7, x ^= x << 17;
            memcpy(&v, &x, sizeof v);
            if (!isfinite(v))
                continue;
            if (i % 2)
                v = (double)(x >> 11) * 0x1p-53 * pow(10.0, (double)(int)(x % 40) - 20.0);
        }
        n++;
        bkp_format_double(buf, sizeof buf, v);
        if (strtod(buf, NULL) != v || strchr(buf, '+') || strstr(buf, "e0") || strstr(buf, "e-0"))
            bad++;
        if (digits_of(buf) > shortest_len(v))
            longer++;
    }
    bkt_ok(bad == 0,
           "numbers: %d doubles all read back as themselves, exponent without + "
           "or leading zeros (%d bad)",
           n, bad);
    bkt_ok(longer * 1000 < n, "numbers: shortest digits for all but %d of %d doubles", longer, n);
    printf("note: %d of %d doubles one digit longer than the shortest\n", longer, n);
    bkp_format_double(buf, sizeof buf, 1e-12);
    bkt_ok(strcmp(buf, "1e-12") == 0, "1e-12 is \"1e-12\" (%s)", buf);
    bkp_format_double(buf, sizeof buf, 1e-5);
    bkt_ok(strcmp(buf, "1e-5") == 0, "1e-5 is \"1e-5\" (%s)", buf);
}

int main(void)
{
    bk_library_init();
    json_object_seed(1);
    test_keys();
    test_errors();
    test_bodies();
    test_random_words();
    test_numbers();
    return bkt_done("test_api");
}
