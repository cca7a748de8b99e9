/* SPDX-License-Identifier: GPL-3.0-or-later */
/* peer.h — benchmark helpers: a monotonic clock, medians, and running the
 * SciPy baseline (../shared/peer/peer_scipy.py) and reading what it prints. */
#ifndef BK_BENCH_PEER_H
#define BK_BENCH_PEER_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "buckle/status.h"

static double bkb_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A timing is only printed for calls that worked: exits naming the call
 * unless st is BK_OK or also_ok (pass BK_OK for none). */
__attribute__((unused)) static void bkb_check(enum bk_status st, enum bk_status also_ok,
                                              const char *what)
{
    if (st != BK_OK && st != also_ok) {
        fprintf(stderr, "benchmark call failed: %s: %s\n", what, bk_strerror(st));
        exit(1);
    }
}

static int bkb_cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double bkb_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, bkb_cmpd);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Median over `batches` of the time of one call, each batch `reps` calls. */
#define BKB_MEDIAN_TIME(batches, reps, stmt)                                                     \
    ({                                                                                           \
        double ts_[batches];                                                                     \
        for (int b_ = 0; b_ < (batches); b_++) {                                                 \
            double t0_ = bkb_now();                                                              \
            for (int r_ = 0; r_ < (reps); r_++) {                                                \
                stmt;                                                                            \
            }                                                                                    \
            ts_[b_] = (bkb_now() - t0_) / (reps);                                                \
        }                                                                                        \
        bkb_median(ts_, (batches));                                                              \
    })

static const char *bkb_peer_dir;
static int bkb_use_peer = 1;

/* Runs the baseline; returns its stdout (malloc'd) or NULL. */
__attribute__((unused)) static char *bkb_run_peer(const char *args)
{
    if (!bkb_use_peer)
        return NULL;
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/peer_scipy.py %s 2>/dev/null", bkb_peer_dir,
             args);
    FILE *p = popen(cmd, "r");
    if (p == NULL)
        return NULL;
    size_t cap = 1 << 16, len = 0;
    char *out = malloc(cap);
    size_t k;
    while (out && (k = fread(out + len, 1, cap - len - 1, p)) > 0) {
        len += k;
        if (len + 1 == cap)
            out = realloc(out, cap *= 2);
    }
    int rc = pclose(p);
    if (out == NULL || len == 0 || rc == -1) {
        free(out);
        return NULL;
    }
    out[len] = '\0';
    return out;
}

/* value after "key" at a line start (or after "# "). */
__attribute__((unused)) static int bkb_peer_value(const char *out, const char *key, double *v)
{
    const char *p = out;
    size_t kl = strlen(key);
    while (p && *p) {
        const char *line = p;
        if (line[0] == '#' && line[1] == ' ')
            line += 2;
        if (strncmp(line, key, kl) == 0 && line[kl] == ' ') {
            *v = strtod(line + kl + 1, NULL);
            return 0;
        }
        p = strchr(p, '\n');
        if (p)
            p++;
    }
    return -1;
}

/* "# at xi=X: psi=... chi=C" */
__attribute__((unused)) static int bkb_peer_chi_at(const char *out, double xi, double *chi)
{
    char pat[64];
    snprintf(pat, sizeof pat, "# at xi=%g:", xi);
    const char *p = strstr(out, pat);
    if (!p)
        return -1;
    p = strstr(p, "chi=");
    if (!p)
        return -1;
    *chi = strtod(p + 4, NULL);
    return 0;
}

#endif
