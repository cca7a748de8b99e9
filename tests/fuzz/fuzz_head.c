/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_head — the gate's request-head reader (src/server/head.c) on
 * arbitrary bytes, and on the same bytes its chunk-size line and trailer
 * readers (the relay's view of a chunked body).  The first byte picks the
 * head limit (64 ... 16384 bytes) so that the size refusals are reached.
 * Invariants: a refusal has one of the documented statuses and a
 * NUL-terminated detail; an accepted head contains a CRLF CRLF within the
 * limit (after the empty lines it may start with) and no bare LF, ends
 * where bks_head_info says, and is accepted again when cut right after
 * it; an accepted chunk-size line starts with a hex digit, ends in its
 * only CRLF within BKS_CHUNK_LINE_MAX, announces at most 2^62 bytes and
 * reads the same when cut after it; an accepted trailer section ends in
 * CRLF CRLF (or is one CRLF) within BKS_TRAILER_MAX; "more" is said only
 * below the limits. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "head.h"

static void check_refusal(const bks_head_refusal *why)
{
    static const int ok[] = {400, 413, 414, 431, 501, 505};
    int found = 0;
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++)
        found |= why->status == ok[i];
    if (!found || memchr(why->detail, '\0', sizeof why->detail) == NULL || why->slug == NULL)
        __builtin_trap();
}

static void check_chunk_line(const char *buf, size_t n)
{
    bks_head_refusal why;
    size_t len = 0, len2 = 0;
    unsigned long long size = 0, size2 = 0;
    enum bks_head_verdict v = bks_chunk_line(buf, n, &why, &len, &size);
    if (v == BKS_HEAD_REFUSE)
        check_refusal(&why);
    else if (v == BKS_HEAD_MORE && n >= BKS_CHUNK_LINE_MAX)
        __builtin_trap();
    else if (v == BKS_HEAD_OK) {
        const char *cr = memchr(buf, '\r', len), *lf = memchr(buf, '\n', len);
        if (len < 3 || len > BKS_CHUNK_LINE_MAX || cr != buf + len - 2 || lf != buf + len - 1 ||
            strchr("0123456789abcdefABCDEF", buf[0]) == NULL || buf[0] == '\0' ||
            size > (1ULL << 62))
            __builtin_trap();
        if (bks_chunk_line(buf, len, &why, &len2, &size2) != BKS_HEAD_OK || len2 != len ||
            size2 != size)
            __builtin_trap();
    }
}

static void check_trailer(const char *buf, size_t n)
{
    bks_head_refusal why;
    size_t len = 0;
    enum bks_head_verdict v = bks_trailer_screen(buf, n, &why, &len);
    if (v == BKS_HEAD_REFUSE)
        check_refusal(&why);
    else if (v == BKS_HEAD_MORE && n >= BKS_TRAILER_MAX)
        __builtin_trap();
    else if (v == BKS_HEAD_OK &&
             (len < 2 || len > BKS_TRAILER_MAX || memcmp(buf + len - 2, "\r\n", 2) != 0 ||
              (len > 2 && (len < 4 || memcmp(buf + len - 4, "\r\n\r\n", 4) != 0))))
        __builtin_trap();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    size_t limit = (size_t)64 << (data[0] % 9);
    const char *buf = (const char *)data + 1;
    size_t n = size - 1;
    check_chunk_line(buf, n);
    check_trailer(buf, n);
    bks_head_refusal why;
    bks_head_info info;
    enum bks_head_verdict v = bks_head_screen(buf, n, limit, &why, &info);
    if (v == BKS_HEAD_REFUSE) {
        check_refusal(&why);
    } else if (v == BKS_HEAD_OK) {
        size_t m = n < limit ? n : limit, i0 = 0;
        while (i0 + 1 < m && buf[i0] == '\r' && buf[i0 + 1] == '\n')
            i0 += 2; /* empty lines before the request line are skipped */
        const char *end = NULL;
        for (size_t i = i0; i + 3 < m && end == NULL; i++)
            if (memcmp(buf + i, "\r\n\r\n", 4) == 0)
                end = buf + i + 4;
        if (end == NULL || info.len != (size_t)(end - buf) || (info.chunked && info.length != 0))
            __builtin_trap();
        for (const char *p = buf; p < end; p++)
            if (*p == '\n' && (p == buf || p[-1] != '\r'))
                __builtin_trap();
        /* the verdict depends on the head alone */
        bks_head_refusal w2;
        if (bks_head_screen(buf, (size_t)(end - buf), limit, &w2, NULL) != BKS_HEAD_OK)
            __builtin_trap();
    }
    return 0;
}
