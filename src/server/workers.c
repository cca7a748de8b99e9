/* SPDX-License-Identifier: GPL-3.0-or-later */
/* workers.c — the compute pool (workers.h): an array of waiting jobs in
 * arrival order (capacity slots, so a pick and its removal cost at most
 * capacity steps), a mutex and a condition variable; workers run at
 * nice +10. */
#define _GNU_SOURCE /* gettid */
#include "workers.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#define BKS_WORKER_NICE 10

typedef struct {
    bks_job_fn fn, deliver;
    void *job;
    bks_client *who;
} slot;

struct bks_pool {
    pthread_mutex_t mu;
    pthread_cond_t work;
    slot *wait; /* waiting jobs, oldest first */
    size_t cap, share, count, reserved, running;
    bks_client anon; /* jobs of connections without a client record */
    unsigned long queue_full, share_full;
    int stop, nthreads;
    pthread_t *th;
};

/* The next job: the oldest of the address with the fewest jobs running. */
static slot take(bks_pool *p)
{
    size_t best = 0;
    for (size_t i = 1; i < p->count && p->wait[best].who->running > 0; i++)
        if (p->wait[i].who->running < p->wait[best].who->running)
            best = i;
    slot s = p->wait[best];
    memmove(&p->wait[best], &p->wait[best + 1], (p->count - best - 1) * sizeof *p->wait);
    p->count--;
    p->reserved--;
    s.who->waiting--;
    s.who->running++;
    p->running++;
    return s;
}

static void *worker(void *arg)
{
    bks_pool *p = arg;
    /* computations yield the CPU to the I/O threads: with every core busy
     * computing, /healthz and cache hits are still answered at once (Linux
     * applies the nice value per thread) */
    setpriority(PRIO_PROCESS, (id_t)gettid(), getpriority(PRIO_PROCESS, 0) + BKS_WORKER_NICE);
    pthread_mutex_lock(&p->mu);
    for (;;) {
        while (p->count == 0 && !p->stop)
            pthread_cond_wait(&p->work, &p->mu);
        if (p->count == 0)
            break; /* stopping and nothing left */
        slot s = take(p);
        pthread_mutex_unlock(&p->mu);
        s.fn(s.job);
        pthread_mutex_lock(&p->mu);
        s.who->running--;
        p->running--;
        pthread_mutex_unlock(&p->mu);
        s.deliver(s.job); /* may close the connection and free who */
        pthread_mutex_lock(&p->mu);
    }
    pthread_mutex_unlock(&p->mu);
    return NULL;
}

bks_pool *bks_pool_new(int nthreads, size_t capacity, size_t share)
{
    if (nthreads < 1 || capacity < 1 || share < 1)
        return NULL;
    bks_pool *p = calloc(1, sizeof *p);
    if (p == NULL)
        return NULL;
    p->wait = calloc(capacity, sizeof *p->wait);
    p->th = calloc((size_t)nthreads, sizeof *p->th);
    p->cap = capacity;
    p->share = share;
    if (p->wait == NULL || p->th == NULL || pthread_mutex_init(&p->mu, NULL) != 0) {
        free(p->wait);
        free(p->th);
        free(p);
        return NULL;
    }
    pthread_cond_init(&p->work, NULL);
    for (int i = 0; i < nthreads; i++) {
        if (pthread_create(&p->th[i], NULL, worker, p) != 0)
            break;
        p->nthreads++;
    }
    if (p->nthreads == 0) {
        bks_pool_free(p);
        return NULL;
    }
    return p;
}

enum bks_reserve bks_pool_reserve(bks_pool *p, bks_client *who)
{
    if (who == NULL)
        who = &p->anon;
    pthread_mutex_lock(&p->mu);
    enum bks_reserve r = BKS_RESERVED;
    if (p->stop || p->reserved >= p->cap) {
        r = BKS_QUEUE_FULL;
        p->queue_full++;
    } else if (who->waiting >= p->share) {
        r = BKS_SHARE_FULL;
        p->share_full++;
    } else {
        p->reserved++;
        who->waiting++; /* counted from the reservation on */
    }
    pthread_mutex_unlock(&p->mu);
    return r;
}

void bks_pool_push(bks_pool *p, bks_job_fn fn, bks_job_fn deliver, void *job, bks_client *who)
{
    pthread_mutex_lock(&p->mu);
    p->wait[p->count++] = (slot){fn, deliver, job, who ? who : &p->anon};
    pthread_cond_signal(&p->work);
    pthread_mutex_unlock(&p->mu);
}

void bks_pool_stats_get(bks_pool *p, bks_pool_stats *st)
{
    pthread_mutex_lock(&p->mu);
    st->waiting = p->count;
    st->running = p->running;
    st->threads = (size_t)p->nthreads;
    st->capacity = p->cap;
    st->share = p->share;
    st->queue_full = p->queue_full;
    st->share_full = p->share_full;
    pthread_mutex_unlock(&p->mu);
}

void bks_pool_free(bks_pool *p)
{
    if (p == NULL)
        return;
    pthread_mutex_lock(&p->mu);
    p->stop = 1;
    pthread_cond_broadcast(&p->work);
    pthread_mutex_unlock(&p->mu);
    for (int i = 0; i < p->nthreads; i++)
        pthread_join(p->th[i], NULL);
    pthread_cond_destroy(&p->work);
    pthread_mutex_destroy(&p->mu);
    free(p->wait);
    free(p->th);
    free(p);
}
