/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api.c — dispatch, normalised query, JSON / CSV / problem encoding. */
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "api_private.h"
#include "args_private.h"
#include "buckle/buckle.h"
#include "query_private.h"

const bkp_endpoint *const bkp_endpoints[] = {
    &bkp_ep_alpha,   &bkp_ep_alpha_curve,   &bkp_ep_exponents,
    &bkp_ep_profile, &bkp_ep_amplification, &bkp_ep_bulk,
    &bkp_ep_modes,   &bkp_ep_tension,       NULL,
};
#define endpoints bkp_endpoints

const char *const bkp_formats_json[] = {"json", NULL};
const char *const bkp_formats_array[] = {"json", "csv", NULL};

const bkp_endpoint *bkp_endpoint_find(const char *path)
{
    for (size_t i = 0; endpoints[i]; i++)
        if (strcmp(endpoints[i]->path, path) == 0)
            return endpoints[i];
    return NULL;
}

static const char *endpoint_names[sizeof endpoints / sizeof endpoints[0]];
static pthread_once_t endpoint_names_once = PTHREAD_ONCE_INIT;

static void endpoint_names_fill(void)
{
    for (size_t i = 0; endpoints[i]; i++)
        endpoint_names[i] = endpoints[i]->path;
}

/* Filled once under pthread_once: callers on several threads (the daemon's
 * I/O threads, the tests) see the whole table, never a half-filled one. */
const char *const *bk_api_endpoints(void)
{
    pthread_once(&endpoint_names_once, endpoint_names_fill);
    return endpoint_names;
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

/* Every body says which software and API made it (the lab notebook's
 * question); request is "GET /v1/alpha?beta=2&tol=1e-10" or NULL. */
json_t *bkp_meta(const char *request)
{
    json_t *m = json_object();
    json_object_set_new(m, "software", json_string("buckle"));
    json_object_set_new(m, "version", json_string(BK_VERSION));
    json_object_set_new(m, "api", json_string(BK_API_VERSION));
    json_object_set_new(m, "request", request ? json_string(request) : json_null());
    return m;
}

/* ---- wire encoding -------------------------------------------------------
 * Bodies are written by this encoder, not json_dumps: jansson 2.14 prints a
 * real with a fixed %.17g (1e-12 becomes 9.9999999999999998e-13); here
 * every double is its shortest round-trip spelling (bkp_format_double),
 * with the exponent written without '+' and leading zeros.  Objects keep
 * their insertion order; strings are escaped as JSON requires and UTF-8 is
 * written as is, as json_dumps does. */
typedef struct {
    char *s;
    size_t len, cap;
    int oom;        /* out of memory, or stopped by the interrupt hook */
    unsigned count; /* values written: the hook is polled every 4096 */
} wbuf;

static void w_put(wbuf *w, const char *p, size_t n)
{
    if (w->oom)
        return;
    if (w->len + n + 2 > w->cap) {
        size_t cap = w->cap ? w->cap : 256;
        while (w->len + n + 2 > cap)
            cap *= 2;
        char *t = realloc(w->s, cap);
        if (t == NULL) {
            w->oom = 1;
            return;
        }
        w->s = t;
        w->cap = cap;
    }
    memcpy(w->s + w->len, p, n);
    w->len += n;
}

static void w_str(wbuf *w, const char *s)
{
    static const char hex[] = "0123456789abcdef";
    w_put(w, "\"", 1);
    const char *run = s;
    for (const char *p = s; *p; p++) {
        unsigned char c = (unsigned char)*p;
        if (c >= 0x20 && c != '"' && c != '\\')
            continue;
        w_put(w, run, (size_t)(p - run));
        char e[7] = {'\\', (char)c, 0};
        size_t n = 2;
        switch (c) {
        case '"':
        case '\\': break;
        case '\n': e[1] = 'n'; break;
        case '\t': e[1] = 't'; break;
        case '\r': e[1] = 'r'; break;
        case '\b': e[1] = 'b'; break;
        case '\f': e[1] = 'f'; break;
        default:
            memcpy(e, "\\u00", 4);
            e[4] = hex[c >> 4];
            e[5] = hex[c & 15];
            n = 6;
        }
        w_put(w, e, n);
        run = p + 1;
    }
    w_put(w, run, strlen(run));
    w_put(w, "\"", 1);
}

/* A JSON real: the shortest round-trip digits, marked as a real (a '.' or
 * an exponent) as jansson does, so 1.0 stays "1.0". */
void bkp_format_real(char *buf, size_t len, double v)
{
    bkp_format_double(buf, len, v);
    if (strpbrk(buf, ".e") == NULL && strlen(buf) + 3 <= len)
        strcat(buf, ".0");
}

static void w_value(wbuf *w, json_t *j, int depth)
{
    char num[48];
    if (depth > 64) {
        w->oom = 1; /* our bodies are a few levels deep: a guard, not a path */
        return;
    }
    /* encoding a large body takes as long as computing it: it counts in the
     * compute deadline (the daemon's hook; the CLI has none) */
    if ((++w->count & 4095) == 0 && !w->oom && bk_interrupted())
        w->oom = 1;
    switch (json_typeof(j)) {
    case JSON_OBJECT: {
        const char *k;
        json_t *v;
        int first = 1;
        w_put(w, "{", 1);
        json_object_foreach(j, k, v)
        {
            if (!first)
                w_put(w, ",", 1);
            first = 0;
            w_str(w, k);
            w_put(w, ":", 1);
            w_value(w, v, depth + 1);
        }
        w_put(w, "}", 1);
        break;
    }
    case JSON_ARRAY:
        w_put(w, "[", 1);
        for (size_t i = 0; i < json_array_size(j); i++) {
            if (i)
                w_put(w, ",", 1);
            w_value(w, json_array_get(j, i), depth + 1);
        }
        w_put(w, "]", 1);
        break;
    case JSON_STRING: w_str(w, json_string_value(j)); break;
    case JSON_INTEGER:
        snprintf(num, sizeof num, "%" JSON_INTEGER_FORMAT, json_integer_value(j));
        w_put(w, num, strlen(num));
        break;
    case JSON_REAL:
        bkp_format_real(num, sizeof num, json_real_value(j));
        w_put(w, num, strlen(num));
        break;
    case JSON_TRUE: w_put(w, "true", 4); break;
    case JSON_FALSE: w_put(w, "false", 5); break;
    case JSON_NULL: w_put(w, "null", 4); break;
    }
}

char *bkp_json_dump(json_t *j)
{
    wbuf w = {NULL, 0, 0, 0, 0};
    w_value(&w, j, 0);
    w_put(&w, "\n", 1);
    if (w.oom) {
        free(w.s);
        return NULL;
    }
    w.s[w.len] = '\0';
    return w.s;
}

void bkp_dump_failed(bk_response *out, const char *endpoint)
{
    if (bk_interrupted())
        bk_response_problem(out, 422, "deadline-exceeded", "Compute deadline exceeded",
                            bkp_cost_param(endpoint),
                            "the answer was not encoded by the compute deadline (encoding "
                            "counts in it); ask for fewer values, or run it with the CLI, "
                            "which has no deadline");
    else
        bk_response_problem(out, 503, "overloaded", "Out of memory", NULL, "out of memory");
}

json_t *bkp_json_body(const char *body, size_t len, bk_response *out)
{
    json_error_t je;
    json_t *root = json_loadb(body ? body : "", len, JSON_REJECT_DUPLICATES, &je);
    if (root == NULL) {
        char d[BK_ERROR_MSG_LEN];
        snprintf(d, sizeof d, "malformed JSON at line %d, column %d: %s", je.line, je.column,
                 je.text);
        bk_response_problem(out, 400, "malformed-body", "Malformed JSON body", NULL, d);
    }
    return root;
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
    json_object_set_new(j, "meta", bkp_meta(NULL));
    char *s = bkp_json_dump(j);
    json_decref(j);
    r->status = status;
    r->problem_type = slug;
    if (s == NULL) {
        /* last resort, still a well-formed problem */
        s = strdup("{\"type\":\"/problems/overloaded\",\"title\":\"Out of memory\","
                   "\"status\":503,\"detail\":\"out of memory\",\"param\":null,"
                   "\"meta\":{\"software\":\"buckle\",\"version\":\"" BK_VERSION
                   "\",\"api\":\"" BK_API_VERSION "\",\"request\":null}}\n");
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

/* Edit distance of a and b (both shorter than 64 bytes), case-insensitive
 * letters counting half: "Beta" is nearer to "beta" than "bets". */
static double name_distance(const char *a, const char *b)
{
    size_t n = strlen(a), m = strlen(b);
    if (n >= 64 || m >= 64)
        return 1e9;
    double d[64][64];
    for (size_t i = 0; i <= n; i++)
        d[i][0] = (double)i;
    for (size_t j = 0; j <= m; j++)
        d[0][j] = (double)j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            double sub = a[i - 1] == b[j - 1] ? 0.0
                         : ((a[i - 1] | 0x20) == (b[j - 1] | 0x20) &&
                            ((a[i - 1] | 0x20) >= 'a' && (a[i - 1] | 0x20) <= 'z'))
                             ? 0.5
                             : 1.0;
            d[i][j] = fmin(fmin(d[i - 1][j] + 1.0, d[i][j - 1] + 1.0), d[i - 1][j - 1] + sub);
        }
    return d[n][m];
}

/* 400 unknown-parameter, naming the nearest known parameter (within two
 * edits) and listing the endpoint's parameters. */
static void unknown_parameter(bkp_args *a, const bkp_endpoint *ep, const char *key)
{
    const char *best = NULL;
    double bd = 2.01;
    char list[400] = "";
    for (const bkp_param *p = ep->params; p && p->name; p++) {
        double d = name_distance(key, p->name);
        if (d < bd)
            bd = d, best = p->name;
        strncat(list, list[0] ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, p->name, sizeof list - strlen(list) - 1);
    }
    for (const char *const *w = ep->wire_names; w && w[0]; w += 2)
        if (strcmp(key, w[0]) == 0)
            best = w[1]; /* a name of before v1 (N -> n_max) */
    char hint[80] = "";
    if (best)
        snprintf(hint, sizeof hint, " -- did you mean %s?", best);
    bkp_args_problem(a, 400, "unknown-parameter", "Unknown parameter", key,
                     "%s/%s has no parameter %.40s%s (its parameters: %s)", BK_API_PREFIX,
                     ep->path, key, hint, list);
}

int bk_api_prepare(const char *endpoint, const bk_query *q, bk_request **out, bk_response *err)
{
    *out = NULL;
    const bkp_endpoint *ep = bkp_endpoint_find(endpoint);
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
    }
    a->params = ep->params;
    for (size_t i = 0; i < q->n && !a->failed; i++)
        if (bkp_param_find(ep->params, q->key[i]) == NULL)
            unknown_parameter(a, ep, q->key[i]);
    if (!a->failed) {
        static const char *const formats[] = {"json", "csv", NULL};
        int fmt = 0;
        if (bkp_arg_present(a, "format") || ep->csv_columns)
            bkp_arg_enum(a, "format", formats, 0, &fmt);
        if (!a->failed && fmt == 1 && ep->csv_columns == NULL)
            bkp_arg_fail(a, "format",
                         "format=csv is offered by array endpoints only; /%s "
                         "returns JSON",
                         ep->path);
        req->csv = fmt == 1;
    }
    if (!a->failed)
        ep->parse(a, req->params);
    for (size_t i = 0; i < q->n && !a->failed; i++)
        if (!a->used[i])
            bkp_args_problem(a, 400, "invalid-parameter", "Invalid parameter", q->key[i],
                             "%.40s does not apply to this request of %s/%s (see `buckle "
                             "help %s`)",
                             q->key[i], BK_API_PREFIX, ep->path, ep->path);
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

/* CSV (docs/API.md "CSV"): comment lines starting with '#' -- the
 * software, API and request, then one line per column with its meaning and
 * unit -- then the header row and one row per element.  A column whose JSON
 * member is a {value, error} pair of arrays becomes two columns, NAME and
 * NAME_err. */
typedef struct {
    const char *name;
    json_t *arr;
    int err;
} csv_col;

static size_t csv_pick(json_t *body, const bkp_column *cols, csv_col *c, size_t max, size_t *nrow)
{
    size_t n = 0;
    *nrow = 0;
    for (size_t i = 0; cols[i].name && n + 2 <= max; i++) {
        json_t *a = json_object_get(body, cols[i].name);
        json_t *v = json_object_get(a, "value"), *e = json_object_get(a, "error");
        if (json_is_array(v) && json_is_array(e)) {
            c[n++] = (csv_col){cols[i].name, v, 0};
            c[n++] = (csv_col){cols[i].name, e, 1};
        } else if (json_is_array(a)) {
            c[n++] = (csv_col){cols[i].name, a, 0};
        } else {
            continue; /* a column this variant does not have */
        }
        if (json_array_size(c[n - 1].arr) > *nrow)
            *nrow = json_array_size(c[n - 1].arr);
    }
    return n;
}

static const char *csv_desc(const bkp_column *cols, const char *name)
{
    for (size_t i = 0; cols[i].name; i++)
        if (strcmp(cols[i].name, name) == 0)
            return cols[i].desc;
    return "";
}

static char *encode_csv(json_t *body, const bkp_column *cols, const char *request)
{
    csv_col c[32];
    size_t nrow, ncol = csv_pick(body, cols, c, 32, &nrow);
    wbuf w = {NULL, 0, 0, 0, 0};
    char line[512];
    snprintf(line, sizeof line, "# buckle %s, API %s: ", BK_VERSION, BK_API_VERSION);
    w_put(&w, line, strlen(line));
    w_put(&w, request ? request : "", request ? strlen(request) : 0);
    w_put(&w, "\n", 1);
    for (size_t k = 0; k < ncol; k++) {
        snprintf(line, sizeof line, "# %s%s: %s%s\n", c[k].name, c[k].err ? "_err" : "",
                 c[k].err ? "error estimate of " : "", csv_desc(cols, c[k].name));
        w_put(&w, line, strlen(line));
    }
    for (size_t k = 0; k < ncol; k++) {
        snprintf(line, sizeof line, "%s%s%s", k ? "," : "", c[k].name, c[k].err ? "_err" : "");
        w_put(&w, line, strlen(line));
    }
    w_put(&w, "\n", 1);
    for (size_t r = 0; r < nrow && !w.oom; r++) {
        /* as in the JSON encoder: encoding counts in the compute deadline */
        if ((r & 1023) == 0 && bk_interrupted())
            w.oom = 1;
        for (size_t k = 0; k < ncol; k++) {
            json_t *v = json_array_get(c[k].arr, r);
            char buf[48] = "";
            if (json_is_integer(v))
                snprintf(buf, sizeof buf, "%" JSON_INTEGER_FORMAT, json_integer_value(v));
            else if (json_is_real(v))
                bkp_format_double(buf, sizeof buf, json_real_value(v));
            if (k)
                w_put(&w, ",", 1);
            w_put(&w, buf, strlen(buf));
        }
        w_put(&w, "\n", 1);
    }
    if (w.oom) {
        free(w.s);
        return NULL;
    }
    w.s[w.len] = '\0';
    return w.s;
}

void bk_api_execute(const bk_request *req, bk_response *out)
{
    memset(out, 0, sizeof *out);
    bkp_out o;
    memset(&o, 0, sizeof o);
    o.status = 200;
    o.body = json_object();
    char request[BKP_REQUEST_LEN];
    snprintf(request, sizeof request, "GET %s/%s", BK_API_PREFIX, req->key);
    if (o.body == NULL || json_object_set_new(o.body, "meta", bkp_meta(request)) != 0) {
        json_decref(o.body);
        bk_response_problem(out, 503, "overloaded", "Out of memory", NULL, "out of memory");
        return;
    }
    double t0 = bkp_now();
    req->ep->compute(req->params, &o);
    out->compute_seconds = bkp_now() - t0;
    if (o.status != 200) { /* the request's name of the library's parameter */
        const char *w = bkp_wire_name(req->ep->wire_names, o.param);
        if (w != o.param)
            snprintf(o.param, sizeof o.param, "%s", w);
    }
    if (o.status != 200 && o.param[0] == '\0' && strcmp(o.slug, "deadline-exceeded") == 0)
        snprintf(o.param, sizeof o.param, "%s", bkp_cost_param(req->ep->path));
    if (o.status != 200) {
        bk_response_problem(out, o.status, o.slug, o.title, o.param, o.detail);
        out->compute_seconds = bkp_now() - t0;
        json_decref(o.body);
        return;
    }
    char *s =
        req->csv ? encode_csv(o.body, req->ep->csv_columns, request) : bkp_json_dump(o.body);
    json_decref(o.body);
    if (s == NULL) {
        bkp_dump_failed(out, req->ep->path);
        return;
    }
    out->status = 200;
    set_body(out, s, req->csv ? "text/csv; charset=utf-8; header=present" : "application/json");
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
    } cost[] = {{"alpha/curve", "n"},
                {"profile", "xi"},
                {"bulk", "tau"},
                {"modes", "tol"},
                {"tension", "n"},
                {"scene", "times"},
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

void bkp_set_value(bkp_out *o, json_t *obj, const char *key, bk_value v)
{
    json_t *j = json_object();
    bkp_set_real(o, j, "value", v.val);
    bkp_set_real(o, j, "error", v.err);
    json_object_set_new(obj, key, j);
}

void bkp_set_value_array(bkp_out *o, json_t *obj, const char *key, const double *val,
                         const double *err, size_t n)
{
    json_t *j = json_object();
    bkp_set_array(o, j, "value", val, n);
    bkp_set_array(o, j, "error", err, n);
    json_object_set_new(obj, key, j);
}

void bkp_set_real_or_null(bkp_out *o, json_t *obj, const char *key, double v)
{
    if (v == 0.0)
        json_object_set_new(obj, key, json_null());
    else
        bkp_set_real(o, obj, key, v);
}

void bkp_set_accuracy(bkp_out *o, double tol, double error_estimate)
{
    json_t *acc = json_object();
    bkp_set_real(o, acc, "tol", tol);
    bkp_set_real(o, acc, "error_estimate", error_estimate);
    json_object_set_new(o->body, "accuracy", acc);
}
