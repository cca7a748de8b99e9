/* SPDX-License-Identifier: GPL-3.0-or-later */
/* args.c — validating argument getters and the normalised query. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_private.h"
#include "args_private.h"
#include "query_private.h"

static int find(const bkp_args *a, const char *key)
{
    for (size_t i = 0; i < a->q->n; i++)
        if (strcmp(a->q->key[i], key) == 0)
            return (int)i;
    return -1;
}

int bkp_arg_present(const bkp_args *a, const char *key)
{
    return find(a, key) >= 0;
}

void *bkp_args_alloc(bkp_args *a, size_t size)
{
    if (a->nalloc == BKP_ARGS_MAX_ALLOC)
        return NULL;
    void *p = calloc(1, size ? size : 1);
    if (p)
        a->alloc[a->nalloc++] = p;
    return p;
}

static int vfail(bkp_args *a, int status, const char *slug, const char *title, const char *key,
                 const char *fmt, va_list ap)
{
    if (a->failed)
        return -1;
    a->failed = 1;
    a->status = status;
    a->slug = slug;
    a->title = title;
    snprintf(a->param, sizeof a->param, "%s", key ? key : "");
    vsnprintf(a->detail, sizeof a->detail, fmt, ap);
    return -1;
}

int bkp_args_problem(bkp_args *a, int status, const char *slug, const char *title,
                     const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int r = vfail(a, status, slug, title, key, fmt, ap);
    va_end(ap);
    return r;
}

int bkp_arg_fail(bkp_args *a, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int r = vfail(a, 400, "invalid-parameter", "Invalid parameter", key, fmt, ap);
    va_end(ap);
    return r;
}

const char *bkp_wire_name(const char *const *pairs, const char *lib)
{
    for (const char *const *w = pairs; lib && w && w[0]; w += 2)
        if (strcmp(lib, w[0]) == 0)
            return w[1];
    return lib;
}

int bkp_refuse(bkp_refusal *r, const char *path, const char *name, const char *fmt, ...)
{
    snprintf(r->param, sizeof r->param, "%s%s%s", path, *path ? "." : "", name);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->detail, sizeof r->detail, fmt, ap);
    va_end(ap);
    return -1;
}

/* The shortest of "%.15g", "%.16g", "%.17g" that reads back as v (every
 * double has a 17-digit one; a double whose shortest form has fewer digits
 * gets it from %.15g, which drops trailing zeros), with the exponent
 * written without '+' and leading zeros ("1e-5", "1e20").  Agrees with
 * the shortest round-trip digits (David Gay's, as Python's repr) on all but
 * rare doubles next to a power of two: tests/core/test_api.c counts. */
void bkp_format_double(char *buf, size_t len, double v)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, len, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    char *e = strchr(buf, 'e');
    if (e == NULL)
        return;
    char *d = e + 1, *src = e + 1;
    if (*src == '+')
        src++;
    else if (*src == '-')
        *d++ = *src++;
    while (*src == '0' && src[1] != '\0')
        src++;
    memmove(d, src, strlen(src) + 1);
}

static int canon_add(bkp_args *a, const char *key, const char *val)
{
    if (a->ncanon == BKP_ARGS_MAX_CANON)
        return bkp_args_problem(a, 400, "invalid-parameter", "Invalid parameter", key,
                                "too many parameters");
    char *k = strdup(key), *v = strdup(val);
    if (k == NULL || v == NULL) {
        free(k);
        free(v);
        return bkp_args_problem(a, 503, "overloaded", "Out of memory", NULL, "out of memory");
    }
    a->canon[a->ncanon].key = k;
    a->canon[a->ncanon].val = v;
    a->ncanon++;
    return 0;
}

/* A finite decimal number as strtod reads it, but only in decimal
 * notation: no leading space, no hex float (0x1p1), no inf/nan words.
 * Returns 0, -1 if it is not such a number, or 1 if it is one that no
 * double holds: it overflows, or underflows to a subnormal or zero (*out
 * is then what strtod made of it). */
static int parse_double(const char *s, double *out)
{
    if (*s == '\0' || strspn(s, "0123456789+-.eE") != strlen(s))
        return -1;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (*end != '\0')
        return -1;
    *out = v;
    if (errno == ERANGE)
        return 1;
    return isfinite(v) ? 0 : -1;
}

/* The problem for a value that is not a finite decimal number, with the
 * reason a query most often has: '+' decodes to a space. */
static int not_a_number(bkp_args *a, const char *key, const char *what, const char *s)
{
    const char *plus = strchr(s, ' ') ? "; a '+' in a query is a space (form encoding): write "
                                        "1e3 or 1e%2B3, not 1e+3"
                                      : "";
    return bkp_arg_fail(a, key, "%s must be %s, got \"%.40s\"%s", key, what, s, plus);
}

/* 422 for a number no double holds (issue 13: never silently altered). */
static int unrepresentable(bkp_args *a, const char *key, const char *s, double v)
{
    return bkp_args_problem(
        a, 422, "out-of-range", "Result out of range", key,
        "%s = %.40s is not representable as a double: it %s (doubles hold magnitudes from "
        "2.2e-308 to 1.8e308); ask a value in that range, or 0",
        key, s, isfinite(v) ? "underflows to a subnormal or zero" : "overflows");
}

const bkp_param *bkp_param_find(const bkp_param *t, const char *name)
{
    for (; t && t->name; t++)
        if (strcmp(t->name, name) == 0)
            return t;
    return NULL;
}

/* The bounds of openapi.yaml (the endpoint's table): outside them a 400. */
static int check_bounds(bkp_args *a, const char *key, double v, const char *item)
{
    const bkp_param *p = bkp_param_find(a->params, key);
    if (p == NULL || p->bounds == 0)
        return 0;
    int lo_bad = (p->bounds & BKP_LO) && ((p->bounds & BKP_XLO) ? !(v > p->lo) : !(v >= p->lo));
    int hi_bad = (p->bounds & BKP_HI) && ((p->bounds & BKP_XHI) ? !(v < p->hi) : !(v <= p->hi));
    if (!lo_bad && !hi_bad)
        return 0;
    char lo[32] = "", hi[32] = "";
    if (p->bounds & BKP_LO)
        bkp_format_double(lo, sizeof lo, p->lo);
    if (p->bounds & BKP_HI)
        bkp_format_double(hi, sizeof hi, p->hi);
    char range[96];
    if ((p->bounds & BKP_LO) && (p->bounds & BKP_HI))
        snprintf(range, sizeof range, "in %s%s, %s%s", (p->bounds & BKP_XLO) ? "(" : "[", lo, hi,
                 (p->bounds & BKP_XHI) ? ")" : "]");
    else if (p->bounds & BKP_LO)
        snprintf(range, sizeof range, "%s %s", (p->bounds & BKP_XLO) ? ">" : ">=", lo);
    else
        snprintf(range, sizeof range, "%s %s", (p->bounds & BKP_XHI) ? "<" : "<=", hi);
    char got[32];
    bkp_format_double(got, sizeof got, v);
    return bkp_arg_fail(a, key, "%s must be %s%s, got %s", key, range, item, got);
}

/* The value of a single-valued key (marked used), NULL if absent or given
 * more than once (then a 400 duplicate-parameter is recorded: only list
 * parameters may repeat, bkp_arg_list). */
static const char *take(bkp_args *a, const char *key)
{
    int first = -1;
    for (size_t i = 0; i < a->q->n; i++) {
        if (strcmp(a->q->key[i], key) != 0)
            continue;
        a->used[i] = 1;
        if (first >= 0) {
            bkp_args_problem(a, 400, "duplicate-parameter", "Duplicate parameter", key,
                             "the parameter %.40s is given more than once; only list "
                             "parameters may repeat (xi=1&xi=2, or xi=1,2)",
                             key);
            return NULL;
        }
        first = (int)i;
    }
    return first < 0 ? NULL : a->q->val[first];
}

/* All values of a list key joined with commas (xi=1,2&xi=3 is xi=1,2,3),
 * marked used; NULL if absent; *oom on allocation failure. */
static char *take_list(bkp_args *a, const char *key, int *oom)
{
    size_t len = 0, k = 0;
    *oom = 0;
    for (size_t i = 0; i < a->q->n; i++)
        if (strcmp(a->q->key[i], key) == 0)
            len += strlen(a->q->val[i]) + 1, k++;
    if (k == 0)
        return NULL;
    char *s = malloc(len);
    if (s == NULL) {
        *oom = 1;
        return NULL;
    }
    size_t pos = 0;
    for (size_t i = 0; i < a->q->n; i++)
        if (strcmp(a->q->key[i], key) == 0) {
            a->used[i] = 1;
            pos += (size_t)snprintf(s + pos, len - pos, "%s%s", pos ? "," : "", a->q->val[i]);
        }
    return s;
}

int bkp_arg_double(bkp_args *a, const char *key, double def, double *out)
{
    const char *s = take(a, key);
    double v = def;
    if (a->failed)
        return -1;
    if (s != NULL) {
        int r = parse_double(s, &v);
        if (r < 0)
            return not_a_number(a, key, "a finite decimal number", s);
        if (r > 0)
            return unrepresentable(a, key, s, v);
        if (check_bounds(a, key, v, ""))
            return -1;
    }
    char buf[40];
    bkp_format_double(buf, sizeof buf, v);
    *out = v;
    return canon_add(a, key, buf);
}

int bkp_arg_double_req(bkp_args *a, const char *key, double *out)
{
    if (!bkp_arg_present(a, key))
        return bkp_args_problem(a, 400, "missing-parameter", "Missing parameter", key,
                                "the parameter %s is required", key);
    return bkp_arg_double(a, key, 0.0, out);
}

int bkp_arg_long(bkp_args *a, const char *key, long def, long lo, long hi, long *out)
{
    const char *s = take(a, key);
    long v = def;
    if (a->failed)
        return -1;
    if (s != NULL) {
        double d;
        if (parse_double(s, &d) != 0 || d != floor(d))
            return not_a_number(a, key, "a whole number", s);
        if (d < (double)lo || d > (double)hi)
            return bkp_arg_fail(a, key, "%s must be between %ld and %ld, got %.40s", key, lo, hi,
                                s);
        v = (long)d;
    }
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    *out = v;
    return canon_add(a, key, buf);
}

int bkp_arg_enum(bkp_args *a, const char *key, const char *const *choices, int def, int *out)
{
    const char *s = take(a, key);
    int v = def;
    if (a->failed)
        return -1;
    if (s != NULL) {
        v = -1;
        for (int i = 0; choices[i]; i++)
            if (strcmp(s, choices[i]) == 0)
                v = i;
        if (v < 0) {
            char list[160] = "";
            for (int i = 0; choices[i]; i++) {
                strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
                strncat(list, choices[i], sizeof list - strlen(list) - 1);
            }
            return bkp_arg_fail(a, key, "%s must be one of %s, got \"%.40s\"", key, list, s);
        }
    }
    if (v < 0)
        return bkp_args_problem(a, 400, "missing-parameter", "Missing parameter", key,
                                "the parameter %s is required", key);
    *out = v;
    return canon_add(a, key, choices[v]);
}

int bkp_arg_list(bkp_args *a, const char *key, double **out, size_t *n)
{
    int oom;
    char *s = take_list(a, key, &oom);
    if (oom)
        return bkp_args_problem(a, 503, "overloaded", "Out of memory", NULL, "out of memory");
    if (s == NULL)
        return 1;
    size_t cnt = 1;
    for (const char *p = s; *p; p++)
        cnt += *p == ',';
    if (cnt > BKP_MAX_LIST) {
        free(s);
        return bkp_arg_fail(a, key, "%s holds %zu values; at most %d are allowed", key, cnt,
                            BKP_MAX_LIST);
    }
    double *v = bkp_args_alloc(a, cnt * sizeof *v);
    char *canon = bkp_args_alloc(a, cnt * 26 + 1);
    char *tmp = s;
    if (v == NULL || canon == NULL) {
        free(tmp);
        return bkp_args_problem(a, 503, "overloaded", "Out of memory", NULL, "out of memory");
    }
    size_t i = 0, pos = 0;
    char *save = NULL;
    /* strtok_r would skip empty fields; walk by hand to reject them */
    char *p = tmp;
    for (;;) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        int pr = parse_double(p, &v[i]);
        if (pr != 0 || check_bounds(a, key, v[i], " (each item)")) {
            char what[80];
            snprintf(what, sizeof what, "a list of finite numbers (item %zu is not)", i + 1);
            if (pr < 0)
                not_a_number(a, key, what, p);
            else if (pr > 0)
                unrepresentable(a, key, p, v[i]);
            free(tmp);
            return -1;
        }
        char buf[40];
        bkp_format_double(buf, sizeof buf, v[i]);
        pos += (size_t)snprintf(canon + pos, cnt * 26 + 1 - pos, "%s%s", i ? "," : "", buf);
        i++;
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    (void)save;
    free(tmp);
    *out = v;
    *n = i;
    return canon_add(a, key, canon) == 0 ? 0 : -1;
}

int bkp_arg_tol(bkp_args *a, double *out)
{
    if (bkp_arg_double(a, "tol", BKP_DEFAULT_TOL, out) != 0)
        return -1;
    if (!(*out >= BK_TOL_MIN && *out <= BK_TOL_MAX))
        return bkp_arg_fail(a, "tol", "tol must be in [%g, %g], got %g", BK_TOL_MIN, BK_TOL_MAX,
                            *out);
    return 0;
}
