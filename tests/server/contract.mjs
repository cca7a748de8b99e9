// SPDX-License-Identifier: GPL-3.0-or-later
// contract.mjs — the API contract v1 (issue 13), checked against openapi.yaml:
//
//   node contract.mjs OPENAPI_YAML BUCKLED BUCKLE API_MD
//
//  1. vocabulary: no two members of one object (nor two parameters of one
//     operation) differ only by case; every member and parameter has a
//     description; every name of the naming table of docs/API.md exists;
//  2. the spec compiles under Ajv's strict mode (OpenAPI's own keywords
//     declared), and unions carry a discriminator;
//  3. the CLI's parameter tables (`buckle help --json`, the tables the
//     daemon parses with) agree with openapi.yaml: names, required,
//     defaults, bounds, enums, lists as exploded arrays;
//  4. against a daemon on 127.0.0.1 (port 0): every error row of issue 13
//     (status, problem type, param), lists both ways, the version header.
// Exit status 0 when every check passed; the count of each is printed.
import { readFileSync, writeFileSync, mkdtempSync } from "node:fs";
import { spawn, execFileSync, spawnSync } from "node:child_process";
import { join } from "node:path";
import { tmpdir } from "node:os";
import YAML from "yaml";
import Ajv2020 from "ajv/dist/2020.js";

const [, , specPath, buckled, buckle, apiMd] = process.argv;
if (!apiMd) {
  console.error("usage: node contract.mjs OPENAPI_YAML BUCKLED BUCKLE API_MD");
  process.exit(2);
}
const spec = YAML.parse(readFileSync(specPath, "utf8"));
let passed = 0, failed = 0;
const ok = (cond, msg) => { if (cond) passed++; else { failed++; console.log("FAIL: " + msg); } };
const deref = (s) => { while (s && s.$ref) s = s.$ref.slice(2).split("/").reduce((o, k) => o[k.replace(/~1/g, "/")], spec); return s; };

// ---- 1. vocabulary -------------------------------------------------------
const objects = [];  // [where, schema] of every schema with properties
function walk(where, s) {
  if (!s || typeof s !== "object") return;
  if (Array.isArray(s)) { s.forEach((x, i) => walk(where + "/" + i, x)); return; }
  if (s.properties && typeof s.properties === "object" && !/\/(if|not)$/.test(where)) objects.push([where, s]);
  for (const [k, v] of Object.entries(s)) if (k !== "example" && k !== "examples") walk(where + "/" + k, v);
}
walk("#/components/schemas", spec.components.schemas);
walk("#/paths", spec.paths);
let described = 0, members = 0;
// no exceptions: every object of every request and response body
let clashFree = 0;
for (const [where, s] of objects) {
  const names = Object.keys(s.properties);
  const lower = new Map();
  for (const n of names) {
    const l = n.toLowerCase();
    ok(!lower.has(l), `${where}: ${n} and ${lower.get(l)} differ only by case`);
    lower.set(l, n);
    const p = s.properties[n];
    members++;
    const d = p.description || (p.$ref && deref(p).description) || (p.const !== undefined && deref(p).description);
    if (d) described++;
    else ok(false, `${where}/properties/${n} has no description`);
  }
  if (new Set(names.map((n) => n.toLowerCase())).size === names.length) clashFree++;
}
ok(clashFree === objects.length, `no case-only clashes: ${clashFree} of ${objects.length} objects`);
// the members a request's enum turns into (observables of /simulate, /scene):
// their values must not clash by case either
for (const [where, s] of objects)
  for (const [n, p] of Object.entries(s.properties)) {
    const en = p.items && deref(p.items).enum;
    if (!en) continue;
    const l = en.map((x) => String(x).toLowerCase());
    ok(new Set(l).size === l.length, `${where}/${n}: enum values ${en} differ only by case`);
  }
ok(objects.length > 40 && described === members, `vocabulary: ${described} of ${members} members of ${objects.length} objects described`);
for (const [path, item] of Object.entries(spec.paths)) {
  for (const op of Object.values(item)) {
    const ps = (op.parameters || []).map(deref);
    const seen = new Map();
    for (const p of ps) {
      ok(!seen.has(p.name.toLowerCase()), `${path}: parameters ${p.name} and ${seen.get(p.name.toLowerCase())} differ only by case`);
      seen.set(p.name.toLowerCase(), p.name);
      ok(!!p.description, `${path}: parameter ${p.name} has no description`);
    }
  }
}
// the naming table of docs/API.md: every name in its first column is in the spec
const specNames = new Set();
for (const [, s] of objects) for (const n of Object.keys(s.properties)) specNames.add(n);
for (const item of Object.values(spec.paths)) for (const op of Object.values(item))
  for (const p of (op.parameters || []).map(deref)) specNames.add(p.name);
const md = readFileSync(apiMd, "utf8");
const table = md.slice(md.indexOf("## Names"), md.indexOf("\n## ", md.indexOf("## Names") + 5));
let tnames = 0;
for (const line of table.split("\n").filter((l) => /^\| `/.test(l))) {
  for (const m of line.split("|")[1].matchAll(/`([A-Za-z_0-9.]+)`/g)) {
    const n = m[1].split(".").pop();
    tnames++;
    ok(specNames.has(n), `docs/API.md names ${n}, which openapi.yaml does not have`);
  }
}
ok(tnames >= 25, `the naming table has ${tnames} names`);

// ---- 2. Ajv strict, discriminators ------------------------------------------
// strict, but strictRequired off: `then: {required: [tau_f_detail]}` names a member
// declared beside the if (the valid if/then idiom), which that rule refuses
const ajv = new Ajv2020({ strict: true, strictRequired: false, allErrors: true, discriminator: true, allowUnionTypes: true });
for (const k of ["openapi", "info", "servers", "security", "tags", "paths", "components", "x-columns", "example"])
  ajv.addKeyword(k);
let strictOk = true;
try {
  // Ajv's discriminator does not take OpenAPI's `mapping` (each branch's const
  // says the same): compile a copy without it
  const copy = JSON.parse(JSON.stringify(spec));
  for (const sch of Object.values(copy.components.schemas)) if (sch.discriminator) delete sch.discriminator.mapping;
  ajv.addSchema({ ...copy, $id: "openapi" });
  for (const name of Object.keys(spec.components.schemas)) ajv.getSchema("openapi#/components/schemas/" + name);
} catch (e) { strictOk = false; console.log("FAIL: Ajv strict: " + e.message); }
ok(strictOk, "every schema of openapi.yaml compiles under Ajv strict mode (discriminator on)");
for (const name of ["Profile", "TensionSpectrum", "SceneSpectrum"])
  ok(spec.components.schemas[name].discriminator, `${name}: a union with a discriminator`);
const csvs = Object.entries(spec.components.schemas).filter(([n]) => n.endsWith("Csv"));
ok(csvs.length >= 6 && csvs.every(([, s]) => s.type === "string" && Array.isArray(s["x-columns"])),
   `${csvs.length} CSV 200s have their own schemas with x-columns`);

// ---- 3. the CLI's tables against openapi.yaml ------------------------------
const tables = JSON.parse(execFileSync(buckle, ["help", "--json"], { encoding: "utf8" }));
const num = (x) => (x === undefined ? undefined : Number(x));
for (const [ep, rows] of Object.entries(tables)) {
  const op = spec.paths["/v1/" + ep] && spec.paths["/v1/" + ep].get;
  ok(!!op, `buckle help: /v1/${ep} is in openapi.yaml`);
  if (!op) continue;
  const ps = new Map(op.parameters.map(deref).map((p) => [p.name, p]));
  ok(rows.length === ps.size && rows.every((r) => ps.has(r.name)),
     `/v1/${ep}: the CLI's parameters ${rows.map((r) => r.name)} are the spec's ${[...ps.keys()]}`);
  for (const r of rows) {
    const p = ps.get(r.name);
    if (!p) continue;
    const s = p.schema, it = s.type === "array" ? s.items : s;
    const where = `/v1/${ep} ${r.name}`;
    ok((p.required || false) === r.required, `${where}: required ${r.required} (spec ${p.required || false})`);
    ok(r.type === s.type, `${where}: type ${r.type} (spec ${s.type})`);
    if (s.type === "array") ok(p.explode === true && p.style === "form", `${where}: a list is style form, explode true`);
    const def = s.default === undefined ? null : String(s.default);
    ok(r.default === def || num(r.default) === num(def), `${where}: default ${r.default} (spec ${def})`);
    for (const b of ["minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"])
      ok(num(r[b]) === num(it[b]), `${where}: ${b} ${r[b]} (spec ${it[b]})`);
    const en = it.enum ? it.enum.map(String).sort() : undefined;
    ok(JSON.stringify(r.enum && [...r.enum].sort()) === JSON.stringify(en), `${where}: enum ${r.enum} (spec ${en})`);
    ok(typeof r.description === "string" && r.description.length > 10, `${where}: described in the CLI`);
  }
  const help = spawnSync(buckle, [ep, "--help"], { encoding: "utf8" });
  ok(help.status === 0 && rows.every((r) => help.stdout.includes(r.name)) && help.stdout.includes("Example:"),
     `buckle ${ep} --help: exit 0, every parameter and an example`);
}
ok(Object.keys(tables).length === Object.keys(spec.paths).filter((p) => p.startsWith("/v1/") && spec.paths[p].get).length,
   "every GET endpoint of the spec has a CLI table");
// the JSON endpoints' help names every observable the spec has, and no other
for (const [ep, schema] of [["scene", "SceneRequest"], ["simulate", "SimulateRequest"]]) {
  const obs = deref(spec.components.schemas[schema].properties.observables.items).enum;
  const hs = spawnSync(buckle, [ep, "--help"], { encoding: "utf8" });
  const listed = (hs.stdout.match(/observables\s+required\s+\[([^\]]*)\]/) || [, ""])[1].split(/[,\s]+/).filter(Boolean);
  ok(hs.status === 0 && JSON.stringify([...listed].sort()) === JSON.stringify([...obs].sort()),
     `buckle ${ep} --help lists the observables ${listed} (spec ${obs})`);
}
const h = spawnSync(buckle, ["help"], { encoding: "utf8" });
ok(h.status === 0 && Object.keys(tables).every((e) => h.stdout.includes(e)), "buckle help lists every endpoint");
const hn = spawnSync(buckle, ["help", "nope"], { encoding: "utf8" });
ok(hn.status === 2 && hn.stdout === "" && hn.stderr.includes("no endpoint"), "buckle help nope: exit 2, stderr");
const csvErr = spawnSync(buckle, ["profile", "type=III", "beta=2", "format=csv"], { encoding: "utf8" });
ok(csvErr.status === 2 && csvErr.stdout === "" && csvErr.stderr.includes("invalid-parameter"),
   "format=csv and an error: nothing on stdout, the problem on stderr");
const missing = spawnSync(buckle, ["scene", "/nonexistent/scene.json"], { encoding: "utf8" });
ok(missing.status === 2 && /No such file or directory/.test(missing.stdout + missing.stderr),
   "buckle scene missing.json names the reason (errno text)");

// ---- 4. against the daemon -------------------------------------------------
const d = spawn(buckled, ["--bind", "127.0.0.1", "--port", "0", "--no-access-log"], { stdio: ["ignore", "pipe", "inherit"] });
const port = await new Promise((res, rej) => {
  let out = "";
  const t = setTimeout(() => rej(new Error("buckled did not start")), 10000);
  d.stdout.on("data", (b) => { out += b; const m = /listening on 127\.0\.0\.1:(\d+)/.exec(out); if (m) { clearTimeout(t); res(Number(m[1])); } });
});
const base = `http://127.0.0.1:${port}`;
const VERSION = spec.info.version;
async function call(method, target, body) {
  const init = { method, headers: {}, redirect: "manual", signal: AbortSignal.timeout(60000) };
  if (body !== undefined) { init.body = typeof body === "string" ? body : JSON.stringify(body); init.headers["Content-Type"] = "application/json"; }
  const r = await fetch(base + target, init);
  const text = await r.text();
  let json = null;
  try { json = JSON.parse(text); } catch { /* CSV */ }
  return { status: r.status, headers: r.headers, text, json };
}
const SCENE = { rod: { L: 10e-6, lp: 17e-6 }, solvent: { eta: 1e-3, T: 293.15 }, initial: { spectrum: "thermal" },
                times: [1e-4], observables: ["tension_mid"], tol: 1e-6 };
const scene = (f) => { const b = JSON.parse(JSON.stringify(SCENE)); f(b); return b; };
const SIM = JSON.parse(readFileSync(join(apiMd, "..", "simulate-hinged.json"), "utf8"));
const sim = (f) => { const b = JSON.parse(JSON.stringify(SIM)); f(b); return b; };
// [label, method, target, body, status, problem type, param, detail must match]
const rows = [
  ["missing member", "POST", "/v1/scene", scene((b) => delete b.rod), 400, "missing-parameter", "rod"],
  ["missing nested member", "POST", "/v1/scene", scene((b) => delete b.rod.L), 400, "missing-parameter", "rod.L"],
  ["mistyped member", "POST", "/v1/scene", scene((b) => { b.rod.Lp = b.rod.lp; delete b.rod.lp; }), 400, "unknown-parameter", "rod.Lp", /did you mean lp/],
  ["unknown top-level member", "POST", "/v1/scene", scene((b) => { b.colour = 1; }), 400, "unknown-parameter", "colour"],
  ["member of the wrong type", "POST", "/v1/scene", scene((b) => { b.rod.L = "long"; }), 400, "invalid-parameter", "rod.L", /must be a number/],
  ["rod.L out of the domain", "POST", "/v1/scene", scene((b) => { b.rod.L = -1; }), 400, "invalid-parameter", "rod.L"],
  ["initial.Lambda", "POST", "/v1/scene", scene((b) => { b.initial = { spectrum: "power", beta: 2, Lambda: -1 }; }), 400, "invalid-parameter", "initial.Lambda"],
  ["mistyped initial member", "POST", "/v1/scene", scene((b) => { b.initial.Lambda = 1; }), 400, "unknown-parameter", "initial.Lambda", /did you mean lp|its members/],
  ["t = 1e-300 s underflows tau", "POST", "/v1/scene", scene((b) => { b.times = [1e-300]; }), 422, "out-of-range", "times", /underflows/],
  ["GET missing parameter", "GET", "/v1/alpha", undefined, 400, "missing-parameter", "beta"],
  ["beta_min at its bound", "GET", "/v1/alpha/curve?beta_min=1", undefined, 400, "invalid-parameter", "beta_min", /> 1/],
  ["beta_max beyond its bound", "GET", "/v1/alpha/curve?beta_min=2&beta_max=3.5", undefined, 400, "invalid-parameter", "beta_max", /< 3/],
  ["n_max beyond the schema's maximum", "GET", "/v1/bulk?spectrum=flat&n_max=1e301&tau=1", undefined, 400, "invalid-parameter", "n_max", /1e300/],
  ["'+' in a number", "GET", "/v1/bulk?spectrum=flat&n_max=100&tau=1e+3", undefined, 400, "invalid-parameter", "tau", /'\+' in a query is a space/],
  ["'+' in a scalar", "GET", "/v1/modes?spectrum=flat&n_max=100&tau=1e+3", undefined, 400, "invalid-parameter", "tau", /'\+' in a query is a space/],
  ["case of a parameter", "GET", "/v1/alpha?Beta=2", undefined, 400, "unknown-parameter", "Beta", /did you mean beta\?/],
  ["a typo", "GET", "/v1/profile?type=II&beta=2&xi_mx=3", undefined, 400, "unknown-parameter", "xi_mx", /did you mean xi_max\?/],
  ["underflow", "GET", "/v1/alpha?beta=1e-400", undefined, 422, "out-of-range", "beta", /underflows/],
  ["overflow", "GET", "/v1/alpha?beta=1e400", undefined, 422, "out-of-range", "beta", /overflows/],
  ["advice the endpoint can follow", "GET", "/v1/amplification?alpha=1e300", undefined, 422, "out-of-range", "u_max", /ask u_max </],
  ["a non-list parameter twice", "GET", "/v1/alpha?beta=2&beta=2", undefined, 400, "duplicate-parameter", "beta"],
  ["N of before v1", "GET", "/v1/bulk?spectrum=flat&N=100&tau=1", undefined, 400, "unknown-parameter", "N", /did you mean n_max\?/],
  ["simulate: initial.N of before v1", "POST", "/v1/simulate", sim((b) => { b.initial.N = b.initial.n_max; delete b.initial.n_max; }), 400, "unknown-parameter", "initial.N", /did you mean n_max\?/],
  ["simulate: phi_mid of before v1", "POST", "/v1/simulate", sim((b) => { b.observables = ["phi_mid"]; }), 400, "invalid-parameter", "observables", /tension_mid/],
  ["simulate: an unknown observable", "POST", "/v1/simulate", sim((b) => { b.observables = ["lambda"]; }), 400, "invalid-parameter", "observables", /one of tension_mean, tension_mid, Phi_mid/],
];
for (const [label, method, target, body, status, type, param, detail] of rows) {
  const r = await call(method, target, body);
  const p = r.json || {};
  ok(r.status === status && p.type === "/problems/" + type && p.param === param && (!detail || detail.test(p.detail)),
     `${label}: ${method} ${target} -> ${status} ${type} param ${param} (got ${r.status} ${p.type} ${p.param}: ${p.detail})`);
}
// the same problem types for GET and POST
const types = new Set(rows.map((r) => r[5]));
ok(["missing-parameter", "unknown-parameter", "invalid-parameter"].every((t) => rows.some((r) => r[1] === "GET" && r[5] === t) && rows.some((r) => r[1] === "POST" && r[5] === t)),
   `GET and POST share the problem types (${[...types]})`);
// lists both ways, for every list parameter, and only for them
const lists = [
  ["/v1/profile?type=II&beta=2&xi=0.5,1,2", "/v1/profile?type=II&beta=2&xi=0.5&xi=1&xi=2"],
  ["/v1/bulk?spectrum=flat&n_max=100&tau=1e-3,1", "/v1/bulk?spectrum=flat&n_max=100&tau=1e-3&tau=1"],
  ["/v1/tension?spectrum=thermal&lp=1&L=10&tau=1&s=0,5,10", "/v1/tension?spectrum=thermal&lp=1&L=10&tau=1&s=0&s=5&s=10"],
  ["/v1/tension?spectrum=table&q=1,2&eps=0.1,0.05&L=10&tau=1&n=3", "/v1/tension?spectrum=table&q=1&q=2&eps=0.1&eps=0.05&L=10&tau=1&n=3"],
];
for (const [a, b] of lists) {
  const ra = await call("GET", a), rb = await call("GET", b);
  ok(ra.status === 200 && rb.status === 200 && ra.headers.get("etag") === rb.headers.get("etag") &&
     ra.json.meta.request === rb.json.meta.request,
     `lists both ways: ${b} is ${a} (${ra.status} ${rb.status}, ${ra.json && ra.json.meta.request})`);
}
// the version on every answer, immutable only under /v1
const every = [["GET", "/v1/alpha?beta=2"], ["GET", "/alpha?beta=2"], ["GET", "/v1/alpha?beta=7"], ["GET", "/v1/nope"],
               ["GET", "/healthz"], ["GET", "/openapi.yaml"], ["POST", "/v1/scene", SCENE], ["GET", "/v1/alpha/curve?n=3&format=csv"]];
for (const [m, t, b] of every) {
  const r = await call(m, t, b);
  const cc = r.headers.get("cache-control") || "";
  ok(r.headers.get("buckle-version") === `${VERSION} (API v1)` &&
     (cc.includes("immutable") === (r.status === 200 && t.startsWith("/v1/"))),
     `${m} ${t}: Buckle-Version ${r.headers.get("buckle-version")}, Cache-Control ${cc} (${r.status})`);
  if (r.json && t === "/healthz") ok(r.json.version === VERSION, `/healthz: version ${r.json.version}`);
  else if (r.json) ok(r.json.meta && r.json.meta.version === VERSION, `${m} ${t}: meta.version in the body`);
  else if (r.status === 200 && t.includes("csv")) ok(r.text.startsWith(`# buckle ${VERSION}, API v1: GET /v1/`), `${t}: the CSV names the version`);
}
const old = await call("GET", "/profile?type=II&beta=2&xi=0.5&xi=1");
ok(old.status === 308 && old.headers.get("location") === "/v1/profile?type=II&beta=2&xi=0.5&xi=1", `the old path redirects (${old.status} ${old.headers.get("location")})`);
d.kill("SIGTERM");
await new Promise((res) => d.on("exit", res));
console.log(`contract: ${passed} passed, ${failed} failed`);
process.exit(failed || passed < 100 ? 1 : 0);
