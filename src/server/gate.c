/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gate.c — the accept loop (gate.h): epoll over the listening socket, an
 * eventfd to stop, and the connections waiting for their first head
 * (edge-triggered: each new segment wakes the gate once, and the head is
 * peeked whole from the start again).  A refused connection is drained,
 * answered, half-closed and kept ("lingering") until the client closes or
 * BKS_LINGER seconds pass, so that closing with unread bytes does not
 * reset the connection before the client has read the answer. */
#define _GNU_SOURCE /* accept4 */
#include "gate.h"

#include <errno.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <time.h>
#include <unistd.h>

#define BKS_LINGER 2.0       /* seconds a refused connection may still send */
#define BKS_REFUSAL_MAX 2048 /* bytes of a refusal (head and problem body)  */
#define BKS_ACCEPT_PAUSE 0.1 /* seconds without accepting after EMFILE etc.  */

typedef struct pend {
    int fd, lingering;
    struct sockaddr_storage sa;
    socklen_t salen;
    bks_client *client;
    double t0; /* accepted, or refused (lingering) */
    struct pend *prev, *next;
} pend;

struct bks_gate {
    int lfd, efd, stopfd, stopped, started_once;
    double paused_until; /* accept paused (out of descriptors) until then */
    bks_gate_cfg cfg;
    bks_gate_ops ops;
    bks_clients *clients;
    char *peek; /* cfg.max_head bytes */
    pend *head;
    atomic_long waiting;
    atomic_ulong refused_heads, client_limit, connection_limit, header_timeouts;
    pthread_t th;
};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void drop(bks_gate *g, pend *p)
{
    epoll_ctl(g->efd, EPOLL_CTL_DEL, p->fd, NULL);
    if (p->prev)
        p->prev->next = p->next;
    else
        g->head = p->next;
    if (p->next)
        p->next->prev = p->prev;
    bks_clients_release(g->clients, p->client);
    atomic_fetch_sub(&g->waiting, 1);
    free(p);
}

static void close_pend(bks_gate *g, pend *p)
{
    close(p->fd);
    drop(g, p);
}

/* Read and discard what the client has sent; 0 at its end of stream. */
static ssize_t drain(int fd, char *buf, size_t cap)
{
    ssize_t n, total = 0;
    while ((n = recv(fd, buf, cap, 0)) > 0)
        total += n;
    return n == 0 ? 0 : total > 0 ? total : -1;
}

static void refuse(bks_gate *g, pend *p, const bks_head_refusal *why)
{
    char out[BKS_REFUSAL_MAX];
    size_t n = g->ops.format(g->ops.ctx, why, out, sizeof out);
    drain(p->fd, g->peek, g->cfg.max_head);
    if (n > 0) {
        ssize_t w = send(p->fd, out, n, MSG_NOSIGNAL);
        (void)w; /* a fresh socket's send buffer holds it; else the client is gone */
    }
    shutdown(p->fd, SHUT_WR);
    atomic_fetch_add(&g->refused_heads, 1);
    p->lingering = 1;
    p->t0 = now();
}

static void on_readable(bks_gate *g, pend *p, uint32_t events)
{
    if (p->lingering) {
        if (drain(p->fd, g->peek, g->cfg.max_head) == 0)
            close_pend(g, p);
        return;
    }
    ssize_t n = recv(p->fd, g->peek, g->cfg.max_head, MSG_PEEK);
    if (n <= 0) {
        if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR))
            close_pend(g, p);
        return;
    }
    bks_head_refusal why;
    switch (bks_head_screen(g->peek, (size_t)n, g->cfg.max_head, &why)) {
    case BKS_HEAD_MORE:
        if (events & (EPOLLRDHUP | EPOLLHUP))
            close_pend(g, p); /* the client has stopped sending: nothing to answer */
        return;
    case BKS_HEAD_REFUSE: refuse(g, p, &why); return;
    case BKS_HEAD_OK: break;
    }
    int fd = p->fd;
    struct sockaddr_storage sa = p->sa;
    socklen_t salen = p->salen;
    epoll_ctl(g->efd, EPOLL_CTL_DEL, fd, NULL);
    /* the server counts the connection from here (its own record of the
     * address); the gate's is released after, so the count never dips */
    g->ops.handoff(g->ops.ctx, fd, (struct sockaddr *)&sa, salen);
    p->fd = -1;
    drop(g, p);
}

static void accept_one(bks_gate *g, int fd, const struct sockaddr_storage *sa, socklen_t salen)
{
    long held = atomic_load(&g->waiting) + g->ops.open(g->ops.ctx);
    if (held >= g->cfg.max_connections) {
        atomic_fetch_add(&g->connection_limit, 1);
        close(fd);
        return;
    }
    bks_client *c =
        bks_clients_acquire(g->clients, (const struct sockaddr *)sa, g->cfg.per_client);
    pend *p = c ? calloc(1, sizeof *p) : NULL;
    if (p == NULL) {
        if (c == NULL)
            atomic_fetch_add(&g->client_limit, 1);
        bks_clients_release(g->clients, c);
        close(fd);
        return;
    }
    p->fd = fd;
    p->sa = *sa;
    p->salen = salen;
    p->client = c;
    p->t0 = now();
    struct epoll_event ev = {.events = EPOLLIN | EPOLLRDHUP | EPOLLET, .data.ptr = p};
    p->next = g->head;
    if (g->head)
        g->head->prev = p;
    g->head = p;
    atomic_fetch_add(&g->waiting, 1);
    if (epoll_ctl(g->efd, EPOLL_CTL_ADD, fd, &ev) != 0)
        close_pend(g, p);
}

static void accept_all(bks_gate *g)
{
    for (;;) {
        struct sockaddr_storage sa;
        socklen_t salen = sizeof sa;
        int fd = accept4(g->lfd, (struct sockaddr *)&sa, &salen, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) {
            if (errno == EINTR || errno == ECONNABORTED)
                continue;
            if (errno != EAGAIN && errno != EWOULDBLOCK) {
                /* out of descriptors or memory: the listening socket stays
                 * readable, so stop watching it for BKS_ACCEPT_PAUSE rather
                 * than spin; the sweep resumes it */
                struct epoll_event el = {.events = 0, .data.ptr = &g->lfd};
                epoll_ctl(g->efd, EPOLL_CTL_MOD, g->lfd, &el);
                g->paused_until = now() + BKS_ACCEPT_PAUSE;
            }
            return;
        }
        accept_one(g, fd, &sa, salen);
    }
}

/* Resume accepting after a pause; close what waited too long: a head not
 * complete within the header deadline, a refused connection past its
 * linger time. */
static void sweep(bks_gate *g)
{
    double t = now();
    if (g->paused_until > 0 && t >= g->paused_until) {
        struct epoll_event el = {.events = EPOLLIN, .data.ptr = &g->lfd};
        epoll_ctl(g->efd, EPOLL_CTL_MOD, g->lfd, &el);
        g->paused_until = 0;
    }
    for (pend *p = g->head, *next; p; p = next) {
        next = p->next;
        if (p->lingering ? t - p->t0 > BKS_LINGER : t - p->t0 > g->cfg.header_timeout) {
            if (!p->lingering)
                atomic_fetch_add(&g->header_timeouts, 1);
            close_pend(g, p);
        }
    }
}

static void *run(void *arg)
{
    bks_gate *g = arg;
    struct epoll_event ev[64];
    for (;;) {
        int n = epoll_wait(g->efd, ev, 64, 100);
        for (int i = 0; i < n; i++) {
            void *tag = ev[i].data.ptr;
            if (tag == &g->stopfd)
                return NULL;
            if (tag == &g->lfd)
                accept_all(g);
            else
                on_readable(g, tag, ev[i].events);
        }
        sweep(g);
    }
}

bks_gate *bks_gate_new(int listen_fd, const bks_gate_cfg *cfg, const bks_gate_ops *ops,
                       bks_clients *clients)
{
    bks_gate *g = calloc(1, sizeof *g);
    if (g == NULL)
        return NULL;
    g->lfd = listen_fd;
    g->cfg = *cfg;
    g->ops = *ops;
    g->clients = clients;
    g->peek = malloc(cfg->max_head);
    g->efd = epoll_create1(EPOLL_CLOEXEC);
    g->stopfd = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    struct epoll_event el = {.events = EPOLLIN, .data.ptr = &g->lfd};
    struct epoll_event es = {.events = EPOLLIN, .data.ptr = &g->stopfd};
    if (g->peek == NULL || g->efd < 0 || g->stopfd < 0 ||
        epoll_ctl(g->efd, EPOLL_CTL_ADD, listen_fd, &el) != 0 ||
        epoll_ctl(g->efd, EPOLL_CTL_ADD, g->stopfd, &es) != 0) {
        if (g->efd >= 0)
            close(g->efd);
        if (g->stopfd >= 0)
            close(g->stopfd);
        free(g->peek);
        free(g);
        return NULL;
    }
    g->stopped = 1; /* until bks_gate_start */
    return g;
}

int bks_gate_start(bks_gate *g)
{
    if (pthread_create(&g->th, NULL, run, g) != 0)
        return -1;
    g->stopped = 0;
    g->started_once = 1;
    return 0;
}

void bks_gate_stop(bks_gate *g)
{
    if (g == NULL || g->stopped)
        return;
    uint64_t one = 1;
    ssize_t w = write(g->stopfd, &one, sizeof one);
    (void)w;
    pthread_join(g->th, NULL);
    close(g->lfd);
    while (g->head)
        close_pend(g, g->head);
    g->stopped = 1;
}

void bks_gate_free(bks_gate *g)
{
    if (g == NULL)
        return;
    if (g->stopped && g->lfd >= 0 && !g->started_once)
        close(g->lfd); /* never started: the listening socket is still open */
    bks_gate_stop(g);
    close(g->efd);
    close(g->stopfd);
    free(g->peek);
    free(g);
}

long bks_gate_waiting(bks_gate *g)
{
    return atomic_load(&g->waiting);
}

void bks_gate_stats_get(bks_gate *g, bks_gate_stats *st)
{
    st->refused_heads = atomic_load(&g->refused_heads);
    st->client_limit = atomic_load(&g->client_limit);
    st->connection_limit = atomic_load(&g->connection_limit);
    st->header_timeouts = atomic_load(&g->header_timeouts);
    st->waiting = atomic_load(&g->waiting);
}
