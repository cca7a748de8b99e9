/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api.h — the request layer shared by the CLI (buckle) and the daemon
 * (buckled): parameter parsing and validation, the normalised query (the
 * cache key), dispatch to libbuckle, and the JSON / CSV / RFC 9457 problem
 * encoders.  The body is a pure function of the normalised query, so the CLI
 * and the daemon produce byte-identical bodies for the same words.
 *
 * Use:  bk_query *q = bk_query_new();  bk_query_add(q, "beta", "2");
 *       bk_request *r;  bk_response resp;
 *       if (bk_api_prepare("alpha", q, &r, &resp) == 0) {   // parsed and valid
 *           puts(bk_request_key(r));                        // "alpha?beta=2&tol=1e-10"
 *           bk_api_execute(r, &resp);                        // computes
 *           bk_request_free(r);
 *       }
 *       ... resp.status, resp.content_type, resp.body ...
 *       bk_response_clear(&resp);  bk_query_free(q);
 */
#ifndef BUCKLE_API_H
#define BUCKLE_API_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The API version: the path prefix of every endpoint ("/v1/alpha"), and
 * meta.api of every body.  docs/API.md says what may change within it. */
#define BK_API_VERSION "v1"
#define BK_API_PREFIX "/" BK_API_VERSION

/* An ordered list of key/value pairs, as they came (order kept, duplicates
 * kept: duplicates are reported as errors by bk_api_prepare). */
typedef struct bk_query bk_query;

bk_query *bk_query_new(void);
void bk_query_free(bk_query *q);
/* Copies key and value.  Returns 0, or -1 on allocation failure. */
int bk_query_add(bk_query *q, const char *key, const char *value);
/* A CLI word "key=value".  Returns 0, -1 on allocation failure, -2 if the
 * word has no '=' or an empty key. */
int bk_query_add_word(bk_query *q, const char *word);
size_t bk_query_count(const bk_query *q);

/* A response: HTTP status, media type, body (NUL-terminated, owned). */
typedef struct bk_response {
    int status;               /* 200, 400, 404, 422, 503 ...                 */
    const char *content_type; /* static string                               */
    char *body;               /* malloc'd, NUL-terminated                     */
    size_t body_len;
    double compute_seconds;   /* time spent in libbuckle                     */
    const char *problem_type; /* for errors: the problem slug, else NULL      */
} bk_response;

void bk_response_clear(bk_response *r);

/* Fill *r with an RFC 9457 problem (application/problem+json).  slug names
 * the problem type (e.g. "not-found"), param may be NULL. */
void bk_response_problem(bk_response *r, int status, const char *slug, const char *title,
                         const char *param, const char *detail);

/* A parsed and validated request. */
typedef struct bk_request bk_request;

/* Parse q for endpoint (path without leading '/', e.g. "alpha/curve").
 * Returns 0 and sets *req on success; otherwise -1, *req = NULL, and *err
 * holds the problem response (400 malformed/missing/unknown parameter,
 * 404 unknown endpoint, 503 out of memory). */
int bk_api_prepare(const char *endpoint, const bk_query *q, bk_request **req, bk_response *err);

/* The normalised query: "endpoint?k=v&k=v" with keys sorted, numbers in
 * round-trip form and defaults filled in.  Owned by req. */
const char *bk_request_key(const bk_request *req);
const char *bk_request_endpoint(const bk_request *req);

/* Compute the response (200 with JSON or CSV, or a 422 problem). */
void bk_api_execute(const bk_request *req, bk_response *out);
void bk_request_free(bk_request *req);

/* prepare + execute. */
void bk_api_handle(const char *endpoint, const bk_query *q, bk_response *out);

/* A JSON request body for endpoint ("scene": the POST /scene of the daemon
 * and `buckle scene FILE.json`).  400 for malformed JSON or unknown and
 * invalid members, 404 for other endpoints, 422 when nothing can be solved,
 * 503 out of memory; the body is a pure function of the request body. */
void bk_api_handle_json(const char *endpoint, const char *body, size_t len, bk_response *out);

/* Options of a JSON request that runs long (POST /simulate): budget_s is
 * the compute deadline a request's estimated cost is held against before
 * it starts (0: none, as in the CLI); progress (may be NULL) is called with
 * the fraction done, 0 .. 1, from the computing thread. */
typedef struct bk_api_options {
    double budget_s;
    void (*progress)(void *ctx, double fraction);
    void *progress_ctx;
} bk_api_options;

/* bk_api_handle_json with options (opt may be NULL: no budget, no progress). */
void bk_api_handle_json_ex(const char *endpoint, const char *body, size_t len,
                           const bk_api_options *opt, bk_response *out);

/* Help generated from the endpoint table (src/api/help.c), the one source
 * of the parameters' names, defaults and domains: bk_api_help writes the
 * text of `buckle help ENDPOINT` (also "scene", "/v1/alpha") to file (a
 * FILE *) and returns 0, or -1 for an unknown endpoint; bk_api_help_list
 * the endpoints with one line each; bk_api_help_json every table as JSON
 * (malloc'd; NULL on allocation failure). */
int bk_api_help(const char *endpoint, void *file);
void bk_api_help_list(void *file);
char *bk_api_help_json(void);

/* Endpoint names, NULL-terminated (for help texts and the daemon's router). */
const char *const *bk_api_endpoints(void);

/* The problem class of an HTTP status for the CLI: 2 for 4xx other than
 * 422, 3 for 422, 4 for 5xx, 0 for 2xx. */
int bk_api_exit_code(int status);

#ifdef __cplusplus
}
#endif
#endif
