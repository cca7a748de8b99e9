/* SPDX-License-Identifier: GPL-3.0-or-later */
/* guard.h — slow-client guard for buckled (issue 11, item 5): every open
 * connection is registered; a thread looks at them every 100 ms and cuts
 * (shutdown(2), after which libmicrohttpd closes the connection) those that
 *  - wait for a request header longer than header_timeout seconds: counted
 *    from the connection's start or its previous response, so that a
 *    client trickling a header byte by byte, or idling between requests,
 *    is closed after header_timeout;
 *  - send a request body slower than min_rate bytes/s on average after its
 *    first second.
 * Connections whose request is being computed or answered are exempt (the
 * compute deadline and libmicrohttpd's idle timeout cover those).
 *
 * Thread safety: one mutex guards the list; phases are atomics, set by the
 * I/O threads without the lock. */
#ifndef BUCKLE_SERVER_GUARD_H
#define BUCKLE_SERVER_GUARD_H

#include <stddef.h>

typedef struct bks_guard bks_guard;
typedef struct bks_guarded bks_guarded;

enum bks_phase { BKS_WAIT_HEADER, BKS_BODY, BKS_BUSY };

bks_guard *bks_guard_new(double header_timeout, long min_rate)
    __attribute__((warn_unused_result));
void bks_guard_free(bks_guard *g); /* NULL-safe; joins the thread */
/* Register a connection's socket (phase BKS_WAIT_HEADER); NULL if out of
 * memory (the connection is then not guarded). */
bks_guarded *bks_guard_open(bks_guard *g, int fd);
void bks_guard_close(bks_guard *g, bks_guarded *c);     /* NULL-safe */
void bks_guard_phase(bks_guarded *c, enum bks_phase p); /* NULL-safe */
void bks_guard_body(bks_guarded *c, size_t bytes);      /* NULL-safe */
/* Connections cut so far. */
unsigned long bks_guard_cuts(bks_guard *g);

#endif
