// SPDX-License-Identifier: GPL-3.0-or-later
// Checks of the deployment files that cannot run here (issue 15):
//  - deploy/docker/Dockerfile, parsed with dockerfile-ast: two stages on
//    Debian 12, every file it COPYs from the context exists, the runtime
//    stage installs exactly the Debian packages the .debs depend on (given
//    on the command line, from dpkg-shlibdeps over this build), a non-root
//    USER, a HEALTHCHECK on /healthz, the version label from an ARG whose
//    default is project(VERSION);
//  - deploy/k8s/*.yaml: every object valid against its Kubernetes schema
//    (kubernetes-models: types, required fields, enums) and strict: every
//    field of every nested object is one its type declares (the field
//    lists of @kubernetes/client-node's models, generated from the
//    Kubernetes OpenAPI spec), so a misspelled field fails -- shown on
//    copies of the real objects with a field misspelled at several depths,
//    each of which kubernetes-models alone accepts; and the cross-references: probes on /healthz,
//    requests and limits, grace period > BUCKLED_SHUTDOWN_TIMEOUT + preStop,
//    memory limit >= cache + connections + 64 MiB, Service/PDB selectors
//    match the pods, the HPA scales the Deployment on CPU, the image tag is
//    the version, the cache tier's ConfigMap is deploy/nginx/buckle.conf
//    (its upstream and listen lines apart), kustomization.yaml lists every file.
// usage: node manifests.mjs SOURCE_DIR "DEB_DEPENDS"
import fs from "node:fs";
import path from "node:path";
import { DockerfileParser } from "dockerfile-ast";
import YAML from "yaml";
// the generated models only (the package's index pulls in its HTTP client)
import * as k8sModels from "@kubernetes/client-node/dist/gen/models/all.js";

const [src, debDepends] = process.argv.slice(2);
let failures = 0, passes = 0;
function ok(cond, msg) {
  if (cond) passes++;
  else { failures++; console.error("manifests: FAIL: " + msg); }
  return cond;
}
const read = (p) => fs.readFileSync(path.join(src, p), "utf8");
const version = /project\(buckle VERSION ([0-9.]+)/.exec(read("CMakeLists.txt"))[1];

// ---- Dockerfile -------------------------------------------------------------
function words(instr) { return instr.getArguments().map((a) => a.getValue()); }

function aptPackages(runArgs) {
  // the names after "apt-get install" up to the next "&&", without options
  const out = [];
  for (let i = 0; i < runArgs.length; i++) {
    if (runArgs[i] === "apt-get" && runArgs[i + 1] === "install") {
      for (let j = i + 2; j < runArgs.length && runArgs[j] !== "&&"; j++)
        if (!runArgs[j].startsWith("-") && runArgs[j] !== "\\") out.push(runArgs[j]);
    }
  }
  return out;
}

function checkDockerfile() {
  const df = DockerfileParser.parse(read("deploy/docker/Dockerfile"));
  const instrs = df.getInstructions();
  const froms = instrs.filter((i) => i.getKeyword() === "FROM");
  ok(froms.length === 2, `two stages, found ${froms.length}`);
  for (const f of froms) ok(/^debian:12(-slim)?$/.test(words(f)[0]), `stage on Debian 12: ${words(f)[0]}`);
  ok(words(froms[froms.length - 1])[0] === "debian:12-slim", "runtime stage on debian:12-slim");
  const lastFrom = instrs.indexOf(froms[froms.length - 1]);
  const runtime = instrs.slice(lastFrom);

  let copies = 0;
  for (const c of instrs.filter((i) => ["COPY", "ADD"].includes(i.getKeyword()))) {
    const w = words(c);
    const flags = typeof c.getFlags === "function" ? c.getFlags().map((f) => f.getName()) : [];
    if (flags.includes("from") || w.some((x) => x.startsWith("--from="))) continue;
    const srcs = w.filter((x) => !x.startsWith("--")).slice(0, -1);
    for (const s of srcs) {
      copies++;
      ok(!/[*?[]/.test(s), `COPY ${s}: no globs (each file is checked)`);
      ok(fs.existsSync(path.join(src, s)), `COPY ${s}: exists in the repository`);
    }
  }
  ok(copies >= 8, `COPY sources checked: ${copies}`);

  const want = debDepends.split(",").map((d) => d.trim().split(/\s/)[0])
    .filter((p) => p && p !== "libc6" && !p.startsWith("libbuckle"))
    .filter((p, i, all) => all.indexOf(p) === i).sort();
  const have = runtime.filter((i) => i.getKeyword() === "RUN").flatMap((r) => aptPackages(words(r))).sort();
  ok(JSON.stringify(have) === JSON.stringify(want),
     `runtime packages ${JSON.stringify(have)} == the .debs' dependencies (less libc6, libbuckle) ${JSON.stringify(want)}`);
  const build = instrs.slice(0, lastFrom).filter((i) => i.getKeyword() === "RUN").flatMap((r) => aptPackages(words(r)));
  for (const p of want) {
    const dev = p.replace(/[0-9.]+$/, "").replace(/-$/, "") + "-dev";
    ok(build.includes(dev), `build stage installs ${dev} (for ${p})`);
  }

  const user = runtime.filter((i) => i.getKeyword() === "USER").map((u) => words(u)[0]);
  ok(user.length === 1 && !/^(0|root)(:|$)/.test(user[0]), `runtime USER non-root: ${user}`);
  const hc = runtime.filter((i) => i.getKeyword() === "HEALTHCHECK");
  ok(hc.length === 1 && hc[0].getTextContent().includes("/healthz"), "HEALTHCHECK on /healthz");
  const arg = instrs.find((i) => i.getKeyword() === "ARG" && words(i)[0].startsWith("BUCKLE_VERSION="));
  ok(arg && words(arg)[0] === `BUCKLE_VERSION=${version}`, `ARG BUCKLE_VERSION=${version} (project version)`);
  const label = runtime.find((i) => i.getKeyword() === "LABEL");
  ok(label && label.getTextContent().includes('org.opencontainers.image.version="${BUCKLE_VERSION}"'),
     "LABEL org.opencontainers.image.version from BUCKLE_VERSION");
  const ep = runtime.find((i) => i.getKeyword() === "ENTRYPOINT");
  ok(ep && ep.getTextContent().includes('"/usr/bin/buckled"'), "ENTRYPOINT the installed daemon");
}

// ---- Kubernetes ---------------------------------------------------------------
async function model(obj) {
  const [group, ver] = obj.apiVersion.includes("/") ? obj.apiVersion.split("/") : [null, obj.apiVersion];
  const mod = group ? `kubernetes-models/${group}/${ver}/${obj.kind}` : `kubernetes-models/${ver}/${obj.kind}`;
  const m = await import(mod);
  return new m[obj.kind](obj);
}

// ---- unknown fields: @kubernetes/client-node's attributeTypeMap -----------
// The model class of a top-level object: apps/v1 Deployment -> V1Deployment,
// autoscaling/v2 HorizontalPodAutoscaler -> V2HorizontalPodAutoscaler.
function modelName(obj) {
  const ver = obj.apiVersion.split("/").at(-1);
  return ver[0].toUpperCase() + ver.slice(1) + obj.kind;
}

const SCALARS = new Set(["string", "number", "boolean", "Date", "any", "object", "IntOrString",
                         "V1MicroTime"]);

// Paths of the fields in value that type (a model name, Array<T>,
// { [key: string]: T; } or a scalar) does not declare; "?type" when a
// type is unknown to the models (the walker itself is then wrong).
function unknownFields(value, type, at = "") {
  if (value === null || value === undefined || SCALARS.has(type)) return [];
  let m = /^Array<(.+)>$/.exec(type);
  if (m) return Array.isArray(value) ? value.flatMap((v, i) => unknownFields(v, m[1], `${at}[${i}]`)) : [];
  m = /^\{ \[key: string\]: (.+); \}$/.exec(type);
  if (m) return Object.entries(value).flatMap(([k, v]) => unknownFields(v, m[1], `${at}.${k}`));
  const cls = k8sModels[type];
  if (!cls || !cls.attributeTypeMap) return [`${at} ?${type}`];
  if (typeof value !== "object" || Array.isArray(value)) return [];
  const fields = new Map(cls.attributeTypeMap.map((a) => [a.baseName, a.type]));
  return Object.entries(value).flatMap(([k, v]) =>
    fields.has(k) ? unknownFields(v, fields.get(k), `${at}.${k}`) : [`${at}.${k}`]);
}

// Misspelled copies of the real objects: the strict check must reject
// each, at the path of the misspelling; kubernetes-models alone passes it.
const MISSPELLED = [
  ["Deployment", (o) => { o.spec.replica = o.spec.replicas; delete o.spec.replicas; }, ".spec.replica"],
  ["Deployment", (o) => { const c = o.spec.template.spec.containers[0];
    c.readinesProbe = c.readinessProbe; delete c.readinessProbe; },
   ".spec.template.spec.containers[0].readinesProbe"],
  ["Deployment", (o) => { o.spec.template.spec.containers[0].livenessProbe.httpGet.paht = "/healthz"; },
   ".spec.template.spec.containers[0].livenessProbe.httpGet.paht"],
  ["Deployment", (o) => { o.spec.template.spec.containers[0].resources.limit = {}; },
   ".spec.template.spec.containers[0].resources.limit"],
  ["Service", (o) => { o.spec.ports[0].targetport = 8080; }, ".spec.ports[0].targetport"],
  ["HorizontalPodAutoscaler", (o) => { o.spec.maxReplica = 3; }, ".spec.maxReplica"],
  ["PodDisruptionBudget", (o) => { o.spec.minAvaliable = 1; }, ".spec.minAvaliable"],
  ["ConfigMap", (o) => { o.metadata.label = {}; }, ".metadata.label"],
];

async function checkMisspelled(objs) {
  for (const [kind, spoil, at] of MISSPELLED) {
    const orig = objs.find((o) => o.kind === kind);
    if (!ok(orig, `a ${kind} to misspell`)) continue;
    const bad = structuredClone(orig);
    spoil(bad);
    const found = unknownFields(bad, modelName(bad));
    ok(found.length === 1 && found[0] === at, `misspelled ${kind} field ${at}: strict check found ${JSON.stringify(found)}`);
    let loose = true;
    try { (await model(bad)).validate(); } catch { loose = false; }
    ok(loose, `misspelled ${kind} field ${at}: kubernetes-models alone accepts it (why the strict check is there)`);
  }
}

function envOf(container) {
  return Object.fromEntries((container.env || []).map((e) => [e.name, e.value]));
}
const mib = (q) => {
  const m = /^([0-9]+)(Mi|Gi)$/.exec(q);
  return m ? Number(m[1]) * (m[2] === "Gi" ? 1024 : 1) : NaN;
};
const matches = (sel, labels) => Object.entries(sel || {}).every(([k, v]) => labels[k] === v);

function checkBuckled(by) {
  const d = by("Deployment", "buckled"), svc = by("Service", "buckled");
  const hpa = by("HorizontalPodAutoscaler", "buckled"), pdb = by("PodDisruptionBudget", "buckled");
  ok(d && svc && hpa && pdb, "buckled Deployment, Service, HPA, PDB present");
  if (!(d && svc && hpa && pdb)) return;
  const pod = d.spec.template, c = pod.spec.containers[0], env = envOf(c);
  for (const p of ["readinessProbe", "livenessProbe"])
    ok(c[p] && c[p].httpGet && c[p].httpGet.path === "/healthz", `${p} on /healthz`);
  for (const k of ["requests", "limits"])
    ok(c.resources && c.resources[k] && c.resources[k].cpu && c.resources[k].memory, `resources.${k} cpu and memory`);
  const drain = Number(env.BUCKLED_SHUTDOWN_TIMEOUT);
  const pre = c.lifecycle && c.lifecycle.preStop && c.lifecycle.preStop.exec
    ? Number(c.lifecycle.preStop.exec.command.at(-1)) : 0;
  ok(drain > 0 && pod.spec.terminationGracePeriodSeconds > drain + pre,
     `terminationGracePeriodSeconds ${pod.spec.terminationGracePeriodSeconds} > shutdown timeout ${drain} + preStop ${pre}`);
  const need = Number(env.BUCKLED_CACHE_MB) + 32 + 64;
  ok(mib(c.resources.limits.memory) >= need, `memory limit ${c.resources.limits.memory} >= cache + connections + 64 MiB = ${need}Mi`);
  ok(c.image.endsWith(`:${version}`), `image tag ${c.image} is the version ${version}`);
  ok(matches(d.spec.selector.matchLabels, pod.metadata.labels), "Deployment selector matches its pods");
  ok(matches(svc.spec.selector, pod.metadata.labels), "Service selector matches the pods");
  ok(svc.spec.ports.every((p) => c.ports.some((q) => q.name === p.targetPort || q.containerPort === p.targetPort)),
     "Service targetPort is a container port");
  ok(Number(env.BUCKLED_PORT) === c.ports[0].containerPort, "BUCKLED_PORT is the container port");
  ok(hpa.spec.scaleTargetRef.kind === "Deployment" && hpa.spec.scaleTargetRef.name === "buckled", "HPA scales the Deployment");
  ok(hpa.spec.metrics.some((m) => m.type === "Resource" && m.resource.name === "cpu"), "HPA on CPU");
  ok(matches(pdb.spec.selector.matchLabels, pod.metadata.labels), "PDB selector matches the pods");
  ok(pdb.spec.minAvailable >= 1 && pdb.spec.minAvailable < d.spec.replicas, "PDB leaves room for one disruption");
}

function checkCache(by) {
  const cm = by("ConfigMap", "buckle-cache"), d = by("Deployment", "buckle-cache"), svc = by("Service", "buckle-cache");
  ok(cm && d && svc, "cache tier ConfigMap, Deployment, Service present");
  if (!(cm && d && svc)) return;
  // the ConfigMap's text is buckle.conf's from proxy_cache_path on, but
  // for the upstream block (the Service) and the listen line
  const conf = cm.data["buckle.conf"];
  const upstream = (t) => /upstream buckled \{[^}]*\}\n/.exec(t);
  const file = read("deploy/nginx/buckle.conf");
  const tail = file.slice(file.indexOf("proxy_cache_path"));
  const wantConf = tail.replace(upstream(tail)[0], upstream(conf) ? upstream(conf)[0] : "?")
    .replace("listen 127.0.0.1:8080;", "listen 8080;");
  ok(conf === wantConf, "ConfigMap buckle.conf is deploy/nginx/buckle.conf (upstream, listen apart)" +
     (conf === wantConf ? "" : `: first difference at line ${conf.split("\n").findIndex((l, i) => l !== wantConf.split("\n")[i]) + 1}`));
  const directives = file.split("\n").map((l) => l.trim()).filter((l) => /^(proxy_|auth_request)/.test(l));
  ok(directives.length >= 20, `proxy_ and auth_request directives in buckle.conf: ${directives.length}`);
  ok(/server buckled\.buckle\.svc\.cluster\.local:8080 /.test(conf), "upstream is the buckled Service");
  const pod = d.spec.template;
  ok(matches(svc.spec.selector, pod.metadata.labels), "cache Service selector matches its pods");
  ok(pod.spec.volumes.some((v) => v.configMap && v.configMap.name === "buckle-cache"), "cache pods mount the ConfigMap");
}

async function checkK8s() {
  const dir = "deploy/k8s";
  const files = fs.readdirSync(path.join(src, dir)).filter((f) => f.endsWith(".yaml")).sort();
  const kust = YAML.parse(read(`${dir}/kustomization.yaml`));
  const listed = [...kust.resources].sort();
  ok(JSON.stringify(listed) === JSON.stringify(files.filter((f) => f !== "kustomization.yaml")),
     `kustomization.yaml lists every manifest: ${listed}`);
  const objs = [];
  for (const f of listed) {
    for (const doc of YAML.parseAllDocuments(read(`${dir}/${f}`))) {
      ok(doc.errors.length === 0, `${f}: YAML parses`);
      const obj = doc.toJSON();
      if (!obj) continue;
      try {
        (await model(obj)).validate();
        ok(true, "");
      } catch (e) {
        ok(false, `${f}: ${obj.kind} ${obj.metadata && obj.metadata.name}: ${e.message}`);
      }
      const unknown = unknownFields(obj, modelName(obj));
      ok(unknown.length === 0, `${f}: ${obj.kind} ${obj.metadata && obj.metadata.name}: unknown fields ${unknown}`);
      objs.push(obj);
    }
  }
  ok(objs.length === 8, `8 objects in deploy/k8s (Namespace; buckled: 4; cache tier: 3), found ${objs.length}`);
  for (const o of objs) if (o.kind !== "Namespace") ok(o.metadata.namespace === "buckle", `${o.kind} ${o.metadata.name} in namespace buckle`);
  const by = (kind, name) => objs.find((o) => o.kind === kind && o.metadata.name === name);
  checkBuckled(by);
  checkCache(by);
  await checkMisspelled(objs);
}

checkDockerfile();
await checkK8s();
console.log(`manifests: ${passes} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
