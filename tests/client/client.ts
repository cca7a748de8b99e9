// SPDX-License-Identifier: GPL-3.0-or-later
// client.ts — a client generated from openapi.yaml (openapi-typescript into
// api.d.ts, openapi-fetch), compiled with `tsc --strict`, calling every
// endpoint of the spec against a buckled on 127.0.0.1 (run.sh starts it).
// The accesses below are typed: a renamed member fails the compile.
import createClient from "openapi-fetch";
import type { paths, components } from "./api.js";
import { readFileSync } from "node:fs";
import { isDeepStrictEqual } from "node:util";

const [base, docs] = process.argv.slice(2);
// JSON bodies (and problem+json): the CSV of the same operations is another client
const client = createClient<paths, `${string}/${string}json`>({ baseUrl: base });
const csvClient = createClient<paths, "text/csv">({ baseUrl: base });
let passed = 0, failed = 0;
function ok(cond: boolean, msg: string): void {
  if (cond) passed++;
  else { failed++; console.log("FAIL: " + msg); }
}
const json = (f: string): unknown => JSON.parse(readFileSync(docs + "/" + f, "utf8"));

const alpha = await client.GET("/v1/alpha", { params: { query: { beta: 2 } } });
ok(alpha.response.status === 200 && alpha.data !== undefined && alpha.data.regime === "II" &&
   alpha.data.meta.api === "v1" && alpha.data.accuracy.error_estimate < 1e-9, "/v1/alpha");

const curve = await client.GET("/v1/alpha/curve", { params: { query: { beta_min: 1.1, beta_max: 2.9, n: 5 } } });
ok(curve.data !== undefined && curve.data.alpha.length === 5, "/v1/alpha/curve");

const ex = await client.GET("/v1/exponents", { params: { query: { beta: 0.5 } } });
ok(ex.data !== undefined && ex.data.regime === "I", "/v1/exponents");

// a list parameter: openapi-fetch sends xi=0.5&xi=1&xi=2 (explode: true)
const prof = await client.GET("/v1/profile", { params: { query: { type: "II", beta: 2, xi: [0.5, 1, 2] } } });
const p = prof.data;
ok(p !== undefined && p.type === "II" && p.xi.length === 3 && p.meta.request !== null &&
   p.meta.request.includes("xi=0.5,1,2"), `/v1/profile with xi as an array (${p && p.meta.request})`);
if (p !== undefined && p.type === "II") ok(p.sqrt_alpha_chi.length === 3, "/v1/profile: the type II branch by its discriminator");

const amp = await client.GET("/v1/amplification", { params: { query: { alpha: 0.5, u_max: 1.5, n: 4 } } });
ok(amp.data !== undefined && amp.data.A.length === 4, "/v1/amplification");

const bulk = await client.GET("/v1/bulk", { params: { query: { spectrum: "flat", n_max: 1e20, tau: [1e-12, 1e-6, 1] } } });
ok(bulk.data !== undefined && bulk.data.tension.length === 3 && bulk.data.spectrum.n_max === 1e20, "/v1/bulk (tau as an array)");

const modes = await client.GET("/v1/modes", { params: { query: { spectrum: "flat", n_max: 100, tau: 1e-3 } } });
ok(modes.data !== undefined && modes.data.mode_number.length === modes.data.eps.length, "/v1/modes");

const ten = await client.GET("/v1/tension", { params: { query: { spectrum: "thermal", lp: 1, L: 10, tau: 1, n: 5 } } });
const t = ten.data;
ok(t !== undefined && t.tension.value.length === 5 && t.tension.error.length === 5 &&
   t.lambda.value > 0 && (t.tau_f === null || t.tau_f.value > 0), "/v1/tension: {value, error} pairs");

const csv = await csvClient.GET("/v1/tension", { params: { query: { spectrum: "thermal", lp: 1, L: 10, tau: 1, n: 5, format: "csv" } },
                                              parseAs: "text" });
ok(typeof csv.data === "string" && csv.data.startsWith("# buckle ") &&
   csv.response.headers.get("content-disposition") === 'attachment; filename="buckle-tension.csv"', "/v1/tension as CSV");

const scBody: components["schemas"]["SceneRequest"] = {
  rod: { L: 10e-6, lp: 17e-6, d: 7e-9 }, solvent: { eta: 1.0e-3, T: 293.15 }, initial: { spectrum: "thermal" },
  times: [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 1, 10], observables: ["tension_mid", "lambda", "delta_R", "delta_RG"], tol: 1e-6 };
ok(isDeepStrictEqual(scBody, json("scene-actin.json")), "docs/scene-actin.json is the typed request");
const sc = await client.POST("/v1/scene", { body: scBody });
ok(sc.data !== undefined && sc.data.spectrum.kind === "thermal" && sc.data.times.length > 0, `POST /v1/scene (${sc.response.status} ${sc.error && sc.error.type})`);

// the request typed by the spec (a renamed member fails the compile), and the
// very body of docs/simulate-hinged.json
const simBody: components["schemas"]["SimulateRequest"] = {
  rod: { L: 1, M: 128, ends: "hinged" }, initial: { modes: "flat", n_max: 8, eps0: 1e-8 },
  times: [1e-4, 1e-2], observables: ["tension_mean", "Phi_mid"], tol: 1e-7 };
ok(isDeepStrictEqual(simBody, json("simulate-hinged.json")), "docs/simulate-hinged.json is the typed request");
const sim = await client.POST("/v1/simulate", { body: simBody });
const st = sim.data && sim.data.times[1];
ok(sim.data !== undefined && sim.data.times.length === 2 && sim.data.meta.request === "POST /v1/simulate" &&
   st !== undefined && st.tension_mean !== undefined && st.Phi_mid !== undefined && st.tension_mid === undefined &&
   st.tension_mean.theory !== null && Math.abs(st.tension_mean.value / st.tension_mean.theory.value - 1) < 1e-3,
   `POST /v1/simulate: tension_mean and Phi_mid, typed, against the theory (${sim.response.status} ${sim.error && sim.error.type}: ${sim.error && sim.error.detail})`);

// the service resources: /healthz typed, the text ones as text
const hz = await client.GET("/healthz");
ok(hz.data !== undefined && hz.data.status === "ok" && (hz.data.meta === undefined || hz.data.meta.api === "v1"), "/healthz");
for (const t of ["/openapi.yaml", "/metrics"] as const) {
  const r = await csvClient.GET(t, { parseAs: "text" });
  ok(r.response.status === 200 && typeof r.data === "string" && r.data.length > 0, t);
}

// a problem is typed too
const bad = await client.GET("/v1/alpha", { params: { query: { beta: 1 } } });
ok(bad.response.status === 422 && bad.error !== undefined && bad.error.param === "beta", "/v1/alpha?beta=1: a typed 422");

console.log(`client: ${passed} passed, ${failed} failed`);
process.exit(failed || passed < 18 ? 1 : 0);
