/* SPDX-License-Identifier: GPL-3.0-or-later */
/* http.c — libmicrohttpd glue for buckled (http.h).
 *
 * Request phases (libmicrohttpd src/examples/demo.c style): the URI log
 * callback allocates the per-request state (raw URI, start time) and counts
 * the request in flight; the access handler answers on its first call (GET
 * and HEAD carry no body: an announced body gets 413 at once); the
 * completion callback writes the access-log line, records the metrics and
 * frees the state.  POST /scene (a JSON body, bk_api_handle_json) collects
 * its body first, at most max_body bytes.
 *
 * Order of checks per request: overload (503) before any work, then URI
 * length (414), route (404), method (OPTIONS preflight 204, else 405 with
 * Allow), body (413), then the resource.  API requests go through the same
 * bk_api_prepare / bk_api_execute as the CLI, so bodies are byte-identical;
 * the result cache is keyed by bk_request_key (the normalised query, which
 * includes the format). */
#define _GNU_SOURCE /* POLLRDHUP */
#include "http.h"

#include <arpa/inet.h>
#include <errno.h>
#include <limits.h>
#include <malloc.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <microhttpd.h>

#include "api.h"
#include "buckle/buckle.h"
#include "cache.h"
#include "clients.h"
#include "encoding.h"
#include "gate.h"
#include "guard.h"
#include "metrics.h"
#include "sha256.h"
#include "workers.h"

/* The embedded dashboard (generated from dashboard.html at build time). */
extern const unsigned char bks_dashboard_html[];
extern const size_t bks_dashboard_html_len;
extern const unsigned char bks_favicon_svg[];
extern const size_t bks_favicon_svg_len;

#define CC_IMMUTABLE "public, max-age=31536000, immutable"
#define CC_DOMAIN_ERROR "public, max-age=60"
#define CC_KEY "public, max-age=60" /* a cache key: it changes with the version */
#define CC_NONE "no-store"
#define CC_REVALIDATE "no-cache"
#define ALLOW "GET, HEAD, OPTIONS"
#define ALLOW_POST "POST, OPTIONS"
#define LOG_URI_MAX 1024

#define CT_JSON "application/json"
#define CT_PROBLEM "application/problem+json"

/* The gzip form of a body (issue 13, item 5): its own strong ETag (the
 * identity ETag with "-gz"), and a prebuilt response that owns the bytes,
 * so that they live while a connection still sends them. */
#define GZ_ETAG_LEN (BKS_ETAG_LEN + 3)
typedef struct {
    struct MHD_Response *hit; /* owns body */
    const char *body;
    size_t len;
    char etag[GZ_ETAG_LEN];
} gz_rep;

typedef struct {
    char *body;
    size_t len;
    char etag[BKS_ETAG_LEN];
    const char *type, *cache_control;
    struct MHD_Response *resp; /* prebuilt 200, shared by all requests */
    gz_rep *gz;                /* NULL: sent as is only (no-store, small) */
} static_res;

enum route {
    R_UNKNOWN,
    R_API,
    R_SCENE,
    R_DASHBOARD,
    R_FAVICON,
    R_HEALTHZ,
    R_METRICS,
    R_OPENAPI,
    R_LEGACY, /* an API path without /v1: 308 to it */
    R_KEY     /* KEY_ROUTE + an API path: its cache key */
};

struct bks_server {
    struct MHD_Daemon *d;
    bks_config cfg;
    bks_cache *cache;
    bks_metrics *metrics;
    size_t max_uri;
    long soft_connections;
    int l_dashboard, l_healthz, l_metrics, l_openapi, l_scene, l_simulate, l_key;
    size_t max_body;
    static_res dashboard, favicon, healthz, openapi;
    unsigned port;
    bks_pool *pool;       /* computations (workers.h)                      */
    bks_guard *guard;     /* slow clients (guard.h)                        */
    bks_clients *clients; /* per-address records (clients.h)               */
    bks_gate *gate;       /* the accept loop in front of MHD (gate.h)      */
    atomic_int stopping;  /* set at the shutdown timeout: cancel everything */
};

struct job;

typedef struct {
    double t0;
    char uri[LOG_URI_MAX + 1]; /* truncated copy for the log */
    size_t uri_len;            /* full length                 */
    int status, label;
    size_t bytes;
    const char *cache; /* "hit", "miss", "collapsed" or "-" */
    int answered, called;
    char method[16];
    char *body; /* POST /scene: the request body, at most max_body bytes */
    size_t body_len;
    int body_too_large;
    int refuse;             /* found in the raw request line: 400 (NUL) or 414 (arguments) */
    size_t nargs;           /* query arguments counted in the raw target */
    struct job *job;        /* the computation this request waits for (suspended) */
    enum bks_coding coding; /* negotiated from Accept-Encoding */
    int overflow;           /* the compute queue was full */
} req_state;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- connections ---------------------------------------------------------- */

/* Per connection (libmicrohttpd's socket context): its slow-client record
 * (guard.h), its address's record (clients.h) and the relay's record
 * (gate.h); any may be NULL. */
typedef struct {
    bks_guarded *guard;
    bks_client *client;
    bks_gate_link *link;
} conn_ctx;

static conn_ctx *conn_of(struct MHD_Connection *c)
{
    const union MHD_ConnectionInfo *ci =
        MHD_get_connection_info(c, MHD_CONNECTION_INFO_SOCKET_CONTEXT);
    return ci ? ci->socket_context : NULL;
}

static bks_guarded *guarded(struct MHD_Connection *c)
{
    conn_ctx *x = conn_of(c);
    return x ? x->guard : NULL;
}

static bks_client *conn_client(struct MHD_Connection *c)
{
    conn_ctx *x = conn_of(c);
    return x ? x->client : NULL;
}

/* ---- responses ---------------------------------------------------------- */

/* The headers of every answer, the gate's refusals included (CORS: any
 * origin may read the answers, a cross-site POST needs a preflight). */
static const char *const common_headers[][2] = {
    {"Access-Control-Allow-Origin", "*"},
    {"Access-Control-Expose-Headers", "ETag, Server-Timing, Cache-Status, Retry-After, "
                                      "Buckle-Version, Location, Content-Disposition"},
    {"Buckle-Version", BK_VERSION " (API " BK_API_VERSION ")"},
    {"Timing-Allow-Origin", "*"},
    {"X-Content-Type-Options", "nosniff"},
};
#define NCOMMON (sizeof common_headers / sizeof common_headers[0])

static void add_common(struct MHD_Response *r)
{
    for (size_t i = 0; i < NCOMMON; i++)
        MHD_add_response_header(r, common_headers[i][0], common_headers[i][1]);
}

static enum MHD_Result queue(struct MHD_Connection *c, req_state *rs, int status,
                             struct MHD_Response *r, size_t body_len, int destroy)
{
    if (r == NULL)
        return MHD_NO; /* out of memory: libmicrohttpd closes the connection */
    enum MHD_Result ret = MHD_queue_response(c, (unsigned)status, r);
    if (destroy)
        MHD_destroy_response(r);
    rs->status = status;
    rs->bytes = body_len;
    rs->answered = 1;
    return ret;
}

/* A bk_response (problem or result) sent as is; takes its body. */
static enum MHD_Result send_bk(struct MHD_Connection *c, req_state *rs, bk_response *b,
                               const char *cache_control, const char *extra_name,
                               const char *extra_value)
{
    size_t len = b->body_len;
    struct MHD_Response *r =
        MHD_create_response_from_buffer(len, b->body ? b->body : (char *)"",
                                        b->body ? MHD_RESPMEM_MUST_FREE : MHD_RESPMEM_PERSISTENT);
    if (r == NULL) {
        bk_response_clear(b);
        return MHD_NO;
    }
    b->body = NULL;
    MHD_add_response_header(r, "Content-Type", b->content_type);
    MHD_add_response_header(r, "Cache-Control", cache_control);
    if (extra_name)
        MHD_add_response_header(r, extra_name, extra_value);
    add_common(r);
    int status = b->status;
    bk_response_clear(b);
    return queue(c, rs, status, r, len, 1);
}

static enum MHD_Result send_problem(struct MHD_Connection *c, req_state *rs, int status,
                                    const char *slug, const char *title, const char *detail,
                                    const char *extra_name, const char *extra_value)
{
    bk_response b;
    memset(&b, 0, sizeof b);
    bk_response_problem(&b, status, slug, title, NULL, detail);
    return send_bk(c, rs, &b, CC_NONE, extra_name, extra_value);
}

/* Weak comparison (RFC 9110 13.1.2) of an If-None-Match list with etag. */
static int etag_matches(const char *inm, const char *etag)
{
    if (inm == NULL)
        return 0;
    size_t elen = strlen(etag);
    const char *p = inm;
    while (*p) {
        while (*p == ' ' || *p == '\t' || *p == ',')
            p++;
        if (*p == '*')
            return 1;
        if (p[0] == 'W' && p[1] == '/')
            p += 2;
        if (*p == '"') {
            const char *q = strchr(p + 1, '"');
            if (q == NULL)
                return 0;
            if ((size_t)(q + 1 - p) == elen && memcmp(p, etag, elen) == 0)
                return 1;
            p = q + 1;
        } else {
            while (*p && *p != ',')
                p++;
        }
    }
    return 0;
}

static ssize_t no_body(void *cls, uint64_t pos, char *buf, size_t max)
{
    (void)cls;
    (void)pos;
    (void)buf;
    (void)max;
    return MHD_CONTENT_READER_END_WITH_ERROR; /* never called: a 304 has no content */
}

/* 304 (RFC 9110 §15.4.5): ETag, Cache-Control and Vary as the 200 would
 * carry them, and the 200's Content-Length (§8.6: a 304 may carry it only
 * with the value the 200 would have; libmicrohttpd 0.9.75 always writes
 * one, so it is that value rather than 0). */
static enum MHD_Result send_304(struct MHD_Connection *c, req_state *rs, const char *etag,
                                size_t len, const char *cache_control, const char *cache_status)
{
    struct MHD_Response *r = MHD_create_response_from_callback(len, 4096, no_body, NULL, NULL);
    if (r == NULL)
        return MHD_NO;
    MHD_add_response_header(r, "ETag", etag);
    MHD_add_response_header(r, "Cache-Control", cache_control);
    MHD_add_response_header(r, "Vary", "Accept-Encoding");
    if (cache_status)
        MHD_add_response_header(r, "Cache-Status", cache_status);
    add_common(r);
    return queue(c, rs, 304, r, 0, 1);
}

/* ---- content codings ------------------------------------------------------ */

static int want_gzip(const req_state *rs, size_t len)
{
    return rs->coding == BKS_GZIP_ONLY || (rs->coding == BKS_GZIP && len >= BKS_GZIP_MIN);
}

static void gz_free(void *p)
{
    gz_rep *g = p;
    if (g->hit)
        MHD_destroy_response(g->hit);
    free(g);
}

/* body gzip-compressed, with its ETag and the headers every gzip answer
 * carries; the caller adds the rest to g->hit.  NULL on failure. */
static gz_rep *gz_make(const char *body, size_t len, const char *etag)
{
    size_t n = 0;
    char *z = bks_gzip(body, len, &n);
    gz_rep *g = z ? calloc(1, sizeof *g) : NULL;
    if (g)
        g->hit = MHD_create_response_from_buffer_with_free_callback(n, z, free);
    if (g == NULL || g->hit == NULL) {
        free(z);
        free(g);
        return NULL;
    }
    g->body = z;
    g->len = n;
    size_t el = strlen(etag);
    snprintf(g->etag, sizeof g->etag, "%.*s-gz\"", (int)(el > 0 ? el - 1 : 0), etag);
    MHD_add_response_header(g->hit, "Content-Encoding", "gzip");
    MHD_add_response_header(g->hit, "ETag", g->etag);
    MHD_add_response_header(g->hit, "Vary", "Accept-Encoding");
    return g;
}

/* ---- static resources --------------------------------------------------- */

static int static_init(static_res *s, char *body, size_t len, const char *type,
                       const char *cache_control)
{
    s->body = body;
    s->len = len;
    s->type = type;
    s->cache_control = cache_control;
    bks_etag(body, len, s->etag);
    s->resp = MHD_create_response_from_buffer(len, body, MHD_RESPMEM_PERSISTENT);
    if (s->resp == NULL)
        return -1;
    MHD_add_response_header(s->resp, "Content-Type", type);
    MHD_add_response_header(s->resp, "Cache-Control", cache_control);
    MHD_add_response_header(s->resp, "ETag", s->etag);
    add_common(s->resp);
    if (strcmp(cache_control, CC_NONE) == 0)
        return 0; /* not cacheable (/healthz): one representation */
    MHD_add_response_header(s->resp, "Vary", "Accept-Encoding");
    s->gz = gz_make(body, len, s->etag);
    if (s->gz) {
        MHD_add_response_header(s->gz->hit, "Content-Type", type);
        MHD_add_response_header(s->gz->hit, "Cache-Control", cache_control);
        add_common(s->gz->hit);
    }
    return 0;
}

static void static_free(static_res *s)
{
    if (s->resp)
        MHD_destroy_response(s->resp);
    if (s->gz)
        gz_free(s->gz);
    free(s->body);
    memset(s, 0, sizeof *s);
}

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return NULL;
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t k = fread(buf + n, 1, cap - n, f);
        n += k;
        if (n < cap)
            break;
        char *t = realloc(buf, 2 * cap);
        if (t == NULL) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = t;
        cap *= 2;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(buf);
        return NULL;
    }
    *len = n;
    return buf;
}

static enum MHD_Result serve_static(struct MHD_Connection *c, req_state *rs, static_res *s)
{
    const gz_rep *gz = s->gz && want_gzip(rs, s->len) ? s->gz : NULL;
    const char *inm = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "If-None-Match");
    if (etag_matches(inm, gz ? gz->etag : s->etag))
        return send_304(c, rs, gz ? gz->etag : s->etag, gz ? gz->len : s->len, s->cache_control,
                        NULL);
    return queue(c, rs, 200, gz ? gz->hit : s->resp, gz ? gz->len : s->len, 0);
}

static enum MHD_Result serve_metrics(bks_server *s, struct MHD_Connection *c, req_state *rs)
{
    bks_cache_stats cs;
    bks_cache_stats_get(s->cache, &cs);
    bks_pool_stats ps;
    bks_pool_stats_get(s->pool, &ps);
    bks_gate_stats gs;
    bks_gate_stats_get(s->gate, &gs);
    bks_load_stats ls = {ps.waiting,
                         ps.capacity,
                         ps.share,
                         ps.running,
                         ps.threads,
                         bks_clients_count(s->clients),
                         gs.waiting,
                         ps.queue_full,
                         ps.share_full,
                         gs.client_limit,
                         gs.connection_limit,
                         gs.header_timeouts,
                         gs.refused_heads + gs.relay_refusals};
    size_t len = 0;
    char *text = bks_metrics_render(s->metrics, &cs, &ls, &len);
    if (text == NULL)
        return send_problem(c, rs, 503, "overloaded", "Out of memory", "out of memory",
                            "Retry-After", "1");
    char etag[BKS_ETAG_LEN];
    bks_etag(text, len, etag);
    struct MHD_Response *r = MHD_create_response_from_buffer(len, text, MHD_RESPMEM_MUST_FREE);
    if (r == NULL) {
        free(text);
        return MHD_NO;
    }
    MHD_add_response_header(r, "Content-Type", "text/plain; version=0.0.4; charset=utf-8");
    MHD_add_response_header(r, "Cache-Control", CC_NONE);
    MHD_add_response_header(r, "ETag", etag);
    add_common(r);
    return queue(c, rs, 200, r, len, 1);
}

/* ---- API ------------------------------------------------------------------ */

typedef struct {
    bk_query *q;
    int bad, oom;
    char word[128];
} args_ctx;

/* MHD's decoded GET arguments, in order, into the bk_query.  A key without
 * '=' (value NULL) or an empty key is refused with the CLI's message for a
 * word that is not key=value, so both give the same body. */
static enum MHD_Result add_arg(void *cls, enum MHD_ValueKind kind, const char *key,
                               const char *value)
{
    (void)kind;
    args_ctx *a = cls;
    if (a->bad || a->oom)
        return MHD_NO;
    if (value == NULL && key[0] == '\0')
        return MHD_YES; /* an empty segment, as in "?&beta=2" */
    if (value == NULL || key[0] == '\0') {
        a->bad = 1;
        snprintf(a->word, sizeof a->word, "%s%s%s", key, value ? "=" : "", value ? value : "");
        return MHD_NO;
    }
    if (bk_query_add(a->q, key, value) != 0) {
        a->oom = 1;
        return MHD_NO;
    }
    return MHD_YES;
}

enum how { HOW_MISS, HOW_HIT, HOW_COLLAPSED };

static void entry_unref_cb(void *cls)
{
    bks_entry_unref(cls);
}

static void response_free_cb(void *cls)
{
    MHD_destroy_response(cls);
}

/* The response for an entry; for HOW_HIT a copy of the body is made so the
 * response can be prebuilt and outlive nothing (it is freed with the entry,
 * and libmicrohttpd keeps it alive while a connection still sends it). */
/* A result any cache may keep: a 200, or a 422 that does not depend on
 * the load (a deadline does).  Only these vary by Accept-Encoding. */
static int cacheable_result(const bks_result *res)
{
    return res->status == 200 || (res->status == 422 && !res->load_dependent);
}

/* The headers of an entry's answer that do not depend on how it was
 * found: type, validators, caching, coding. */
static void result_headers(struct MHD_Response *r, const bks_result *res, const gz_rep *gz)
{
    MHD_add_response_header(r, "Content-Type", res->content_type);
    if (strncmp(res->content_type, "text/csv", 8) == 0) {
        /* a download's name: buckle-ENDPOINT.csv (alpha/curve: alpha-curve) */
        char cd[96];
        size_t n = strcspn(res->key, "?");
        int k = snprintf(cd, sizeof cd, "attachment; filename=\"buckle-%.*s.csv\"",
                         (int)(n < 40 ? n : 40), res->key);
        for (int i = (int)sizeof "attachment; filename=\"buckle-" - 1; i < k; i++)
            cd[i] = cd[i] == '/' ? '-' : cd[i];
        MHD_add_response_header(r, "Content-Disposition", cd);
    }
    if (res->status == 200) {
        if (gz == NULL) /* the gzip response has its own */
            MHD_add_response_header(r, "ETag", res->etag);
        MHD_add_response_header(r, "Cache-Control", CC_IMMUTABLE);
    } else {
        /* a deadline 422 depends on the load, not on the request */
        MHD_add_response_header(r, "Cache-Control",
                                cacheable_result(res) ? CC_DOMAIN_ERROR : CC_NONE);
        if (res->status == 503)
            MHD_add_response_header(r, "Retry-After", "1");
    }
    if (cacheable_result(res) && gz == NULL)
        MHD_add_response_header(r, "Vary", "Accept-Encoding");
}

static struct MHD_Response *entry_response(const bks_result *res, bks_entry *e, enum how how,
                                           enum bks_store st, double wait_s, const gz_rep *gz)
{
    struct MHD_Response *r;
    if (how == HOW_HIT) {
        r = MHD_create_response_from_buffer(res->body_len, (void *)res->body,
                                            MHD_RESPMEM_MUST_COPY);
    } else {
        bks_entry_ref(e); /* the entry holds gz, gz the bytes */
        r = MHD_create_response_from_buffer_with_free_callback_cls(
            gz ? gz->len : res->body_len, (void *)(gz ? gz->body : res->body), entry_unref_cb, e);
        if (r == NULL)
            bks_entry_unref(e);
    }
    if (r == NULL)
        return NULL;
    result_headers(r, res, gz);
    if (gz) {
        MHD_add_response_header(r, "Content-Encoding", "gzip");
        MHD_add_response_header(r, "ETag", gz->etag);
        MHD_add_response_header(r, "Vary", "Accept-Encoding");
    }
    char timing[96];
    switch (how) {
    case HOW_HIT:
        MHD_add_response_header(r, "Cache-Status", "buckled; hit");
        MHD_add_response_header(r, "Server-Timing", "cache;desc=\"hit\", compute;dur=0");
        break;
    case HOW_COLLAPSED:
        MHD_add_response_header(r, "Cache-Status", "buckled; fwd=miss; collapsed");
        snprintf(timing, sizeof timing, "cache;desc=\"collapsed\";dur=%.3f, compute;dur=0",
                 1e3 * wait_s);
        MHD_add_response_header(r, "Server-Timing", timing);
        break;
    case HOW_MISS:
        MHD_add_response_header(r, "Cache-Status",
                                st == BKS_STORED      ? "buckled; fwd=miss; stored"
                                : st == BKS_TOO_LARGE ? "buckled; fwd=miss; detail=too-large"
                                                      : "buckled; fwd=miss");
        snprintf(timing, sizeof timing, "compute;dur=%.3f", 1e3 * res->compute_seconds);
        MHD_add_response_header(r, "Server-Timing", timing);
        break;
    }
    add_common(r);
    return r;
}

/* The entry's gzip form, made (once, on the calling thread) if need be and
 * kept with the entry in the cache; NULL if it cannot be made. */
static const gz_rep *entry_gz(bks_server *s, bks_entry *e)
{
    gz_rep *g = bks_entry_alt(e);
    if (g)
        return g;
    const bks_result *res = bks_entry_result(e);
    if ((g = gz_make(res->body, res->body_len, res->etag)) == NULL)
        return NULL;
    result_headers(g->hit, res, g);
    MHD_add_response_header(g->hit, "Cache-Status", "buckled; hit");
    MHD_add_response_header(g->hit, "Server-Timing", "cache;desc=\"hit\", compute;dur=0");
    add_common(g->hit);
    return bks_entry_attach_alt(s->cache, e, g, gz_free, g->len + 512);
}

/* If-None-Match on a 200 (RFC 9110 §13.1.2): a match is 304 for GET and
 * HEAD, 412 for POST /scene ("*" there: no current representation of
 * /scene, so the condition holds and the request is answered).  Returns 1
 * and *r when answered. */
static int conditional(struct MHD_Connection *c, req_state *rs, const bks_result *res,
                       const gz_rep *gz, enum how how, enum MHD_Result *r)
{
    const char *inm = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "If-None-Match");
    const char *etag = gz ? gz->etag : res->etag;
    if (res->status != 200 || !etag_matches(inm, etag))
        return 0;
    if (strcmp(rs->method, "POST") == 0) {
        if (strspn(inm, " \t*") == strlen(inm))
            return 0;
        *r = send_problem(c, rs, 412, "precondition-failed", "Precondition failed",
                          "If-None-Match matches this scene's result: a POST is not answered "
                          "with 304; send the request without If-None-Match",
                          "ETag", etag);
        return 1;
    }
    *r = send_304(c, rs, etag, gz ? gz->len : res->body_len, CC_IMMUTABLE,
                  how == HOW_HIT ? "buckled; hit" : "buckled; fwd=miss");
    return 1;
}

static enum MHD_Result reply_entry(bks_server *s, struct MHD_Connection *c, req_state *rs,
                                   bks_entry *e, enum how how, enum bks_store st, double wait_s)
{
    const bks_result *res = bks_entry_result(e);
    rs->cache = how == HOW_HIT ? "hit" : how == HOW_COLLAPSED ? "collapsed" : "miss";
    const gz_rep *gz =
        cacheable_result(res) && want_gzip(rs, res->body_len) ? entry_gz(s, e) : NULL;
    enum MHD_Result r;
    if (conditional(c, rs, res, gz, how, &r))
        return r;
    size_t len = gz ? gz->len : res->body_len;
    if (how == HOW_HIT && (gz || res->aux))
        return queue(c, rs, res->status, gz ? gz->hit : res->aux, len, 0);
    return queue(c, rs, res->status, entry_response(res, e, how, st, wait_s, gz), len, 1);
}

/* ---- computations on the worker pool ------------------------------------
 * A cache hit is answered on the I/O thread.  Otherwise the connection is
 * suspended and a job goes to the pool: the worker looks the key up again
 * (single flight: it may wait for an identical computation, holding a
 * worker, never an I/O thread), computes under the interrupt hook (compute
 * deadline, client gone, shutdown), publishes, and resumes the connection;
 * the handler, called again, answers from the job. */
typedef void (*compute_fn)(struct job *j, bk_response *out);

typedef struct job {
    bks_server *s;
    struct MHD_Connection *c;
    char key[96 + 1]; /* POST keys; API keys use req's             */
    const char *keyp;
    bk_request *req;  /* owned (API requests)                      */
    const char *body; /* borrowed from the suspended request       */
    size_t len;
    compute_fn compute;
    enum bks_coding coding; /* the client's, to compress in the worker */
    double deadline, next_poll;
    int fd, gone;
    /* results */
    bks_entry *e;
    enum how how;
    enum bks_store st;
    double wait_s;
    bk_response fail; /* when no entry could be made */
    atomic_int done;
} job;

#define BKS_TRIM_BYTES (1u << 20) /* trim after a miss this large or 50 ms long */

static void job_free(job *j)
{
    if (j == NULL)
        return;
    bks_entry_unref(j->e);
    bk_response_clear(&j->fail);
    bk_request_free(j->req);
    free(j);
}

/* The interrupt hook (buckle/status.h): past the deadline, at shutdown, or
 * when the client has closed its side (polled every 20 ms). */
static int job_interrupt(void *ctx)
{
    job *j = ctx;
    if (atomic_load(&j->s->stopping))
        return 1;
    double t = now();
    if (t > j->deadline)
        return 1;
    if (j->fd >= 0 && t >= j->next_poll) {
        j->next_poll = t + 0.02;
        struct pollfd pf = {j->fd, POLLRDHUP, 0};
        if (poll(&pf, 1, 0) > 0 && (pf.revents & (POLLRDHUP | POLLHUP | POLLERR))) {
            j->gone = 1;
            return 1;
        }
    }
    return 0;
}

static void job_run(void *arg)
{
    job *j = arg;
    bks_server *s = j->s;
    bk_response b;
    memset(&b, 0, sizeof b);
    bks_flight *f = NULL;
    double t0 = now();
    enum bks_lookup k = bks_cache_get(s->cache, j->keyp, &j->e, &f);
    if (k == BKS_HIT || k == BKS_COLLAPSED) {
        j->how = k == BKS_HIT ? HOW_HIT : HOW_COLLAPSED;
        j->st = BKS_NOT_STORED;
        j->wait_s = now() - t0;
    } else {
        bk_interrupt_set(job_interrupt, j);
        j->compute(j, &b);
        bk_interrupt_set(NULL, NULL);
        bks_metrics_solver(s->metrics, b.compute_seconds);
        /* a deadline result depends on the load, not on the request */
        int cut = b.problem_type && strcmp(b.problem_type, "deadline-exceeded") == 0;
        int cacheable = (b.status == 200 || b.status == 422) && !cut && !j->gone;
        bks_entry *e = bks_entry_new(j->keyp, &b);
        if (e && cut)
            bks_entry_mark_load_dependent(e);
        if (e == NULL) {
            if (f)
                bks_cache_complete(s->cache, f, NULL, 0);
            j->fail = b;
            memset(&b, 0, sizeof b);
        } else {
            const bks_result *res = bks_entry_result(e);
            if (cacheable && s->cfg.cache_mb > 0) {
                struct MHD_Response *hit = entry_response(res, e, HOW_HIT, BKS_STORED, 0, NULL);
                if (hit)
                    bks_entry_set_aux(e, hit, response_free_cb, res->body_len + 512);
            }
            j->st = bks_cache_complete(s->cache, f, e, cacheable);
            j->e = e;
            j->how = HOW_MISS;
            if (cacheable && (j->coding == BKS_GZIP_ONLY ||
                              (j->coding == BKS_GZIP && res->body_len >= BKS_GZIP_MIN)))
                entry_gz(s, e); /* here, not on the I/O thread */
        }
    }
    bk_response_clear(&b);
    /* a large computation leaves freed arenas behind in this thread: give
     * them back, so that RSS returns near its baseline (issue 11, item 8) */
    if (j->how == HOW_MISS &&
        (j->e == NULL || bks_entry_result(j->e)->body_len > BKS_TRIM_BYTES ||
         bks_entry_result(j->e)->compute_seconds > 0.05))
        malloc_trim(0);
}

/* After the pool has counted the job finished: wake the connection. */
static void job_deliver(void *arg)
{
    job *j = arg;
    struct MHD_Connection *c = j->c;
    atomic_store(&j->done, 1);
    MHD_resume_connection(c);
}

/* Answer from a cache hit, or suspend the connection and queue a job
 * (503 with Retry-After when the queue is full).  Takes j. */
static enum MHD_Result dispatch(bks_server *s, struct MHD_Connection *c, req_state *rs, job *j)
{
    bks_entry *e = NULL;
    if (bks_cache_peek(s->cache, j->keyp, &e)) {
        enum MHD_Result ret = reply_entry(s, c, rs, e, HOW_HIT, BKS_NOT_STORED, 0);
        bks_entry_unref(e);
        job_free(j);
        return ret;
    }
    bks_client *who = conn_client(c);
    enum bks_reserve slot = bks_pool_reserve(s->pool, who);
    if (slot != BKS_RESERVED) {
        job_free(j);
        return send_problem(c, rs, 503, "overloaded", "Service overloaded",
                            slot == BKS_SHARE_FULL
                                ? "this client address already has its share of the compute "
                                  "queue waiting; retry after the time in Retry-After"
                                : "every compute worker is busy and the queue is full; retry "
                                  "after the time in Retry-After",
                            "Retry-After", "1");
    }
    const union MHD_ConnectionInfo *ci =
        MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD);
    j->fd = ci ? (int)ci->connect_fd : -1;
    j->s = s;
    j->c = c;
    j->deadline = now() + s->cfg.deadline;
    j->coding = rs->coding;
    rs->job = j;
    MHD_suspend_connection(c);
    bks_pool_push(s->pool, job_run, job_deliver, j, who);
    return MHD_YES;
}

/* The handler's call after the worker resumed the connection. */
static enum MHD_Result answer_job(struct MHD_Connection *c, req_state *rs)
{
    job *j = rs->job;
    rs->job = NULL;
    enum MHD_Result ret;
    if (j->e) {
        ret = reply_entry(j->s, c, rs, j->e, j->how, j->st, j->wait_s);
    } else {
        rs->cache = "miss";
        ret =
            send_bk(c, rs, &j->fail, CC_NONE, j->fail.status == 503 ? "Retry-After" : NULL, "1");
    }
    job_free(j);
    return ret;
}

static void compute_query(job *j, bk_response *out)
{
    bk_api_execute(j->req, out);
}

static enum MHD_Result serve_api(bks_server *s, struct MHD_Connection *c, req_state *rs,
                                 const char *endpoint)
{
    bk_response b;
    memset(&b, 0, sizeof b);
    args_ctx a = {bk_query_new(), 0, 0, ""};
    if (a.q == NULL)
        return send_problem(c, rs, 503, "overloaded", "Out of memory", "out of memory",
                            "Retry-After", "1");
    MHD_get_connection_values(c, MHD_GET_ARGUMENT_KIND, add_arg, &a);
    enum MHD_Result ret;
    bk_request *req = NULL;
    job *j = NULL;
    if (a.oom) {
        ret = send_problem(c, rs, 503, "overloaded", "Out of memory", "out of memory",
                           "Retry-After", "1");
    } else if (a.bad) {
        char detail[200];
        snprintf(detail, sizeof detail, "expected key=value, got \"%.80s\"", a.word);
        ret = send_problem(c, rs, 400, "invalid-parameter", "Invalid parameter", detail, NULL,
                           NULL);
    } else if (bk_api_prepare(endpoint, a.q, &req, &b) != 0) {
        /* a 422 of the request itself (a number no double holds) is a domain error */
        ret = send_bk(c, rs, &b, b.status == 422 ? CC_DOMAIN_ERROR : CC_NONE,
                      b.status == 503 ? "Retry-After" : NULL, "1");
    } else if ((j = calloc(1, sizeof *j)) == NULL) {
        bk_request_free(req);
        ret = send_problem(c, rs, 503, "overloaded", "Out of memory", "out of memory",
                           "Retry-After", "1");
    } else {
        j->req = req;
        j->keyp = bk_request_key(req);
        j->compute = compute_query;
        ret = dispatch(s, c, rs, j);
    }
    bk_query_free(a.q);
    return ret;
}

/* POST /scene: the JSON body through bk_api_handle_json, cached by the
 * SHA-256 of the body (the result is a pure function of it). */
static void compute_scene(job *j, bk_response *out)
{
    bk_api_options opt = {j->s->cfg.deadline, NULL, NULL}; /* for "verify" */
    bk_api_handle_json_ex("scene", j->body, j->len, &opt, out);
}

/* POST /simulate: the same, and a request whose estimated cost exceeds the
 * compute deadline is refused before it starts (a 422 saying what fits) */
static void compute_simulate(job *j, bk_response *out)
{
    bk_api_options opt = {j->s->cfg.deadline, NULL, NULL};
    bk_api_handle_json_ex("simulate", j->body, j->len, &opt, out);
}

static enum MHD_Result serve_scene(bks_server *s, struct MHD_Connection *c, req_state *rs,
                                   const char *url)
{
    int sim = strcmp(url, "/simulate") == 0;
    job *j = calloc(1, sizeof *j);
    if (j == NULL)
        return send_problem(c, rs, 503, "overloaded", "Out of memory", "out of memory",
                            "Retry-After", "1");
    uint8_t d[32];
    bks_sha256(rs->body ? rs->body : "", rs->body_len, d);
    size_t k = (size_t)snprintf(j->key, sizeof j->key, "POST %s#", sim ? "simulate" : "scene");
    for (int i = 0; i < 32; i++)
        k += (size_t)snprintf(j->key + k, sizeof j->key - k, "%02x", d[i]);
    j->keyp = j->key;
    j->body = rs->body ? rs->body : "";
    j->len = rs->body_len;
    j->compute = sim ? compute_simulate : compute_scene;
    return dispatch(s, c, rs, j);
}

/* ---- routing -------------------------------------------------------------- */

#define KEY_ROUTE "/cache-key"
#define KEY_HEADER_MAX 4096

static int printable(const char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s <= 0x20 || (unsigned char)*s >= 0x7f)
            return 0;
    return 1;
}

/* A header value safe to echo: visible ASCII and spaces, not too long. */
static int printable_header(const char *s)
{
    size_t n = 0;
    for (; *s; s++, n++)
        if ((unsigned char)*s < 0x20 || (unsigned char)*s >= 0x7f || n > 200)
            return 0;
    return 1;
}

static enum route classify(bks_server *s, const char *url, int *label)
{
    if (strcmp(url, "/") == 0) {
        *label = s->l_dashboard;
        return R_DASHBOARD;
    }
    if (strcmp(url, "/favicon.svg") == 0 || strcmp(url, "/favicon.ico") == 0) {
        *label = s->l_dashboard; /* the page's icon, an SVG under both names */
        return R_FAVICON;
    }
    if (strcmp(url, "/healthz") == 0) {
        *label = s->l_healthz;
        return R_HEALTHZ;
    }
    if (strcmp(url, "/metrics") == 0) {
        *label = s->l_metrics;
        return R_METRICS;
    }
    if (strcmp(url, "/openapi.yaml") == 0) {
        *label = s->l_openapi;
        return R_OPENAPI;
    }
    if (strncmp(url, KEY_ROUTE "/", sizeof KEY_ROUTE) == 0) {
        *label = s->l_key;
        return R_KEY;
    }
    /* the API under /v1 (BK_API_PREFIX); its old paths redirect there */
    int v1 = strncmp(url, BK_API_PREFIX "/", sizeof BK_API_PREFIX) == 0;
    const char *path = v1 ? url + sizeof BK_API_PREFIX - 1 : url;
    if (strcmp(path, "/scene") == 0 || strcmp(path, "/simulate") == 0) {
        *label = path[1] == 's' && path[2] == 'c' ? s->l_scene : s->l_simulate;
        return v1 ? R_SCENE : R_LEGACY; /* a JSON body */
    }
    if (path[0] == '/')
        for (const char *const *e = bk_api_endpoints(); *e; e++)
            if (strcmp(path + 1, *e) == 0) {
                *label = bks_metrics_label(s->metrics, *e);
                return v1 ? R_API : R_LEGACY;
            }
    *label = bks_metrics_label(s->metrics, "other");
    return R_UNKNOWN;
}

/* GET /cache-key/v1/ENDPOINT?QUERY: the key this daemon's cache uses for GET
 * /v1/ENDPOINT?QUERY (bk_request_key: the normalised query), in the header
 * Buckle-Cache-Key of an empty 200, so that a cache in front keys on it too
 * (deploy/nginx/buckle.conf, with auth_request) and the normalisation rule
 * keeps one home.  Nothing is computed.  No header when that GET is
 * not a valid API request (its answer is a no-store problem: nothing to
 * key) or its key would be longer than KEY_HEADER_MAX; 503 when out of
 * memory.  The key starts with the software version, so that a cache
 * in front never serves an old version's result after an upgrade; the
 * answer may be kept 60 s (CC_KEY). */
static enum MHD_Result serve_key(bks_server *s, struct MHD_Connection *c, req_state *rs,
                                 const char *inner)
{
    args_ctx a = {bk_query_new(), 0, 0, ""};
    bk_request *req = NULL;
    bk_response b;
    memset(&b, 0, sizeof b);
    int label, oom = a.q == NULL;
    if (!oom && classify(s, inner, &label) == R_API) {
        MHD_get_connection_values(c, MHD_GET_ARGUMENT_KIND, add_arg, &a);
        oom = a.oom ||
              (!a.bad && bk_api_prepare(inner + sizeof BK_API_PREFIX, a.q, &req, &b) != 0 &&
               b.status == 503);
    }
    bk_response_clear(&b);
    bk_query_free(a.q);
    const char *key = req ? bk_request_key(req) : NULL;
    struct MHD_Response *r =
        oom ? NULL : MHD_create_response_from_buffer(0, (char *)"", MHD_RESPMEM_PERSISTENT);
    if (r == NULL) {
        bk_request_free(req);
        return send_problem(c, rs, 503, "overloaded", "Out of memory", "out of memory",
                            "Retry-After", "1");
    }
    char vkey[KEY_HEADER_MAX + 64];
    if (key && strlen(key) <= KEY_HEADER_MAX && printable(key)) {
        /* the version first: after an upgrade every key is new, so a cache
         * in front never serves a result of the old version as the new */
        snprintf(vkey, sizeof vkey, "%s %s", BK_VERSION, key);
        MHD_add_response_header(r, "Buckle-Cache-Key", vkey);
    }
    bk_request_free(req);
    MHD_add_response_header(r, "Cache-Control", CC_KEY);
    add_common(r);
    return queue(c, rs, 200, r, 0, 1);
}

static int has_body(struct MHD_Connection *c)
{
    const char *cl = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Length");
    if (cl && strspn(cl, "0 \t") != strlen(cl))
        return 1;
    return MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Transfer-Encoding") != NULL;
}

static enum MHD_Result not_found(struct MHD_Connection *c, req_state *rs, const char *url)
{
    if (url[0] == '/' && printable(url)) {
        /* the CLI's body for `buckle NAME` */
        bk_query *q = bk_query_new();
        bk_request *req = NULL;
        bk_response b;
        memset(&b, 0, sizeof b);
        if (q && bk_api_prepare(url + 1, q, &req, &b) != 0) {
            bk_query_free(q);
            return send_bk(c, rs, &b, CC_NONE, NULL, NULL);
        }
        bk_request_free(req);
        bk_query_free(q);
        bk_response_clear(&b);
    }
    return send_problem(c, rs, 404, "not-found", "Not found",
                        "no such resource; see /openapi.yaml for the list", NULL, NULL);
}

static enum MHD_Result preflight(struct MHD_Connection *c, req_state *rs, const char *allow)
{
    struct MHD_Response *r =
        MHD_create_response_from_buffer(0, (char *)"", MHD_RESPMEM_PERSISTENT);
    if (r == NULL)
        return MHD_NO;
    const char *want =
        MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Access-Control-Request-Headers");
    char allow_headers[256];
    snprintf(allow_headers, sizeof allow_headers, "%s",
             want && printable_header(want) ? want : "If-None-Match, Content-Type");
    MHD_add_response_header(r, "Allow", allow);
    MHD_add_response_header(r, "Access-Control-Allow-Methods", allow);
    MHD_add_response_header(r, "Access-Control-Allow-Headers", allow_headers);
    MHD_add_response_header(r, "Access-Control-Max-Age", "86400");
    MHD_add_response_header(r, "Cache-Control", CC_NONE);
    add_common(r);
    return queue(c, rs, 204, r, 0, 1);
}

/* ---- strict framing, limits, media type ---------------------------------- */

typedef struct {
    const char *name;
    int count;
    size_t bytes, headers;
    const char *first;
    int differ;
} hdr_count;

static enum MHD_Result count_hdr(void *cls, enum MHD_ValueKind kind, const char *key,
                                 const char *value)
{
    (void)kind;
    hdr_count *h = cls;
    h->headers++;
    h->bytes += strlen(key) + (value ? strlen(value) : 0) + 4;
    if (h->name && strcasecmp(key, h->name) == 0) {
        if (h->count++ == 0)
            h->first = value;
        else if (value == NULL || h->first == NULL || strcmp(value, h->first) != 0)
            h->differ = 1;
    }
    return MHD_YES;
}

static int header_times(struct MHD_Connection *c, const char *name, int *differ)
{
    hdr_count h = {name, 0, 0, 0, NULL, 0};
    MHD_get_connection_values(c, MHD_HEADER_KIND, count_hdr, &h);
    if (differ)
        *differ = h.differ;
    return h.count;
}

static enum MHD_Result first_arg(void *cls, enum MHD_ValueKind kind, const char *key,
                                 const char *value)
{
    (void)kind;
    (void)value;
    *(const char **)cls = key;
    return MHD_NO;
}

/* application/json, with optional parameters (charset=utf-8). */
static int is_json_type(const char *ct)
{
    static const char want[] = "application/json";
    if (ct == NULL || strncasecmp(ct, want, sizeof want - 1) != 0)
        return 0;
    char next = ct[sizeof want - 1];
    return next == '\0' || next == ';' || next == ' ' || next == '\t';
}

#define BKS_MAX_HEADER_BYTES 8192 /* the header block; more gets 431 */
#define BKS_MAX_HEADERS 100

/* POST /scene or /simulate (path) before its body is read: an
 * uncompressed body (415), of media type application/json (415), and no
 * query arguments (400).
 * Returns 1 and *r when answered. */
static int refuse_scene(struct MHD_Connection *c, req_state *rs, const char *path,
                        enum MHD_Result *r)
{
    char detail[200];
    const char *ce = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Encoding");
    if (ce && strcasecmp(ce, "identity") != 0) {
        /* RFC 9110 §15.5.16: 415 with the codings accepted in Accept-Encoding */
        snprintf(detail, sizeof detail,
                 "POST %s takes an uncompressed JSON body, got Content-Encoding \"%.40s\"", path,
                 printable_header(ce) ? ce : "?");
        *r = send_problem(c, rs, 415, "unsupported-media-type", "Unsupported media type", detail,
                          "Accept-Encoding", "identity");
        return 1;
    }
    const char *ct = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Type");
    if (!is_json_type(ct)) {
        snprintf(detail, sizeof detail,
                 "POST %s takes Content-Type: application/json, got %s%.60s%s", path,
                 ct ? "\"" : "",
                 ct && printable_header(ct) ? ct
                 : ct                       ? "?"
                                            : "none",
                 ct ? "\"" : "");
        *r = send_problem(c, rs, 415, "unsupported-media-type", "Unsupported media type", detail,
                          "Accept-Post", "application/json");
        return 1;
    }
    const char *arg = NULL;
    MHD_get_connection_values(c, MHD_GET_ARGUMENT_KIND, first_arg, &arg);
    if (arg) {
        bk_response b;
        memset(&b, 0, sizeof b);
        snprintf(detail, sizeof detail,
                 "POST %s takes no query parameters (got \"%.60s\"); the request is the "
                 "JSON body",
                 path, printable(arg) ? arg : "?");
        bk_response_problem(&b, 400, "invalid-parameter", "Invalid parameter",
                            printable(arg) && strlen(arg) < BK_ERROR_PARAM_LEN ? arg : NULL,
                            detail);
        *r = send_bk(c, rs, &b, CC_NONE, NULL, NULL);
        return 1;
    }
    return 0;
}

/* Checks on the first call, before any body is read: what the raw request
 * line showed (NUL, too many arguments), the header block's size, framing
 * (one Host on HTTP/1.1, one Content-Length, not with Transfer-Encoding),
 * and for POST /scene the media type and the absence of query arguments.
 * Returns 1 and *r when the request was answered. */
static int refuse_early(bks_server *s, struct MHD_Connection *c, req_state *rs,
                        const char *version, const char *post_scene, enum MHD_Result *r)
{
    char detail[200];
    if (rs->refuse == 400) {
        *r = send_problem(c, rs, 400, "bad-request", "Bad request",
                          "the request target contains an encoded NUL (%00)", NULL, NULL);
        return 1;
    }
    if (rs->refuse == 414) {
        snprintf(detail, sizeof detail,
                 "the request target has %zu query arguments; at most %ld are accepted",
                 rs->nargs, s->cfg.max_args);
        *r = send_problem(c, rs, 414, "uri-too-long", "URI too long", detail, NULL, NULL);
        return 1;
    }
    hdr_count all = {NULL, 0, 0, 0, NULL, 0};
    MHD_get_connection_values(c, MHD_HEADER_KIND, count_hdr, &all);
    if (all.bytes > BKS_MAX_HEADER_BYTES || all.headers > BKS_MAX_HEADERS) {
        snprintf(detail, sizeof detail,
                 "the request has %zu header fields, %zu bytes; at most %d fields, %d bytes",
                 all.headers, all.bytes, BKS_MAX_HEADERS, BKS_MAX_HEADER_BYTES);
        *r = send_problem(c, rs, 431, "header-fields-too-large",
                          "Request header fields too large", detail, NULL, NULL);
        return 1;
    }
    int cl_differ = 0;
    int hosts = header_times(c, "Host", NULL);
    int cls = header_times(c, "Content-Length", &cl_differ);
    int te = header_times(c, "Transfer-Encoding", NULL);
    const char *why = NULL;
    if (hosts > 1)
        why = "more than one Host header";
    else if (hosts == 0 && strcmp(version, "HTTP/1.1") == 0)
        why = "no Host header (required in HTTP/1.1)";
    else if (cls > 1)
        why = cl_differ ? "conflicting Content-Length headers" : "repeated Content-Length header";
    else if (cls == 1 && te > 0)
        why = "both Content-Length and Transfer-Encoding";
    if (why) {
        *r = send_problem(c, rs, 400, "bad-request", "Bad request", why, NULL, NULL);
        return 1;
    }
    return post_scene ? refuse_scene(c, rs, post_scene, r) : 0;
}

/* 308 Permanent Redirect from an API path of before v1 (/alpha?beta=2) to
 * the same under BK_API_PREFIX (/v1/alpha?beta=2); the query is
 * re-encoded from the decoded arguments (unreserved characters and ','
 * as they are, all else %XX).  308 keeps the method and body (POST /scene). */
typedef struct {
    char *s;
    size_t len, cap;
} loc_buf;

static void loc_put(loc_buf *b, const char *p, int encode)
{
    static const char hex[] = "0123456789ABCDEF";
    for (; *p && b->s; p++) {
        if (b->len + 4 >= b->cap) {
            char *t = realloc(b->s, b->cap * 2);
            if (t == NULL) {
                free(b->s);
                b->s = NULL;
                return;
            }
            b->s = t;
            b->cap *= 2;
        }
        unsigned char ch = (unsigned char)*p;
        if (!encode || (ch < 0x80 && (strchr("-._~,", ch) || (ch >= '0' && ch <= '9') ||
                                      ((ch | 0x20) >= 'a' && (ch | 0x20) <= 'z')))) {
            b->s[b->len++] = (char)ch;
        } else {
            b->s[b->len++] = '%';
            b->s[b->len++] = hex[ch >> 4];
            b->s[b->len++] = hex[ch & 15];
        }
        b->s[b->len] = '\0';
    }
}

static enum MHD_Result loc_arg(void *cls, enum MHD_ValueKind kind, const char *key,
                               const char *value)
{
    (void)kind;
    loc_buf *b = cls;
    loc_put(b, strchr(b->s ? b->s : "", '?') ? "&" : "?", 0);
    loc_put(b, key, 1);
    if (value) {
        loc_put(b, "=", 0);
        loc_put(b, value, 1);
    }
    return b->s ? MHD_YES : MHD_NO;
}

static enum MHD_Result redirect_v1(struct MHD_Connection *c, req_state *rs, const char *url)
{
    loc_buf b = {malloc(256), 0, 256};
    if (b.s)
        b.s[0] = '\0';
    loc_put(&b, BK_API_PREFIX, 0);
    loc_put(&b, url, 0);
    MHD_get_connection_values(c, MHD_GET_ARGUMENT_KIND, loc_arg, &b);
    if (b.s == NULL)
        return send_problem(c, rs, 503, "overloaded", "Out of memory", "out of memory",
                            "Retry-After", "1");
    char detail[200];
    snprintf(detail, sizeof detail, "the API lives under %s/ now: %s%.120s", BK_API_PREFIX,
             BK_API_PREFIX, url);
    bk_response p;
    memset(&p, 0, sizeof p);
    bk_response_problem(&p, 308, "moved", "Moved to " BK_API_PREFIX, NULL, detail);
    enum MHD_Result r = send_bk(c, rs, &p, "public, max-age=86400", "Location", b.s);
    free(b.s);
    return r;
}

/* The request line's checks once the request is complete: overload (503),
 * target length (414), route (404), method (OPTIONS preflight 204, else
 * 405 with Allow) and bodies (413).  Returns 1 and *r when answered. */
static int refuse_request(bks_server *s, struct MHD_Connection *c, req_state *rs, enum route rt,
                          const char *url, const char *method, int body, enum MHD_Result *r)
{
    char detail[160];
    /* every open connection counts, those still in the gate included */
    if (bks_metrics_connections(s->metrics) + bks_gate_waiting(s->gate) > s->soft_connections) {
        *r = send_problem(c, rs, 503, "overloaded", "Service overloaded",
                          "too many open connections; retry after the time in Retry-After",
                          "Retry-After", "1");
    } else if (rs->uri_len > s->max_uri) {
        snprintf(detail, sizeof detail,
                 "the request target has %zu bytes; at most %zu are accepted", rs->uri_len,
                 s->max_uri);
        *r = send_problem(c, rs, 414, "uri-too-long", "URI too long", detail, NULL, NULL);
    } else if (rt == R_UNKNOWN) {
        *r = not_found(c, rs, url);
    } else if (rt == R_LEGACY) {
        *r = redirect_v1(c, rs, url);
    } else if (strcmp(method, "OPTIONS") == 0) {
        *r = preflight(c, rs, rt == R_SCENE ? ALLOW_POST : ALLOW);
    } else if (rt == R_SCENE ? strcmp(method, "POST") != 0
                             : strcmp(method, "GET") != 0 && strcmp(method, "HEAD") != 0) {
        snprintf(detail, sizeof detail, "%s answers %s only",
                 rt == R_API || printable(url) ? url : "this resource",
                 rt == R_SCENE ? "POST (a JSON body) and OPTIONS" : "GET, HEAD and OPTIONS");
        *r = send_problem(c, rs, 405, "method-not-allowed", "Method not allowed", detail, "Allow",
                          rt == R_SCENE ? ALLOW_POST : ALLOW);
    } else if (rs->coding == BKS_UNACCEPTABLE) {
        *r = send_problem(c, rs, 406, "not-acceptable", "Not acceptable",
                          "Accept-Encoding refuses both identity and gzip, the codings this "
                          "server sends; accept one of them",
                          NULL, NULL);
    } else if (body) {
        *r = send_problem(c, rs, 413, "payload-too-large", "Content too large",
                          "GET and HEAD take no request body", NULL, NULL);
    } else if (rs->body_too_large) {
        snprintf(detail, sizeof detail, "the request body is larger than %zu bytes", s->max_body);
        *r = send_problem(c, rs, 413, "payload-too-large", "Content too large", detail, NULL,
                          NULL);
    } else {
        return 0;
    }
    return 1;
}

static enum MHD_Result serve_route(bks_server *s, struct MHD_Connection *c, req_state *rs,
                                   enum route rt, const char *url)
{
    switch (rt) {
    case R_API: return serve_api(s, c, rs, url + sizeof BK_API_PREFIX);
    case R_LEGACY: break;
    case R_SCENE: return serve_scene(s, c, rs, url + sizeof BK_API_PREFIX - 1);
    case R_DASHBOARD: return serve_static(c, rs, &s->dashboard);
    case R_FAVICON: return serve_static(c, rs, &s->favicon);
    case R_HEALTHZ: return serve_static(c, rs, &s->healthz);
    case R_OPENAPI:
        if (s->openapi.resp == NULL)
            return send_problem(c, rs, 404, "not-found", "Not found",
                                "openapi.yaml was not found when the daemon started", NULL, NULL);
        return serve_static(c, rs, &s->openapi);
    case R_METRICS: return serve_metrics(s, c, rs);
    case R_KEY: return serve_key(s, c, rs, url + sizeof KEY_ROUTE - 1);
    case R_UNKNOWN: break;
    }
    return not_found(c, rs, url);
}

enum step { STEP_ANSWER, STEP_WAIT, STEP_FAIL };

/* POST /scene: collect the body (at most max_body bytes; a larger
 * announced one is refused at once, a larger chunked one is read to its
 * end and then refused).  STEP_ANSWER on the last call. */
static enum step collect_body(bks_server *s, struct MHD_Connection *c, req_state *rs,
                              const char *data, size_t *size, enum MHD_Result *r)
{
    if (!rs->called) {
        rs->called = 1;
        const char *cl = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Length");
        if (cl && strtoull(cl, NULL, 10) > s->max_body) {
            char detail[160];
            snprintf(detail, sizeof detail,
                     "the request body has %.20s bytes; at most %zu are accepted", cl,
                     s->max_body);
            *r = send_problem(c, rs, 413, "payload-too-large", "Content too large", detail, NULL,
                              NULL);
            return STEP_FAIL;
        }
        return STEP_WAIT;
    }
    if (*size == 0) {
        bks_guard_phase(guarded(c), BKS_BUSY); /* the body is in */
        return STEP_ANSWER;
    }
    size_t n = *size;
    *size = 0;
    bks_guard_body(guarded(c), n);
    if (rs->body_too_large || rs->body_len + n > s->max_body) {
        rs->body_too_large = 1;
        return STEP_WAIT;
    }
    char *t = realloc(rs->body, rs->body_len + n + 1);
    if (t == NULL) {
        *r = MHD_NO;
        return STEP_FAIL;
    }
    memcpy(t + rs->body_len, data, n);
    rs->body = t;
    rs->body_len += n;
    rs->body[rs->body_len] = '\0';
    return STEP_WAIT;
}

static enum MHD_Result handler(void *cls, struct MHD_Connection *c, const char *url,
                               const char *method, const char *version, const char *upload_data,
                               size_t *upload_data_size, void **req_cls)
{
    bks_server *s = cls;
    req_state *rs = *req_cls;
    if (rs == NULL)
        return MHD_NO; /* no memory for the state: close */
    if (rs->answered) {
        *upload_data_size = 0; /* discard a body sent anyway */
        return MHD_YES;
    }
    if (rs->job)
        return atomic_load(&rs->job->done) ? answer_job(c, rs) : MHD_YES;
    snprintf(rs->method, sizeof rs->method, "%s", printable(method) ? method : "?");
    enum route rt = classify(s, url, &rs->label);
    int post_scene = rt == R_SCENE && strcmp(method, "POST") == 0;
    enum MHD_Result r = MHD_YES;
    if (!rs->called) {
        /* the request line and the header block, before any body is read */
        bks_guard_phase(guarded(c), post_scene ? BKS_BODY : BKS_BUSY);
        rs->coding = bks_coding_negotiate(
            MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Accept-Encoding"));
        if (refuse_early(s, c, rs, version, post_scene ? url : NULL, &r))
            return r;
    }
    int body = 0;
    if (post_scene) {
        enum step st = collect_body(s, c, rs, upload_data, upload_data_size, &r);
        if (st != STEP_ANSWER)
            return st == STEP_WAIT ? MHD_YES : r;
    } else {
        /* Answer on the second call, when the request is complete: a
         * response queued on the first call makes libmicrohttpd close the
         * connection (it will not read past an unread body).  A request
         * that announces a body is answered at once, so that body is never
         * read. */
        body = has_body(c) || *upload_data_size != 0;
        if (!rs->called && !body) {
            rs->called = 1;
            return MHD_YES;
        }
    }
    if (refuse_request(s, c, rs, rt, url, method, body, &r))
        return r;
    return serve_route(s, c, rs, rt, url);
}

/* ---- request state, log, metrics ------------------------------------------ */

/* The raw request target, before libmicrohttpd decodes it and stores its
 * arguments in the connection's memory pool: an encoded NUL (which would
 * cut the path or a value short) is refused, and so are more than max_args
 * arguments.  For the latter the query is emptied in place (the target is
 * in the connection's read buffer, which libmicrohttpd parses after this
 * callback), so that storing hundreds of arguments cannot exhaust the
 * pool and leave no room for the 414. */
static void screen_target(bks_server *s, req_state *rs, const char *uri)
{
    const char *q = strchr(uri, '?');
    size_t n = 0;
    if (q) {
        n = 1;
        for (const char *p = q + 1; *p; p++)
            n += *p == '&';
    }
    rs->nargs = n;
    for (const char *p = strstr(uri, "%"); p; p = strchr(p + 1, '%'))
        if (p[1] == '0' && p[2] == '0') {
            rs->refuse = 400;
            break;
        }
    if (rs->refuse == 0 && n > (size_t)s->cfg.max_args) {
        rs->refuse = 414;
        char *w = (char *)(uintptr_t)q; /* the connection's own buffer */
        w[1] = '\0';
    }
}

static void *uri_log(void *cls, const char *uri, struct MHD_Connection *c)
{
    (void)c;
    bks_server *s = cls;
    req_state *rs = malloc(sizeof *rs);
    if (rs == NULL)
        return NULL;
    rs->t0 = now();
    rs->uri_len = strlen(uri);
    size_t n = rs->uri_len < LOG_URI_MAX ? rs->uri_len : LOG_URI_MAX;
    memcpy(rs->uri, uri, n);
    rs->uri[n] = '\0';
    rs->status = 0;
    rs->label = bks_metrics_label(s->metrics, "other");
    rs->bytes = 0;
    rs->cache = "-";
    rs->answered = 0;
    rs->called = 0;
    rs->body = NULL;
    rs->body_len = 0;
    rs->body_too_large = 0;
    rs->job = NULL;
    rs->overflow = 0;
    rs->refuse = 0;
    rs->coding = BKS_IDENTITY;
    snprintf(rs->method, sizeof rs->method, "-");
    screen_target(s, rs, uri);
    bks_metrics_request_begin(s->metrics);
    return rs;
}

/* The access-log line: time, client, "METHOD target", status, body bytes,
 * duration, cache outcome.  One write(2), so lines from different threads
 * do not interleave. */
static void access_log(struct MHD_Connection *c, const req_state *rs, double dt,
                       enum MHD_RequestTerminationCode toe)
{
    char addr[INET6_ADDRSTRLEN] = "-";
    const union MHD_ConnectionInfo *ci =
        MHD_get_connection_info(c, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
    if (ci && ci->client_addr) {
        const struct sockaddr *sa = ci->client_addr;
        if (sa->sa_family == AF_INET)
            inet_ntop(AF_INET, &((const struct sockaddr_in *)(const void *)sa)->sin_addr, addr,
                      sizeof addr);
        else if (sa->sa_family == AF_INET6)
            inet_ntop(AF_INET6, &((const struct sockaddr_in6 *)(const void *)sa)->sin6_addr, addr,
                      sizeof addr);
    }
    char target[4 * LOG_URI_MAX + 8];
    size_t t = 0;
    for (const unsigned char *p = (const unsigned char *)rs->uri; *p; p++) {
        if (*p < 0x20 || *p >= 0x7f || *p == '"' || *p == '\\')
            t += (size_t)snprintf(target + t, sizeof target - t, "\\x%02x", *p);
        else
            target[t++] = (char)*p;
    }
    target[t] = '\0';
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    struct tm tm;
    gmtime_r(&ts.tv_sec, &tm);
    char line[sizeof target + 256];
    int n = snprintf(line, sizeof line,
                     "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ %s \"%s %s%s\" %d %zu %.3fms %s%s\n",
                     tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min,
                     tm.tm_sec, ts.tv_nsec / 1000000, addr, rs->method, target,
                     rs->uri_len > LOG_URI_MAX ? "..." : "", rs->status, rs->bytes, 1e3 * dt,
                     rs->cache, toe == MHD_REQUEST_TERMINATED_COMPLETED_OK ? "" : " aborted");
    if (n > 0) {
        size_t len = (size_t)n < sizeof line ? (size_t)n : sizeof line - 1;
        ssize_t w = write(STDERR_FILENO, line, len);
        (void)w;
    }
}

static void completed(void *cls, struct MHD_Connection *c, void **req_cls,
                      enum MHD_RequestTerminationCode toe)
{
    bks_server *s = cls;
    req_state *rs = *req_cls;
    bks_guard_phase(guarded(c), BKS_WAIT_HEADER); /* the next request's header */
    conn_ctx *x = conn_of(c);
    if (x)
        bks_gate_done(x->link); /* the relay may send a refusal queued after it */
    if (rs == NULL)
        return;
    *req_cls = NULL;
    double dt = now() - rs->t0;
    bks_metrics_request_end(s->metrics, rs->label, rs->status, dt);
    if (s->cfg.access_log)
        access_log(c, rs, dt, toe);
    job_free(rs->job); /* resumed, but closed before the handler answered */
    free(rs->body);
    free(rs);
}

static void conn_notify(void *cls, struct MHD_Connection *c, void **socket_ctx,
                        enum MHD_ConnectionNotificationCode code)
{
    bks_server *s = cls;
    bks_metrics_connection(s->metrics, code == MHD_CONNECTION_NOTIFY_STARTED ? 1 : -1);
    if (code == MHD_CONNECTION_NOTIFY_STARTED) {
        conn_ctx *x = calloc(1, sizeof *x);
        *socket_ctx = x;
        if (x == NULL)
            return;
        const union MHD_ConnectionInfo *fd =
            MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD);
        const union MHD_ConnectionInfo *sa =
            MHD_get_connection_info(c, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
        x->guard = fd ? bks_guard_open(s->guard, (int)fd->connect_fd) : NULL;
        x->link = fd ? bks_gate_link_take(s->gate, (int)fd->connect_fd) : NULL;
        /* the gate has checked the limit; here the address is only counted */
        x->client = sa ? bks_clients_acquire(s->clients, sa->client_addr, LONG_MAX) : NULL;
    } else if (*socket_ctx) {
        conn_ctx *x = *socket_ctx;
        bks_guard_close(s->guard, x->guard);
        bks_clients_release(s->clients, x->client);
        bks_gate_link_release(x->link);
        free(x);
        *socket_ctx = NULL;
    }
}

/* ---- lifecycle ------------------------------------------------------------ */

static int make_static(bks_server *s, char *err, size_t errlen)
{
    size_t len = bks_dashboard_html_len;
    char *page = NULL;
    if (s->cfg.dashboard[0]) {
        page = read_file(s->cfg.dashboard, &len);
        if (page == NULL) {
            snprintf(err, errlen, "cannot read the dashboard %s: %s", s->cfg.dashboard,
                     strerror(errno));
            return -1;
        }
    } else if ((page = malloc(len + 1)) != NULL) {
        memcpy(page, bks_dashboard_html, len);
    }
    char *health = malloc(256);
    char *icon = malloc(bks_favicon_svg_len + 1);
    if (page == NULL || health == NULL || icon == NULL) {
        free(page);
        free(health);
        free(icon);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    /* meta as on every body (docs/API.md "Versions") */
    snprintf(health, 256,
             "{\"status\":\"ok\",\"version\":\"%s\",\"meta\":{\"software\":\"buckle\","
             "\"version\":\"%s\",\"api\":\"%s\",\"request\":\"GET /healthz\"}}\n",
             BK_VERSION, BK_VERSION, BK_API_VERSION);
    if (static_init(&s->dashboard, page, len, "text/html; charset=utf-8", CC_REVALIDATE) ||
        static_init(&s->healthz, health, strlen(health), CT_JSON, CC_NONE) ||
        static_init(&s->favicon, memcpy(icon, bks_favicon_svg, bks_favicon_svg_len),
                    bks_favicon_svg_len, "image/svg+xml", CC_REVALIDATE)) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    size_t ylen;
    char *yaml = read_file(s->cfg.openapi, &ylen);
    if (yaml == NULL) {
        fprintf(stderr, "buckled: warning: cannot read %s (%s); /openapi.yaml will be 404\n",
                s->cfg.openapi, strerror(errno));
        return 0;
    }
    if (static_init(&s->openapi, yaml, ylen, "application/yaml", CC_REVALIDATE)) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    return 0;
}

/* ---- the gate's side (gate.h) ------------------------------------------- */

static void gate_handoff(void *ctx, int fd, const struct sockaddr *sa, socklen_t len)
{
    bks_server *s = ctx;
    MHD_add_connection(s->d, fd, sa, len); /* closes fd when it fails */
}

static long gate_open(void *ctx)
{
    return bks_metrics_connections(((bks_server *)ctx)->metrics);
}

/* A refusal as the bytes of a whole response: the same problem document,
 * Cache-Control and common headers as a refusal libmicrohttpd delivers. */
static size_t gate_format(void *ctx, const bks_head_refusal *why, char *buf, size_t cap)
{
    (void)ctx;
    bk_response b;
    memset(&b, 0, sizeof b);
    bk_response_problem(&b, why->status, why->slug, why->title, NULL, why->detail);
    if (b.body == NULL)
        return 0;
    int n = snprintf(buf, cap,
                     "HTTP/1.1 %d %s\r\nContent-Type: %s\r\nContent-Length: %zu\r\n"
                     "Cache-Control: %s\r\nConnection: close\r\n",
                     why->status, MHD_get_reason_phrase_for((unsigned)why->status),
                     b.content_type, b.body_len, CC_NONE);
    for (size_t i = 0; i < NCOMMON && n > 0 && (size_t)n < cap; i++)
        n += snprintf(buf + n, cap - (size_t)n, "%s: %s\r\n", common_headers[i][0],
                      common_headers[i][1]);
    if (n > 0 && (size_t)n < cap)
        n += snprintf(buf + n, cap - (size_t)n, "\r\n%s", b.body);
    bk_response_clear(&b);
    return n > 0 && (size_t)n < cap ? (size_t)n : 0;
}

/* ---- lifecycle ------------------------------------------------------------- */

/* The metric labels: the API endpoints, then the daemon's own resources. */
static int make_metrics(bks_server *s)
{
    const char *const own[] = {"dashboard", "healthz",  "metrics",  "openapi.yaml",
                               "scene",     "simulate", "cache-key"};
    const char *const *eps = bk_api_endpoints();
    size_t n = 0, k = sizeof own / sizeof own[0];
    while (eps[n])
        n++;
    const char **labels = calloc(n + k + 1, sizeof *labels);
    if (labels == NULL)
        return -1;
    memcpy(labels, eps, n * sizeof *labels);
    memcpy(labels + n, own, k * sizeof *labels);
    s->metrics = bks_metrics_new(labels);
    free(labels);
    if (s->metrics == NULL)
        return -1;
    s->l_dashboard = bks_metrics_label(s->metrics, "dashboard");
    s->l_healthz = bks_metrics_label(s->metrics, "healthz");
    s->l_metrics = bks_metrics_label(s->metrics, "metrics");
    s->l_openapi = bks_metrics_label(s->metrics, "openapi.yaml");
    s->l_scene = bks_metrics_label(s->metrics, "scene");
    s->l_simulate = bks_metrics_label(s->metrics, "simulate");
    s->l_key = bks_metrics_label(s->metrics, "cache-key");
    return 0;
}

/* The listening socket (bound, listening, non-blocking), or -1.  Its
 * receive buffer holds a whole first head for the gate to peek at. */
static int listen_on(const bks_config *cfg, size_t max_head, char *err, size_t errlen)
{
    struct sockaddr_storage ss;
    memset(&ss, 0, sizeof ss);
    struct sockaddr_in *v4 = (struct sockaddr_in *)&ss;
    struct sockaddr_in6 *v6 = (struct sockaddr_in6 *)&ss;
    socklen_t len = sizeof *v4;
    if (inet_pton(AF_INET, cfg->bind, &v4->sin_addr) == 1) {
        v4->sin_family = AF_INET;
        v4->sin_port = htons((uint16_t)cfg->port);
    } else if (inet_pton(AF_INET6, cfg->bind, &v6->sin6_addr) == 1) {
        v6->sin6_family = AF_INET6;
        v6->sin6_port = htons((uint16_t)cfg->port);
        len = sizeof *v6;
    } else {
        snprintf(err, errlen, "--bind %s is not a numeric IPv4 or IPv6 address", cfg->bind);
        return -1;
    }
    int fd = socket(ss.ss_family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    int one = 1, rcv = (int)(2 * max_head);
    if (fd >= 0) {
        setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcv, sizeof rcv);
        if (ss.ss_family == AF_INET6)
            setsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &one, sizeof one);
    }
    if (fd < 0 || bind(fd, (struct sockaddr *)&ss, len) != 0 || listen(fd, 1024) != 0) {
        snprintf(err, errlen, "cannot listen on %s port %ld: %s", cfg->bind, cfg->port,
                 strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    return fd;
}

/* libmicrohttpd's messages to stderr, but for those about TCP options:
 * its sockets are the gate's socketpairs (gate.h), where TCP_NODELAY and
 * TCP_CORK do not exist and nothing is delayed. */
static void mhd_log(void *cls, const char *fmt, va_list ap)
{
    (void)cls;
    if (strstr(fmt, "option to %s state failed") || strstr(fmt, "push the data"))
        return;
    fputs("buckled: libmicrohttpd: ", stderr);
    vfprintf(stderr, fmt, ap);
}

static int start_mhd(bks_server *s)
{
    const bks_config *cfg = &s->cfg;
    unsigned flags = MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_AUTO | MHD_USE_ITC |
                     MHD_USE_ERROR_LOG | MHD_ALLOW_SUSPEND_RESUME | MHD_USE_NO_LISTEN_SOCKET;
    s->d = MHD_start_daemon(
        flags, 0, NULL, NULL, handler, s, MHD_OPTION_EXTERNAL_LOGGER, mhd_log, s,
        MHD_OPTION_THREAD_POOL_SIZE, (unsigned)cfg->threads, MHD_OPTION_CONNECTION_LIMIT,
        (unsigned)cfg->max_connections, MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)cfg->timeout,
        MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)cfg->conn_memory_kb * 1024,
        MHD_OPTION_STRICT_FOR_CLIENT,
        (int)0, /* Host and framing: checked here, answered as problems */
        MHD_OPTION_URI_LOG_CALLBACK, uri_log, s, MHD_OPTION_NOTIFY_COMPLETED, completed, s,
        MHD_OPTION_NOTIFY_CONNECTION, conn_notify, s, MHD_OPTION_END);
    return s->d ? 0 : -1;
}

/* The gate on the listening socket: limits, header deadline, strict head. */
static int start_gate(bks_server *s, char *err, size_t errlen)
{
    size_t max_head = bks_config_max_head(&s->cfg);
    int fd = listen_on(&s->cfg, max_head, err, errlen);
    if (fd < 0)
        return -1;
    struct sockaddr_storage ss;
    socklen_t len = sizeof ss;
    if (getsockname(fd, (struct sockaddr *)&ss, &len) == 0)
        s->port = ntohs(ss.ss_family == AF_INET6 ? ((struct sockaddr_in6 *)&ss)->sin6_port
                                                 : ((struct sockaddr_in *)&ss)->sin_port);
    bks_gate_cfg gc = {s->cfg.header_timeout, s->cfg.per_client, s->cfg.max_connections,
                       max_head};
    bks_gate_ops ops = {gate_handoff, gate_format, gate_open, s};
    s->gate = bks_gate_new(fd, &gc, &ops, s->clients);
    if (s->gate == NULL)
        close(fd);
    /* s->gate is set before the first connection can reach the handlers */
    if (s->gate == NULL || bks_gate_start(s->gate) != 0) {
        snprintf(err, errlen, "cannot start the accept thread");
        return -1;
    }
    return 0;
}

bks_server *bks_server_start(const bks_config *cfg, char *err, size_t errlen)
{
    bks_server *s = calloc(1, sizeof *s);
    if (s == NULL) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    s->cfg = *cfg;
    /* libmicrohttpd shares the connection limit among the pool's threads */
    if (s->cfg.threads > s->cfg.max_connections)
        s->cfg.threads = s->cfg.max_connections;
    cfg = &s->cfg;
    s->max_uri = bks_config_max_uri(cfg);
    s->max_body = (size_t)cfg->max_body_kb * 1024;
    s->soft_connections = cfg->max_connections - (cfg->max_connections + 7) / 8;
    if (s->soft_connections < 1)
        s->soft_connections = 1;
    s->cache = bks_cache_new((size_t)(cfg->cache_mb * 1048576.0));
    s->clients = bks_clients_new();
    if (make_metrics(s) != 0 || s->cache == NULL || s->clients == NULL) {
        snprintf(err, errlen, "out of memory");
        bks_server_stop(s);
        return NULL;
    }
    if (make_static(s, err, errlen) != 0) {
        bks_server_stop(s);
        return NULL;
    }
    /* glibc's malloc_trim initialises glibc's allocator on its first call.
     * Under a sanitizer, which replaces malloc, nothing else has done so,
     * and two workers' first job_run trims raced: each ran ptmalloc_init
     * and claimed the main arena, and glibc aborted at their exit
     * (__malloc_arena_thread_freeres: attached_threads).  The first call is
     * made here, before any worker runs. */
    malloc_trim(0);
    s->pool = bks_pool_new((int)cfg->workers, (size_t)cfg->queue, (size_t)cfg->queue_share);
    s->guard = bks_guard_new(cfg->header_timeout, cfg->min_rate);
    if (s->pool == NULL || s->guard == NULL) {
        snprintf(err, errlen, "cannot start %ld compute workers", cfg->workers);
        bks_server_stop(s);
        return NULL;
    }
    if (start_mhd(s) != 0) {
        snprintf(err, errlen, "cannot start libmicrohttpd: %s",
                 errno ? strerror(errno) : "it refused the options");
        bks_server_stop(s);
        return NULL;
    }
    if (start_gate(s, err, errlen) != 0) {
        bks_server_stop(s);
        return NULL;
    }
    return s;
}

unsigned bks_server_port(const bks_server *s)
{
    return s->port;
}

void bks_server_quiesce(bks_server *s)
{
    bks_gate_quiesce(s->gate); /* closes the listening socket; relays go on */
}

int bks_server_drain(bks_server *s, double timeout)
{
    double end = now() + timeout;
    while (bks_metrics_in_flight(s->metrics) > 0) {
        if (now() > end)
            return -1;
        struct timespec ts = {0, 5000000};
        nanosleep(&ts, NULL);
    }
    return 0;
}

void bks_server_cancel(bks_server *s)
{
    atomic_store(&s->stopping, 1);
}

void bks_server_stop(bks_server *s)
{
    if (s == NULL)
        return;
    /* cancel what still computes; the workers resume their connections */
    atomic_store(&s->stopping, 1);
    bks_gate_quiesce(s->gate); /* no new connections; its counters stay readable */
    bks_pool_free(s->pool);
    if (s->d)
        MHD_stop_daemon(s->d);
    bks_gate_free(s->gate); /* after the I/O threads, which read it; lets answers drain */
    bks_guard_free(s->guard);
    bks_clients_free(s->clients);
    static_free(&s->dashboard);
    static_free(&s->favicon);
    static_free(&s->healthz);
    static_free(&s->openapi);
    bks_cache_free(s->cache);
    bks_metrics_free(s->metrics);
    free(s);
}
