/* SPDX-License-Identifier: GPL-3.0-or-later */
/* head.c — strict request-head reader (head.h).  Grammar, RFC 9112:
 *   request-line = method SP request-target SP HTTP-version CRLF   (§3)
 *   field-line   = field-name ":" OWS field-value OWS CRLF        (§5)
 * with method and field-name tokens (RFC 9110 §5.6.2), a target of
 * visible ASCII, field values of VCHAR, SP, HTAB and obs-text.  Leading
 * empty lines before the request line are skipped (§2.2). */
#include "head.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define BKS_MAX_CONTENT_LENGTH_DIGITS 18 /* below 2^63: larger is 413 */

static int tchar(unsigned char c)
{
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
           (c != 0 && strchr("!#$%&'*+-.^_`|~", c) != NULL);
}

static enum bks_head_verdict refuse(bks_head_refusal *why, int status, const char *detail)
{
    static const struct {
        int status;
        const char *slug, *title;
    } kinds[] = {
        {400, "bad-request", "Bad request"},
        {413, "payload-too-large", "Content too large"},
        {414, "uri-too-long", "URI too long"},
        {431, "header-fields-too-large", "Request header fields too large"},
        {501, "not-implemented", "Not implemented"},
        {505, "http-version-not-supported", "HTTP version not supported"},
    };
    size_t k = 0;
    while (k + 1 < sizeof kinds / sizeof kinds[0] && kinds[k].status != status)
        k++;
    why->status = kinds[k].status;
    why->slug = kinds[k].slug;
    why->title = kinds[k].title;
    snprintf(why->detail, sizeof why->detail, "%s", detail);
    return BKS_HEAD_REFUSE;
}

/* The line starting at p: its length without CRLF in *n, 1 if complete,
 * 0 if no LF yet, -1 for a bare LF or a bare CR. */
static int line(const char *p, const char *end, size_t *n)
{
    const char *lf = memchr(p, '\n', (size_t)(end - p));
    if (lf == NULL) {
        const char *cr = memchr(p, '\r', (size_t)(end - p));
        return cr && cr < end - 1 ? -1 : 0; /* a CR last may precede its LF */
    }
    if (lf == p || lf[-1] != '\r')
        return -1;
    *n = (size_t)(lf - 1 - p);
    return memchr(p, '\r', *n) ? -1 : 1;
}

static enum bks_head_verdict request_line(const char *p, size_t n, bks_head_refusal *why)
{
    size_t i = 0;
    while (i < n && tchar((unsigned char)p[i]))
        i++;
    if (i == 0 || i >= n || p[i] != ' ')
        return refuse(why, 400, "the request line is not METHOD SP TARGET SP HTTP-VERSION");
    size_t t = ++i;
    while (i < n && (unsigned char)p[i] > 0x20 && (unsigned char)p[i] < 0x7f)
        i++;
    if (i == t || i >= n || p[i] != ' ')
        return refuse(why, 400,
                      "the request target must be visible ASCII without spaces, "
                      "followed by one space and the HTTP version");
    const char *v = p + i + 1;
    size_t vn = n - i - 1;
    if (vn == 8 && memcmp(v, "HTTP/1.", 7) == 0 && (v[7] == '0' || v[7] == '1'))
        return BKS_HEAD_OK;
    if (vn == 8 && memcmp(v, "HTTP/", 5) == 0 && v[5] >= '0' && v[5] <= '9' && v[6] == '.' &&
        v[7] >= '0' && v[7] <= '9')
        return refuse(why, 505, "only HTTP/1.0 and HTTP/1.1 are served");
    return refuse(why, 400, "the request line does not end in HTTP/1.0 or HTTP/1.1");
}

/* The value of a field, without surrounding whitespace. */
static void trim(const char **v, size_t *n)
{
    while (*n && (**v == ' ' || **v == '\t')) {
        (*v)++;
        (*n)--;
    }
    while (*n && ((*v)[*n - 1] == ' ' || (*v)[*n - 1] == '\t'))
        (*n)--;
}

/* The framing fields seen so far in a head (or a trailer section). */
typedef struct framing {
    int content_length, transfer_encoding, trailer; /* counts; trailer: refuse both */
    unsigned long long length;
} framing;

static enum bks_head_verdict framing_field(const char *name, size_t nn, const char *v, size_t vn,
                                           framing *f, bks_head_refusal *why)
{
    trim(&v, &vn);
    int cl = nn == 14 && strncasecmp(name, "Content-Length", 14) == 0;
    int te = nn == 17 && strncasecmp(name, "Transfer-Encoding", 17) == 0;
    if ((cl || te) && f->trailer)
        return refuse(why, 400,
                      "a trailer section may not carry Content-Length or "
                      "Transfer-Encoding");
    if (cl) {
        if (vn == 0 || strspn(v, "0123456789") < vn)
            return refuse(why, 400, "Content-Length must be one decimal number of bytes");
        if (vn > BKS_MAX_CONTENT_LENGTH_DIGITS)
            return refuse(why, 413, "Content-Length is too large");
        f->length = strtoull(v, NULL, 10); /* digits only, < 10^18: exact */
        f->content_length++;
    } else if (te) {
        if (vn != 7 || strncasecmp(v, "chunked", 7) != 0)
            return refuse(why, 501, "the only transfer coding accepted is chunked, alone");
        f->transfer_encoding++;
    }
    if (f->content_length + f->transfer_encoding > 1)
        return refuse(why, 400,
                      "the body's length is ambiguous: more than one Content-Length or "
                      "Transfer-Encoding field, or both");
    return BKS_HEAD_OK;
}

static enum bks_head_verdict field_line(const char *p, size_t n, framing *f,
                                        bks_head_refusal *why)
{
    if (p[0] == ' ' || p[0] == '\t')
        return refuse(why, 400,
                      "obsolete line folding (a header line that starts with "
                      "whitespace) is not accepted");
    size_t i = 0;
    while (i < n && tchar((unsigned char)p[i]))
        i++;
    if (i == n || p[i] != ':' || i == 0)
        return refuse(why, 400,
                      i < n && (p[i] == ' ' || p[i] == '\t')
                          ? "whitespace between a header name and its colon"
                          : "a header line is not NAME: VALUE");
    for (size_t k = i + 1; k < n; k++) {
        unsigned char c = (unsigned char)p[k];
        if ((c < 0x20 && c != '\t') || c == 0x7f)
            return refuse(why, 400, "a header value contains a control character");
    }
    return framing_field(p, i, p + i + 1, n - i - 1, f, why);
}

/* The field lines from p up to and including the empty line that ends
 * them (first: the request line comes first).  On BKS_HEAD_OK *end is
 * just past that empty line. */
static enum bks_head_verdict field_lines(const char *buf, const char *p, size_t len, size_t max,
                                         int first, framing *f, const char **end_out,
                                         bks_head_refusal *why)
{
    const char *end = buf + (len < max ? len : max);
    for (;;) {
        size_t n = 0;
        int got = line(p, end, &n);
        if (got < 0)
            return refuse(why, 400,
                          f->trailer ? "a trailer line does not end in CRLF (bare LF or CR)"
                                     : "a line of the request head does not end in CRLF (bare LF "
                                       "or CR)");
        if (got == 0) {
            if (len < max)
                return BKS_HEAD_MORE;
            char d[160];
            snprintf(d, sizeof d, "the %s is larger than %zu bytes",
                     f->trailer ? "trailer section"
                     : first    ? "request line"
                                : "request head",
                     max);
            return refuse(why, first ? 414 : 431, d);
        }
        enum bks_head_verdict v;
        if (first)
            v = request_line(p, n, why);
        else if (n == 0) {
            *end_out = p + 2;
            return BKS_HEAD_OK;
        } else
            v = field_line(p, n, f, why);
        if (v != BKS_HEAD_OK)
            return v;
        first = 0;
        p += n + 2;
    }
}

enum bks_head_verdict bks_head_screen(const char *buf, size_t len, size_t max_head,
                                      bks_head_refusal *why, bks_head_info *info)
{
    const char *p = buf, *end = buf + (len < max_head ? len : max_head);
    while (end - p >= 2 && p[0] == '\r' && p[1] == '\n')
        p += 2; /* empty lines before the request line */
    framing f = {0, 0, 0, 0};
    const char *stop = NULL;
    enum bks_head_verdict v = field_lines(buf, p, len, max_head, 1, &f, &stop, why);
    if (v == BKS_HEAD_OK && info) {
        info->len = (size_t)(stop - buf);
        info->chunked = f.transfer_encoding > 0;
        info->length = f.content_length ? f.length : 0;
    }
    return v;
}

static int hexval(unsigned char c)
{
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
}

enum bks_head_verdict bks_chunk_line(const char *buf, size_t len, bks_head_refusal *why,
                                     size_t *line_len, unsigned long long *size)
{
    size_t n = len < BKS_CHUNK_LINE_MAX ? len : BKS_CHUNK_LINE_MAX, i = 0;
    int full = len >= BKS_CHUNK_LINE_MAX; /* no more bytes may complete the line */
    unsigned long long v = 0;
    for (; i < n && hexval((unsigned char)buf[i]) >= 0; i++) {
        if (i >= 16 || v > (1ULL << 62) >> 4)
            return refuse(why, 413, "a chunk size of more than 16 hex digits or over 2^62 bytes");
        v = v << 4 | (unsigned long long)hexval((unsigned char)buf[i]);
    }
    if (i == n)
        return BKS_HEAD_MORE; /* only digits so far (16 at most: far below the cap) */
    if (i == 0)
        return refuse(why, 400, "a chunk-size line does not start with a hexadecimal size");
    if (buf[i] == ';') /* extensions: visible ASCII, SP, HTAB; their meaning is ignored */
        while (i < n && (((unsigned char)buf[i] >= 0x20 && buf[i] != 0x7f) || buf[i] == '\t'))
            i++;
    if (i == n || (buf[i] == '\r' && i + 1 == n))
        return full ? refuse(why, 400,
                             "a chunk-size line (with its extensions) is longer than 1024 bytes")
                    : BKS_HEAD_MORE;
    if (buf[i] != '\r' || buf[i + 1] != '\n')
        return refuse(why, 400,
                      "a chunk-size line is not HEX-SIZE [;extensions] CRLF (bare LF, "
                      "whitespace or a control character)");
    *line_len = i + 2;
    *size = v;
    return BKS_HEAD_OK;
}

enum bks_head_verdict bks_trailer_screen(const char *buf, size_t len, bks_head_refusal *why,
                                         size_t *section_len)
{
    framing f = {0, 0, 1, 0};
    const char *stop = NULL;
    enum bks_head_verdict v = field_lines(buf, buf, len, BKS_TRAILER_MAX, 0, &f, &stop, why);
    if (v == BKS_HEAD_OK)
        *section_len = (size_t)(stop - buf);
    return v;
}
