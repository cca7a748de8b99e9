/* SPDX-License-Identifier: GPL-3.0-or-later */
/* metrics.h — the daemon's counters, rendered in the Prometheus text
 * exposition format (version 0.0.4) by /metrics.
 *
 * Series:  buckled_requests_total{endpoint,code}, buckled_request_duration_seconds
 * (histogram per endpoint), buckled_requests_in_flight, buckled_connections_open,
 * buckled_solver_calls_total, buckled_solver_seconds_total, buckled_cache_*,
 * buckled_queue_* and buckled_workers_* (the compute pool), buckled_clients_open,
 * buckled_rejections_total{reason} (load refusals) and buckled_gate_* (the
 * accept loop).
 * All updates are lock-free (C11 atomics); endpoint labels are fixed at
 * init so the series set is bounded whatever the clients send. */
#ifndef BUCKLE_SERVER_METRICS_H
#define BUCKLE_SERVER_METRICS_H

#include <stddef.h>

#include "cache.h"

typedef struct bks_metrics bks_metrics;

/* labels: NULL-terminated endpoint labels; "other" is appended for
 * everything else. */
bks_metrics *bks_metrics_new(const char *const *labels) __attribute__((warn_unused_result));
void bks_metrics_free(bks_metrics *m);

/* Index of label (the "other" index if unknown). */
int bks_metrics_label(const bks_metrics *m, const char *label);

void bks_metrics_request_begin(bks_metrics *m);
void bks_metrics_request_end(bks_metrics *m, int label, int status, double seconds);
long bks_metrics_in_flight(const bks_metrics *m);
void bks_metrics_connection(bks_metrics *m, int delta);
long bks_metrics_connections(const bks_metrics *m);
void bks_metrics_solver(bks_metrics *m, double seconds);

/* The load: compute queue, workers, per-client and connection limits. */
typedef struct bks_load_stats {
    size_t queue_waiting, queue_capacity, queue_share, workers_busy, workers, clients;
    long gate_waiting;
    unsigned long queue_full, share_full;         /* 503: queue full, client's share full */
    unsigned long client_limit, connection_limit; /* closed at accept                     */
    unsigned long header_timeouts, refused_heads; /* the gate                             */
} bks_load_stats;

/* The exposition text (malloc'd, NUL-terminated), or NULL. */
char *bks_metrics_render(const bks_metrics *m, const bks_cache_stats *cs,
                         const bks_load_stats *ls, size_t *len);

#endif
