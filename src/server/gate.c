/* SPDX-License-Identifier: GPL-3.0-or-later */
/* gate.c — the accept loop and relay (gate.h).  One thread, one epoll
 * set (edge-triggered), three kinds of connection:
 *  - HEAD: accepted, its first request head not yet complete; peeked at
 *    (MSG_PEEK) from the start on every new segment, closed at the header
 *    deadline;
 *  - RELAY: handed to libmicrohttpd as one end of a socketpair; the gate
 *    moves the bytes between the client's socket and its own end of the
 *    pair.  Upstream it screens every request head and the framing of
 *    chunked bodies before it lets them through (head.h); downstream it
 *    copies.  Bytes are peeked, sent, and only then consumed, so nothing
 *    is buffered here: a full socket on either side stops the other
 *    (back-pressure through the kernel's buffers).  A refusal waits until
 *    libmicrohttpd has completed the requests before it (bks_gate_done),
 *    is sent after their answers, and ends the connection;
 *  - LINGER: answered and half-closed; drained until the client closes or
 *    BKS_LINGER seconds pass, so that closing with unread bytes does not
 *    reset the connection before the client has read the answer. */
#define _GNU_SOURCE /* accept4, POLLRDHUP */
#include "gate.h"

#include <errno.h>
#include <poll.h>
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
#define BKS_MOVE (64 * 1024) /* bytes moved per step                         */
#define BKS_PEEK_FIRST 4096  /* a head is screened from this many bytes first */
#define BKS_PUMP_STEPS 16    /* steps for one connection before the others'  */
#define BKS_STOP_FLUSH 1.0   /* seconds bks_gate_stop lets answers drain     */
#define BKS_QUIESCE_WAIT 1.0 /* seconds bks_gate_quiesce waits for the thread */

enum phase { PH_HEAD, PH_RELAY, PH_LINGER };
/* What the relay screens next upstream, once its credit is forwarded. */
enum up { UP_HEAD, UP_CHUNK_LINE, UP_CHUNK_CRLF, UP_TRAILER, UP_STOP };

struct bks_gate_link {
    atomic_ulong done; /* requests libmicrohttpd has completed          */
    atomic_int refs;   /* the relay's and libmicrohttpd's               */
    atomic_int want;   /* the relay waits for done: wake the gate      */
    bks_gate *g;
};

typedef struct conn {
    int fd, mfd; /* the client's socket; the gate's end of the pair (-1) */
    enum phase phase;
    struct sockaddr_storage sa;
    socklen_t salen;
    bks_client *client; /* PH_HEAD only: then libmicrohttpd counts the address */
    double t0;          /* accepted, or lingering since                       */
    /* PH_RELAY */
    enum up up;
    unsigned long long credit; /* screened bytes still to forward upstream   */
    unsigned long heads;       /* request heads forwarded                    */
    int up_done;               /* nothing more goes upstream                 */
    int refusing;              /* a refusal waits for the earlier answers   */
    int in_body;               /* ... inside a body whose head was forwarded */
    bks_gate_link *link;
    int c_in, c_out, m_in, m_out; /* readiness (edge-triggered: until EAGAIN) */
    int c_wait, m_wait;           /* EPOLLOUT asked for on that socket        */
    int c_hup, m_hup;             /* that side's end of stream was reported   */
    char *down;                   /* downstream bytes the client did not take */
    size_t down_len, down_off;
    char *out; /* the refusal, BKS_REFUSAL_MAX bytes */
    size_t out_len, out_off;
    int sending; /* the refusal is being sent */
    int queued, dead;
    struct conn *prev, *next, *ready; /* all connections; the ready queue */
} conn;

struct bks_gate {
    int lfd, efd, ctlfd, wakefd, stopped, started_once;
    atomic_int cmd, quiesced; /* 1 quiesce, 2 stop */
    double paused_until;      /* accept paused (out of descriptors) until then */
    bks_gate_cfg cfg;
    bks_gate_ops ops;
    bks_clients *clients;
    char *peek; /* max(cfg.max_head, BKS_MOVE) bytes */
    size_t peek_cap;
    conn *head, *ready, *dead;
    atomic_long waiting, relayed, refusing;
    atomic_ulong refused_heads, client_limit, connection_limit, header_timeouts, relay_refusals;
    pthread_mutex_t lk; /* links */
    bks_gate_link **links;
    size_t nlinks;
    pthread_t th;
};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int would_block(void)
{
    return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
}

/* ---- links: the relay's view of libmicrohttpd's progress ------------------- */

static void link_release(bks_gate_link *l)
{
    if (l && atomic_fetch_sub(&l->refs, 1) == 1)
        free(l);
}

/* A link for the pair end mfd that libmicrohttpd is about to get. */
static bks_gate_link *link_register(bks_gate *g, int mfd)
{
    bks_gate_link *l = calloc(1, sizeof *l), *old = NULL;
    if (l == NULL)
        return NULL;
    atomic_init(&l->refs, 2);
    l->g = g;
    pthread_mutex_lock(&g->lk);
    if ((size_t)mfd >= g->nlinks) {
        size_t n = (size_t)mfd * 2 + 64;
        bks_gate_link **t = realloc(g->links, n * sizeof *t);
        if (t)
            memset(t + g->nlinks, 0, (n - g->nlinks) * sizeof *t), g->links = t, g->nlinks = n;
    }
    if ((size_t)mfd < g->nlinks) {
        old = g->links[mfd]; /* libmicrohttpd never took it: its fd was closed */
        g->links[mfd] = l;
    } else
        atomic_fetch_sub(&l->refs, 1); /* no table: the relay runs without it */
    pthread_mutex_unlock(&g->lk);
    link_release(old);
    return l;
}

bks_gate_link *bks_gate_link_take(bks_gate *g, int fd)
{
    bks_gate_link *l = NULL;
    if (g == NULL)
        return NULL;
    pthread_mutex_lock(&g->lk);
    if (fd >= 0 && (size_t)fd < g->nlinks) {
        l = g->links[fd];
        g->links[fd] = NULL;
    }
    pthread_mutex_unlock(&g->lk);
    return l;
}

void bks_gate_done(bks_gate_link *l)
{
    if (l == NULL)
        return;
    atomic_fetch_add(&l->done, 1);
    if (atomic_load(&l->want)) {
        uint64_t one = 1;
        ssize_t w = write(l->g->wakefd, &one, sizeof one);
        (void)w;
    }
}

void bks_gate_link_release(bks_gate_link *l)
{
    link_release(l);
}

/* ---- connections ----------------------------------------------------------- */

static void unlink_conn(bks_gate *g, conn *c)
{
    if (c->prev)
        c->prev->next = c->next;
    else
        g->head = c->next;
    if (c->next)
        c->next->prev = c->prev;
}

/* Close and forget c; freed at the end of the loop (events may name it). */
static void kill_conn(bks_gate *g, conn *c)
{
    if (c->dead)
        return;
    if (c->fd >= 0) {
        epoll_ctl(g->efd, EPOLL_CTL_DEL, c->fd, NULL);
        close(c->fd);
    }
    if (c->mfd >= 0) {
        epoll_ctl(g->efd, EPOLL_CTL_DEL, c->mfd, NULL);
        close(c->mfd);
    }
    if (c->phase != PH_RELAY)
        atomic_fetch_sub(&g->waiting, 1);
    else
        atomic_fetch_sub(&g->relayed, 1);
    if (c->refusing)
        atomic_fetch_sub(&g->refusing, 1);
    bks_clients_release(g->clients, c->client);
    link_release(c->link);
    unlink_conn(g, c);
    c->dead = 1;
    c->next = g->dead;
    g->dead = c;
}

static void reap(bks_gate *g)
{
    while (g->dead) {
        conn *c = g->dead;
        g->dead = c->next;
        free(c->out);
        free(c->down);
        free(c);
    }
}

/* Read and discard what the client has sent; 0 at its end of stream. */
static ssize_t drain(int fd, char *buf, size_t cap)
{
    ssize_t n, total = 0;
    while ((n = recv(fd, buf, cap, 0)) > 0)
        total += n;
    return n == 0 ? 0 : total > 0 ? total : -1;
}

static void linger(bks_gate *g, conn *c)
{
    shutdown(c->fd, SHUT_WR);
    if (c->phase == PH_RELAY) {
        atomic_fetch_sub(&g->relayed, 1);
        atomic_fetch_add(&g->waiting, 1);
    }
    if (c->refusing) {
        atomic_fetch_sub(&g->refusing, 1);
        c->refusing = 0;
    }
    c->phase = PH_LINGER;
    c->t0 = now();
    if (drain(c->fd, g->peek, g->peek_cap) == 0)
        kill_conn(g, c);
}

/* A first head refused: answer, half-close, linger. */
static void refuse_first(bks_gate *g, conn *c, const bks_head_refusal *why)
{
    char out[BKS_REFUSAL_MAX];
    size_t n = g->ops.format(g->ops.ctx, why, out, sizeof out);
    drain(c->fd, g->peek, g->peek_cap);
    if (n > 0) {
        ssize_t w = send(c->fd, out, n, MSG_NOSIGNAL);
        (void)w; /* a fresh socket's send buffer holds it; else the client is gone */
    }
    atomic_fetch_add(&g->refused_heads, 1);
    linger(g, c);
}

/* ---- the relay ------------------------------------------------------------- */

/* Edge-triggered epoll, EPOLLOUT only while a send waits for room (the
 * pair's end would report every read libmicrohttpd makes). */
static void want_out(bks_gate *g, conn *c, int pair, int on)
{
    int *w = pair ? &c->m_wait : &c->c_wait;
    if (*w == on)
        return;
    *w = on;
    struct epoll_event e = {.events = EPOLLIN | EPOLLRDHUP | EPOLLET | (on ? EPOLLOUT : 0u)};
    e.data.u64 = (uint64_t)(uintptr_t)c | (uint64_t)pair; /* low bit: the pair's end */
    epoll_ctl(g->efd, EPOLL_CTL_MOD, pair ? c->mfd : c->fd, &e);
}

/* Downstream bytes the client did not take yet: 1 sent some, 2 it is
 * still full, 0 none left, -2 the client is gone. */
static int down_flush(bks_gate *g, conn *c)
{
    if (c->down_off >= c->down_len)
        return 0;
    if (!c->c_out)
        return 2;
    ssize_t w = send(c->fd, c->down + c->down_off, c->down_len - c->down_off, MSG_NOSIGNAL);
    if (w < 0 && !would_block())
        return -2;
    if (w < 0 || (c->down_off += (size_t)w) < c->down_len) {
        c->c_out = 0;
        want_out(g, c, 0, 1);
    }
    return w > 0 ? 1 : 2;
}

/* Downstream: 1 moved, 0 libmicrohttpd has nothing now, 2 the client is
 * full, -1 libmicrohttpd closed its end, -2 the client is gone.  force:
 * read even if no event said the pair's end is readable. */
static int down_step(bks_gate *g, conn *c, int force)
{
    int f = down_flush(g, c);
    if (f != 0)
        return f;
    if (!c->m_in && !force)
        return 0;
    ssize_t n = recv(c->mfd, g->peek, BKS_MOVE, 0);
    if (n == 0 || (n < 0 && !would_block()))
        return -1;
    if (n < 0 || (n < BKS_MOVE && !c->m_hup))
        c->m_in = 0; /* drained (a short read empties a stream socket); an end
                      * of stream reported with the data is read next */
    if (n < 0)
        return 0;
    ssize_t w = c->c_out ? send(c->fd, g->peek, (size_t)n, MSG_NOSIGNAL) : 0;
    if (w < 0 && !would_block())
        return -2;
    if (w < n) { /* keep the rest until the client has room */
        if (c->down == NULL && (c->down = malloc(BKS_MOVE)) == NULL)
            return -2;
        w = w < 0 ? 0 : w;
        memcpy(c->down, g->peek + w, (size_t)(n - w));
        c->down_len = (size_t)(n - w);
        c->down_off = 0;
        c->c_out = 0;
        want_out(g, c, 0, 1);
    }
    return 1;
}

/* Send the first n screened bytes of g->peek (peeked from the client) to
 * libmicrohttpd and consume what it took: 1 moved, 0 it is full, -3 it
 * closed its end. */
static int up_send(bks_gate *g, conn *c, size_t n)
{
    if (!c->m_out)
        return 0;
    ssize_t w = send(c->mfd, g->peek, n, MSG_NOSIGNAL);
    if (w < 0 && !would_block())
        return -3;
    if (w < (ssize_t)n) {
        c->m_out = 0;
        c->c_in = 1; /* the rest is still queued on the client's socket */
        want_out(g, c, 1, 1);
    }
    if (w <= 0)
        return 0;
    ssize_t r = recv(c->fd, g->peek, (size_t)w, MSG_TRUNC); /* TCP: discards */
    (void)r;
    c->credit -= (unsigned long long)w;
    return 1;
}

/* Upstream, screened bytes (a body): 1 moved, 0 wait, -1 the client
 * ended, -2 the client is gone, -3 libmicrohttpd closed its end. */
static int up_move(bks_gate *g, conn *c)
{
    if (!c->c_in || !c->m_out)
        return 0;
    size_t want = c->credit < BKS_MOVE ? (size_t)c->credit : BKS_MOVE;
    ssize_t n = recv(c->fd, g->peek, want, MSG_PEEK);
    if (n <= 0) {
        if (n < 0 && would_block())
            c->c_in = 0;
        return n == 0 ? -1 : would_block() ? 0 : -2;
    }
    if ((size_t)n < want && !c->c_hup)
        c->c_in = 0; /* all there is: more arrives with an event */
    return up_send(g, c, (size_t)n);
}

static void start_refusal(bks_gate *g, conn *c, const bks_head_refusal *why)
{
    c->out = malloc(BKS_REFUSAL_MAX);
    c->out_len = c->out ? g->ops.format(g->ops.ctx, why, c->out, BKS_REFUSAL_MAX) : 0;
    c->refusing = 1;
    c->in_body = c->up != UP_HEAD;
    c->up = UP_STOP;
    c->up_done = 1;
    atomic_fetch_add(&g->refusing, 1);
    atomic_fetch_add(&g->relay_refusals, 1);
    if (c->link)
        atomic_store(&c->link->want, 1);
}

static size_t screen_cap(const bks_gate *g, enum up u)
{
    return u == UP_HEAD         ? g->cfg.max_head
           : u == UP_CHUNK_LINE ? BKS_CHUNK_LINE_MAX
           : u == UP_TRAILER    ? BKS_TRAILER_MAX
                                : 2;
}

/* Screen what comes next in buf[0, n): BKS_HEAD_OK sets the credit and
 * the next state. */
static enum bks_head_verdict screen_next(conn *c, const char *buf, size_t n, size_t cap,
                                         bks_head_refusal *why)
{
    bks_head_info hi;
    size_t len = 0;
    unsigned long long size = 0;
    enum bks_head_verdict v;
    switch (c->up) {
    case UP_HEAD:
        if ((v = bks_head_screen(buf, n, cap, why, &hi)) == BKS_HEAD_OK) {
            c->credit = hi.len + (hi.chunked ? 0 : hi.length);
            c->up = hi.chunked ? UP_CHUNK_LINE : UP_HEAD;
            c->heads++;
        }
        return v;
    case UP_CHUNK_LINE:
        if ((v = bks_chunk_line(buf, n, why, &len, &size)) == BKS_HEAD_OK) {
            c->credit = len + size;
            c->up = size ? UP_CHUNK_CRLF : UP_TRAILER;
        }
        return v;
    case UP_CHUNK_CRLF:
        if (n < 2)
            return BKS_HEAD_MORE;
        if (buf[0] != '\r' || buf[1] != '\n') {
            why->status = 400;
            why->slug = "bad-request";
            why->title = "Bad request";
            strcpy(why->detail, "a chunk's data is not followed by CRLF");
            return BKS_HEAD_REFUSE;
        }
        c->credit = 2;
        c->up = UP_CHUNK_LINE;
        return BKS_HEAD_OK;
    case UP_TRAILER:
        if ((v = bks_trailer_screen(buf, n, why, &len)) == BKS_HEAD_OK) {
            c->credit = len;
            c->up = UP_HEAD;
        }
        return v;
    case UP_STOP: break;
    }
    return BKS_HEAD_MORE;
}

static int client_ended(int fd)
{
    struct pollfd p = {fd, POLLRDHUP, 0};
    return poll(&p, 1, 0) > 0 && (p.revents & (POLLRDHUP | POLLHUP | POLLERR));
}

/* Upstream, the next head or framing line, and as much of what it
 * announces as was peeked with it: as up_move. */
static int up_screen(bks_gate *g, conn *c)
{
    if (!c->c_in || !c->m_out)
        return 0;
    size_t cap = screen_cap(g, c->up);
    size_t want = cap < BKS_PEEK_FIRST ? cap : BKS_PEEK_FIRST;
    for (;;) {
        ssize_t n = recv(c->fd, g->peek, want, MSG_PEEK);
        if (n <= 0) {
            if (n < 0 && would_block())
                c->c_in = 0;
            return n == 0 ? -1 : would_block() ? 0 : -2;
        }
        bks_head_refusal why;
        enum bks_head_verdict v = screen_next(c, g->peek, (size_t)n, cap, &why);
        if (v == BKS_HEAD_MORE && (size_t)n == want && want < cap) {
            want = cap; /* a long head: look at all of it */
            continue;
        }
        if (v == BKS_HEAD_MORE) {
            c->c_in = 0; /* seen all there is: more arrives with an event */
            return client_ended(c->fd) ? -1 : 0;
        }
        if (v == BKS_HEAD_REFUSE) {
            start_refusal(g, c, &why);
            return 1;
        }
        size_t send_now = c->credit < (unsigned long long)n ? (size_t)c->credit : (size_t)n;
        if ((size_t)n < want && send_now == (size_t)n && !c->c_hup)
            c->c_in = 0; /* everything peeked is sent below */
        int u = up_send(g, c, send_now);
        return u == 0 ? 1 : u; /* screened: progress even if not sent yet */
    }
}

/* libmicrohttpd's end is to be closed (it closed, or the refusal's turn):
 * close the pair, then send the refusal or end the connection. */
static void mhd_end(bks_gate *g, conn *c)
{
    /* a request libmicrohttpd already answered (early, inside its body)
     * gets no second answer; looked at before the close, which makes it
     * count the request as completed (aborted) */
    int answered = c->in_body && c->link && atomic_load(&c->link->done) >= c->heads;
    epoll_ctl(g->efd, EPOLL_CTL_DEL, c->mfd, NULL);
    close(c->mfd);
    c->mfd = -1;
    c->up_done = 1;
    if (c->refusing && c->out_len > 0 && !answered)
        c->sending = 1;
    else
        linger(g, c);
}

/* The refusal: 1 progress, 0 the client is full, -1 done or gone. */
static int send_out(bks_gate *g, conn *c)
{
    ssize_t w = send(c->fd, c->out + c->out_off, c->out_len - c->out_off, MSG_NOSIGNAL);
    if (w < 0 && would_block()) {
        c->c_out = 0;
        want_out(g, c, 0, 1);
        return 0;
    }
    if (w > 0 && (c->out_off += (size_t)w) < c->out_len)
        return 1;
    linger(g, c);
    return -1;
}

/* The requests before the refused one are answered: time for the refusal. */
static int earlier_answered(const conn *c)
{
    return c->link == NULL || atomic_load(&c->link->done) + (unsigned long)c->in_body >= c->heads;
}

/* One step each way: 1 if anything moved, 0 if not, -1 if c is gone. */
static int relay_step(bks_gate *g, conn *c)
{
    if (c->sending)
        return send_out(g, c);
    /* read before looking at the pair: an answer's bytes are in it before
     * libmicrohttpd counts the request done */
    int refuse_now = c->refusing && earlier_answered(c);
    int d = down_step(g, c, refuse_now), moved = d == 1;
    if (d == -2) {
        kill_conn(g, c);
        return -1;
    }
    if (d == -1 || (d == 0 && refuse_now)) {
        mhd_end(g, c);
        return c->dead || c->phase == PH_LINGER ? -1 : 1;
    }
    if (c->up_done)
        return moved;
    int u = c->credit > 0 ? up_move(g, c) : up_screen(g, c);
    if (u == -2) {
        kill_conn(g, c);
        return -1;
    }
    if (u == -1 || u == -3) {
        c->up_done = 1; /* the client stopped sending (or libmicrohttpd is gone) */
        shutdown(c->mfd, SHUT_WR);
    }
    return moved || u == 1;
}

static void push_ready(bks_gate *g, conn *c)
{
    if (!c->queued) {
        c->queued = 1;
        c->ready = g->ready;
        g->ready = c;
    }
}

static void pump(bks_gate *g, conn *c)
{
    for (int k = 0; k < BKS_PUMP_STEPS; k++) {
        if (c->dead || c->phase != PH_RELAY)
            return;
        int r = relay_step(g, c);
        if (r <= 0)
            return;
    }
    push_ready(g, c); /* more to do: after the others' turn */
}

/* The first head is complete and well-formed: relay the connection. */
static void start_relay(bks_gate *g, conn *c)
{
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, sv) != 0) {
        kill_conn(g, c);
        return;
    }
    c->mfd = sv[0];
    c->link = link_register(g, sv[1]);
    c->c_in = c->c_out = c->m_out = 1; /* try: EAGAIN says otherwise */
    struct epoll_event em = {.events = EPOLLIN | EPOLLRDHUP | EPOLLET};
    em.data.u64 = (uint64_t)(uintptr_t)c | 1u;
    epoll_ctl(g->efd, EPOLL_CTL_ADD, c->mfd, &em);
    atomic_fetch_add(&g->relayed, 1);
    c->phase = PH_RELAY;
    c->up = UP_HEAD;
    /* the server counts the connection from here (its own record of the
     * address); the gate's is released after, so the count never dips */
    g->ops.handoff(g->ops.ctx, sv[1], (struct sockaddr *)&c->sa, c->salen);
    bks_clients_release(g->clients, c->client);
    c->client = NULL;
    atomic_fetch_sub(&g->waiting, 1);
    pump(g, c);
}

static void on_head(bks_gate *g, conn *c, uint32_t events)
{
    ssize_t n = recv(c->fd, g->peek, g->cfg.max_head, MSG_PEEK);
    if (n <= 0) {
        if (n == 0 || !would_block())
            kill_conn(g, c);
        return;
    }
    bks_head_refusal why;
    switch (bks_head_screen(g->peek, (size_t)n, g->cfg.max_head, &why, NULL)) {
    case BKS_HEAD_MORE:
        if (events & (EPOLLRDHUP | EPOLLHUP))
            kill_conn(g, c); /* the client has stopped sending: nothing to answer */
        return;
    case BKS_HEAD_REFUSE: refuse_first(g, c, &why); return;
    case BKS_HEAD_OK: start_relay(g, c); return;
    }
}

static void on_event(bks_gate *g, conn *c, int pair, uint32_t events)
{
    if (c->dead)
        return;
    int in = (events & (EPOLLIN | EPOLLRDHUP | EPOLLHUP | EPOLLERR)) != 0;
    int out = (events & (EPOLLOUT | EPOLLHUP | EPOLLERR)) != 0;
    int hup = (events & (EPOLLRDHUP | EPOLLHUP | EPOLLERR)) != 0;
    if (pair)
        c->m_hup |= hup;
    else
        c->c_hup |= hup;
    switch (c->phase) {
    case PH_HEAD: on_head(g, c, events); return;
    case PH_RELAY:
        if (pair) {
            c->m_in |= in;
            c->m_out |= out;
            if (out)
                want_out(g, c, 1, 0);
        } else {
            c->c_in |= in;
            c->c_out |= out;
            if (out)
                want_out(g, c, 0, 0);
        }
        pump(g, c);
        return;
    case PH_LINGER:
        if (drain(c->fd, g->peek, g->peek_cap) == 0)
            kill_conn(g, c);
        return;
    }
}

/* ---- accepting ------------------------------------------------------------- */

static void accept_one(bks_gate *g, int fd, const struct sockaddr_storage *sa, socklen_t salen)
{
    long held = atomic_load(&g->waiting) + g->ops.open(g->ops.ctx);
    if (held >= g->cfg.max_connections) {
        atomic_fetch_add(&g->connection_limit, 1);
        close(fd);
        return;
    }
    bks_client *cl =
        bks_clients_acquire(g->clients, (const struct sockaddr *)sa, g->cfg.per_client);
    conn *c = cl ? calloc(1, sizeof *c) : NULL;
    if (c == NULL) {
        if (cl == NULL)
            atomic_fetch_add(&g->client_limit, 1);
        bks_clients_release(g->clients, cl);
        close(fd);
        return;
    }
    c->fd = fd;
    c->mfd = -1;
    c->sa = *sa;
    c->salen = salen;
    c->client = cl;
    c->t0 = now();
    struct epoll_event ev = {.events = EPOLLIN | EPOLLRDHUP | EPOLLET, .data.ptr = c};
    c->next = g->head;
    if (g->head)
        g->head->prev = c;
    g->head = c;
    atomic_fetch_add(&g->waiting, 1);
    if (epoll_ctl(g->efd, EPOLL_CTL_ADD, fd, &ev) != 0)
        kill_conn(g, c);
}

static void accept_all(bks_gate *g)
{
    for (;;) { /* bounded by the listening socket's backlog */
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
    if (g->paused_until > 0 && t >= g->paused_until && g->lfd >= 0) {
        struct epoll_event el = {.events = EPOLLIN, .data.ptr = &g->lfd};
        epoll_ctl(g->efd, EPOLL_CTL_MOD, g->lfd, &el);
        g->paused_until = 0;
    }
    for (conn *c = g->head, *next; c; c = next) {
        next = c->next;
        if (c->phase == PH_LINGER ? t - c->t0 > BKS_LINGER
                                  : c->phase == PH_HEAD && t - c->t0 > g->cfg.header_timeout) {
            if (c->phase == PH_HEAD)
                atomic_fetch_add(&g->header_timeouts, 1);
            kill_conn(g, c);
        }
    }
}

/* The wake: some refusals may wait no longer. */
static void woken(bks_gate *g)
{
    uint64_t v;
    ssize_t r = read(g->wakefd, &v, sizeof v);
    (void)r;
    for (conn *c = g->head; c; c = c->next)
        if (c->refusing)
            push_ready(g, c);
}

static void run_ready(bks_gate *g)
{
    conn *q = g->ready;
    g->ready = NULL;
    while (q) {
        conn *c = q;
        q = c->ready;
        c->queued = 0;
        pump(g, c);
    }
}

/* The control eventfd: 1 when stopping (return), else quiesce. */
static int control(bks_gate *g)
{
    uint64_t v;
    ssize_t r = read(g->ctlfd, &v, sizeof v);
    (void)r;
    if (atomic_load(&g->cmd) == 2)
        return 1;
    if (g->lfd >= 0) {
        epoll_ctl(g->efd, EPOLL_CTL_DEL, g->lfd, NULL);
        close(g->lfd);
        g->lfd = -1;
    }
    atomic_store(&g->quiesced, 1);
    return 0;
}

static void *run(void *arg)
{
    bks_gate *g = arg;
    struct epoll_event ev[64];
    double last_sweep = 0;
    for (;;) {
        int n = epoll_wait(g->efd, ev, 64, g->ready ? 0 : 100);
        for (int i = 0; i < n; i++) {
            void *tag = ev[i].data.ptr;
            if (tag == &g->ctlfd) {
                if (control(g))
                    return NULL;
            } else if (tag == &g->lfd)
                accept_all(g);
            else if (tag == &g->wakefd)
                woken(g);
            else
                on_event(g, (conn *)(ev[i].data.u64 & ~(uint64_t)1), (int)(ev[i].data.u64 & 1),
                         ev[i].events);
        }
        run_ready(g);
        reap(g);
        double t = now();
        if (n == 0 || t - last_sweep > 0.1) {
            sweep(g);
            reap(g);
            last_sweep = t;
        }
    }
}

/* ---- lifecycle ------------------------------------------------------------- */

static int watch(bks_gate *g, int fd, void *tag)
{
    struct epoll_event e = {.events = EPOLLIN, .data.ptr = tag};
    return epoll_ctl(g->efd, EPOLL_CTL_ADD, fd, &e);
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
    g->peek_cap = cfg->max_head > BKS_MOVE ? cfg->max_head : BKS_MOVE;
    g->peek = malloc(g->peek_cap);
    g->efd = epoll_create1(EPOLL_CLOEXEC);
    g->ctlfd = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    g->wakefd = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    pthread_mutex_init(&g->lk, NULL);
    if (g->peek == NULL || g->efd < 0 || g->ctlfd < 0 || g->wakefd < 0 ||
        watch(g, listen_fd, &g->lfd) != 0 || watch(g, g->ctlfd, &g->ctlfd) != 0 ||
        watch(g, g->wakefd, &g->wakefd) != 0) {
        g->stopped = 1;
        g->lfd = -1; /* the caller closes it */
        bks_gate_free(g);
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

static void command(bks_gate *g, int cmd)
{
    atomic_store(&g->cmd, cmd);
    uint64_t one = 1;
    ssize_t w = write(g->ctlfd, &one, sizeof one);
    (void)w;
}

static void pause_ms(long ms)
{
    struct timespec ts = {0, ms * 1000000L};
    nanosleep(&ts, NULL);
}

void bks_gate_quiesce(bks_gate *g)
{
    if (g == NULL || g->stopped || atomic_load(&g->quiesced))
        return;
    command(g, 1);
    for (double end = now() + BKS_QUIESCE_WAIT; !atomic_load(&g->quiesced) && now() < end;)
        pause_ms(1);
}

void bks_gate_stop(bks_gate *g)
{
    if (g == NULL || g->stopped)
        return;
    bks_gate_quiesce(g);
    /* answers on their way to clients drain (libmicrohttpd's ends close
     * when it stops), for a bounded time */
    for (double end = now() + BKS_STOP_FLUSH; atomic_load(&g->relayed) > 0 && now() < end;)
        pause_ms(5);
    command(g, 2);
    pthread_join(g->th, NULL);
    if (g->lfd >= 0)
        close(g->lfd);
    g->lfd = -1;
    while (g->head)
        kill_conn(g, g->head);
    reap(g);
    g->stopped = 1;
}

void bks_gate_free(bks_gate *g)
{
    if (g == NULL)
        return;
    if (g->stopped && g->lfd >= 0 && !g->started_once)
        close(g->lfd); /* never started: the listening socket is still open */
    bks_gate_stop(g);
    if (g->efd >= 0)
        close(g->efd);
    if (g->ctlfd >= 0)
        close(g->ctlfd);
    if (g->wakefd >= 0)
        close(g->wakefd);
    for (size_t i = 0; i < g->nlinks; i++)
        link_release(g->links[i]);
    free(g->links);
    pthread_mutex_destroy(&g->lk);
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
    st->relay_refusals = atomic_load(&g->relay_refusals);
    st->waiting = atomic_load(&g->waiting);
    st->relayed = atomic_load(&g->relayed);
}
