/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gate.h — buckled's accept loop and relay in front of libmicrohttpd
 * (issue 11, items 3-5; issue 13, item 5).  libmicrohttpd 0.9.75 has no
 * option to replace its own error pages (plain HTML without CORS headers,
 * sent for a malformed Content-Length, a head larger than its memory
 * pool, a bad HTTP version, a header line without a colon, malformed
 * chunk framing) and accepts bare LF and obs-fold.  So the daemon listens
 * itself: one thread accepts, enforces the connection limits, and peeks
 * (MSG_PEEK) at each new connection until its first request head is
 * complete; a malformed one is answered here with a problem+json (the
 * same headers as every answer) and the connection is closed.  A
 * well-formed one makes the connection a relay: libmicrohttpd gets one
 * end of a socketpair (MHD_add_connection, with the client's address),
 * and the gate moves the bytes between the client and the other end,
 * screening every later request head and every chunked body's framing
 * on the way (head.h).  A refusal there is sent after the answers to the
 * requests before it (libmicrohttpd reports each completed request with
 * bks_gate_done) and closes the connection.  So no byte libmicrohttpd
 * reads has failed the strict reader, and none of its HTML pages can be
 * provoked.
 *
 * Thread safety: one thread of its own; the ops callbacks are called from
 * it.  bks_gate_link_take, bks_gate_done and bks_gate_link_release may be
 * called from any thread (libmicrohttpd's). */
#ifndef BUCKLE_SERVER_GATE_H
#define BUCKLE_SERVER_GATE_H

#include <stddef.h>
#include <sys/socket.h>

#include "clients.h"
#include "head.h"

typedef struct bks_gate bks_gate;
typedef struct bks_gate_link bks_gate_link;

typedef struct bks_gate_cfg {
    double header_timeout; /* seconds from accept to a complete first head */
    long per_client;       /* open connections per client address          */
    long max_connections;  /* open connections in all                      */
    size_t max_head;       /* largest first head, bytes                    */
} bks_gate_cfg;

typedef struct bks_gate_ops {
    /* Take a relayed connection (its head unread); closes fd on failure. */
    void (*handoff)(void *ctx, int fd, const struct sockaddr *sa, socklen_t len);
    /* The whole HTTP response for a refusal into buf; its length (0: none). */
    size_t (*format)(void *ctx, const bks_head_refusal *why, char *buf, size_t cap);
    /* Connections the server holds now (beyond those waiting in the gate). */
    long (*open)(void *ctx);
    void *ctx;
} bks_gate_ops;

typedef struct bks_gate_stats {
    unsigned long refused_heads;    /* answered here with a problem     */
    unsigned long client_limit;     /* closed: the address had per_client */
    unsigned long connection_limit; /* closed: max_connections open     */
    unsigned long header_timeouts;  /* closed: no complete head in time */
    unsigned long relay_refusals;   /* a later head or chunk framing refused */
    long waiting;                   /* connections the server does not hold */
    long relayed;                   /* connections relayed to the server  */
} bks_gate_stats;

/* A gate on listen_fd (bound and listening; the gate owns it from here,
 * also on failure of bks_gate_start).  It accepts nothing until
 * bks_gate_start, so that the caller can publish the pointer first (the
 * callbacks and other threads may use it as soon as connections arrive). */
bks_gate *bks_gate_new(int listen_fd, const bks_gate_cfg *cfg, const bks_gate_ops *ops,
                       bks_clients *clients) __attribute__((warn_unused_result));
/* Start the accept thread: 0, or -1 (then only bks_gate_free). */
int bks_gate_start(bks_gate *g);
/* Stop accepting (close the listening socket); relayed connections go on.
 * Returns when the listening socket is closed (at most 1 s).  NULL-safe. */
void bks_gate_quiesce(bks_gate *g);
/* Stop: quiesce, let answers on their way drain for at most 1 s (call it
 * after libmicrohttpd has stopped), close every connection, join the
 * thread (the statistics stay readable).  NULL-safe. */
void bks_gate_stop(bks_gate *g);
void bks_gate_free(bks_gate *g); /* stops first; NULL-safe */
void bks_gate_stats_get(bks_gate *g, bks_gate_stats *st);
long bks_gate_waiting(bks_gate *g); /* connections the server does not hold */

/* The relay's record of the connection whose socket (libmicrohttpd's end
 * of the pair) is fd: NULL if the gate made none.  Taken once, when
 * libmicrohttpd starts the connection; bks_gate_link_release when it
 * closes.  bks_gate_done: one more request on it completed (all its bytes
 * written).  NULL-safe. */
bks_gate_link *bks_gate_link_take(bks_gate *g, int fd);
void bks_gate_done(bks_gate_link *l);
void bks_gate_link_release(bks_gate_link *l);

#endif
