/* SPDX-License-Identifier: GPL-3.0-or-later */
/* config.h — buckled's settings: one row per option in config.c (name,
 * environment variable, bounds, default, help), read from the environment
 * first and then from the command line, which wins. */
#ifndef BUCKLE_SERVER_CONFIG_H
#define BUCKLE_SERVER_CONFIG_H

#include <stddef.h>

typedef struct bks_config {
    char bind[64];         /* numeric IPv4 or IPv6 address              */
    long port;             /* 0: any free port (printed on stdout)      */
    long threads;          /* MHD thread-pool size                       */
    double cache_mb;       /* result cache cap, MiB (0: no cache)        */
    long max_connections;  /* hard limit; 503 above 7/8 of it            */
    long timeout;          /* idle seconds before a connection is closed */
    long conn_memory_kb;   /* per-connection memory (request line, headers) */
    long max_body_kb;      /* largest POST /scene body                   */
    long shutdown_timeout; /* seconds to wait for in-flight requests     */
    char openapi[1024];    /* path of openapi.yaml                       */
    char dashboard[1024];  /* "" = the embedded page                     */
    int access_log;        /* one line per request on stderr             */
    long workers;          /* compute threads (off the I/O threads)      */
    long queue;            /* computations waiting beyond the workers    */
    long queue_share;      /* of those, per client address (0: queue/2)  */
    double deadline;       /* compute deadline per request, seconds      */
    long per_client;       /* open connections per client address        */
    double header_timeout; /* seconds for a whole request header         */
    long min_rate;         /* bytes/s a request body must keep up        */
    long max_args;         /* query arguments per request                */
} bks_config;

/* Defaults, then BUCKLED_* variables, then argv.  Returns 0 to run, 1 if
 * --help/--version was answered (exit 0), -1 on a bad value (a message is on
 * stderr; exit 2). */
int bks_config_load(bks_config *cfg, int argc, char **argv);

/* 0 if cfg->bind is a numeric IPv4 or IPv6 address. */
int bks_config_check_bind(const char *bind);

/* Longest URI (path and query) accepted; longer ones get 414. */
size_t bks_config_max_uri(const bks_config *cfg);

/* Largest first request head (request line and header block) the gate
 * accepts; larger ones get 414/431 before libmicrohttpd reads them. */
size_t bks_config_max_head(const bks_config *cfg);

#endif
