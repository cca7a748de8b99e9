/* SPDX-License-Identifier: GPL-3.0-or-later */
/* api_private.h — what an endpoint module sees: argument getters that
 * validate, record the normalised form, and fail with a problem; and the
 * output object it fills. */
#ifndef BUCKLE_API_PRIVATE_H
#define BUCKLE_API_PRIVATE_H

#include <stddef.h>

#include <jansson.h>

#include "api.h"
#include "buckle/status.h"

#define BKP_MAX_LIST 10000  /* values in a comma-separated list          */
#define BKP_MAX_GRID 100000 /* points in a generated grid                */
#define BKP_DEFAULT_TOL 1e-10

typedef struct bkp_args bkp_args;

/* Getters.  `def` is used when the key is absent; a required key has no
 * default (use the _req variants).  On a bad value they record a 400 problem
 * naming the key and return -1; then the endpoint's parse returns -1. */
int bkp_arg_double(bkp_args *a, const char *key, double def, double *out);
int bkp_arg_double_req(bkp_args *a, const char *key, double *out);
/* Integer in [lo, hi]; the wire value may be written "1e3" if it is whole. */
int bkp_arg_long(bkp_args *a, const char *key, long def, long lo, long hi, long *out);
/* One of choices[] (NULL-terminated); *out is its index. */
int bkp_arg_enum(bkp_args *a, const char *key, const char *const *choices, int def, int *out);
/* Comma-separated doubles, 1..BKP_MAX_LIST of them.  *out is owned by the
 * request (freed with it).  Returns 0 if present, 1 if absent, -1 on error. */
int bkp_arg_list(bkp_args *a, const char *key, double **out, size_t *n);
int bkp_arg_present(const bkp_args *a, const char *key);
/* Tolerance: in [BK_TOL_MIN, BK_TOL_MAX], default BKP_DEFAULT_TOL. */
int bkp_arg_tol(bkp_args *a, double *out);
/* Record a 400 problem about key (for cross-parameter checks). */
int bkp_arg_fail(bkp_args *a, const char *key, const char *fmt, ...) BK_PRINTF(3, 4);
/* Memory owned by the request. */
void *bkp_args_alloc(bkp_args *a, size_t size);

/* The output of a compute: a JSON object, or a problem. */
typedef struct bkp_out {
    json_t *body;             /* object being filled                     */
    int status;               /* 200 unless a problem was set            */
    const char *slug, *title; /* problem                                  */
    char param[BK_ERROR_PARAM_LEN];
    char detail[BK_ERROR_MSG_LEN + 64];
    double compute_seconds; /* added to by bkp_timer_* around library calls */
} bkp_out;

/* Map a libbuckle failure to a problem (400 for BK_EINVAL, 422 for the
 * domain, solution and tolerance classes, 503 for BK_ENOMEM). */
int bkp_out_fail(bkp_out *o, enum bk_status st, const bk_error *err);
/* BK_ECANCELED (the daemon's compute deadline) on the wire: 422
 * deadline-exceeded, this detail, and as param the one bkp_cost_param names
 * unless the solver named one. */
#define BKP_DEADLINE_DETAIL                                                                      \
    "the computation was stopped at the compute deadline; ask less work (fewer or "              \
    "shorter lists, a smaller n, a looser tol) or run it with the CLI, which has no deadline"
const char *bkp_cost_param(const char *endpoint);
/* The problem type of a failed status ("outside-domain", ...). */
const char *bkp_status_slug(enum bk_status st);

/* JSON helpers; a non-finite number turns the output into a 422 problem
 * (libbuckle promises never to produce one: this is a guard, not a path). */
void bkp_set_real(bkp_out *o, json_t *obj, const char *key, double v);
void bkp_set_int(bkp_out *o, json_t *obj, const char *key, long long v);
void bkp_set_str(bkp_out *o, json_t *obj, const char *key, const char *s);
void bkp_set_array(bkp_out *o, json_t *obj, const char *key, const double *v, size_t n);
void bkp_set_accuracy(bkp_out *o, double tol, double error_estimate);
/* The one shape of a number with its error estimate (docs/API.md "Names"):
 * {"value": v, "error": e}, for arrays {"value": [...], "error": [...]}. */
void bkp_set_value(bkp_out *o, json_t *obj, const char *key, bk_value v);
void bkp_set_value_array(bkp_out *o, json_t *obj, const char *key, const double *val,
                         const double *err, size_t n);
/* null where the library's 0 means "none" (a cutoff that is not there). */
void bkp_set_real_or_null(bkp_out *o, json_t *obj, const char *key, double v);

/* The wire form of a body: json_dumps (compact, 17 significant digits) plus
 * a trailing newline.  malloc'd; NULL on allocation failure or when the
 * calling thread's interrupt hook (polled every 4096 values) stops it;
 * then bkp_dump_failed(out, endpoint) answers 422 deadline-exceeded
 * (param: bkp_cost_param(endpoint)) or 503. */
char *bkp_json_dump(json_t *j);
void bkp_dump_failed(bk_response *out, const char *endpoint);

/* Monotonic clock, seconds. */
double bkp_now(void);

/* A CSV column: the member of the JSON body, and its meaning with unit
 * (written as a '#' comment line above the header row). */
typedef struct bkp_column {
    const char *name, *desc;
} bkp_column;
/* A static table of columns {name, desc}, ..., ended by {NULL, NULL}. */
#define BKP_COLUMNS(table, ...) static const bkp_column table[] = {__VA_ARGS__, {NULL, NULL}}

/* The "meta" member of every body (software, version, API, request). */
json_t *bkp_meta(const char *request);
#define BKP_REQUEST_LEN 4096 /* longer requests are cut in meta.request */
/* Shortest round-trip spelling of a double ("1e-12", "0.1"); _real marks
 * a whole number as a JSON real ("1.0"). */
void bkp_format_double(char *buf, size_t len, double v);
void bkp_format_real(char *buf, size_t len, double v);

/* A query parameter as openapi.yaml declares it: the one table that the
 * CLI's help prints, unknown names are checked against (with the nearest
 * one suggested), and bounds are enforced from (a value outside them is a
 * 400 naming the parameter).  tests/server/contract.mjs checks every
 * table against openapi.yaml. */
enum bkp_kind { BKP_NUMBER, BKP_INTEGER, BKP_ENUM, BKP_LIST };
#define BKP_LO 1u  /* lo is a lower bound          */
#define BKP_XLO 2u /* ... exclusive                */
#define BKP_HI 4u  /* hi is an upper bound         */
#define BKP_XHI 8u /* ... exclusive                */
typedef struct bkp_param {
    const char *name;
    enum bkp_kind kind;
    int required;    /* 1: always; 0: optional, or needed by another's value */
    const char *def; /* the default as written on the wire; NULL: none */
    unsigned bounds; /* BKP_LO ...; of each item for a list */
    double lo, hi;
    const char *const *choices; /* BKP_ENUM, NULL-terminated */
    const char *desc;           /* meaning, unit, when it applies */
} bkp_param;

/* shared rows */
#define BKP_P_TOL                                                                                \
    {                                                                                            \
        "tol", BKP_NUMBER, 0, "1e-10", BKP_LO | BKP_HI, 1e-15, 0.1, NULL,                        \
            "requested accuracy (relative, or absolute for the profiles psi and chi)"            \
    }
extern const char *const bkp_formats_json[], *const bkp_formats_array[];
#define BKP_P_FORMAT_JSON                                                                        \
    {                                                                                            \
        "format", BKP_ENUM, 0, "json", 0, 0, 0, bkp_formats_json, "json only (no arrays here)"   \
    }
#define BKP_P_FORMAT_ARRAY                                                                       \
    {                                                                                            \
        "format", BKP_ENUM, 0, "json", 0, 0, 0, bkp_formats_array,                               \
            "json, or csv (docs/API.md \"CSV\")"                                                 \
    }
#define BKP_P_END                                                                                \
    {                                                                                            \
        NULL, BKP_NUMBER, 0, NULL, 0, 0, 0, NULL, NULL                                           \
    }
/* The last rows of most tables with CSV output: tol, format, the end. */
#define BKP_P_TOL_CSV_END BKP_P_TOL, BKP_P_FORMAT_ARRAY, BKP_P_END

typedef struct bkp_endpoint {
    const char *path;
    size_t params_size;
    int (*parse)(bkp_args *a, void *params);
    /* returns 0; problems go into o */
    void (*compute)(const void *params, bkp_out *o);
    /* array members written as CSV columns when format=csv (NULL: no CSV) */
    const bkp_column *csv_columns;
    /* pairs {library name, wire name, ..., NULL}: the param of a problem
     * from libbuckle, renamed to what the request calls it ("N" -> "n_max") */
    const char *const *wire_names;
    const bkp_param *params; /* every query parameter, BKP_P_END last */
    const char *summary;     /* one line for the CLI's help */
    const char *example;     /* CLI words of a typical request */
} bkp_endpoint;
/* An endpoint at path and the members it has by name: its parsed parameters
 * (the struct x_params), x_parse, x_compute and the parameter table
 * x_params_t. */
#define BKP_ENDPOINT_CODE(path_, x)                                                              \
    .path = path_, .params_size = sizeof(x##_params), .parse = x##_parse,                        \
    .compute = x##_compute, .params = x##_params_t
/* ... and its CSV columns x_cols. */
#define BKP_ENDPOINT_CSV(path_, x) BKP_ENDPOINT_CODE(path_, x), .csv_columns = x##_cols

/* A refused POST body (api_scene.c, api_simulate.c): the member it names
 * and why.  bkp_refuse sets param to path.name (name alone for path "") and
 * the detail printf-style, and returns -1. */
typedef struct bkp_refusal {
    char param[BK_ERROR_PARAM_LEN];
    char detail[BK_ERROR_MSG_LEN + 64];
} bkp_refusal;
int bkp_refuse(bkp_refusal *r, const char *path, const char *name, const char *fmt, ...)
    BK_PRINTF(4, 5);

/* POST /scene with options (api_scene.c; bk_api_handle_json_ex dispatches). */
void bkp_scene_json(const char *body, size_t len, const bk_api_options *opt, bk_response *out);
/* A POST body parsed as JSON (duplicate members refused), or NULL with a 400
 * malformed-body problem in out naming the line and column. */
json_t *bkp_json_body(const char *body, size_t len, bk_response *out);

/* The wire's name of a library parameter lib in pairs {library name, wire
 * name, ..., NULL} (an endpoint's wire_names, a body's members), or lib
 * itself if the pairs do not rename it (args.c; NULL-safe). */
const char *bkp_wire_name(const char *const *pairs, const char *lib);

/* The row of name in a parameter table, or NULL (args.c). */
const bkp_param *bkp_param_find(const bkp_param *t, const char *name);

/* The endpoint table, NULL-terminated (api.c). */
extern const bkp_endpoint *const bkp_endpoints[];
const bkp_endpoint *bkp_endpoint_find(const char *path);

/* Endpoint tables, one per module (api_<module>.c). */
extern const bkp_endpoint bkp_ep_alpha, bkp_ep_alpha_curve, bkp_ep_exponents;
extern const bkp_endpoint bkp_ep_profile, bkp_ep_amplification;
extern const bkp_endpoint bkp_ep_bulk, bkp_ep_modes;
extern const bkp_endpoint bkp_ep_tension;

#endif
