/* SPDX-License-Identifier: GPL-3.0-or-later */
/* help.c — the parameter tables (api_private.h bkp_param) as text for
 * `buckle help ENDPOINT` and as JSON for `buckle help --json`, which
 * tests/server/contract.mjs compares with openapi.yaml: one source. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_private.h"

/* "number in (0, 1]", "whole number >= 2", "one of I, II", "list of numbers > 0" */
static void domain_text(const bkp_param *p, char *buf, size_t len)
{
    static const char *const kind[] = {"number", "whole number", "one of", "list of numbers"};
    size_t pos = (size_t)snprintf(buf, len, "%s", kind[p->kind]);
    if (p->choices) {
        for (int i = 0; p->choices[i] && pos < len; i++)
            pos += (size_t)snprintf(buf + pos, len - pos, "%s%s", i ? ", " : " ", p->choices[i]);
        return;
    }
    char lo[32], hi[32];
    bkp_format_double(lo, sizeof lo, p->lo);
    bkp_format_double(hi, sizeof hi, p->hi);
    if ((p->bounds & BKP_LO) && (p->bounds & BKP_HI))
        snprintf(buf + pos, len - pos, " in %s%s, %s%s", (p->bounds & BKP_XLO) ? "(" : "[", lo,
                 hi, (p->bounds & BKP_XHI) ? ")" : "]");
    else if (p->bounds & BKP_LO)
        snprintf(buf + pos, len - pos, " %s %s", (p->bounds & BKP_XLO) ? ">" : ">=", lo);
    else if (p->bounds & BKP_HI)
        snprintf(buf + pos, len - pos, " %s %s", (p->bounds & BKP_XHI) ? "<" : "<=", hi);
}

static int endpoint_text(FILE *f, const bkp_endpoint *ep)
{
    fprintf(f, "buckle %s -- %s\n  the body of GET %s/%s?key=value&... (openapi.yaml)\n\n",
            ep->path, ep->summary, BK_API_PREFIX, ep->path);
    fprintf(f, "Parameters (key=value; lists as a,b,c or repeated):\n");
    for (const bkp_param *p = ep->params; p->name; p++) {
        char dom[160], need[40];
        domain_text(p, dom, sizeof dom);
        if (p->required)
            snprintf(need, sizeof need, "required");
        else if (p->def)
            snprintf(need, sizeof need, "default %s", p->def);
        else
            snprintf(need, sizeof need, "optional");
        fprintf(f, "  %-9s %-15s %s\n  %9s %s\n", p->name, need, dom, "", p->desc);
    }
    fprintf(f, "\nExample:\n  buckle %s %s\n", ep->path, ep->example);
    return 0;
}

static const char scene_help[] =
    "buckle scene FILE.json -- a rod in SI units: POST " BK_API_PREFIX
    "/scene with FILE as its body\n"
    "  (FILE - reads standard input; openapi.yaml, SceneRequest)\n\n"
    "Members of the JSON body:\n"
    "  rod          required  {L: m, lp: m | kappa: J m, d: m (optional)}\n"
    "  solvent      required  {eta: Pa s, T: K, zeta_perp, zeta_hat, rho (optional)}\n"
    "  initial      required  {spectrum: thermal [lp, dims, qmin, qmax] |\n"
    "                          power, beta, Lambda [qmin, qmax] | table, q[], eps[]}\n"
    "  times        required  [s, ...], 1 to 10000, each > 0\n"
    "  observables  required  [tension_mid, tension_profile, lambda, delta_R, delta_RG,\n"
    "                          release_profile, mode_spectrum, w2, bending_energy, dissipation]\n"
    "  n            default 21     points of a profile, 2 to 100000\n"
    "  tol          default 1e-8   relative accuracy\n\n"
    "Example:\n  buckle scene docs/scene-actin.json\n";

static const char simulate_help[] =
    "buckle simulate FILE.json -- the rod's equations of motion simulated, with the theory's\n"
    "  prediction beside every scalar: POST " BK_API_PREFIX "/simulate with FILE as its body\n"
    "  (FILE - reads standard input; openapi.yaml, SimulateRequest; docs/SIMULATION.md)\n\n"
    "Members of the JSON body (reduced units, kappa = zeta_perp = 1):\n"
    "  rod          required  {L, M (default 256), ends: free | hinged, zeta (default 0.5)}\n"
    "  initial      required  {modes: flat | power | peaked, n_max, eps0 [beta, n0, w, random]\n"
    "                          | spectrum: power, beta, Lambda [qmin, qmax]\n"
    "                          | spectrum: thermal, lp [dims, qmin, qmax]\n"
    "                          | spectrum: table, q[], eps[] | contour: [...]}\n"
    "                          (a spectrum: field uniform | bending_modes, free ends)\n"
    "  times        required  [tau, ...], 1 to 1000, increasing\n"
    "  observables  required  [tension_mean, tension_mid, Phi_mid, width, delta_R, delta_RG,\n"
    "                          w2, stored, tension_profile, Phi_profile, eps_profile,\n"
    "                          mode_spectrum]\n"
    "  realisations default 1, seed default 1,\n"
    "  effects [anisotropy, two_components, longitudinal_bending],\n"
    "  tol default 1e-6, max_steps, theory default true, theory_tol default 1e-8\n\n"
    "Example:\n  buckle simulate docs/simulate-hinged.json\n";

int bk_api_help(const char *endpoint, void *file)
{
    FILE *f = file;
    if (endpoint[0] == '/')
        endpoint++;
    if (strncmp(endpoint, BK_API_VERSION "/", sizeof BK_API_VERSION) == 0)
        endpoint += sizeof BK_API_VERSION;
    if (strcmp(endpoint, "scene") == 0 || strcmp(endpoint, "simulate") == 0) {
        fputs(endpoint[1] == 'c' ? scene_help : simulate_help, f);
        return 0;
    }
    const bkp_endpoint *ep = bkp_endpoint_find(endpoint);
    return ep ? endpoint_text(f, ep) : -1;
}

void bk_api_help_list(void *file)
{
    FILE *f = file;
    for (size_t i = 0; bkp_endpoints[i]; i++)
        fprintf(f, "  %-14s %s\n", bkp_endpoints[i]->path, bkp_endpoints[i]->summary);
    fprintf(f, "  %-14s %s\n", "scene", "a rod in SI units (POST /v1/scene, a JSON body)");
    fprintf(f, "  %-14s %s\n", "simulate",
            "the equations of motion simulated, theory beside (POST /v1/simulate)");
}

/* {"alpha": [{"name", "kind", "required", "default", "minimum" | "exclusiveMinimum", ...,
 *             "enum", "description"}, ...], ...} */
char *bk_api_help_json(void)
{
    static const char *const kind[] = {"number", "integer", "string", "array"};
    json_t *all = json_object();
    for (size_t i = 0; bkp_endpoints[i]; i++) {
        json_t *arr = json_array();
        for (const bkp_param *p = bkp_endpoints[i]->params; p->name; p++) {
            json_t *j = json_object();
            json_object_set_new(j, "name", json_string(p->name));
            json_object_set_new(
                j, "type",
                json_string(p->kind == BKP_INTEGER && p->choices ? "integer" : kind[p->kind]));
            json_object_set_new(j, "required", json_boolean(p->required));
            json_object_set_new(j, "default", p->def ? json_string(p->def) : json_null());
            if (p->bounds & BKP_LO)
                json_object_set_new(j, (p->bounds & BKP_XLO) ? "exclusiveMinimum" : "minimum",
                                    json_real(p->lo));
            if (p->bounds & BKP_HI)
                json_object_set_new(j, (p->bounds & BKP_XHI) ? "exclusiveMaximum" : "maximum",
                                    json_real(p->hi));
            if (p->choices) {
                json_t *e = json_array();
                for (int k = 0; p->choices[k]; k++)
                    json_array_append_new(e, json_string(p->choices[k]));
                json_object_set_new(j, "enum", e);
            }
            json_object_set_new(j, "description", json_string(p->desc));
            json_array_append_new(arr, j);
        }
        json_object_set_new(all, bkp_endpoints[i]->path, arr);
    }
    char *s = bkp_json_dump(all);
    json_decref(all);
    return s;
}
