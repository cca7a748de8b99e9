/* SPDX-License-Identifier: GPL-3.0-or-later */
/* http.h — buckled's HTTP layer on libmicrohttpd: routing, request phases,
 * limits, caching headers, static resources.  Every endpoint named by
 * bk_api_endpoints() is served at /NAME; besides: / (dashboard), /healthz,
 * /metrics, /openapi.yaml.
 *
 * Lifecycle:  s = bks_server_start(&cfg, err, sizeof err);
 *             ... bks_server_quiesce(s);  bks_server_drain(s, 30);
 *             bks_server_stop(s);
 * json_object_seed() and bk_library_init() must have been called
 * before bks_server_start (its threads use jansson and libbuckle). */
#ifndef BUCKLE_SERVER_HTTP_H
#define BUCKLE_SERVER_HTTP_H

#include <stddef.h>

#include "config.h"

typedef struct bks_server bks_server;

/* Bind, start the thread pool and serve.  NULL on failure, with a message
 * in err. */
bks_server *bks_server_start(const bks_config *cfg, char *err, size_t errlen)
    __attribute__((warn_unused_result));
/* The bound port (the chosen one when cfg->port was 0). */
unsigned bks_server_port(const bks_server *s);
/* Stop accepting connections (the listening socket is closed); requests on
 * open connections are still answered. */
void bks_server_quiesce(bks_server *s);
/* Wait until no request is being answered, at most timeout seconds.
 * Returns 0 when idle, -1 on timeout. */
int bks_server_drain(bks_server *s, double timeout);
/* Interrupt every running computation (its request gets 422
 * deadline-exceeded) and refuse to start new ones: for the end of the
 * shutdown timeout. */
void bks_server_cancel(bks_server *s);
/* Close every connection, join the threads, free everything.  NULL-safe. */
void bks_server_stop(bks_server *s);

#endif
