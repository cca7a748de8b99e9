/* SPDX-License-Identifier: GPL-3.0-or-later */
/* config.c — option table, environment and command line (config.h). */
#include "config.h"

#include <arpa/inet.h>
#include <errno.h>
#include <math.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "buckle/buckle.h"

#ifndef BKS_OPENAPI_PATH
#define BKS_OPENAPI_PATH "openapi.yaml"
#endif
#ifndef BKS_OPENAPI_INSTALLED
#define BKS_OPENAPI_INSTALLED ""
#endif

enum kind { K_STR, K_LONG, K_DOUBLE, K_FLAG };

typedef struct {
    const char *flag, *env, *meta;
    enum kind kind;
    size_t off, size; /* size: buffer size for K_STR */
    double lo, hi;
    const char *help;
} option;

#define OFF(f) offsetof(bks_config, f)
static const option options[] = {
    {"--bind", "BUCKLED_BIND", "ADDR", K_STR, OFF(bind), sizeof((bks_config *)0)->bind, 0, 0,
     "numeric IPv4/IPv6 address to listen on (default 127.0.0.1)"},
    {"--port", "BUCKLED_PORT", "N", K_LONG, OFF(port), 0, 0, 65535,
     "TCP port (default 8080; 0 = any free port, printed on stdout)"},
    {"--threads", "BUCKLED_THREADS", "N", K_LONG, OFF(threads), 0, 1, 1024,
     "HTTP I/O threads (default: the number of online CPUs)"},
    {"--workers", "BUCKLED_WORKERS", "N", K_LONG, OFF(workers), 0, 1, 1024,
     "compute threads (default: the number of online CPUs)"},
    {"--queue", "BUCKLED_QUEUE", "N", K_LONG, OFF(queue), 0, 1, 100000,
     "computations that may wait for a worker (default 64); more get 503"},
    {"--queue-share", "BUCKLED_QUEUE_SHARE", "N", K_LONG, OFF(queue_share), 0, 0, 100000,
     "computations one client address may have waiting (default: half of --queue)"},
    {"--deadline", "BUCKLED_DEADLINE", "S", K_DOUBLE, OFF(deadline), 0, 0.01, 86400,
     "compute deadline per request in seconds (default 2); past it 422"},
    {"--per-client", "BUCKLED_PER_CLIENT", "N", K_LONG, OFF(per_client), 0, 1, 100000,
     "open connections per client address (default 64)"},
    {"--header-timeout", "BUCKLED_HEADER_TIMEOUT", "S", K_DOUBLE, OFF(header_timeout), 0, 0.1,
     3600, "seconds for a request header to arrive whole (default 10)"},
    {"--min-rate", "BUCKLED_MIN_RATE", "B", K_LONG, OFF(min_rate), 0, 0, 1 << 30,
     "bytes/s a request body must average after its first second (default 1024)"},
    {"--max-args", "BUCKLED_MAX_ARGS", "N", K_LONG, OFF(max_args), 0, 1, 4096,
     "query arguments per request (default 64); more get 414"},
    {"--cache-mb", "BUCKLED_CACHE_MB", "MB", K_DOUBLE, OFF(cache_mb), 0, 0, 1048576,
     "result cache cap in MiB (default 64; 0 disables storing)"},
    {"--max-connections", "BUCKLED_MAX_CONNECTIONS", "N", K_LONG, OFF(max_connections), 0, 2,
     100000, "connection limit (default 1024); above 7/8 of it requests get 503"},
    {"--timeout", "BUCKLED_TIMEOUT", "S", K_LONG, OFF(timeout), 0, 1, 86400,
     "idle connection timeout in seconds (default 30)"},
    {"--conn-memory-kb", "BUCKLED_CONN_MEMORY_KB", "KB", K_LONG, OFF(conn_memory_kb), 0, 16,
     65536, "memory per connection in KiB (default 128); URIs over half of it get 414"},
    {"--max-body-kb", "BUCKLED_MAX_BODY_KB", "KB", K_LONG, OFF(max_body_kb), 0, 1, 1048576,
     "largest POST /scene body in KiB (default 1024); larger ones get 413"},
    {"--shutdown-timeout", "BUCKLED_SHUTDOWN_TIMEOUT", "S", K_LONG, OFF(shutdown_timeout), 0, 0,
     3600, "seconds to let in-flight requests finish on SIGTERM (default 30)"},
    {"--openapi", "BUCKLED_OPENAPI", "PATH", K_STR, OFF(openapi),
     sizeof((bks_config *)0)->openapi, 0, 0, "openapi.yaml to serve (default: the repo's)"},
    {"--dashboard", "BUCKLED_DASHBOARD", "PATH", K_STR, OFF(dashboard),
     sizeof((bks_config *)0)->dashboard, 0, 0, "HTML page for / (default: the built-in one)"},
    {"--no-access-log", "BUCKLED_NO_ACCESS_LOG", NULL, K_FLAG, OFF(access_log), 0, 0, 0,
     "do not write the per-request line on stderr"},
};
#define NOPTIONS (sizeof options / sizeof options[0])

static void usage(FILE *f)
{
    fprintf(f, "usage: buckled [options]\n"
               "HTTP/JSON daemon of buckle: GET /ENDPOINT?key=value returns the body that\n"
               "`buckle ENDPOINT key=value` prints.  Options (environment variable in []):\n");
    for (size_t i = 0; i < NOPTIONS; i++) {
        char lhs[64];
        snprintf(lhs, sizeof lhs, "%s%s%s", options[i].flag, options[i].meta ? " " : "",
                 options[i].meta ? options[i].meta : "");
        fprintf(f, "  %-22s %s [%s]\n", lhs, options[i].help, options[i].env);
    }
    fprintf(f, "  %-22s %s\n  %-22s %s\n", "--help", "this text", "--version",
            "print the version");
}

static int set(bks_config *cfg, const option *o, const char *val, const char *from)
{
    char *dst = (char *)cfg + o->off;
    char *end;
    switch (o->kind) {
    case K_FLAG: *(int *)dst = 0; return 0;
    case K_STR:
        if (strlen(val) >= o->size) {
            fprintf(stderr, "buckled: %s: value too long\n", from);
            return -1;
        }
        memcpy(dst, val, strlen(val) + 1);
        return 0;
    case K_LONG:
    case K_DOUBLE: {
        errno = 0;
        double v = strtod(val, &end);
        if (*val == '\0' || *end != '\0' || errno || !isfinite(v) || v < o->lo || v > o->hi ||
            (o->kind == K_LONG && v != floor(v))) {
            fprintf(stderr, "buckled: %s must be %s in [%g, %g], got \"%s\"\n", from,
                    o->kind == K_LONG ? "a whole number" : "a number", o->lo, o->hi, val);
            return -1;
        }
        if (o->kind == K_LONG)
            *(long *)dst = (long)v;
        else
            *(double *)dst = v;
        return 0;
    }
    }
    return -1;
}

static void defaults(bks_config *cfg)
{
    memset(cfg, 0, sizeof *cfg);
    snprintf(cfg->bind, sizeof cfg->bind, "127.0.0.1");
    cfg->port = 8080;
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    cfg->threads = n > 0 ? (n > 1024 ? 1024 : n) : 1;
    cfg->cache_mb = 64;
    cfg->max_connections = 1024;
    cfg->timeout = 30;
    cfg->conn_memory_kb = 128;
    cfg->max_body_kb = 1024;
    cfg->shutdown_timeout = 30;
    cfg->access_log = 1;
    cfg->workers = cfg->threads;
    cfg->queue = 64;
    cfg->deadline = 2.0;
    cfg->per_client = 64;
    cfg->header_timeout = 10.0;
    cfg->min_rate = 1024;
    cfg->max_args = 64;
    /* the build tree's copy, else the installed one */
    const char *path = BKS_OPENAPI_PATH;
    if (access(path, R_OK) != 0 && BKS_OPENAPI_INSTALLED[0] != '\0')
        path = BKS_OPENAPI_INSTALLED;
    snprintf(cfg->openapi, sizeof cfg->openapi, "%s", path);
}

int bks_config_load(bks_config *cfg, int argc, char **argv)
{
    defaults(cfg);
    for (size_t i = 0; i < NOPTIONS; i++) {
        const char *v = getenv(options[i].env);
        if (v == NULL || (options[i].kind == K_FLAG && (*v == '\0' || strcmp(v, "0") == 0)))
            continue;
        if (set(cfg, &options[i], v, options[i].env) != 0)
            return -1;
    }
    for (int a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
            usage(stdout);
            return 1;
        }
        if (strcmp(argv[a], "--version") == 0) {
            printf("buckled %s\n", BK_VERSION);
            return 1;
        }
        const option *o = NULL;
        const char *val = NULL;
        for (size_t i = 0; i < NOPTIONS && o == NULL; i++) {
            size_t fl = strlen(options[i].flag);
            if (strncmp(argv[a], options[i].flag, fl) != 0)
                continue;
            if (argv[a][fl] == '\0')
                o = &options[i];
            else if (argv[a][fl] == '=' && options[i].kind != K_FLAG) {
                o = &options[i];
                val = argv[a] + fl + 1;
            }
        }
        if (o == NULL) {
            fprintf(stderr, "buckled: unknown option \"%s\" (see --help)\n", argv[a]);
            return -1;
        }
        if (o->kind != K_FLAG && val == NULL) {
            if (a + 1 == argc) {
                fprintf(stderr, "buckled: %s needs a value\n", o->flag);
                return -1;
            }
            val = argv[++a];
        }
        if (set(cfg, o, val ? val : "", o->flag) != 0)
            return -1;
    }
    if (cfg->queue_share == 0)
        cfg->queue_share = cfg->queue / 2 > 0 ? cfg->queue / 2 : 1;
    if (cfg->queue_share > cfg->queue)
        cfg->queue_share = cfg->queue;
    if (bks_config_check_bind(cfg->bind) != 0) {
        fprintf(stderr, "buckled: --bind %s is not a numeric IPv4 or IPv6 address\n", cfg->bind);
        return -1;
    }
    return 0;
}

int bks_config_check_bind(const char *bind)
{
    unsigned char a[sizeof(struct in6_addr)];
    return inet_pton(AF_INET, bind, a) == 1 || inet_pton(AF_INET6, bind, a) == 1 ? 0 : -1;
}

size_t bks_config_max_uri(const bks_config *cfg)
{
    return (size_t)cfg->conn_memory_kb * 1024 / 2;
}

size_t bks_config_max_head(const bks_config *cfg)
{
    /* the longest target (half the pool) and the largest header block
     * (http.c) with room to spare; the pool's last 3/8 hold libmicrohttpd's
     * records and the response head */
    return (size_t)cfg->conn_memory_kb * 1024 / 8 * 5;
}
