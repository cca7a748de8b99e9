/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_head — the gate's request-head reader (src/server/head.c) on
 * arbitrary bytes.  The first byte picks the head limit (64 ... 16384
 * bytes) so that the size refusals are reached.  Invariants: a refusal
 * has one of the documented statuses and a NUL-terminated detail; an
 * accepted head contains a CRLF CRLF within the limit (after the empty
 * lines it may start with) and no bare LF, and is accepted again when cut
 * right after it. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "head.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    size_t limit = (size_t)64 << (data[0] % 9);
    const char *buf = (const char *)data + 1;
    size_t n = size - 1;
    bks_head_refusal why;
    enum bks_head_verdict v = bks_head_screen(buf, n, limit, &why, NULL);
    if (v == BKS_HEAD_REFUSE) {
        static const int ok[] = {400, 413, 414, 431, 501, 505};
        int found = 0;
        for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++)
            found |= why.status == ok[i];
        if (!found || memchr(why.detail, '\0', sizeof why.detail) == NULL || why.slug == NULL)
            __builtin_trap();
    } else if (v == BKS_HEAD_OK) {
        size_t m = n < limit ? n : limit, i0 = 0;
        while (i0 + 1 < m && buf[i0] == '\r' && buf[i0 + 1] == '\n')
            i0 += 2; /* empty lines before the request line are skipped */
        const char *end = NULL;
        for (size_t i = i0; i + 3 < m && end == NULL; i++)
            if (memcmp(buf + i, "\r\n\r\n", 4) == 0)
                end = buf + i + 4;
        if (end == NULL)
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
