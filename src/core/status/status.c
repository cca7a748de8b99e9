/* SPDX-License-Identifier: GPL-3.0-or-later */
/* status.c — status names and the error-context helpers (buckle/status.h). */
#include "buckle/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#undef bk_error_set /* the analyzer's macro (status.h); here is the function */

const char *bk_strerror(enum bk_status status)
{
    switch (status) {
    case BK_OK: return "success";
    case BK_EINVAL: return "invalid argument";
    case BK_EDOM: return "outside the solvable domain";
    case BK_ENOSOL: return "no solution exists";
    case BK_ETOL: return "tolerance cannot be met";
    case BK_ERANGE: return "result out of the range of double";
    case BK_EMAXITER: return "iteration limit reached";
    case BK_ENOMEM: return "out of memory";
    case BK_ECANCELED: return "interrupted (compute deadline)";
    }
    return "unknown status";
}

enum bk_status bk_error_set(bk_error *err, enum bk_status status, const char *param,
                            const char *fmt, ...)
{
    if (err == NULL)
        return status;
    err->status = status;
    snprintf(err->param, sizeof err->param, "%s", param ? param : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    return status;
}

void bk_error_clear(bk_error *err)
{
    if (err == NULL)
        return;
    err->status = BK_OK;
    err->param[0] = '\0';
    err->msg[0] = '\0';
}

void bk_library_init(void)
{
    gsl_set_error_handler_off();
}

static _Thread_local bk_interrupt_fn hook_fn;
static _Thread_local void *hook_ctx;

void bk_interrupt_set(bk_interrupt_fn fn, void *ctx)
{
    hook_fn = fn;
    hook_ctx = ctx;
}

int bk_interrupted(void)
{
    return hook_fn != NULL && hook_fn(hook_ctx) != 0;
}
