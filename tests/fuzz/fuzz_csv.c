/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_csv — the CSV writer: /profile and /tension with format=csv and
 * parameters taken from the input's doubles; a 200 must be CSV with '#'
 * comment lines first (docs/API.md "CSV"), then a header line and rows of
 * the same number of fields, each a number. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz_common.h"

static double take(const uint8_t **p, size_t *n)
{
    double v = 0.0;
    if (*n >= 8) {
        memcpy(&v, *p, 8);
        *p += 8;
        *n -= 8;
    }
    return v;
}

static void check_csv(const char *s)
{
    size_t fields = 0, line = 0;
    while (*s == '#') {
        const char *e = strchr(s, '\n');
        if (e == NULL)
            __builtin_trap();
        s = e + 1;
    }
    while (*s) {
        const char *e = strchr(s, '\n');
        if (e == NULL)
            __builtin_trap(); /* every line ends with a newline */
        size_t f = 1;
        for (const char *c = s; c < e; c++)
            f += *c == ',';
        if (line == 0)
            fields = f;
        else if (f != fields)
            __builtin_trap();
        if (line > 0) {
            char *end;
            for (const char *c = s; c < e; c = end + (*end == ',')) {
                double v = strtod(c, &end);
                if (end == c || !isfinite(v))
                    __builtin_trap();
            }
        }
        line++;
        s = e + 1;
    }
    if (line < 2)
        __builtin_trap();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    bkf_init();
    if (size < 1)
        return 0;
    int which = data[0] % 2;
    data++;
    size--;
    char w[4][64];
    double a = take(&data, &size), b = take(&data, &size), c = take(&data, &size);
    long n = 2 + (long)(size % 300);
    bk_query *q = bk_query_new();
    bk_query_add_word(q, "format=csv");
    if (which == 0) {
        bk_query_add_word(q, "type=II");
        snprintf(w[0], sizeof w[0], "beta=%.17g", a);
        snprintf(w[1], sizeof w[1], "xi_max=%.17g", b);
    } else {
        bk_query_add_word(q, "spectrum=thermal");
        snprintf(w[0], sizeof w[0], "lp=%.17g", a);
        snprintf(w[1], sizeof w[1], "L=%.17g", b);
        snprintf(w[2], sizeof w[2], "tau=%.17g", c);
        bk_query_add_word(q, w[2]);
    }
    snprintf(w[3], sizeof w[3], "n=%ld", n);
    bk_query_add_word(q, w[0]);
    bk_query_add_word(q, w[1]);
    bk_query_add_word(q, w[3]);
    bk_response r;
    BKF_UNDER_DEADLINE(bk_api_handle(which ? "tension" : "profile", q, &r));
    if (r.status == 200)
        check_csv(r.body);
    else
        bkf_check(&r);
    bk_response_clear(&r);
    bk_query_free(q);
    return 0;
}
