/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Results do not depend on what other threads compute (found by the cache
 * tier's fault test, tests/deploy/fault.py: /bulk bodies from the daemon
 * differed from the CLI's in the last digits under concurrent load, from
 * function-local static work arrays in confined_continuum.c).
 *
 * Each of NREQ bulk/profile/tension requests is answered once alone (the
 * reference), then NTHREADS threads answer all of them ROUNDS times in
 * different orders, at the same time: every body must be byte-identical to
 * the reference. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "bk_test.h"
#include "buckle/status.h"

#define NREQ 24
#define NTHREADS 4
#define ROUNDS 6

static char query[NREQ][160];
static char *ref[NREQ];
static int mismatches[NTHREADS];

static void make_queries(void)
{
    for (int k = 0; k < NREQ; k++) {
        if (k % 3 == 0)
            snprintf(query[k], sizeof query[k],
                     "bulk spectrum=flat n_max=%de12 tau_min=1e-12 tau_max=1e3 n=300", k + 1);
        else if (k % 3 == 1)
            snprintf(query[k], sizeof query[k],
                     "bulk spectrum=power beta=%.2f n_max=1e%d tau_min=1e-9 tau_max=1e2 n=200",
                     0.5 + 0.1 * k, 4 + k % 7);
        else
            snprintf(query[k], sizeof query[k], "profile type=II beta=%.3f xi_max=8 n=100",
                     1.1 + 0.07 * k);
    }
}

static char *answer(int k)
{
    char buf[160], *save = NULL;
    snprintf(buf, sizeof buf, "%s", query[k]);
    const char *ep = strtok_r(buf, " ", &save);
    bk_query *q = bk_query_new();
    for (const char *w = strtok_r(NULL, " ", &save); w; w = strtok_r(NULL, " ", &save))
        bk_query_add_word(q, w);
    bk_response r = {0};
    bk_api_handle(ep, q, &r);
    bk_query_free(q);
    char *body = r.status == 200 ? strdup(r.body) : NULL;
    bk_response_clear(&r);
    return body;
}

static void *worker(void *arg)
{
    int id = (int)(size_t)arg;
    for (int round = 0; round < ROUNDS; round++)
        for (int j = 0; j < NREQ; j++) {
            int k = (j * (2 * id + 1) + round * 7) % NREQ; /* a different order per thread */
            char *b = answer(k);
            if (b == NULL || strcmp(b, ref[k]) != 0)
                mismatches[id]++;
            free(b);
        }
    return NULL;
}

int main(void)
{
    bk_library_init();
    make_queries();
    for (int k = 0; k < NREQ; k++) {
        ref[k] = answer(k);
        bkt_ok(ref[k] != NULL, "reference answer %d (%s)", k, query[k]);
        if (ref[k] == NULL)
            return bkt_done("test_threads");
    }
    pthread_t th[NTHREADS];
    for (int i = 0; i < NTHREADS; i++)
        pthread_create(&th[i], NULL, worker, (void *)(size_t)i);
    int total = 0;
    for (int i = 0; i < NTHREADS; i++) {
        pthread_join(th[i], NULL);
        total += mismatches[i];
    }
    printf("test_threads: %d threads x %d rounds x %d requests: %d bodies differ from the "
           "single-threaded answer\n",
           NTHREADS, ROUNDS, NREQ, total);
    bkt_ok(total == 0, "%d of %d concurrent answers differ", total, NTHREADS * ROUNDS * NREQ);
    for (int k = 0; k < NREQ; k++)
        free(ref[k]);
    return bkt_done("test_threads");
}
