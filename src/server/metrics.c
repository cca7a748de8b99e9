/* SPDX-License-Identifier: GPL-3.0-or-later */
/* metrics.c — counters and their Prometheus text rendering (metrics.h). */
#include "metrics.h"

#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "buckle/buckle.h"

/* Status codes the daemon answers with; anything else counts as "other". */
static const int codes[] = {200, 204, 304, 400, 404, 405, 406, 412,
                            413, 414, 415, 422, 431, 503, 0};
#define NCODES (sizeof codes / sizeof codes[0])

/* Latency buckets, seconds (upper bounds; +Inf implied). */
static const double bounds[] = {0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                0.1,    0.25,    0.5,    1,     2.5,    5,     10,   30};
#define NBOUNDS (sizeof bounds / sizeof bounds[0])

typedef struct {
    atomic_ullong requests[NCODES];
    atomic_ullong bucket[NBOUNDS + 1];
    atomic_ullong sum_ns;
} per_label;

struct bks_metrics {
    int nlabels;
    char **labels;
    per_label *per;
    atomic_long in_flight, connections;
    atomic_ullong solver_calls, solver_ns;
};

bks_metrics *bks_metrics_new(const char *const *labels)
{
    bks_metrics *m = calloc(1, sizeof *m);
    if (m == NULL)
        return NULL;
    int n = 0;
    while (labels[n])
        n++;
    m->nlabels = n + 1;
    m->labels = calloc((size_t)m->nlabels, sizeof *m->labels);
    m->per = calloc((size_t)m->nlabels, sizeof *m->per);
    if (m->labels == NULL || m->per == NULL) {
        bks_metrics_free(m);
        return NULL;
    }
    for (int i = 0; i < m->nlabels; i++)
        if ((m->labels[i] = strdup(i < n ? labels[i] : "other")) == NULL) {
            bks_metrics_free(m);
            return NULL;
        }
    /* calloc'd atomics: zero is a valid initial state for lock-free types */
    return m;
}

void bks_metrics_free(bks_metrics *m)
{
    if (m == NULL)
        return;
    if (m->labels)
        for (int i = 0; i < m->nlabels; i++)
            free(m->labels[i]);
    free(m->labels);
    free(m->per);
    free(m);
}

int bks_metrics_label(const bks_metrics *m, const char *label)
{
    for (int i = 0; i < m->nlabels - 1; i++)
        if (strcmp(m->labels[i], label) == 0)
            return i;
    return m->nlabels - 1;
}

void bks_metrics_request_begin(bks_metrics *m)
{
    atomic_fetch_add_explicit(&m->in_flight, 1, memory_order_relaxed);
}

void bks_metrics_request_end(bks_metrics *m, int label, int status, double seconds)
{
    if (label < 0 || label >= m->nlabels)
        label = m->nlabels - 1;
    per_label *p = &m->per[label];
    size_t c = 0;
    while (codes[c] && codes[c] != status)
        c++;
    atomic_fetch_add_explicit(&p->requests[c], 1, memory_order_relaxed);
    size_t b = 0;
    while (b < NBOUNDS && seconds > bounds[b])
        b++;
    atomic_fetch_add_explicit(&p->bucket[b], 1, memory_order_relaxed);
    atomic_fetch_add_explicit(&p->sum_ns, (unsigned long long)(seconds * 1e9),
                              memory_order_relaxed);
    atomic_fetch_sub_explicit(&m->in_flight, 1, memory_order_relaxed);
}

long bks_metrics_in_flight(const bks_metrics *m)
{
    return atomic_load_explicit(&m->in_flight, memory_order_relaxed);
}

void bks_metrics_connection(bks_metrics *m, int delta)
{
    atomic_fetch_add_explicit(&m->connections, delta, memory_order_relaxed);
}

long bks_metrics_connections(const bks_metrics *m)
{
    return atomic_load_explicit(&m->connections, memory_order_relaxed);
}

void bks_metrics_solver(bks_metrics *m, double seconds)
{
    atomic_fetch_add_explicit(&m->solver_calls, 1, memory_order_relaxed);
    atomic_fetch_add_explicit(&m->solver_ns, (unsigned long long)(seconds * 1e9),
                              memory_order_relaxed);
}

/* A growing string. */
typedef struct {
    char *s;
    size_t len, cap;
    int failed;
} sbuf;

static void put(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void put(sbuf *b, const char *fmt, ...)
{
    if (b->failed)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(b->s + b->len, b->cap - b->len, fmt, ap);
        va_end(ap);
        if (n < 0) {
            b->failed = 1;
            return;
        }
        if ((size_t)n < b->cap - b->len) {
            b->len += (size_t)n;
            return;
        }
        size_t cap = 2 * b->cap + (size_t)n;
        char *s = realloc(b->s, cap);
        if (s == NULL) {
            b->failed = 1;
            return;
        }
        b->s = s;
        b->cap = cap;
    }
}

#define LOAD(x) ((unsigned long long)atomic_load_explicit(&(x), memory_order_relaxed))

static void render_requests(sbuf *b, const bks_metrics *m)
{
    put(b, "# HELP buckled_requests_total HTTP requests answered, by endpoint and status.\n"
           "# TYPE buckled_requests_total counter\n");
    for (int i = 0; i < m->nlabels; i++)
        for (size_t c = 0; c < NCODES; c++) {
            unsigned long long v = LOAD(m->per[i].requests[c]);
            if (v == 0 && codes[c] != 200)
                continue;
            if (codes[c])
                put(b, "buckled_requests_total{endpoint=\"%s\",code=\"%d\"} %llu\n", m->labels[i],
                    codes[c], v);
            else
                put(b, "buckled_requests_total{endpoint=\"%s\",code=\"other\"} %llu\n",
                    m->labels[i], v);
        }
    put(b, "# HELP buckled_request_duration_seconds Time from request line to response "
           "queued.\n# TYPE buckled_request_duration_seconds histogram\n");
    for (int i = 0; i < m->nlabels; i++) {
        unsigned long long cum = 0;
        for (size_t k = 0; k <= NBOUNDS; k++) {
            cum += LOAD(m->per[i].bucket[k]);
            if (k < NBOUNDS)
                put(b,
                    "buckled_request_duration_seconds_bucket{endpoint=\"%s\",le=\"%g\"} %llu\n",
                    m->labels[i], bounds[k], cum);
            else
                put(b,
                    "buckled_request_duration_seconds_bucket{endpoint=\"%s\",le=\"+Inf\"} "
                    "%llu\n",
                    m->labels[i], cum);
        }
        put(b, "buckled_request_duration_seconds_sum{endpoint=\"%s\"} %.9f\n", m->labels[i],
            1e-9 * (double)LOAD(m->per[i].sum_ns));
        put(b, "buckled_request_duration_seconds_count{endpoint=\"%s\"} %llu\n", m->labels[i],
            cum);
    }
    put(b,
        "# HELP buckled_requests_in_flight Requests being answered now.\n"
        "# TYPE buckled_requests_in_flight gauge\nbuckled_requests_in_flight %ld\n",
        bks_metrics_in_flight(m));
    put(b,
        "# HELP buckled_connections_open Open client connections.\n"
        "# TYPE buckled_connections_open gauge\nbuckled_connections_open %ld\n",
        bks_metrics_connections(m));
}

/* One series with its HELP and TYPE lines. */
static void series(sbuf *b, const char *name, const char *type, const char *help,
                   unsigned long long v)
{
    put(b, "# HELP %s %s\n# TYPE %s %s\n%s %llu\n", name, help, name, type, name, v);
}

static void render_cache(sbuf *b, const bks_metrics *m, const bks_cache_stats *cs)
{
    series(b, "buckled_solver_calls_total", "counter",
           "Computations run by libbuckle (cache misses).", LOAD(m->solver_calls));
    put(b,
        "# HELP buckled_solver_seconds_total Time spent computing.\n"
        "# TYPE buckled_solver_seconds_total counter\nbuckled_solver_seconds_total %.9f\n",
        1e-9 * (double)LOAD(m->solver_ns));
    series(b, "buckled_cache_hits_total", "counter", "Requests answered from the result cache.",
           cs->hits);
    series(b, "buckled_cache_misses_total", "counter", "Requests that computed their result.",
           cs->misses);
    series(b, "buckled_cache_collapsed_total", "counter",
           "Requests that waited for an identical request's computation (single flight).",
           cs->collapsed);
    series(b, "buckled_cache_evictions_total", "counter", "Entries evicted to hold the byte cap.",
           cs->evictions);
    series(b, "buckled_cache_inserts_total", "counter", "Entries stored.", cs->inserts);
    series(b, "buckled_cache_too_large_total", "counter",
           "Results larger than the whole cache, not stored.", cs->too_large);
    series(b, "buckled_cache_entries", "gauge", "Entries stored.", cs->entries);
    series(b, "buckled_cache_bytes", "gauge",
           "Bytes held by the cache (bodies, keys, bookkeeping).", cs->bytes);
    series(b, "buckled_cache_capacity_bytes", "gauge", "The cache's byte cap (--cache-mb).",
           cs->capacity);
}

static void render_load(sbuf *b, const bks_load_stats *ls)
{
    series(b, "buckled_queue_depth", "gauge", "Computations waiting for a compute worker.",
           ls->queue_waiting);
    series(b, "buckled_queue_capacity", "gauge", "Computations that may wait (--queue).",
           ls->queue_capacity);
    series(b, "buckled_queue_share", "gauge",
           "Computations one client address may have waiting (--queue-share).", ls->queue_share);
    series(b, "buckled_workers_busy", "gauge", "Compute workers running a computation.",
           ls->workers_busy);
    series(b, "buckled_workers", "gauge", "Compute workers (--workers).", ls->workers);
    series(b, "buckled_clients_open", "gauge", "Client addresses with an open connection.",
           ls->clients);
    put(b,
        "# HELP buckled_rejections_total Requests and connections refused for load, by "
        "reason: queue_full and client_share (503), client_connections and connections "
        "(closed at accept, --per-client and --max-connections).\n"
        "# TYPE buckled_rejections_total counter\n"
        "buckled_rejections_total{reason=\"queue_full\"} %lu\n"
        "buckled_rejections_total{reason=\"client_share\"} %lu\n"
        "buckled_rejections_total{reason=\"client_connections\"} %lu\n"
        "buckled_rejections_total{reason=\"connections\"} %lu\n",
        ls->queue_full, ls->share_full, ls->client_limit, ls->connection_limit);
    series(b, "buckled_gate_waiting", "gauge",
           "Connections the gate holds without libmicrohttpd: first head not complete, or "
           "answered and closing.",
           (unsigned long long)(ls->gate_waiting > 0 ? ls->gate_waiting : 0));
    series(
        b, "buckled_gate_refused_total", "counter",
        "Request heads and chunk framing refused before libmicrohttpd (malformed or too large).",
        ls->refused_heads);
    series(b, "buckled_gate_header_timeouts_total", "counter",
           "Connections closed without a complete first head within --header-timeout.",
           ls->header_timeouts);
}

char *bks_metrics_render(const bks_metrics *m, const bks_cache_stats *cs,
                         const bks_load_stats *ls, size_t *len)
{
    sbuf b = {malloc(16384), 0, 16384, 0};
    if (b.s == NULL)
        return NULL;
    put(&b,
        "# HELP buckled_build_info Version of buckled.\n# TYPE buckled_build_info gauge\n"
        "buckled_build_info{version=\"%s\"} 1\n",
        BK_VERSION);
    render_requests(&b, m);
    render_cache(&b, m, cs);
    render_load(&b, ls);
    if (b.failed) {
        free(b.s);
        return NULL;
    }
    *len = b.len;
    return b.s;
}
