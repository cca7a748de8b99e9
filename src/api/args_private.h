/* SPDX-License-Identifier: GPL-3.0-or-later */
/* args_private.h — the layout of bkp_args, for args.c and api.c. */
#ifndef BUCKLE_ARGS_PRIVATE_H
#define BUCKLE_ARGS_PRIVATE_H

#include "api_private.h"

#define BKP_ARGS_MAX_CANON 32
#define BKP_ARGS_MAX_ALLOC 16

struct bkp_args {
    const bk_query *q;
    const bkp_param *params; /* the endpoint's table (api_private.h) */
    unsigned char *used;     /* per pair of q                       */
    struct {
        char *key, *val;
    } canon[BKP_ARGS_MAX_CANON];
    int ncanon;
    void *alloc[BKP_ARGS_MAX_ALLOC];
    size_t nalloc;
    int failed, status;
    const char *slug, *title;
    char param[BK_ERROR_PARAM_LEN];
    char detail[BK_ERROR_MSG_LEN + 64];
};

int bkp_args_problem(bkp_args *a, int status, const char *slug, const char *title,
                     const char *key, const char *fmt, ...) BK_PRINTF(6, 7);

#endif
