/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cache.h — the daemon's result cache: computed responses keyed by the
 * normalised query (bk_request_key, which already names the format), kept
 * in a least-recently-used list bounded in bytes, with single-flight
 * de-duplication: while one thread computes a key, identical requests wait
 * for its result instead of computing it again.
 *
 * Thread-safe: one mutex guards the table, the LRU list and the flights;
 * entries are reference-counted, so an entry evicted while a response still
 * uses it lives until its last reference goes.
 *
 * Use:  bks_entry *e;  bks_flight *f;
 *       switch (bks_cache_get(c, key, &e, &f)) {
 *       case BKS_HIT: case BKS_COLLAPSED:  ... use e ...;  bks_entry_unref(e);  break;
 *       case BKS_LEAD:  e = bks_entry_new(key, &resp);   // after computing
 *                       bks_cache_complete(c, f, e, cacheable);  ... ;  bks_entry_unref(e);
 *       }
 * A leader must always call bks_cache_complete, even on failure (with the
 * failure's entry), or its waiters wait for ever. */
#ifndef BUCKLE_SERVER_CACHE_H
#define BUCKLE_SERVER_CACHE_H

#include <stddef.h>
#include <stdint.h>

#include "api.h"
#include "sha256.h"

typedef struct bks_cache bks_cache;
typedef struct bks_flight bks_flight;
typedef struct bks_entry bks_entry;

/* What an entry holds (read-only once the entry is published). */
typedef struct bks_result {
    const char *key;
    int status;               /* 200, or the problem's status             */
    const char *content_type; /* static string                            */
    const char *body;
    size_t body_len;
    double compute_seconds;
    char etag[BKS_ETAG_LEN]; /* strong ETag of the body                   */
    void *aux;               /* owned by the entry, see bks_entry_set_aux */
    int load_dependent;      /* depends on the load (a deadline): no-store */
} bks_result;

/* A new entry (one reference) with key copied and the body taken from
 * *resp (resp->body becomes NULL).  NULL on allocation failure (resp is then
 * left untouched). */
bks_entry *bks_entry_new(const char *key, bk_response *resp);
const bks_result *bks_entry_result(const bks_entry *e);
/* Attach aux (e.g. a prebuilt HTTP response), freed with aux_free when the
 * entry is freed; extra_bytes is added to the entry's cost.  Only before the
 * entry is published with bks_cache_complete. */
void bks_entry_set_aux(bks_entry *e, void *aux, void (*aux_free)(void *), size_t extra_bytes);
/* The result depends on the load, not only on the key (a compute
 * deadline): sent with Cache-Control: no-store.  Only before publishing. */
void bks_entry_mark_load_dependent(bks_entry *e);
void bks_entry_ref(bks_entry *e);
void bks_entry_unref(bks_entry *e); /* NULL-safe */

/* A second representation of the result (the gzip-compressed body),
 * attached at most once and at any time, also after publishing; its bytes
 * count toward the entry's cost and the cache's cap (evicting others if
 * needed).  Returns what is attached: alt, or the one an earlier call
 * attached (alt is then freed with alt_free).  bks_entry_alt: NULL until
 * then.  Thread-safe. */
void *bks_entry_attach_alt(bks_cache *c, bks_entry *e, void *alt, void (*alt_free)(void *),
                           size_t bytes);
void *bks_entry_alt(const bks_entry *e);

/* capacity_bytes = 0 disables storage (single flight still works). */
bks_cache *bks_cache_new(size_t capacity_bytes) __attribute__((warn_unused_result));
void bks_cache_free(bks_cache *c); /* NULL-safe; no flight may be running */

enum bks_lookup {
    BKS_HIT,       /* *e: a stored entry (one reference for the caller)            */
    BKS_LEAD,      /* the caller computes, then calls bks_cache_complete(c, *f, ...) */
    BKS_COLLAPSED, /* waited for another thread's computation; *e is its result  */
    BKS_NOMEM      /* no memory for the flight: compute without sharing         */
};
enum bks_lookup bks_cache_get(bks_cache *c, const char *key, bks_entry **e, bks_flight **f);

/* A stored entry for key without waiting: 1 and *e (one reference for the
 * caller), or 0 (not stored; a flight may be running).  Counts a hit. */
int bks_cache_peek(bks_cache *c, const char *key, bks_entry **e);

enum bks_store { BKS_STORED, BKS_NOT_STORED, BKS_TOO_LARGE, BKS_DISABLED };
/* Publish the leader's result: store e if cacheable and it fits (evicting
 * least recently used entries), hand it to the waiters, end the flight.
 * The caller keeps its own reference. */
enum bks_store bks_cache_complete(bks_cache *c, bks_flight *f, bks_entry *e, int cacheable);

typedef struct bks_cache_stats {
    uint64_t hits, misses, collapsed, evictions, inserts, too_large;
    size_t entries, bytes, capacity;
} bks_cache_stats;
void bks_cache_stats_get(bks_cache *c, bks_cache_stats *st);

#endif
