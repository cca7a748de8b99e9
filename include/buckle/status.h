/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle/status.h — status codes, error context and the result type that
 * every libbuckle solver returns.
 *
 * Conventions (as GSL's gsl_errno.h, with jansson's optional error struct):
 *  - every solver returns an `enum bk_status`; BK_OK is 0;
 *  - on failure, if the caller passed a non-NULL `bk_error *`, it is filled
 *    with a message that says why and what to ask instead, and with the name
 *    of the offending parameter (or "" when no single parameter is to blame);
 *  - no NaN or Inf is ever stored in a result: a case that cannot be done to
 *    the asked tolerance returns BK_ETOL, not a number.
 */
#ifndef BUCKLE_STATUS_H
#define BUCKLE_STATUS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* BK_API marks what libbuckle exports.  The library is built with hidden
 * visibility (src/core/CMakeLists.txt), so a public function is declared
 *     BK_API enum bk_status bk_thing(...) BK_WUR;
 * in include/buckle/; without BK_API it is not exported, and the symbol
 * test (tests/install/symbols.sh, ctest install_symbols) fails. */
#if defined(__GNUC__)
#define BK_API __attribute__((visibility("default")))
#else
#define BK_API
#endif

#if defined(__GNUC__)
#define BK_WUR __attribute__((warn_unused_result))
#define BK_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define BK_WUR
#define BK_PRINTF(a, b)
#endif

enum bk_status {
    BK_OK = 0,
    BK_EINVAL,   /* malformed argument: not a number, NaN, tol <= 0, n < 1  */
    BK_EDOM,     /* valid, but outside the solver's domain (e.g. beta >= 3) */
    BK_ENOSOL,   /* valid, but no solution exists (e.g. alpha_inf too low)  */
    BK_ETOL,     /* the asked tolerance cannot be met here                  */
    BK_ERANGE,   /* a result would overflow or underflow double             */
    BK_EMAXITER, /* an iteration did not converge within its limit          */
    BK_ENOMEM,   /* an allocation failed                                    */
    BK_ECANCELED /* stopped by the calling thread's interrupt hook (below)  */
};

#define BK_ERROR_MSG_LEN 320
#define BK_ERROR_PARAM_LEN 32

typedef struct bk_error {
    enum bk_status status;
    char param[BK_ERROR_PARAM_LEN]; /* offending parameter, "" if none    */
    char msg[BK_ERROR_MSG_LEN];     /* why, and what to ask instead       */
} bk_error;

/* A scalar result: value and an estimate of its absolute error. */
typedef struct bk_value {
    double val;
    double err;
} bk_value;

/* Short, static, human-readable name of a status ("domain error", ...). */
BK_API const char *bk_strerror(enum bk_status status);

/* Fill *err (if not NULL) and return status.  The message is formatted
 * printf-style.  Used by the library and by its front ends alike.  The one
 * status-returning function without BK_WUR: it returns its own argument. */
BK_API enum bk_status bk_error_set(bk_error *err, enum bk_status status, const char *param,
                                   const char *fmt, ...) BK_PRINTF(4, 5);
#ifdef __clang_analyzer__
/* For clang's static analyzer only (it cannot see status.c from another
 * file): the call returns its status, so a failed path is not taken for a
 * successful one (.clang-tidy). */
#define bk_error_set(err, status, ...) ((void)(bk_error_set)(err, status, __VA_ARGS__), (status))
#endif

/* Reset *err (if not NULL) to BK_OK with empty strings. */
BK_API void bk_error_clear(bk_error *err);

/* libbuckle calls GSL, whose default error handler aborts the process.
 * Call bk_library_init() once at start-up, before any thread is started:
 * it switches GSL's handler off (gsl_set_error_handler_off), after which
 * every GSL status is checked by libbuckle and reported as a bk_status. */
BK_API void bk_library_init(void);

/* Cooperative cancellation (a compute deadline, a client that went away).
 * bk_interrupt_set installs fn(ctx) as the calling thread's interrupt hook
 * (fn = NULL removes it); the solvers poll it at bounded intervals of work
 * (per solve and per tau of the confined solver, per time of bk_scene_run,
 * per point of the /alpha/curve sweep) and, when it returns non-zero,
 * stop with BK_ECANCELED and no result.  The hook is thread-local: each
 * thread has its own, and a thread without one is never interrupted.
 * bk_interrupted() returns the hook's verdict (0 without a hook).
 * Thread safety: both only touch the calling thread's state. */
typedef int (*bk_interrupt_fn)(void *ctx);
BK_API void bk_interrupt_set(bk_interrupt_fn fn, void *ctx);
BK_API int bk_interrupted(void);

/* Smallest and largest tolerance any solver accepts; outside: BK_EINVAL. */
#define BK_TOL_MIN 1e-15
#define BK_TOL_MAX 0.1

#ifdef __cplusplus
}
#endif
#endif /* BUCKLE_STATUS_H */
