/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api.c — dispatch, normalised query, JSON / CSV / problem encoding. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "api_private.h"
#include "args_private.h"
#include "query_private.h"

static const bkp_endpoint *const endpoints[] = {
    &bkp_ep_alpha,  &bkp_ep_alpha_curve, &bkp_ep_exponents,
    &bkp_ep_profile, &bkp_ep_amplification, &bkp_ep_bulk, &bkp_ep_modes, &bkp_ep_tension, NULL,
};

const char *const *bk_api_endpoints(void)
{
    static const char *names[sizeof endpoints / sizeof endpoints[0]];
    if (names[0] == NULL)
        for (size_t i = 0; endpoints[i]; i++)
            names[i] = endpoints[i]->path;
    return names;
}

struct bk_request {
    const bkp_endpoint *ep;
    void *params;
    int csv;
    char *key;
    bkp_args args;
};

double bkp_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int bk_api_exit_code(int status)
{
    if (status < 300)
        return 0;
    if (status == 422)
        return 3;
    if (status < 500)
        return 2;
    return 4;
}

void bk_response_clear(bk_response *r)
{
    free(r->body);
    memset(r, 0, sizeof *r);
}

static void set_body(bk_response *r, char *body, const char *type)
{
    free(r->body);
    r->body = body;
    r->body_len = body ? strlen(body) : 0;
    r->content_type = type;
}

char *bkp_json_dump(json_t *j)
{
    char *s = json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(17));
    if (s == NULL)
        return NULL;
    size_t n = strlen(s);
    char *t = realloc(s, n + 2);
    if (t == NULL) {
        free(s);
        return NULL;
    }
    t[n] = '\n';
    t[n + 1] = '\0';
    return t;
}

/* json_string, or, if s is not valid UTF-8 (a value echoed from the query,
 * or one cut inside a character by a %.40s), a copy with every non-ASCII
 * byte replaced by '?', so a problem always has all its members. */
static json_t *string_lossy(const char *s)
{
    json_t *j = json_string(s);
    if (j != NULL)
        return j;
    char *t = strdup(s);
    if (t == NULL)
        return NULL;
    for (char *p = t; *p; p++)
        if ((unsigned char)*p >= 0x80)
            *p = '?';
    j = json_string(t);
    free(t);
    return j;
}

void bk_response_problem(bk_response *r, int status, const char *slug, const char *title,
                         const char *param, const char *detail)
{
    char type[96];
    snprintf(type, sizeof type, "/problems/%s", slug);
    json_t *j = json_object();
    json_object_set_new(j, "type", json_string(type));
    json_object_set_new(j, "title", string_lossy(title));
    json_object_set_new(j, "status", json_integer(status));
    json_object_set_new(j, "detail", string_lossy(detail ? detail : ""));
    if (param && *param)
        json_object_set_new(j, "param", string_lossy(param));
    else
        json_object_set_new(j, "param", json_null());
    char *s = bkp_json_dump(j);
    json_decref(j);
    r->status = status;
    r->problem_type = slug;
    if (s == NULL) {
        /* last resort, still a well-formed problem */
        s = strdup("{\"type\":\"/problems/overloaded\",\"title\":\"Out of memory\","
                   "\"status\":503,\"detail\":\"out of memory\",\"param\":null}\n");
        r->status = 503;
        r->problem_type = "overloaded";
    }
    set_body(r, s, "application/problem+json");
}

static void args_free(bkp_args *a)
{
    free(a->used);
    for (int i = 0; i < a->ncanon; i++) {
        free(a->canon[i].key);
        free(a->canon[i].val);
    }
    for (size_t i = 0; i < a->nalloc; i++)
        free(a->alloc[i]);
}

void bk_request_free(bk_request *req)
{
    if (req == NULL)
        return;
    args_free(&req->args);
    free(req->params);
    free(req->key);
    free(req);
}

const char *bk_request_key(const bk_request *req)
{
    return req->key;
}

const char *bk_request_endpoint(const bk_request *req)
{
    return req->ep->path;
}

static int canon_cmp(const void *x, const void *y)
{
    const char *const *a = x, *const *b = y;
    return strcmp(*a, *b);
}

static char *make_key(const bkp_endpoint *ep, bkp_args *a)
{
    size_t len = strlen(ep->path) + 2;
    for (int i = 0; i < a->ncanon; i++)
        len += strlen(a->canon[i].key) + strlen(a->canon[i].val) + 2;
    char *key = malloc(len);
    if (key == NULL)
        return NULL;
    /* sort by key (keys are unique here) */
    for (int i = 1; i < a->ncanon; i++)
        for (int j = i; j > 0 && canon_cmp(&a->canon[j - 1].key, &a->canon[j].key) > 0; j--) {
            char *k = a->canon[j].key, *v = a->canon[j].val;
            a->canon[j] = a->canon[j - 1];
            a->canon[j - 1].key = k;
            a->canon[j - 1].val = v;
        }
    size_t pos = (size_t)snprintf(key, len, "%s", ep->path);
    for (int i = 0; i < a->ncanon; i++)
        pos += (size_t)snprintf(key + pos, len - pos, "%c%s=%s", i ? '&' : '?', a->canon[i].key,
                                a->canon[i].val);
    return key;
}

int bk_api_prepare(const char *endpoint, const bk_query *q, bk_request **out, bk_response *err)
{
    *out = NULL;
    const bkp_endpoint *ep = NULL;
    for (size_t i = 0; endpoints[i]; i++)
        if (strcmp(endpoints[i]->path, endpoint) == 0)
            ep = endpoints[i];
    if (ep == NULL) {
        char detail[200];
        snprintf(detail, sizeof detail, "no endpoint /%.80s; see /openapi.yaml for the list",
                 endpoint);
        bk_response_problem(err, 404, "not-found", "Not found", NULL, detail);
        return -1;
    }
    bk_request *req = calloc(1, sizeof *req);
    if (req == NULL || (req->params = calloc(1, ep->params_size ? ep->params_size : 1)) == NULL ||
        (req->args.used = calloc(q->n + 1, 1)) == NULL) {
        bk_request_free(req);
        bk_response_problem(err, 503, "overloaded", "Out of memory", NULL, "out of memory");
        return -1;
    }
    req->ep = ep;
    bkp_args *a = &req->args;
    a->q = q;
    for (size_t i = 0; i < q->n && !a->failed; i++) {
        if (q->key[i][0] == '\0')
            bkp_args_problem(a, 400, "invalid-parameter", "Invalid parameter", NULL,
                             "empty parameter name");
        for (size_t j = 0; j < i && !a->failed; j++)
            if (strcmp(q->key[i], q->key[j]) == 0)
                bkp_args_problem(a, 400, "duplicate-parameter", "Duplicate parameter", q->key[i],
                                 "the parameter %.40s is given more than once", q->key[i]);
    }
    if (!a->failed) {
        static const char *const formats[] = {"json", "csv", NULL};
        int fmt = 0;
        if (bkp_arg_present(a, "format") || ep->csv_columns)
            bkp_arg_enum(a, "format", formats, 0, &fmt);
        if (!a->failed && fmt == 1 && ep->csv_columns == NULL)
            bkp_arg_fail(a, "format", "format=csv is offered by array endpoints only; /%s "
                                      "returns JSON",
                         ep->path);
        req->csv = fmt == 1;
    }
    if (!a->failed)
        ep->parse(a, req->params);
    for (size_t i = 0; i < q->n && !a->failed; i++)
        if (!a->used[i])
            bkp_args_problem(a, 400, "unknown-parameter", "Unknown parameter", q->key[i],
                             "/%s takes no parameter %.40s; see /openapi.yaml", ep->path,
                             q->key[i]);
    if (!a->failed && (req->key = make_key(ep, a)) == NULL)
        bkp_args_problem(a, 503, "overloaded", "Out of memory", NULL, "out of memory");
    if (a->failed) {
        bk_response_problem(err, a->status, a->slug, a->title, a->param, a->detail);
        bk_request_free(req);
        return -1;
    }
    *out = req;
    return 0;
}

/* CSV: header row of the columns present, one row per element. */
static char *encode_csv(json_t *body, const char *const *cols)
{
    size_t ncol = 0, nrow = 0;
    json_t *arr[32];
    const char *name[32];
    for (size_t i = 0; cols[i] && ncol < 32; i++) {
        json_t *a = json_object_get(body, cols[i]);
        if (!json_is_array(a))
            continue; /* a column this variant does not have */
        name[ncol] = cols[i];
        arr[ncol++] = a;
        if (json_array_size(a) > nrow)
            nrow = json_array_size(a);
    }
    size_t cap = 64 + ncol * 32 * (nrow + 1), pos = 0;
    char *s = malloc(cap);
    if (s == NULL)
        return NULL;
    for (size_t c = 0; c < ncol; c++)
        pos += (size_t)snprintf(s + pos, cap - pos, "%s%s", c ? "," : "", name[c]);
    s[pos++] = '\n';
    for (size_t r = 0; r < nrow; r++) {
        for (size_t c = 0; c < ncol; c++) {
            json_t *v = json_array_get(arr[c], r);
            char buf[40] = "";
            if (json_is_integer(v))
                snprintf(buf, sizeof buf, "%lld", (long long)json_integer_value(v));
            else if (json_is_real(v))
                snprintf(buf, sizeof buf, "%.17g", json_real_value(v));
            pos += (size_t)snprintf(s + pos, cap - pos, "%s%s", c ? "," : "", buf);
        }
        s[pos++] = '\n';
    }
    s[pos] = '\0';
    return s;
}

void bk_api_execute(const bk_request *req, bk_response *out)
{
    memset(out, 0, sizeof *out);
    bkp_out o;
    memset(&o, 0, sizeof o);
    o.status = 200;
    o.body = json_object();
    if (o.body == NULL) {
        bk_response_problem(out, 503, "overloaded", "Out of memory", NULL, "out of memory");
        return;
    }
    double t0 = bkp_now();
    req->ep->compute(req->params, &o);
    out->compute_seconds = bkp_now() - t0;
    if (o.status != 200 && o.param[0] == '\0' && strcmp(o.slug, "deadline-exceeded") == 0)
        snprintf(o.param, sizeof o.param, "%s", bkp_cost_param(req->ep->path));
    if (o.status != 200) {
        bk_response_problem(out, o.status, o.slug, o.title, o.param, o.detail);
        out->compute_seconds = bkp_now() - t0;
        json_decref(o.body);
        return;
    }
    char *s = req->csv ? encode_csv(o.body, req->ep->csv_columns) : bkp_json_dump(o.body);
    json_decref(o.body);
    if (s == NULL) {
        bk_response_problem(out, 503, "overloaded", "Out of memory", NULL, "out of memory");
        return;
    }
    out->status = 200;
    set_body(out, s, req->csv ? "text/csv; charset=utf-8" : "application/json");
}

void bk_api_handle(const char *endpoint, const bk_query *q, bk_response *out)
{
    bk_request *req;
    memset(out, 0, sizeof *out);
    if (bk_api_prepare(endpoint, q, &req, out) != 0)
        return;
    bk_api_execute(req, out);
    bk_request_free(req);
}

/* ---- output helpers --------------------------------------------------- */

static void out_problem(bkp_out *o, int status, const char *slug, const char *title,
                        const char *param, const char *fmt, ...) BK_PRINTF(6, 7);

static void out_problem(bkp_out *o, int status, const char *slug, const char *title,
                        const char *param, const char *fmt, ...)
{
    if (o->status != 200)
        return;
    o->status = status;
    o->slug = slug;
    o->title = title;
    snprintf(o->param, sizeof o->param, "%s", param ? param : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(o->detail, sizeof o->detail, fmt, ap);
    va_end(ap);
}

/* How a failed status goes on the wire: HTTP status, problem type, title. */
static const struct {
    int http;
    const char *slug, *title;
} status_problem[] = {
    [BK_EINVAL] = {400, "invalid-parameter", "Invalid parameter"},
    [BK_EDOM] = {422, "outside-domain", "Outside the solvable domain"},
    [BK_ENOSOL] = {422, "no-solution", "No solution exists"},
    [BK_ETOL] = {422, "tolerance-not-met", "Tolerance cannot be met"},
    [BK_ERANGE] = {422, "out-of-range", "Result out of range"},
    [BK_EMAXITER] = {422, "not-converged", "Iteration did not converge"},
    [BK_ENOMEM] = {503, "overloaded", "Out of memory"},
    [BK_ECANCELED] = {422, "deadline-exceeded", "Compute deadline exceeded"},
};

/* The parameter that sets an endpoint's amount of work: what a request
 * stopped at the compute deadline should ask less of. */
const char *bkp_cost_param(const char *endpoint)
{
    static const struct {
        const char *ep, *param;
    } cost[] = {{"alpha/curve", "n"}, {"profile", "xi"}, {"bulk", "tau"},
                {"modes", "tol"},     {"tension", "n"}, {"scene", "times"},
                {"simulate", "realisations"}};
    for (size_t i = 0; i < sizeof cost / sizeof cost[0]; i++)
        if (strcmp(endpoint, cost[i].ep) == 0)
            return cost[i].param;
    return "tol";
}

const char *bkp_status_slug(enum bk_status st)
{
    if (st <= BK_OK || st > BK_ECANCELED)
        st = BK_EINVAL;
    return status_problem[st].slug;
}

int bkp_out_fail(bkp_out *o, enum bk_status st, const bk_error *err)
{
    if (st == BK_OK)
        return 0;
    const char *msg = err && err->msg[0] ? err->msg : bk_strerror(st);
    const char *param = err ? err->param : NULL;
    if (st == BK_ECANCELED)
        msg = BKP_DEADLINE_DETAIL;
    if (st < BK_OK || st > BK_ECANCELED)
        st = BK_EINVAL;
    out_problem(o, status_problem[st].http, status_problem[st].slug, status_problem[st].title,
                param, "%s", msg);
    return -1;
}

static int finite_or_fail(bkp_out *o, const char *key, double v)
{
    if (isfinite(v))
        return 1;
    out_problem(o, 422, "out-of-range", "Result out of range", key,
                "the result %s is not representable as a finite number", key);
    return 0;
}

void bkp_set_real(bkp_out *o, json_t *obj, const char *key, double v)
{
    if (finite_or_fail(o, key, v))
        json_object_set_new(obj, key, json_real(v));
}

void bkp_set_int(bkp_out *o, json_t *obj, const char *key, long long v)
{
    (void)o;
    json_object_set_new(obj, key, json_integer(v));
}

void bkp_set_str(bkp_out *o, json_t *obj, const char *key, const char *s)
{
    (void)o;
    json_object_set_new(obj, key, json_string(s));
}

void bkp_set_array(bkp_out *o, json_t *obj, const char *key, const double *v, size_t n)
{
    json_t *arr = json_array();
    for (size_t i = 0; i < n; i++) {
        if (!finite_or_fail(o, key, v[i]))
            break;
        json_array_append_new(arr, json_real(v[i]));
    }
    json_object_set_new(obj, key, arr);
}

void bkp_set_accuracy(bkp_out *o, double tol, double error_estimate)
{
    json_t *acc = json_object();
    bkp_set_real(o, acc, "tol", tol);
    bkp_set_real(o, acc, "error_estimate", error_estimate);
    json_object_set_new(o->body, "accuracy", acc);
}
