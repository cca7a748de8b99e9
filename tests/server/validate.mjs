// SPDX-License-Identifier: GPL-3.0-or-later
// validate.mjs — checks every response recorded by test_http against
// openapi.yaml with a JSON-schema validator (Ajv, draft 2020-12, the dialect
// of OpenAPI 3.1).
//
//   node validate.mjs OPENAPI_YAML RESPONSES_DIR
//
// RESPONSES_DIR/<group>/manifest.tsv rows: path, status, media type, body file.
// For each row the operation GET <path> must document <status> with <media
// type>; a JSON body must parse and validate against that schema; a text body
// must be non-empty.  Unknown paths must be 404 problems.  Also checks that
// every documented 200 JSON schema was exercised at least once.
import { readFileSync, readdirSync, existsSync } from "node:fs";
import { join } from "node:path";
import YAML from "yaml";
import Ajv2020 from "ajv/dist/2020.js";

const [, , specPath, dir] = process.argv;
if (!specPath || !dir) {
  console.error("usage: node validate.mjs OPENAPI_YAML RESPONSES_DIR");
  process.exit(2);
}
const spec = YAML.parse(readFileSync(specPath, "utf8"));
// strict (issue 13), with OpenAPI's own keywords declared; strictRequired off
// for the if/then idiom, and the discriminators' `mapping` (which Ajv does
// not take; each branch's const says the same) left out of the compiled copy
const ajv = new Ajv2020({ strict: true, strictRequired: false, allErrors: true, discriminator: true,
                          allowUnionTypes: true });
for (const k of ["openapi", "info", "servers", "security", "tags", "paths", "components", "x-columns", "example"])
  ajv.addKeyword(k);
const compiledSpec = JSON.parse(JSON.stringify(spec));
for (const sch of Object.values(compiledSpec.components.schemas)) if (sch.discriminator) delete sch.discriminator.mapping;
ajv.addSchema({ ...compiledSpec, $id: "openapi" });

const esc = (s) => s.replace(/~/g, "~0").replace(/\//g, "~1");
const get = (ptr) =>
  ptr.split("/").slice(1).reduce((o, k) => (o === undefined ? o : o[k.replace(/~1/g, "/").replace(/~0/g, "~")]), spec);

// JSON pointer of the schema for (path, status, media type), or an error text.
function schemaPointer(path, status, mt, method = "get") {
  const item = spec.paths[path];
  const p = item ? path : null;
  if (!p) return { err: `path ${path} is not in openapi.yaml` };
  if (!item[method]) return { err: `${method.toUpperCase()} ${path} is not documented` };
  let ptr = `/paths/${esc(p)}/${method}/responses/${status}`;
  let r = get(ptr);
  if (!r) return { err: `${method.toUpperCase()} ${path} does not document status ${status}` };
  while (r.$ref) {
    ptr = r.$ref.slice(1);
    r = get(ptr);
  }
  if (!r.content) return { err: `GET ${path} ${status} documents no body`, nobody: true };
  if (!r.content[mt]) return { err: `GET ${path} ${status} does not document ${mt} (has ${Object.keys(r.content)})` };
  return { ptr: `${ptr}/content/${esc(mt)}/schema` };
}

const compiled = new Map();
function validator(ptr) {
  if (!compiled.has(ptr)) compiled.set(ptr, ajv.compile({ $ref: "openapi#" + encodeURI(ptr) }));
  return compiled.get(ptr);
}

let passed = 0, failed = 0;
const seen = new Set();
const fail = (msg) => { failed++; console.log("FAIL: " + msg); };

const groups = existsSync(dir) ? readdirSync(dir, { withFileTypes: true }).filter((d) => d.isDirectory()) : [];
for (const g of groups) {
  const mpath = join(dir, g.name, "manifest.tsv");
  if (!existsSync(mpath)) continue;
  for (const line of readFileSync(mpath, "utf8").split("\n")) {
    if (!line) continue;
    const [path, status, mt, file, m] = line.split("\t");
    const method = (m || "GET").toLowerCase();
    const body = readFileSync(join(dir, g.name, file));
    const where = `${g.name}/${file} ${method.toUpperCase()} ${path} -> ${status} ${mt}`;
    let sp = schemaPointer(path, status, mt, method);
    if (sp.err && spec.paths[path] && !spec.paths[path][method]) {
      // a method the path does not have: must be a 405 problem
      sp = status === "405" && mt === "application/problem+json"
        ? { ptr: "/components/schemas/Problem" }
        : { err: `${method.toUpperCase()} ${path} answered ${status} ${mt}, not a 405 problem` };
    }
    if (sp.err && !spec.paths[path] && spec.paths["/v1" + path]) {
      // a path of before v1: a 308 problem pointing at /v1 + path
      sp = status === "308" && mt === "application/problem+json"
        ? { ptr: "/components/schemas/Problem" }
        : { err: `old path ${path} answered ${status} ${mt}, not a 308 problem` };
    }
    if (sp.err && !spec.paths[path]) {
      // an unknown path: must be a 404 problem
      sp = status === "404" && mt === "application/problem+json"
        ? { ptr: "/components/schemas/Problem" }
        : { err: `unknown path ${path} answered ${status} ${mt}, not a 404 problem` };
    }
    if (sp.err) { fail(`${where}: ${sp.err}`); continue; }
    seen.add(sp.ptr);
    const schema = get(sp.ptr);
    if (mt === "application/json" || mt === "application/problem+json") {
      let doc;
      try { doc = JSON.parse(body.toString("utf8")); } catch (e) { fail(`${where}: not JSON: ${e.message}`); continue; }
      const v = validator(sp.ptr);
      if (v(doc)) passed++;
      else fail(`${where}: ${ajv.errorsText(v.errors)}\n  body: ${body.toString("utf8").slice(0, 300)}`);
    } else {
      let sch = schema;
      while (sch && sch.$ref) sch = get(sch.$ref.slice(1));
      const text = body.toString("utf8");
      if (!(sch && sch.type === "string" && body.length > 0)) { fail(`${where}: empty body or non-string schema`); continue; }
      if (sch["x-columns"]) {
        // CSV (docs/API.md "CSV"): '#' lines (the request, one per column), the header, rows
        const lines = text.split("\n").filter((l) => l !== "");
        const comments = lines.filter((l) => l.startsWith("#"));
        const head = lines[comments.length].split(",");
        let k = 0;
        const inOrder = head.every((c) => { while (k < sch["x-columns"].length && sch["x-columns"][k] !== c) k++; return k++ < sch["x-columns"].length; });
        const rows = lines.slice(comments.length + 1);
        if (inOrder && comments.length === head.length + 1 && comments[0].startsWith("# buckle ") &&
            rows.every((r) => r.split(",").length === head.length && r.split(",").every((x) => x === "" || isFinite(Number(x)))))
          passed++;
        else fail(`${where}: CSV header ${head} (x-columns ${sch["x-columns"]}), ${comments.length} comment lines`);
      } else passed++;
    }
  }
}

// every documented JSON result schema of an endpoint that exists was exercised
const served = new Set(groups.flatMap((g) => {
  const m = join(dir, g.name, "manifest.tsv");
  return existsSync(m) ? readFileSync(m, "utf8").split("\n").filter(Boolean).map((l) => l.split("\t")[0]) : [];
}));
for (const [path, item] of Object.entries(spec.paths)) {
  if (!served.has(path)) { console.log(`note: ${path} is documented but was not exercised (not built yet?)`); continue; }
  const ptr = schemaPointer(path, "200", path === "/metrics" ? "text/plain" : path === "/openapi.yaml" ? "application/yaml" : path === "/" ? "text/html" : "application/json", item.get ? "get" : "post");
  if (ptr.ptr && !seen.has(ptr.ptr)) fail(`${path}: 200 body never validated`);
  else passed++;
}
console.log(`validate: ${passed} passed, ${failed} failed`);
process.exit(failed || passed === 0 ? 1 : 0);
