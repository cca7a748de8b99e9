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
//     (status, problem type, param), lists both ways, the version header,
//     the HTTP details (304, 412, gzip and Vary, 415, 414 with CORS); every
//     answer received is validated against openapi.yaml (Ajv strict).
// Exit status 0 when every check passed; the count of each is printed.
import { readFileSync, writeFileSync, mkdtempSync } from "node:fs";
import { spawn, execFileSync, spawnSync } from "node:child_process";
import http from "node:http";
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
// a long compute deadline: the rows' answers must not depend on the machine's load
const d = spawn(buckled, ["--bind", "127.0.0.1", "--port", "0", "--no-access-log", "--deadline", "120"], { stdio: ["ignore", "pipe", "inherit"] });
const port = await new Promise((res, rej) => {
  let out = "";
  const t = setTimeout(() => rej(new Error("buckled did not start")), 10000);
  d.stdout.on("data", (b) => { out += b; const m = /listening on 127\.0\.0\.1:(\d+)/.exec(out); if (m) { clearTimeout(t); res(Number(m[1])); } });
});
const base = `http://127.0.0.1:${port}`;
const VERSION = spec.info.version;
// every answer this suite receives is validated against openapi.yaml (Ajv
// strict, the compiled spec of section 2): its status and media type must be
// documented for the operation, and a JSON body must match that schema
const esc = (k) => k.replace(/~/g, "~0").replace(/\//g, "~1");
const compiled = new Map();
let validated = 0;
const templated = Object.keys(spec.paths).filter((p) => p.includes("{"))
  .map((p) => [new RegExp("^" + p.replace(/\{[^}]+\}/g, ".+") + "$"), p]);
function responseSchema(method, target, status, mt) {
  let path = target.split("?")[0];
  if (!spec.paths[path]) for (const [re, p] of templated) if (re.test(path)) path = p;
  const item = spec.paths[path];
  if (!item) return spec.paths["/v1" + path] ? (status === 308 ? "/components/schemas/Problem" : `old path ${path} answered ${status}`)
                                            : (status === 404 ? "/components/schemas/Problem" : `unknown path ${path} answered ${status}`);
  const m = method.toLowerCase();
  if (!item[m]) return status === 405 ? "/components/schemas/Problem" : `${method} ${path} answered ${status}, not 405`;
  let ptr = `/paths/${esc(path)}/${m}/responses/${status}`, r = item[m].responses[String(status)];
  if (!r) return `${method} ${path} does not document ${status}`;
  while (r.$ref) { ptr = r.$ref.slice(1); r = deref(r); }
  if (!r.content) return mt ? `${method} ${path} ${status} documents no body, got ${mt}` : null;
  if (!r.content[mt]) return `${method} ${path} ${status} does not document ${mt} (has ${Object.keys(r.content)})`;
  return `${ptr}/content/${esc(mt)}/schema`;
}
function validate(method, target, res) {
  const mt = (res.headers.get("content-type") || "").split(";")[0].trim();
  const ptr = responseSchema(method, target, res.status, res.text === "" ? "" : mt);
  if (ptr === null) { validated++; return; }
  if (!ptr.startsWith("/")) { ok(false, `${method} ${target}: ${ptr}`); return; }
  if (!mt.endsWith("json")) { ok(res.text.length > 0, `${method} ${target}: ${res.status} ${mt} body is empty`); validated++; return; }
  if (!compiled.has(ptr)) compiled.set(ptr, ajv.compile({ $ref: "openapi#" + encodeURI(ptr) }));
  const v = compiled.get(ptr);
  ok(res.json !== null && v(res.json), `${method} ${target} -> ${res.status}: the body does not match ${ptr}: ${ajv.errorsText(v.errors)}`);
  validated++;
}
async function call(method, target, body, headers = {}) {
  const init = { method, headers: { ...headers }, redirect: "manual", signal: AbortSignal.timeout(60000) };
  if (body !== undefined) { init.body = typeof body === "string" ? body : JSON.stringify(body); init.headers["Content-Type"] ??= "application/json"; }
  const r = await fetch(base + target, init);
  const text = await r.text();
  let json = null;
  try { json = JSON.parse(text); } catch { /* CSV */ }
  const res = { status: r.status, headers: r.headers, text, json };
  validate(method, target, res);
  return res;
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
// the HTTP details of issue 13: 304 without a body's headers, 412 for a
// conditional POST, gzip negotiated with Vary, 415 for an encoded body,
// problem+json with CORS for an over-long request
const first = await call("GET", "/v1/alpha?beta=2");
const etag = first.headers.get("etag");
const nm = await call("GET", "/v1/alpha?beta=2", undefined, { "If-None-Match": etag });
// RFC 9110 §8.6: a 304's Content-Length, if any, is the 200's (fetch asks for gzip)
ok(nm.status === 304 && nm.text === "" && nm.headers.get("etag") === etag &&
   (!nm.headers.has("content-length") || nm.headers.get("content-length") === first.headers.get("content-length")),
   `304: the ETag, no Content-Length but the 200's (got ${nm.status}, ${nm.headers.get("content-length")} vs ${first.headers.get("content-length")})`);
for (const [t, body] of [["/v1/scene", SCENE], ["/v1/simulate", SIM]]) {
  const sc = await call("POST", t, body);
  const cp = await call("POST", t, body, { "If-None-Match": sc.headers.get("etag") });
  ok(sc.status === 200 && cp.status === 412 && cp.json && cp.json.type === "/problems/precondition-failed",
     `POST ${t} with a matching If-None-Match: 412 precondition-failed (got ${cp.status} ${cp.json && cp.json.type})`);
}
const gz = await fetch(base + "/v1/tension?spectrum=thermal&lp=1&L=10&tau=1", { headers: { "Accept-Encoding": "gzip" } });
const gzText = await gz.text();
ok(gz.status === 200 && gz.headers.get("content-encoding") === "gzip" && /accept-encoding/i.test(gz.headers.get("vary") || "") &&
   JSON.parse(gzText).meta.version === VERSION,
   `gzip: Content-Encoding ${gz.headers.get("content-encoding")}, Vary ${gz.headers.get("vary")}`);
const enc = await call("POST", "/v1/scene", JSON.stringify(SCENE), { "Content-Encoding": "gzip" });
ok(enc.status === 415 && enc.json && enc.json.type === "/problems/unsupported-media-type",
   `POST /v1/scene with Content-Encoding: gzip: 415 (got ${enc.status} ${enc.json && enc.json.type})`);
// on a new connection, and on one that has served a request before (before
// the gate screened every head, libmicrohttpd's HTML page answered that one)
const reused = await call("GET", "/v1/alpha?beta=" + "2".repeat(200000), undefined, { Origin: "http://example.org" });
ok(reused.status === 414 && (reused.headers.get("content-type") || "").startsWith("application/problem+json") &&
   reused.headers.get("access-control-allow-origin") === "*",
   `a 200 kB request line on a reused connection: 414 problem+json with CORS (got ${reused.status} ${reused.headers.get("content-type")})`);
const long = await new Promise((res, rej) => {
  const target = "/v1/alpha?beta=" + "2".repeat(200000);
  const q = http.get({ host: "127.0.0.1", port, path: target, agent: false, headers: { Origin: "http://example.org" } }, (r) => {
    let text = "";
    r.setEncoding("utf8");
    r.on("data", (c) => { text += c; });
    r.on("end", () => {
      let json = null;
      try { json = JSON.parse(text); } catch { /* not JSON */ }
      const res1 = { status: r.statusCode, headers: new Headers(r.headers), text, json };
      validate("GET", target, res1);
      res(res1);
    });
  });
  q.on("error", rej);
  q.setTimeout(30000, () => q.destroy(new Error("timeout")));
});
ok(long.status === 414 && (long.headers.get("content-type") || "").startsWith("application/problem+json") &&
   long.headers.get("access-control-allow-origin") === "*",
   `a 200 kB request line: 414 problem+json with CORS (got ${long.status} ${long.headers.get("content-type")} ${long.headers.get("access-control-allow-origin")})`);
// the service resources the tables above do not reach
const ck = await call("GET", "/cache-key/v1/alpha?beta=2.0");
ok(ck.status === 200 && ck.headers.get("buckle-cache-key") === `${VERSION} alpha?beta=2&tol=1e-10`,
   `/cache-key/v1/alpha?beta=2.0: ${ck.status} ${ck.headers.get("buckle-cache-key")}`);
for (const t of ["/metrics", "/openapi.yaml", "/", "/favicon.ico", "/favicon.svg"]) {
  const r = await call("GET", t);
  ok(r.status === 200 && r.text.length > 0, `GET ${t}: ${r.status}`);
}
const old = await call("GET", "/profile?type=II&beta=2&xi=0.5&xi=1");
ok(old.status === 308 && old.headers.get("location") === "/v1/profile?type=II&beta=2&xi=0.5&xi=1", `the old path redirects (${old.status} ${old.headers.get("location")})`);
d.kill("SIGTERM");
await new Promise((res) => d.on("exit", res));
ok(validated >= rows.length + 2 * lists.length + every.length + 16, `${validated} answers validated against openapi.yaml`);
console.log(`contract: ${passed} passed, ${failed} failed; ${validated} answers validated against openapi.yaml`);
process.exit(failed || passed < 100 ? 1 : 0);
