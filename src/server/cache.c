/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cache.c — bounded-bytes LRU with single flight (cache.h). */
#include "cache.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Bookkeeping per entry beyond key and body (struct, table slot, list). */
#define ENTRY_OVERHEAD 128

struct bks_entry {
    bks_result r;
    char *key, *body;
    void (*aux_free)(void *);
    _Atomic(void *) alt; /* bks_entry_attach_alt; set under the cache mutex */
    void (*alt_free)(void *);
    atomic_long refs;
    size_t cost;
    uint64_t hash;
    int stored;
    bks_entry *prev, *next; /* LRU list, most recent first */
    bks_entry *hnext;       /* hash chain                  */
};

struct bks_flight {
    char *key;
    uint64_t hash;
    pthread_cond_t done_cv;
    int done, users; /* users: the leader plus the waiters */
    bks_entry *result;
    bks_flight *next;
};

struct bks_cache {
    pthread_mutex_t mu;
    size_t capacity, bytes, entries;
    bks_entry **table;
    size_t nbuckets; /* power of two */
    bks_entry *head, *tail;
    bks_flight *flights;
    uint64_t hits, misses, collapsed, evictions, inserts, too_large;
};

static uint64_t hash_str(const char *s)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a */
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

bks_entry *bks_entry_new(const char *key, bk_response *resp)
{
    bks_entry *e = calloc(1, sizeof *e);
    if (e == NULL || (e->key = strdup(key)) == NULL) {
        free(e);
        return NULL;
    }
    e->body = resp->body;
    resp->body = NULL;
    e->r.key = e->key;
    e->r.status = resp->status;
    e->r.content_type = resp->content_type;
    e->r.body = e->body ? e->body : "";
    e->r.body_len = e->body ? resp->body_len : 0;
    e->r.compute_seconds = resp->compute_seconds;
    bks_etag(e->r.body, e->r.body_len, e->r.etag);
    atomic_init(&e->refs, 1);
    e->hash = hash_str(key);
    e->cost = ENTRY_OVERHEAD + strlen(key) + 1 + e->r.body_len;
    return e;
}

const bks_result *bks_entry_result(const bks_entry *e)
{
    return &e->r;
}

void bks_entry_set_aux(bks_entry *e, void *aux, void (*aux_free)(void *), size_t extra_bytes)
{
    e->r.aux = aux;
    e->aux_free = aux_free;
    e->cost += extra_bytes;
}

void bks_entry_mark_load_dependent(bks_entry *e)
{
    e->r.load_dependent = 1;
}

void bks_entry_ref(bks_entry *e)
{
    atomic_fetch_add_explicit(&e->refs, 1, memory_order_relaxed);
}

void bks_entry_unref(bks_entry *e)
{
    if (e == NULL || atomic_fetch_sub_explicit(&e->refs, 1, memory_order_acq_rel) != 1)
        return;
    if (e->aux_free && e->r.aux)
        e->aux_free(e->r.aux);
    void *alt = atomic_load(&e->alt);
    if (alt)
        e->alt_free(alt);
    free(e->body);
    free(e->key);
    free(e);
}

bks_cache *bks_cache_new(size_t capacity_bytes)
{
    bks_cache *c = calloc(1, sizeof *c);
    if (c == NULL)
        return NULL;
    c->nbuckets = 1024;
    c->table = calloc(c->nbuckets, sizeof *c->table);
    if (c->table == NULL || pthread_mutex_init(&c->mu, NULL) != 0) {
        free(c->table);
        free(c);
        return NULL;
    }
    c->capacity = capacity_bytes;
    return c;
}

static void lru_unlink(bks_cache *c, bks_entry *e)
{
    if (e->prev)
        e->prev->next = e->next;
    else
        c->head = e->next;
    if (e->next)
        e->next->prev = e->prev;
    else
        c->tail = e->prev;
    e->prev = e->next = NULL;
}

static void lru_push_front(bks_cache *c, bks_entry *e)
{
    e->prev = NULL;
    e->next = c->head;
    if (c->head)
        c->head->prev = e;
    c->head = e;
    if (c->tail == NULL)
        c->tail = e;
}

static bks_entry *table_find(bks_cache *c, const char *key, uint64_t h)
{
    for (bks_entry *e = c->table[h & (c->nbuckets - 1)]; e; e = e->hnext)
        if (e->hash == h && strcmp(e->key, key) == 0)
            return e;
    return NULL;
}

static void table_remove(bks_cache *c, bks_entry *e)
{
    bks_entry **pp = &c->table[e->hash & (c->nbuckets - 1)];
    while (*pp != e)
        pp = &(*pp)->hnext;
    *pp = e->hnext;
    e->hnext = NULL;
}

/* Double the table when it is more than full on average (never fails hard:
 * on allocation failure the chains just get longer). */
static void table_grow(bks_cache *c)
{
    if (c->entries < c->nbuckets)
        return;
    size_t nb = 2 * c->nbuckets;
    bks_entry **t = calloc(nb, sizeof *t);
    if (t == NULL)
        return;
    for (size_t i = 0; i < c->nbuckets; i++)
        for (bks_entry *e = c->table[i], *n; e; e = n) {
            n = e->hnext;
            e->hnext = t[e->hash & (nb - 1)];
            t[e->hash & (nb - 1)] = e;
        }
    free(c->table);
    c->table = t;
    c->nbuckets = nb;
}

static void evict(bks_cache *c, bks_entry *e)
{
    table_remove(c, e);
    lru_unlink(c, e);
    c->bytes -= e->cost;
    c->entries--;
    e->stored = 0;
    bks_entry_unref(e);
}

void *bks_entry_attach_alt(bks_cache *c, bks_entry *e, void *alt, void (*alt_free)(void *),
                           size_t bytes)
{
    pthread_mutex_lock(&c->mu);
    void *have = atomic_load(&e->alt);
    if (have == NULL) {
        e->alt_free = alt_free;
        e->cost += bytes;
        atomic_store(&e->alt, alt);
        if (e->stored) {
            c->bytes += bytes;
            while (c->bytes > c->capacity && c->tail) {
                evict(c, c->tail); /* e itself perhaps: the caller holds a reference */
                c->evictions++;
            }
        }
    }
    pthread_mutex_unlock(&c->mu);
    if (have == NULL)
        return alt;
    alt_free(alt);
    return have;
}

void *bks_entry_alt(const bks_entry *e)
{
    return atomic_load(&((bks_entry *)(uintptr_t)e)->alt);
}

void bks_cache_free(bks_cache *c)
{
    if (c == NULL)
        return;
    while (c->tail)
        evict(c, c->tail);
    free(c->table);
    pthread_mutex_destroy(&c->mu);
    free(c);
}

static void flight_release(bks_cache *c, bks_flight *f)
{
    /* with c->mu held */
    (void)c;
    if (--f->users > 0)
        return;
    bks_entry_unref(f->result);
    pthread_cond_destroy(&f->done_cv);
    free(f->key);
    free(f);
}

/* a hit, under the lock: the entry to the front of the LRU list, one
 * reference for the caller, counted */
static void touch_hit(bks_cache *c, bks_entry *e)
{
    if (c->head != e) {
        lru_unlink(c, e);
        lru_push_front(c, e);
    }
    bks_entry_ref(e);
    c->hits++;
}

int bks_cache_peek(bks_cache *c, const char *key, bks_entry **out)
{
    uint64_t h = hash_str(key);
    *out = NULL;
    pthread_mutex_lock(&c->mu);
    bks_entry *e = table_find(c, key, h);
    if (e) {
        touch_hit(c, e);
        *out = e;
    }
    pthread_mutex_unlock(&c->mu);
    return e != NULL;
}

enum bks_lookup bks_cache_get(bks_cache *c, const char *key, bks_entry **out, bks_flight **fout)
{
    uint64_t h = hash_str(key);
    *out = NULL;
    *fout = NULL;
    pthread_mutex_lock(&c->mu);
    bks_entry *e = table_find(c, key, h);
    if (e) {
        touch_hit(c, e);
        pthread_mutex_unlock(&c->mu);
        *out = e;
        return BKS_HIT;
    }
    bks_flight *f = c->flights;
    while (f && !(f->hash == h && strcmp(f->key, key) == 0))
        f = f->next;
    if (f) {
        f->users++;
        c->collapsed++;
        while (!f->done)
            pthread_cond_wait(&f->done_cv, &c->mu);
        *out = f->result;
        if (*out)
            bks_entry_ref(*out);
        flight_release(c, f);
        pthread_mutex_unlock(&c->mu);
        /* the leader had no memory for an entry: compute alone */
        return *out ? BKS_COLLAPSED : BKS_NOMEM;
    }
    c->misses++;
    f = calloc(1, sizeof *f);
    if (f == NULL || (f->key = strdup(key)) == NULL ||
        pthread_cond_init(&f->done_cv, NULL) != 0) {
        if (f)
            free(f->key);
        free(f);
        pthread_mutex_unlock(&c->mu);
        return BKS_NOMEM;
    }
    f->hash = h;
    f->users = 1;
    f->next = c->flights;
    c->flights = f;
    pthread_mutex_unlock(&c->mu);
    *fout = f;
    return BKS_LEAD;
}

enum bks_store bks_cache_complete(bks_cache *c, bks_flight *f, bks_entry *e, int cacheable)
{
    enum bks_store st = BKS_NOT_STORED;
    pthread_mutex_lock(&c->mu);
    if (cacheable && e && !e->stored) {
        if (c->capacity == 0) {
            st = BKS_DISABLED;
        } else if (e->cost > c->capacity) {
            st = BKS_TOO_LARGE;
            c->too_large++;
        } else if (table_find(c, e->key, e->hash) == NULL) {
            while (c->bytes + e->cost > c->capacity && c->tail) {
                evict(c, c->tail);
                c->evictions++;
            }
            bks_entry_ref(e);
            e->stored = 1;
            bks_entry **slot = &c->table[e->hash & (c->nbuckets - 1)];
            e->hnext = *slot;
            *slot = e;
            lru_push_front(c, e);
            c->bytes += e->cost;
            c->entries++;
            c->inserts++;
            table_grow(c);
            st = BKS_STORED;
        }
    }
    if (f) {
        bks_flight **pp = &c->flights;
        while (*pp && *pp != f)
            pp = &(*pp)->next;
        if (*pp)
            *pp = f->next;
        if (e)
            bks_entry_ref(e);
        f->result = e;
        f->done = 1;
        pthread_cond_broadcast(&f->done_cv);
        flight_release(c, f);
    }
    pthread_mutex_unlock(&c->mu);
    return st;
}

void bks_cache_stats_get(bks_cache *c, bks_cache_stats *st)
{
    pthread_mutex_lock(&c->mu);
    st->hits = c->hits;
    st->misses = c->misses;
    st->collapsed = c->collapsed;
    st->evictions = c->evictions;
    st->inserts = c->inserts;
    st->too_large = c->too_large;
    st->entries = c->entries;
    st->bytes = c->bytes;
    st->capacity = c->capacity;
    pthread_mutex_unlock(&c->mu);
}
