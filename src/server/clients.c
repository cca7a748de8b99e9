/* SPDX-License-Identifier: GPL-3.0-or-later */
/* clients.c — the per-address table (clients.h): a chained hash table of
 * records, grown never; the number of records is bounded by the number of
 * open connections (--max-connections). */
#include "clients.h"

#include <netinet/in.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define NBUCKETS 1024u

struct bks_clients {
    pthread_mutex_t mu;
    size_t count;
    bks_client *bucket[NBUCKETS];
};

bks_clients *bks_clients_new(void)
{
    bks_clients *t = calloc(1, sizeof *t);
    if (t && pthread_mutex_init(&t->mu, NULL) != 0) {
        free(t);
        t = NULL;
    }
    return t;
}

void bks_clients_free(bks_clients *t)
{
    if (t == NULL)
        return;
    for (size_t i = 0; i < NBUCKETS; i++)
        while (t->bucket[i]) {
            bks_client *c = t->bucket[i];
            t->bucket[i] = c->next;
            free(c);
        }
    pthread_mutex_destroy(&t->mu);
    free(t);
}

/* The address in 16 bytes (IPv4 as ::ffff:a.b.c.d); -1 if not IP. */
static int address(const struct sockaddr *sa, unsigned char out[16])
{
    if (sa == NULL)
        return -1;
    if (sa->sa_family == AF_INET) {
        static const unsigned char mapped[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff};
        memcpy(out, mapped, 12);
        memcpy(out + 12, &((const struct sockaddr_in *)(const void *)sa)->sin_addr, 4);
        return 0;
    }
    if (sa->sa_family == AF_INET6) {
        memcpy(out, &((const struct sockaddr_in6 *)(const void *)sa)->sin6_addr, 16);
        return 0;
    }
    return -1;
}

static unsigned slot(const unsigned char a[16])
{
    uint32_t h = 2166136261u; /* FNV-1a */
    for (int i = 0; i < 16; i++)
        h = (h ^ a[i]) * 16777619u;
    return h % NBUCKETS;
}

bks_client *bks_clients_acquire(bks_clients *t, const struct sockaddr *sa, long limit)
{
    unsigned char a[16];
    if (address(sa, a) != 0)
        return NULL;
    unsigned k = slot(a);
    pthread_mutex_lock(&t->mu);
    bks_client *c = t->bucket[k];
    while (c && memcmp(c->addr, a, 16) != 0)
        c = c->next;
    if (c == NULL && (c = calloc(1, sizeof *c)) != NULL) {
        memcpy(c->addr, a, 16);
        c->next = t->bucket[k];
        t->bucket[k] = c;
        t->count++;
    }
    if (c && c->conns >= limit)
        c = NULL;
    else if (c)
        c->conns++;
    pthread_mutex_unlock(&t->mu);
    return c;
}

void bks_clients_release(bks_clients *t, bks_client *c)
{
    if (c == NULL)
        return;
    pthread_mutex_lock(&t->mu);
    if (--c->conns <= 0) {
        bks_client **p = &t->bucket[slot(c->addr)];
        while (*p != c)
            p = &(*p)->next;
        *p = c->next;
        t->count--;
        free(c);
    }
    pthread_mutex_unlock(&t->mu);
}

size_t bks_clients_count(bks_clients *t)
{
    pthread_mutex_lock(&t->mu);
    size_t n = t->count;
    pthread_mutex_unlock(&t->mu);
    return n;
}
