/* SPDX-License-Identifier: GPL-3.0-or-later */
/* head.h — the strict reader of a request head (RFC 9112 §2-§6) that the
 * gate (gate.h) runs on the bytes it peeks from a new connection, before
 * libmicrohttpd sees them.  It refuses what libmicrohttpd 0.9.75 would
 * accept leniently (bare LF line ends, obs-fold continuation lines, bare
 * CR, control bytes) or answer with its own HTML page (a Content-Length
 * that is not a decimal number, a header line without a colon, a bad
 * HTTP version, a head larger than the connection's memory pool), and a
 * Transfer-Encoding other than chunked (libmicrohttpd would read such a
 * body until the connection closes).
 *
 * Semantic checks that libmicrohttpd parses correctly (one Host, one
 * Content-Length, not with Transfer-Encoding, header count and size) stay
 * in http.c, which sees every request, not only a connection's first.
 *
 * Thread safety: a pure function. */
#ifndef BUCKLE_SERVER_HEAD_H
#define BUCKLE_SERVER_HEAD_H

#include <stddef.h>

enum bks_head_verdict {
    BKS_HEAD_OK,    /* a complete, well-formed head                     */
    BKS_HEAD_MORE,  /* well-formed so far; wait for more bytes           */
    BKS_HEAD_REFUSE /* *why says what to answer (then close)            */
};

typedef struct bks_head_refusal {
    int status;       /* 400, 413, 414, 431, 501 or 505 */
    const char *slug; /* problem type                   */
    const char *title;
    char detail[160];
} bks_head_refusal;

/* Screen the first request head in buf[0, len).  max_head: the largest
 * head accepted; when len >= max_head and the head is still incomplete it
 * is refused (414 while the request line is incomplete, else 431). */
enum bks_head_verdict bks_head_screen(const char *buf, size_t len, size_t max_head,
                                      bks_head_refusal *why);

#endif
