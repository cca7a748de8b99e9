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
 * Since the gate relays every byte to libmicrohttpd (gate.h), these run on
 * every request head of a connection, and on the framing of chunked
 * bodies (RFC 9112 §7.1): the chunk-size lines, the CRLF after each
 * chunk's data and the trailer section, which libmicrohttpd would also
 * read leniently (bare LF) or answer with HTML.  The framing the relay
 * follows is the framing libmicrohttpd follows, so a head that leaves it
 * ambiguous (two Content-Length or Transfer-Encoding fields, or both) is
 * refused here.  Semantic checks that libmicrohttpd parses correctly
 * (one Host, header count and size) stay in http.c.
 *
 * Thread safety: pure functions. */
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

/* How the body after an accepted head is framed (RFC 9112 §6.3). */
typedef struct bks_head_info {
    size_t len;                /* bytes of the head, its final CRLF CRLF included */
    int chunked;               /* Transfer-Encoding: chunked                      */
    unsigned long long length; /* Content-Length (0 when absent or chunked)       */
} bks_head_info;

#define BKS_CHUNK_LINE_MAX 1024 /* a chunk-size line with its extensions, CRLF included */
#define BKS_TRAILER_MAX 4096    /* a trailer section, its final CRLF included        */

/* Screen the request head at the start of buf[0, len).  max_head: the
 * largest head accepted; when len >= max_head and the head is still
 * incomplete it is refused (414 while the request line is incomplete,
 * else 431).  On BKS_HEAD_OK *info (may be NULL) describes it. */
enum bks_head_verdict bks_head_screen(const char *buf, size_t len, size_t max_head,
                                      bks_head_refusal *why, bks_head_info *info);
/* Screen the chunk-size line at the start of buf[0, len): 1 to 16 hex
 * digits (a size over 2^62: 413), optional extensions of visible ASCII,
 * CRLF, at most BKS_CHUNK_LINE_MAX bytes.  On BKS_HEAD_OK *line_len is
 * its length with the CRLF and *size the chunk's. */
enum bks_head_verdict bks_chunk_line(const char *buf, size_t len, bks_head_refusal *why,
                                     size_t *line_len, unsigned long long *size);
/* Screen the trailer section after the last chunk at the start of
 * buf[0, len): field lines as in a head, no framing fields, then CRLF, at
 * most BKS_TRAILER_MAX bytes.  On BKS_HEAD_OK *section_len is its length. */
enum bks_head_verdict bks_trailer_screen(const char *buf, size_t len, bks_head_refusal *why,
                                         size_t *section_len);

#endif
