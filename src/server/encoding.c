/* SPDX-License-Identifier: GPL-3.0-or-later */
/* encoding.c — Accept-Encoding negotiation and gzip (encoding.h). */
#include "encoding.h"

#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <zlib.h>

#define BKS_GZIP_LEVEL 6 /* zlib's default: 2-3x on the JSON bodies, ~ 1 ms per 100 kB */

/* The q-value of one list element's parameters ("; q=0.5"); 1 if none,
 * -1 if malformed (the element is then ignored). */
static double qvalue(const char *p, const char *end)
{
    double q = 1;
    while (p < end) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == ';'))
            p++;
        if (end - p >= 2 && (p[0] == 'q' || p[0] == 'Q') && p[1] == '=') {
            char *stop;
            q = strtod(p + 2, &stop);
            if (stop == p + 2 || q < 0 || q > 1)
                return -1;
            p = stop;
        } else {
            while (p < end && *p != ';')
                p++;
        }
    }
    return q;
}

enum bks_coding bks_coding_negotiate(const char *ae)
{
    if (ae == NULL)
        return BKS_IDENTITY;
    double gz = -1, id = -1, star = -1;
    for (const char *p = ae; *p;) {
        while (*p == ' ' || *p == '\t' || *p == ',')
            p++;
        const char *tok = p;
        while (*p && *p != ',' && *p != ';' && *p != ' ' && *p != '\t')
            p++;
        size_t n = (size_t)(p - tok);
        const char *end = strchr(p, ',');
        if (end == NULL)
            end = p + strlen(p);
        double q = qvalue(p, end);
        p = end;
        if (n == 0 || q < 0)
            continue;
        if ((n == 4 && strncasecmp(tok, "gzip", 4) == 0) ||
            (n == 6 && strncasecmp(tok, "x-gzip", 6) == 0))
            gz = q;
        else if (n == 8 && strncasecmp(tok, "identity", 8) == 0)
            id = q;
        else if (n == 1 && *tok == '*')
            star = q;
    }
    if (gz < 0)
        gz = star >= 0 ? star : 0;
    if (id < 0)
        id = star == 0 ? 0 : 1;
    if (gz > 0 && gz >= id)
        return id > 0 ? BKS_GZIP : BKS_GZIP_ONLY;
    if (id > 0)
        return BKS_IDENTITY;
    return gz > 0 ? BKS_GZIP_ONLY : BKS_UNACCEPTABLE;
}

char *bks_gzip(const char *buf, size_t len, size_t *out_len)
{
    if (len > UINT_MAX / 2)
        return NULL; /* one deflate call takes a uInt */
    z_stream z;
    memset(&z, 0, sizeof z);
    /* windowBits 15 + 16: a gzip header and trailer around the deflate stream */
    if (deflateInit2(&z, BKS_GZIP_LEVEL, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        return NULL;
    uLong cap = deflateBound(&z, (uLong)len) + 32;
    char *out = malloc(cap);
    if (out == NULL) {
        deflateEnd(&z);
        return NULL;
    }
    z.next_in = (Bytef *)(uintptr_t)buf;
    z.avail_in = (uInt)len;
    z.next_out = (Bytef *)out;
    z.avail_out = (uInt)cap;
    int rc = deflate(&z, Z_FINISH);
    *out_len = (size_t)z.total_out;
    deflateEnd(&z);
    if (rc != Z_STREAM_END) {
        free(out);
        return NULL;
    }
    return out;
}
