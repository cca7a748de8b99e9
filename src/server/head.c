/* SPDX-License-Identifier: GPL-3.0-or-later */
/* head.c — strict request-head reader (head.h).  Grammar, RFC 9112:
 *   request-line = method SP request-target SP HTTP-version CRLF   (§3)
 *   field-line   = field-name ":" OWS field-value OWS CRLF        (§5)
 * with method and field-name tokens (RFC 9110 §5.6.2), a target of
 * visible ASCII, field values of VCHAR, SP, HTAB and obs-text.  Leading
 * empty lines before the request line are skipped (§2.2). */
#include "head.h"

#include <stdio.h>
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

static enum bks_head_verdict framing_field(const char *name, size_t nn, const char *v, size_t vn,
                                           bks_head_refusal *why)
{
    trim(&v, &vn);
    if (nn == 14 && strncasecmp(name, "Content-Length", 14) == 0) {
        if (vn == 0 || strspn(v, "0123456789") < vn)
            return refuse(why, 400, "Content-Length must be one decimal number of bytes");
        if (vn > BKS_MAX_CONTENT_LENGTH_DIGITS)
            return refuse(why, 413, "Content-Length is too large");
    } else if (nn == 17 && strncasecmp(name, "Transfer-Encoding", 17) == 0) {
        if (vn != 7 || strncasecmp(v, "chunked", 7) != 0)
            return refuse(why, 501, "the only transfer coding accepted is chunked, alone");
    }
    return BKS_HEAD_OK;
}

static enum bks_head_verdict field_line(const char *p, size_t n, bks_head_refusal *why)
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
    return framing_field(p, i, p + i + 1, n - i - 1, why);
}

enum bks_head_verdict bks_head_screen(const char *buf, size_t len, size_t max_head,
                                      bks_head_refusal *why)
{
    const char *p = buf, *end = buf + (len < max_head ? len : max_head);
    while (end - p >= 2 && p[0] == '\r' && p[1] == '\n')
        p += 2; /* empty lines before the request line */
    int first = 1;
    for (;;) {
        size_t n = 0;
        int got = line(p, end, &n);
        if (got < 0)
            return refuse(why, 400,
                          "a line of the request head does not end in CRLF (bare LF "
                          "or CR)");
        if (got == 0) {
            if (len < max_head)
                return BKS_HEAD_MORE;
            char d[160];
            snprintf(d, sizeof d, "the request %s is larger than %zu bytes",
                     first ? "line" : "head", max_head);
            return refuse(why, first ? 414 : 431, d);
        }
        enum bks_head_verdict v;
        if (first)
            v = request_line(p, n, why);
        else if (n == 0)
            return BKS_HEAD_OK;
        else
            v = field_line(p, n, why);
        if (v != BKS_HEAD_OK)
            return v;
        first = 0;
        p += n + 2;
    }
}
