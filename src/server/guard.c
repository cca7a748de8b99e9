/* SPDX-License-Identifier: GPL-3.0-or-later */
/* guard.c — the slow-client guard (guard.h): a doubly linked list of
 * registered sockets and one thread scanning it. */
#include "guard.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <time.h>

struct bks_guarded {
    int fd;
    atomic_int phase;
    _Atomic double t0;   /* start of the current phase */
    atomic_size_t bytes; /* body bytes in BKS_BODY      */
    int cut;
    bks_guarded *prev, *next;
};

struct bks_guard {
    pthread_mutex_t mu;
    pthread_cond_t cv;
    bks_guarded *head;
    double header_timeout;
    long min_rate;
    int stop;
    atomic_ulong cuts;
    pthread_t th;
};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int too_slow(const bks_guard *g, bks_guarded *c, double t)
{
    double dt = t - atomic_load(&c->t0);
    switch (atomic_load(&c->phase)) {
    case BKS_WAIT_HEADER: return dt > g->header_timeout;
    case BKS_BODY: return dt > 1.0 && (double)atomic_load(&c->bytes) < (double)g->min_rate * dt;
    default: return 0;
    }
}

static void *scan(void *arg)
{
    bks_guard *g = arg;
    pthread_mutex_lock(&g->mu);
    while (!g->stop) {
        double t = now();
        for (bks_guarded *c = g->head; c; c = c->next)
            if (!c->cut && too_slow(g, c, t)) {
                c->cut = 1;
                shutdown(c->fd, SHUT_RDWR);
                atomic_fetch_add(&g->cuts, 1);
            }
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 100000000L;
        if (ts.tv_nsec >= 1000000000L) {
            ts.tv_sec++;
            ts.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&g->cv, &g->mu, &ts);
    }
    pthread_mutex_unlock(&g->mu);
    return NULL;
}

bks_guard *bks_guard_new(double header_timeout, long min_rate)
{
    bks_guard *g = calloc(1, sizeof *g);
    if (g == NULL)
        return NULL;
    g->header_timeout = header_timeout;
    g->min_rate = min_rate;
    pthread_mutex_init(&g->mu, NULL);
    pthread_cond_init(&g->cv, NULL);
    if (pthread_create(&g->th, NULL, scan, g) != 0) {
        pthread_cond_destroy(&g->cv);
        pthread_mutex_destroy(&g->mu);
        free(g);
        return NULL;
    }
    return g;
}

void bks_guard_free(bks_guard *g)
{
    if (g == NULL)
        return;
    pthread_mutex_lock(&g->mu);
    g->stop = 1;
    pthread_cond_signal(&g->cv);
    pthread_mutex_unlock(&g->mu);
    pthread_join(g->th, NULL);
    while (g->head) {
        bks_guarded *c = g->head;
        g->head = c->next;
        free(c);
    }
    pthread_cond_destroy(&g->cv);
    pthread_mutex_destroy(&g->mu);
    free(g);
}

bks_guarded *bks_guard_open(bks_guard *g, int fd)
{
    bks_guarded *c = calloc(1, sizeof *c);
    if (c == NULL)
        return NULL;
    c->fd = fd;
    atomic_store(&c->phase, BKS_WAIT_HEADER);
    atomic_store(&c->t0, now());
    pthread_mutex_lock(&g->mu);
    c->next = g->head;
    if (g->head)
        g->head->prev = c;
    g->head = c;
    pthread_mutex_unlock(&g->mu);
    return c;
}

void bks_guard_close(bks_guard *g, bks_guarded *c)
{
    if (c == NULL)
        return;
    pthread_mutex_lock(&g->mu);
    if (c->prev)
        c->prev->next = c->next;
    else
        g->head = c->next;
    if (c->next)
        c->next->prev = c->prev;
    pthread_mutex_unlock(&g->mu);
    free(c);
}

void bks_guard_phase(bks_guarded *c, enum bks_phase p)
{
    if (c == NULL)
        return;
    atomic_store(&c->bytes, 0);
    atomic_store(&c->t0, now());
    atomic_store(&c->phase, (int)p);
}

void bks_guard_body(bks_guarded *c, size_t bytes)
{
    if (c != NULL)
        atomic_fetch_add(&c->bytes, bytes);
}

unsigned long bks_guard_cuts(bks_guard *g)
{
    return atomic_load(&g->cuts);
}
