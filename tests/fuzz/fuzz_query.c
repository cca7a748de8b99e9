/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_query — the query parser: the input is a query string
 * "k=v&k=v..." (split at '&' as the daemon does, no percent-decoding) for
 * an endpoint chosen by its first byte; bk_api_prepare must answer every
 * input with a request or a 400/404 problem (or the 422 out-of-range of a
 * number no double holds, docs/API.md), and a prepared request's
 * normalised key must prepare again to the same key. */
#include <stdlib.h>

#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    bkf_init();
    if (size < 1 || size > 4096)
        return 0;
    const char *const *eps = bk_api_endpoints();
    size_t neps = 0;
    while (eps[neps])
        neps++;
    const char *ep = eps[data[0] % neps];
    char *s = malloc(size);
    memcpy(s, data + 1, size - 1);
    s[size - 1] = '\0';
    bk_query *q = bk_query_new();
    for (char *save = NULL, *w = strtok_r(s, "&", &save); w; w = strtok_r(NULL, "&", &save))
        if (bk_query_add_word(q, w) == -1)
            break;
    bk_request *req = NULL;
    bk_response r;
    memset(&r, 0, sizeof r);
    if (bk_api_prepare(ep, q, &req, &r) == 0) {
        /* the key is itself a valid query for the same endpoint */
        const char *key = bk_request_key(req);
        const char *qs = strchr(key, '?');
        char *k2 = strdup(qs ? qs + 1 : "");
        bk_query *q2 = bk_query_new();
        for (char *sv = NULL, *w = strtok_r(k2, "&", &sv); w; w = strtok_r(NULL, "&", &sv))
            bk_query_add_word(q2, w);
        bk_request *req2 = NULL;
        bk_response r2;
        memset(&r2, 0, sizeof r2);
        if (bk_api_prepare(ep, q2, &req2, &r2) != 0 || strcmp(bk_request_key(req2), key) != 0)
            __builtin_trap();
        bk_request_free(req2);
        bk_response_clear(&r2);
        bk_query_free(q2);
        free(k2);
    } else {
        bkf_check(&r);
        int range =
            r.status == 422 && r.problem_type && strcmp(r.problem_type, "out-of-range") == 0;
        if (r.status != 400 && r.status != 404 && r.status != 503 && !range)
            __builtin_trap();
    }
    bk_request_free(req);
    bk_response_clear(&r);
    bk_query_free(q);
    free(s);
    return 0;
}
