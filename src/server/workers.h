/* SPDX-License-Identifier: GPL-3.0-or-later */
/* workers.h — buckled's compute pool: a fixed number of threads taking jobs
 * from a bounded queue, so that computations never run on libmicrohttpd's
 * I/O threads (issue 11, item 4), shared fairly between client addresses
 * (item 3):
 *  - each address may have at most share jobs waiting (beyond those
 *    running), so one address filling the queue gets its own 503s while
 *    the others still queue;
 *  - a free worker takes the oldest waiting job of the address that has
 *    the fewest jobs running, so one address keeping every worker busy
 *    does not delay another's first job beyond the end of one computation.
 *
 * Use:  switch (bks_pool_reserve(p, who)) { case 0: ... bks_pool_push(p, fn, job, who); ... }
 * A reservation is a promise of a queue slot: reserve first, then do what
 * must happen before the job may run (suspend the connection), then push.
 *
 * Thread safety: all functions may be called from any thread; one mutex
 * guards the queue and the waiting/running fields of every bks_client.
 * bks_pool_free runs every job still queued (so that each suspended
 * connection is resumed), then joins the threads. */
#ifndef BUCKLE_SERVER_WORKERS_H
#define BUCKLE_SERVER_WORKERS_H

#include <stddef.h>

#include "clients.h"

typedef struct bks_pool bks_pool;
typedef void (*bks_job_fn)(void *job);

/* nthreads >= 1 threads, at most capacity >= 1 jobs waiting, at most
 * share >= 1 of them from one address; NULL on failure. */
bks_pool *bks_pool_new(int nthreads, size_t capacity, size_t share)
    __attribute__((warn_unused_result));

enum bks_reserve { BKS_RESERVED = 0, BKS_QUEUE_FULL = -1, BKS_SHARE_FULL = -2 };
/* A slot for a job of who (NULL: an address without a record, counted as
 * one anonymous client). */
enum bks_reserve bks_pool_reserve(bks_pool *p, bks_client *who);
/* Queue a job into a slot reserved for who (cannot fail).  A worker calls
 * fn(job), counts the job finished, then calls deliver(job): after deliver
 * the pool no longer touches who, so deliver may end its connection. */
void bks_pool_push(bks_pool *p, bks_job_fn fn, bks_job_fn deliver, void *job, bks_client *who);

typedef struct bks_pool_stats {
    size_t waiting, running, threads, capacity, share;
    unsigned long queue_full, share_full; /* refused reservations */
} bks_pool_stats;
void bks_pool_stats_get(bks_pool *p, bks_pool_stats *st);
void bks_pool_free(bks_pool *p); /* NULL-safe */

#endif
