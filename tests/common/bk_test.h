/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bk_test.h — test helpers on top of GSL's gsl_test (gsl/gsl_test.h):
 * reference tables, counted checks and the closing "N passed, M failed" line.
 * Every check is counted; a test program exits non-zero if any failed. */
#ifndef BK_TEST_H
#define BK_TEST_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_test.h>

#include "buckle/status.h"

static int bkt_pass, bkt_fail;

/* check a condition; the message says what was checked */
static void bkt_ok(int cond, const char *fmt, ...) __attribute__((format(printf, 2, 3), unused));
static void bkt_ok(int cond, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (cond) {
        bkt_pass++;
        if (getenv("BK_TEST_VERBOSE")) {
            printf("PASS: ");
            vprintf(fmt, ap);
            printf("\n");
        }
    } else {
        bkt_fail++;
        printf("FAIL: ");
        vprintf(fmt, ap);
        printf("\n");
    }
    va_end(ap);
}

/* A library call's status is never dropped (every one is BK_WUR): the call
 * must give `expect` or `also` (pass the same status twice for one).
 * Returns the status.  BKT_OK(call) expects BK_OK; BKT_STATUS(call, a, b)
 * accepts a or b, e.g. BK_ETOL where the values are filled all the same. */
#define BKT_OK(call) bkt_status((call), BK_OK, BK_OK, #call, __LINE__)
#define BKT_STATUS(call, a, b) bkt_status((call), (a), (b), #call, __LINE__)
__attribute__((unused)) static enum bk_status bkt_status(enum bk_status st, enum bk_status expect,
                                                         enum bk_status also, const char *call,
                                                         int line)
{
    bkt_ok(st == expect || st == also, "line %d: %s gives %s (expected %s%s%s)", line, call,
           bk_strerror(st), bk_strerror(expect), also != expect ? " or " : "",
           also != expect ? bk_strerror(also) : "");
    return st;
}

__attribute__((unused)) static int bkt_done(const char *name)
{
    printf("%s: %d passed, %d failed\n", name, bkt_pass, bkt_fail);
    return bkt_fail ? 1 : 0;
}

/* A reference table: rows of ncol doubles, read from a TSV file whose lines
 * starting with '#' are comments.  Values are read with strtod (double). */
typedef struct {
    int nrow, ncol;
    double *v; /* v[r * ncol + c] */
} bkt_table;

__attribute__((unused)) static bkt_table bkt_read_table(const char *dir, const char *name)
{
    bkt_table t = {0, 0, NULL};
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        printf("FAIL: cannot open reference table %s\n", path);
        bkt_fail++;
        return t;
    }
    char line[8192];
    int cap = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n')
            continue;
        double row[64];
        int nc = 0;
        char *p = line, *end;
        while (nc < 64) {
            double x = strtod(p, &end);
            if (end == p)
                break;
            row[nc++] = x;
            p = end;
        }
        if (nc == 0)
            continue;
        if (t.ncol == 0)
            t.ncol = nc;
        if (nc != t.ncol)
            continue;
        if (t.nrow == cap) {
            cap = cap ? 2 * cap : 64;
            t.v = realloc(t.v, (size_t)cap * (size_t)t.ncol * sizeof(double));
        }
        memcpy(t.v + (size_t)t.nrow * (size_t)t.ncol, row, (size_t)nc * sizeof(double));
        t.nrow++;
    }
    fclose(f);
    return t;
}

#define BKT_AT(t, r, c) ((t).v[(size_t)(r) * (size_t)(t).ncol + (size_t)(c)])

#endif
