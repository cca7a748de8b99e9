/* SPDX-License-Identifier: GPL-3.0-or-later */
/* clients.h — buckled's per-client-address records (issue 11, items 3 and
 * 5): open connections per address (the --per-client limit, enforced by the
 * gate before a connection reaches libmicrohttpd) and the address's share
 * of the compute queue (workers.h).
 *
 * A record lives while its address has an open connection; a job always
 * belongs to an open (suspended) connection, so a record outlives its jobs.
 *
 * Use:  bks_client *c = bks_clients_acquire(t, sa, limit);   // NULL: at limit
 *       ... bks_clients_release(t, c);
 *
 * Thread safety: the table has one mutex (acquire, release, counts); the
 * fields waiting and running are the compute pool's and are guarded by the
 * pool's mutex. */
#ifndef BUCKLE_SERVER_CLIENTS_H
#define BUCKLE_SERVER_CLIENTS_H

#include <stddef.h>
#include <sys/socket.h>

typedef struct bks_clients bks_clients;

typedef struct bks_client {
    unsigned char addr[16];  /* IPv4 (mapped into IPv6 form) or IPv6 */
    long conns;              /* open connections (table mutex)         */
    size_t waiting, running; /* jobs of this address (pool mutex)     */
    struct bks_client *next;
} bks_client;

bks_clients *bks_clients_new(void) __attribute__((warn_unused_result));
void bks_clients_free(bks_clients *t); /* NULL-safe; every record is freed */

/* One more connection for sa's address: its record, or NULL when the
 * address already has limit connections open (or out of memory, or sa is
 * not IPv4/IPv6). */
bks_client *bks_clients_acquire(bks_clients *t, const struct sockaddr *sa, long limit);
/* One connection fewer; the record is freed with its last one.  NULL-safe. */
void bks_clients_release(bks_clients *t, bks_client *c);
/* Addresses with an open connection. */
size_t bks_clients_count(bks_clients *t);

#endif
