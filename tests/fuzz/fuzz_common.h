/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_common.h — shared by the libFuzzer targets (tests/fuzz): a compute
 * deadline through libbuckle's interrupt hook (buckle/status.h), so that a
 * solver input can take at most BKF_DEADLINE seconds of solver time before
 * BK_ECANCELED; anything that does not poll the hook is caught by
 * libFuzzer's -timeout (deploy/test.sh: 10 s), which reports it as a hang. */
#ifndef BK_FUZZ_COMMON_H
#define BK_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <time.h>

#include <jansson.h>

#include "api.h"
#include "buckle/buckle.h"

#define BKF_DEADLINE 2.0

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static inline double bkf_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int bkf_hook(void *ctx)
{
    return bkf_now() > *(const double *)ctx;
}

/* Run r = bk_api_* under the deadline. */
#define BKF_UNDER_DEADLINE(stmt)                                                                 \
    do {                                                                                         \
        double bkf_end = bkf_now() + BKF_DEADLINE;                                               \
        bk_interrupt_set(bkf_hook, &bkf_end);                                                    \
        stmt;                                                                                    \
        bk_interrupt_set(NULL, NULL);                                                            \
    } while (0)

static inline void bkf_init(void)
{
    static int done;
    if (!done) {
        bk_library_init();
        json_object_seed(1);
        done = 1;
    }
}

/* Every response is a well-formed body with a known status. */
static inline void bkf_check(const bk_response *r)
{
    if (r->body == NULL || strlen(r->body) != r->body_len)
        __builtin_trap();
    switch (r->status) {
    case 200:
    case 400:
    case 404:
    case 422:
    case 503: break;
    default: __builtin_trap();
    }
    if (r->status != 200 || strcmp(r->content_type, "application/json") == 0) {
        json_t *j = json_loads(r->body, 0, NULL);
        if (j == NULL)
            __builtin_trap();
        json_decref(j);
    }
}

#endif
