/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_hardening.c — issue 11 at the library level:
 *  1. threads: four threads solve the same confined spectra (the continuum
 *     branch uses the binomial and Bell tables that were lazily filled
 *     statics) and the scene; every result must equal the serial one bit
 *     for bit.  Under the ThreadSanitizer build (deploy/test.sh) this is
 *     the regression test for the binom[][] race.
 *  2. the interrupt hook (buckle/status.h): solvers stop with BK_ECANCELED
 *     within a bounded number of polls, and the request layer answers 422
 *     deadline-exceeded naming the parameter to relax;
 *  3. POST /scene: the last grid point of a profile is L itself (it was
 *     rounded above L for 24 of 495 (L, n) pairs), and n x times is capped. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "api.h"
#include "bk_test.h"
#include "buckle/buckle.h"

/* ---- 1. threads ------------------------------------------------------------ */

static const bk_spectrum specs[] = {
    {BK_SPECTRUM_POWER, 1e6, 0.5, 0, 0},
    {BK_SPECTRUM_FLAT, 1e20, 0, 0, 0},
    {BK_SPECTRUM_PEAKED, 1e20, 0, 1e16, 1e16},
    {BK_SPECTRUM_POWER, 1e300, 2.0, 0, 0},
};
static const double taus[] = {1e-30, 1e-20, 1e-14, 1e-9, 1e-3}; /* continuum, direct */
#define NS (sizeof specs / sizeof specs[0])
#define NT (sizeof taus / sizeof taus[0])
#define NTHREADS 4

typedef struct {
    double phi[NS][NT], Phi[NS][NT];
    int st[NS][NT];
    char *scene;
} results;

static const char scene_body[] =
    "{\"rod\": {\"L\": 10e-6, \"lp\": 17e-6}, \"solvent\": {\"eta\": 1e-3, \"T\": 293.15},"
    " \"initial\": {\"spectrum\": \"thermal\"}, \"times\": [1e-6, 1e-4, 1e-2, 1],"
    " \"observables\": [\"tension_mid\", \"tension_profile\", \"lambda\"], \"n\": 9}";

static void *solve_all(void *arg)
{
    results *r = arg;
    for (size_t i = 0; i < NS; i++) {
        bk_error err;
        bk_confined *c = bk_confined_alloc(&specs[i], &err);
        for (size_t k = 0; k < NT; k++) {
            bk_confined_point p;
            memset(&p, 0, sizeof p);
            r->st[i][k] = c ? (int)bk_confined_solve(c, taus[k], 1e-10, &p, &err) : -1;
            r->phi[i][k] = p.phi.val;
            r->Phi[i][k] = p.Phi.val;
        }
        bk_confined_free(c);
    }
    bk_response resp;
    bk_api_handle_json("scene", scene_body, strlen(scene_body), &resp);
    r->scene = resp.body;
    resp.body = NULL;
    bk_response_clear(&resp);
    return NULL;
}

static void test_threads(void)
{
    /* the threads first: a table filled lazily on first use would be
     * filled by all of them at once (what ThreadSanitizer reported) */
    static results serial, par[NTHREADS];
    pthread_t th[NTHREADS];
    for (int t = 0; t < NTHREADS; t++)
        pthread_create(&th[t], NULL, solve_all, &par[t]);
    for (int t = 0; t < NTHREADS; t++)
        pthread_join(th[t], NULL);
    solve_all(&serial);
    int solved = 0;
    for (size_t i = 0; i < NS; i++)
        for (size_t k = 0; k < NT; k++)
            solved += serial.st[i][k] == BK_OK;
    bkt_ok(solved >= 16, "threads: %d of %zu serial solves succeed", solved, NS * NT);
    for (int t = 0; t < NTHREADS; t++) {
        int same = memcmp(serial.phi, par[t].phi, sizeof serial.phi) == 0 &&
                   memcmp(serial.Phi, par[t].Phi, sizeof serial.Phi) == 0 &&
                   memcmp(serial.st, par[t].st, sizeof serial.st) == 0;
        bkt_ok(same, "thread %d: confined results bit-identical to the serial ones", t);
        bkt_ok(serial.scene && par[t].scene && strcmp(serial.scene, par[t].scene) == 0,
               "thread %d: scene body identical to the serial one", t);
        free(par[t].scene);
    }
    free(serial.scene);
}

/* ---- 2. the interrupt hook --------------------------------------------------- */

typedef struct {
    int calls, stop_after;
} counter;

static int count_hook(void *ctx)
{
    counter *k = ctx;
    return ++k->calls > k->stop_after;
}

static json_t *handle(const char *ep, const char *const *words, int *status)
{
    bk_query *q = bk_query_new();
    for (; *words; words++)
        bk_query_add_word(q, *words);
    bk_response r;
    bk_api_handle(ep, q, &r);
    bk_query_free(q);
    *status = r.status;
    json_t *j = json_loads(r.body ? r.body : "", 0, NULL);
    bk_response_clear(&r);
    return j;
}

static void check_cut(const char *what, json_t *j, int st, const char *param)
{
    const char *type = json_string_value(json_object_get(j, "type"));
    const char *p = json_string_value(json_object_get(j, "param"));
    bkt_ok(st == 422 && type && strcmp(type, "/problems/deadline-exceeded") == 0 && p &&
               strcmp(p, param) == 0,
           "%s: 422 deadline-exceeded param %s (got %d %s %s)", what, param, st,
           type ? type : "-", p ? p : "-");
}

/* Count every poll of a large /bulk, then stop it at the last, which must
 * be the encoder's: the answer is the deadline 422 that says so. */
static void check_encoder_cut(const char *what, const char *const *words, int csv)
{
    int hs;
    counter k = {0, 1 << 30};
    bk_interrupt_set(count_hook, &k);
    json_t *j = handle("bulk", words, &hs);
    bk_interrupt_set(NULL, NULL);
    bkt_ok(hs == 200 && (j == NULL) == csv, "%s, uncut: 200 and %s (%d)", what,
           csv ? "not JSON" : "JSON", hs);
    json_decref(j);
    int total = k.calls;
    k = (counter){0, total - 1};
    bk_interrupt_set(count_hook, &k);
    j = handle("bulk", words, &hs);
    bk_interrupt_set(NULL, NULL);
    check_cut(what, j, hs, "tau");
    const char *detail = json_string_value(json_object_get(j, "detail"));
    bkt_ok(detail && strstr(detail, "encoded"), "... %s: the encoding was cut (%d polls): %s",
           what, total, detail ? detail : "-");
    json_decref(j);
}

static void test_interrupt(void)
{
    bk_error err;
    bkt_ok(bk_interrupted() == 0, "no hook: never interrupted");
    bk_confined *c = bk_confined_alloc(&specs[0], &err);
    double tau[50];
    bk_confined_point pts[50];
    for (int i = 0; i < 50; i++)
        tau[i] = 1e-8 * pow(1.3, i);
    counter k = {0, 10};
    bk_interrupt_set(count_hook, &k);
    enum bk_status st = bk_confined_history(c, tau, 50, 1e-10, pts, &err);
    bk_interrupt_set(NULL, NULL);
    bkt_ok(st == BK_ECANCELED && k.calls == 11,
           "history of 50 taus stops at the 11th poll: status %d, %d polls", (int)st, k.calls);
    st = bk_confined_history(c, tau, 50, 1e-10, pts, &err);
    bkt_ok(st == BK_OK, "hook removed: the same history solves (status %d)", (int)st);
    bk_confined_free(c);
    bkt_ok(strcmp(bk_strerror(BK_ECANCELED), "unknown status") != 0, "BK_ECANCELED has a name");

    int hs;
    k = (counter){0, 3};
    bk_interrupt_set(count_hook, &k);
    json_t *j = handle("bulk",
                       (const char *[]){"spectrum=flat", "n_max=1e20", "tau_min=1e-9",
                                        "tau_max=1", "n=100", NULL},
                       &hs);
    bk_interrupt_set(NULL, NULL);
    check_cut("bulk, 100 taus, cut after 3", j, hs, "tau");
    json_decref(j);
    k = (counter){0, 5};
    bk_interrupt_set(count_hook, &k);
    j = handle("alpha/curve", (const char *[]){"beta_min=1.1", "beta_max=2.9", "n=1000", NULL},
               &hs);
    bk_interrupt_set(NULL, NULL);
    check_cut("alpha/curve, n = 1000, cut after 5", j, hs, "n");
    json_decref(j);

    /* the encoding of the body counts in the deadline, JSON and CSV alike */
    const char *const big[] = {"spectrum=flat", "n_max=1e20", "tau_min=1e-9",
                               "tau_max=1",     "n=20000",    NULL};
    const char *const big_csv[] = {
        "spectrum=flat", "n_max=1e20", "tau_min=1e-9", "tau_max=1", "n=20000",
        "format=csv",    NULL};
    check_encoder_cut("bulk, 20000 taus", big, 0);
    check_encoder_cut("bulk csv, 20000 taus", big_csv, 1);

    k = (counter){0, 1};
    bk_interrupt_set(count_hook, &k);
    bk_response r;
    bk_api_handle_json("scene", scene_body, strlen(scene_body), &r);
    bk_interrupt_set(NULL, NULL);
    j = json_loads(r.body ? r.body : "", 0, NULL);
    check_cut("scene, 4 times, cut after 1", j, r.status, "times");
    json_decref(j);
    bk_response_clear(&r);
}

/* ---- 3. POST /scene grid and caps ----------------------------------------------- */

static int scene_status(const char *body, char *param, size_t plen)
{
    bk_response r;
    bk_api_handle_json("scene", body, strlen(body), &r);
    json_t *j = json_loads(r.body ? r.body : "", 0, NULL);
    const char *p = json_string_value(json_object_get(j, "param"));
    snprintf(param, plen, "%s", p ? p : "");
    json_decref(j);
    int st = r.status;
    bk_response_clear(&r);
    return st;
}

static void test_scene_grid(void)
{
    static const double Ls[] = {1e-5, 2e-5, 3e-6, 7e-6};
    static const int ns[] = {50, 99, 2, 3, 1000};
    int bad = 0, tot = 0;
    char body[512], param[64];
    for (size_t i = 0; i < 4; i++)
        for (size_t k = 0; k < 5; k++) {
            snprintf(body, sizeof body,
                     "{\"rod\": {\"L\": %.17g, \"lp\": 17e-6}, \"solvent\": {\"eta\": 1e-3, "
                     "\"T\": 293.15}, \"initial\": {\"spectrum\": \"thermal\"}, \"times\": "
                     "[1e-3], \"observables\": [\"tension_profile\"], \"n\": %d}",
                     Ls[i], ns[k]);
            int st = scene_status(body, param, sizeof param);
            tot++;
            if (st != 200) {
                bad++;
                printf("  L = %g, n = %d: status %d param %s\n", Ls[i], ns[k], st, param);
            }
        }
    bkt_ok(bad == 0, "profile grids: %d of %d (L, n) pairs fail (rod.L = 1e-5, n = 50 did)", bad,
           tot);
    /* n x times above the cap: 400 naming n, before any work */
    size_t cap = 4096;
    char *big = malloc(cap + 256);
    int w =
        snprintf(big, cap + 256,
                 "{\"rod\": {\"L\": 1e-5, \"lp\": 17e-6}, \"solvent\": {\"eta\": 1e-3, \"T\": "
                 "293.15}, \"initial\": {\"spectrum\": \"thermal\"}, \"observables\": "
                 "[\"tension_profile\"], \"n\": 100000, \"times\": [1");
    for (int t = 1; t < 40; t++)
        w += snprintf(big + w, cap + 256 - (size_t)w, ", %d", t + 1);
    snprintf(big + w, cap + 256 - (size_t)w, "]}");
    int st = scene_status(big, param, sizeof param);
    bkt_ok(st == 400 && strcmp(param, "n") == 0,
           "n = 100000 at 40 times (4e6 points): 400 param n (got %d %s)", st, param);
    free(big);
}

int main(void)
{
    bk_library_init();
    json_object_seed(0);
    test_threads();
    test_interrupt();
    test_scene_grid();
    return bkt_done("test_hardening");
}
