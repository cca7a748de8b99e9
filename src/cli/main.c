/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle — command-line front end.
 *
 *   buckle ENDPOINT key=value ...
 *
 * prints exactly the body that the daemon returns for
 * GET /ENDPOINT?key=value&... (same parser, same encoder: src/api).
 * Exit status: 0 success; 2 malformed, missing or unknown parameter, or
 * unknown endpoint (the HTTP 400/404 class); 3 valid request outside the
 * solvable domain (422); 4 out of memory (503).  On an error the RFC 9457
 * problem object goes to stdout (to stderr for format=csv, so that stdout
 * holds CSV or nothing) and a one-line message to stderr.
 *
 *   buckle --help | help [ENDPOINT | --json] | ENDPOINT --help
 *
 * prints the endpoints, or one endpoint's parameters with defaults,
 * domains and an example, from the table the daemon uses (src/api/help.c);
 * --json the tables, which tests/server/contract.mjs checks against
 * openapi.yaml.
 *
 *   buckle scene FILE.json      (FILE "-": standard input)
 *   buckle simulate FILE.json
 *
 * print the body of POST /scene (POST /simulate) with that file as its JSON
 * body; simulate shows a progress bar on stderr when stderr is a terminal. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "api.h"
#include "buckle/buckle.h"

static void usage(FILE *f)
{
    fprintf(
        f, "usage: buckle ENDPOINT [key=value ...]   the body of GET /v1/ENDPOINT?key=value&...\n"
           "       buckle scene FILE.json            POST /v1/scene (FILE - reads stdin)\n"
           "       buckle simulate FILE.json         POST /v1/simulate\n"
           "       buckle help ENDPOINT | buckle ENDPOINT --help   its parameters\n"
           "       buckle --help | --version\n\n"
           "Endpoints:\n");
    bk_api_help_list(f);
    fprintf(f, "\nExamples:\n"
               "  buckle alpha beta=2\n"
               "  buckle profile type=II beta=2 xi=0.5,1,2\n"
               "  buckle profile type=I beta=0 alpha_inf=1 xi_max=5 n=11 format=csv\n"
               "  buckle tension spectrum=thermal lp=1 L=10 tau=1 n=5\n"
               "  buckle scene docs/scene-actin.json\n"
               "  buckle simulate docs/simulate-hinged.json\n"
               "Bodies: openapi.yaml; names, lists, numbers, CSV: docs/API.md.\n"
               "Exit status: 0 ok, 2 bad request, 3 valid but not solvable (see the problem's\n"
               "detail), 4 out of memory.  Errors: the problem on stdout (JSON) or, for\n"
               "format=csv, on stderr only; a one-line message on stderr.\n");
}

/* `buckle help [ENDPOINT | --json]`, `buckle ENDPOINT --help` */
static int help(const char *endpoint)
{
    if (endpoint == NULL) {
        usage(stdout);
        return 0;
    }
    if (strcmp(endpoint, "--json") == 0) {
        char *s = bk_api_help_json();
        if (s == NULL)
            return 4;
        fputs(s, stdout);
        free(s);
        return 0;
    }
    if (bk_api_help(endpoint, stdout) == 0)
        return 0;
    fprintf(stderr, "buckle: no endpoint %s; `buckle --help` lists them\n", endpoint);
    return 2;
}

/* Largest scene file read: the daemon's default body cap (--max-body-kb
 * 1024) times 16; a longer input (e.g. /dev/zero) is refused, not read to
 * the end of memory. */
#define CLI_MAX_INPUT ((size_t)16 << 20)

/* The whole file (or stdin for "-"), NUL-terminated; NULL if unreadable,
 * and NULL with *too_long set past CLI_MAX_INPUT bytes. */
static char *slurp(const char *path, size_t *len, int *too_long, int *err)
{
    *too_long = 0;
    *err = 0;
    FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    if (f == NULL) {
        *err = errno;
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t r = fread(buf + n, 1, cap - n - 1, f);
        n += r;
        if (n + 1 < cap)
            break;
        if (cap > CLI_MAX_INPUT) {
            *too_long = 1;
            free(buf);
            buf = NULL;
            break;
        }
        char *nb = realloc(buf, cap * 2);
        if (nb == NULL) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    if (buf && ferror(f)) {
        *err = errno ? errno : EIO;
        free(buf);
        buf = NULL;
    } else if (buf == NULL && !*too_long) {
        *err = ENOMEM;
    }
    if (f != stdin)
        fclose(f);
    if (buf) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}

/* The body on stdout; on an error also a one-line message on stderr, and
 * for format=csv the problem on stderr instead of stdout (so that a CSV
 * file written with > holds CSV or nothing). */
static int finish(bk_response *resp, int csv)
{
    int code = bk_api_exit_code(resp->status);
    fwrite(resp->body, 1, resp->body_len, code != 0 && csv ? stderr : stdout);
    if (code != 0) {
        json_t *j = json_loads(resp->body, 0, NULL);
        const char *detail = json_string_value(json_object_get(j, "detail"));
        const char *param = json_string_value(json_object_get(j, "param"));
        fprintf(stderr, "buckle: %d %s%s%s\n", resp->status, param ? param : "",
                param ? ": " : "", detail ? detail : "error");
        json_decref(j);
    }
    bk_response_clear(resp);
    return code;
}

/* The progress bar of `buckle simulate` on a terminal: redrawn when the
 * shown percentage changes, erased at the end. */
typedef struct {
    int shown;
} bar_state;

static void bar(void *ctx, double fraction)
{
    bar_state *b = ctx;
    int pct = (int)(100.0 * (fraction < 0 ? 0 : fraction > 1 ? 1 : fraction));
    if (pct == b->shown)
        return;
    b->shown = pct;
    char line[48];
    memset(line, ' ', 40);
    memset(line, '#', (size_t)(pct * 40 / 100));
    line[40] = '\0';
    fprintf(stderr, "\rsimulating [%s] %3d%%", line, pct);
    fflush(stderr);
}

static int run_scene(int argc, char **argv)
{
    bk_response resp;
    memset(&resp, 0, sizeof resp);
    if (argc != 3) {
        char detail[120];
        snprintf(detail, sizeof detail,
                 "usage: buckle %s FILE.json (FILE - reads standard input)", argv[1]);
        bk_response_problem(&resp, 400, "invalid-parameter", "Invalid parameter", NULL, detail);
        return finish(&resp, 0);
    }
    size_t len = 0;
    int too_long = 0, err = 0;
    char *body = slurp(argv[2], &len, &too_long, &err);
    if (body == NULL) {
        char detail[300];
        if (too_long)
            snprintf(detail, sizeof detail, "%.200s is longer than %zu bytes", argv[2],
                     CLI_MAX_INPUT);
        else
            snprintf(detail, sizeof detail, "cannot read %.200s: %s", argv[2], strerror(err));
        bk_response_problem(&resp, too_long ? 413 : 400,
                            too_long ? "payload-too-large" : "invalid-parameter",
                            too_long ? "Content too large" : "Invalid parameter", NULL, detail);
        return finish(&resp, 0);
    }
    bar_state b = {-1};
    bk_api_options opt = {0.0, isatty(2) ? bar : NULL, &b};
    bk_api_handle_json_ex(argv[1], body, len, &opt, &resp);
    if (b.shown >= 0)
        fprintf(stderr, "\r%60s\r", "");
    free(body);
    return finish(&resp, 0);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)
        return help(NULL);
    if (strcmp(argv[1], "help") == 0)
        return help(argc > 2 ? argv[2] : NULL);
    if (strcmp(argv[1], "--version") == 0) {
        printf("buckle %s (API %s)\n", BK_VERSION, BK_API_VERSION);
        return 0;
    }
    for (int i = 2; i < argc; i++)
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0)
            return help(argv[1]);
    bk_library_init();
    json_object_seed(0); /* random; output order is insertion order anyway */
    if (strcmp(argv[1], "scene") == 0 || strcmp(argv[1], "simulate") == 0)
        return run_scene(argc, argv);
    /* "alpha", "/alpha" and "/v1/alpha" (a path copied from a URL) */
    const char *endpoint = argv[1];
    if (endpoint[0] == '/')
        endpoint++;
    if (strncmp(endpoint, BK_API_VERSION "/", sizeof BK_API_VERSION) == 0)
        endpoint += sizeof BK_API_VERSION;
    bk_query *q = bk_query_new();
    bk_response resp;
    memset(&resp, 0, sizeof resp);
    if (q == NULL) {
        fprintf(stderr, "buckle: out of memory\n");
        return 4;
    }
    int csv = 0;
    for (int i = 2; i < argc; i++) {
        csv |= strcmp(argv[i], "format=csv") == 0;
        int r = bk_query_add_word(q, argv[i]);
        if (r == -2) {
            char detail[200];
            snprintf(detail, sizeof detail, "expected key=value, got \"%.80s\"", argv[i]);
            bk_response_problem(&resp, 400, "invalid-parameter", "Invalid parameter", NULL,
                                detail);
            break;
        }
        if (r != 0) {
            bk_response_problem(&resp, 503, "overloaded", "Out of memory", NULL, "out of memory");
            break;
        }
    }
    if (resp.body == NULL)
        bk_api_handle(endpoint, q, &resp);
    bk_query_free(q);
    return finish(&resp, csv);
}
