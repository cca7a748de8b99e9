/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_number — the number parser: the input (up to 64 bytes) is the value
 * of beta in /alpha?beta=..., of tol and of the list xi of /profile.
 * A value is accepted only if it reads as a finite decimal number; the
 * normalised key then holds a round-trip spelling of it. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include "fuzz_common.h"

static void one(const char *ep, const char *key, const char *val, const char *extra)
{
    bk_query *q = bk_query_new();
    bk_query_add(q, key, val);
    if (extra)
        bk_query_add_word(q, extra);
    bk_request *req = NULL;
    bk_response r;
    memset(&r, 0, sizeof r);
    if (bk_api_prepare(ep, q, &req, &r) == 0) {
        /* accepted: strtod must read all of it as a finite number, and the
         * value contains only decimal-notation characters */
        if (strcmp(key, "xi") != 0) {
            char *end;
            double v = strtod(val, &end);
            if (*end != '\0' || !isfinite(v) || strspn(val, "0123456789+-.eE") != strlen(val))
                __builtin_trap();
        }
    } else {
        bkf_check(&r);
        /* 400, or 422 out-of-range for a decimal number no double holds
         * (strtod overflows or underflows: issue 13, never silently altered) */
        int erange = 0;
        for (const char *p = val; *p;) { /* any item of a list */
            char *end;
            errno = 0;
            (void)strtod(p, &end);
            erange |= errno == ERANGE && (*end == '\0' || *end == ',');
            p = *end == ',' ? end + 1 : (end > p ? end : p + 1);
        }
        if (!(r.status == 400 ||
              (r.status == 422 && erange && strcmp(r.problem_type, "out-of-range") == 0)))
            __builtin_trap();
    }
    bk_request_free(req);
    bk_response_clear(&r);
    bk_query_free(q);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    bkf_init();
    if (size > 64)
        return 0;
    char v[65];
    memcpy(v, data, size);
    v[size] = '\0';
    if (strlen(v) != size)
        return 0; /* the wire cannot carry a NUL (the daemon refuses %00) */
    one("alpha", "beta", v, NULL);
    one("alpha", "tol", v, "beta=2");
    one("profile", "xi", v, "type=II&beta=2");
    return 0;
}
