// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end test of the dashboard at / (issue 14) in Debian's chromium,
// driven by playwright-core (npm, tests/browser/package-lock.json; it
// downloads no browser).  It starts buckled on 127.0.0.1 port 0 and, for each
// panel: changes a parameter and checks that the request happened and that
// the plotted data equal the API's answer (fetched again here, outside the
// page), loads the panel's permalink in a fresh page and checks that the same
// state and data come back, enters an invalid value and checks that the API's
// own message stands next to that control and that the curve is gone.  It
// saves a screenshot per panel under OUTDIR.  Throughout: no console error,
// no failed request, nothing requested outside the daemon, favicon 200.
//
//   node dashboard.test.mjs BUCKLED OUTDIR DOCS_DIR
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import { isDeepStrictEqual } from "node:util";

const [buckledPath, outDir, docsDir] = process.argv.slice(2);
const CHROMIUM = process.env.BK_CHROMIUM || "/usr/bin/chromium";
const STEP_MS = 60000;
let passed = 0, failed = 0;

function ok(cond, msg) {
  if (cond) passed++; else failed++;
  console.log((cond ? "ok   " : "FAIL ") + msg);
  return cond;
}

/* ---- the daemon ---- */

function startDaemon() {
  const d = spawn(buckledPath, ["--bind", "127.0.0.1", "--port", "0"], { stdio: ["ignore", "pipe", "pipe"] });
  d.stderr.on("data", () => {}); // the access log
  return new Promise((resolve, reject) => {
    const t = setTimeout(() => reject(new Error("buckled did not start in 20 s")), 20000);
    let out = "";
    d.stdout.on("data", (b) => {
      out += b;
      const m = /listening on (127\.0\.0\.1:\d+)/.exec(out);
      if (m) { clearTimeout(t); resolve({ d, base: "http://" + m[1] }); }
    });
    d.on("exit", (code) => reject(new Error("buckled exited with " + code)));
  });
}

/* ---- what the API says, fetched here (not by the page) ---- */

let base;
async function api(url, init) {
  const r = await fetch(base + url, init);
  return { status: r.status, body: await r.json() };
}
const positive = (a) => a.map((v) => (typeof v === "number" && v > 0 && isFinite(v) ? v : null));
const constant = (x, v) => x.map(() => v);
const param = (url, k) => new URL(url, base).searchParams.get(k);

/* Per panel: the control to change and its new value, how the page's requests
 * must look, the plotted data the API's answers give, and an invalid value. */
const PANELS = [
  { id: "tension", key: "taus", value: "0.5, 5", invalid: { key: "L", value: "-1" },
    want: (reqs) => reqs.some((r) => /\/tension\?.*tau=0\.5&n=201/.test(r.url)) && reqs.some((r) => /tau=5&n=201/.test(r.url)),
    async expected(reqs) {
      const prof = [];
      for (const tau of ["0.5", "5"]) prof.push((await api(reqs.find((r) => param(r.url, "tau") === tau && param(r.url, "n") === "201").url)).body);
      const sweep = reqs.filter((r) => param(r.url, "n") === "2");
      const sb = [];
      for (const r of sweep) sb.push((await api(r.url)).body);
      const s = prof[0].s;
      return [[s].concat(prof.flatMap((b) => [b.Phi.value, constant(s, b.Phi_bulk.value)])),
              [s].concat(prof.flatMap((b) => [b.tension.value, constant(s, b.tension_bulk.value)])),
              [sweep.map((r) => Number(param(r.url, "tau"))), positive(sb.map((b) => b.delta_R.value)), positive(sb.map((b) => b.delta_RG.value))]];
    },
    async extra(page, reqs) {
      const marks = await page.evaluate(() => buckle.panels.tension.charts.map((u) => u.spec.marks.map((m) => m.x)));
      const prof = [];
      for (const tau of ["0.5", "5"]) prof.push((await api(reqs.find((r) => param(r.url, "tau") === tau && param(r.url, "n") === "201").url)).body);
      const lam = prof.flatMap((b) => (b.lambda.value < b.L / 2 ? [b.lambda.value, b.L - b.lambda.value] : []));
      const tf = prof[0].tau_f === null ? null : prof[0].tau_f.value;
      return [lam.length === 4 && isDeepStrictEqual(marks, [lam, lam, typeof tf === "number" ? [tf] : []]),
              "λ and L − λ marked at the API's λ = " + prof.map((b) => b.lambda.value.toPrecision(4)).join(", ") + ", τ_f at " + tf];
    } },
  { id: "scene", key: "preset", value: "microtubule", select: true, invalid: { key: "L", value: "-1" },
    want: (reqs) => reqs.length === 1 && reqs[0].method === "POST" &&
      isDeepStrictEqual(JSON.parse(reqs[0].body), JSON.parse(readFileSync(docsDir + "/scene-microtubule.json", "utf8"))),
    async expected() {
      const b = (await api("/v1/scene", { method: "POST", headers: { "Content-Type": "application/json" },
                                       body: readFileSync(docsDir + "/scene-microtubule.json") })).body;
      const prof = b.times.filter((t) => t.tension_profile);
      return [[b.times.map((t) => t.t), positive(b.times.map((t) => t.tension_mid.value * 1e12)),
               positive(b.times.map((t) => t.tension_bulk.value * 1e12))],
              [prof[0].tension_profile.s.map((x) => x * 1e6)].concat(prof.map((t) => t.tension_profile.tension.value.map((f) => f * 1e12)))];
    },
    async extra(page) {
      const b = (await api("/v1/scene", { method: "POST", headers: { "Content-Type": "application/json" },
                                       body: readFileSync(docsDir + "/scene-microtubule.json") })).body;
      const rows = await page.$$eval("#panel-scene .tablewrap table tr", (trs) => trs.map((tr) => tr.textContent));
      const crit = b.times.flatMap((t) => t.effects.included.concat(t.effects.skipped).map((e) => e.criterion));
      const all = rows.join("\n");
      return [rows.length === b.times.length + 1 && crit.length > 0 && crit.every((c) => all.includes(c)) &&
              b.times.every((t) => all.includes(t.regime)),
              "the table beside the plot has one row per time (" + (rows.length - 1) + ") with the regime and all " +
              crit.length + " effect criteria of the answer"];
    } },
  { id: "bl2", key: "betas", value: "1.3, 2.7", invalid: { key: "betas", value: "3.5" },
    want: (reqs) => reqs.length === 2 && param(reqs[0].url, "beta") === "1.3" && param(reqs[1].url, "beta") === "2.7",
    async expected(reqs) {
      const bs = [];
      for (const r of reqs) bs.push((await api(r.url)).body);
      return [[bs[0].xi].concat(bs.flatMap((b) => [b.sqrt_alpha_chi, constant(b.xi, b.sqrt_alpha)]))];
    } },
  { id: "bl1", key: "alphas", value: "1, 3", invalid: { key: "alphas", value: "0.1" },
    want: (reqs) => reqs.length === 2 && param(reqs[0].url, "alpha_inf") === "1" && param(reqs[1].url, "alpha_inf") === "3",
    async expected(reqs) {
      const bs = [];
      for (const r of reqs) bs.push((await api(r.url)).body);
      return [[bs[0].xi].concat(bs.map((b) => b.chi))];
    },
    async extra(page, reqs) {
      const ac = (await api(reqs[0].url)).body.alpha_c;
      const note = await page.textContent("#panel-bl1 .note");
      return [typeof ac === "number" && note.includes("α_c") && note.includes(String(+ac.toPrecision(6))),
              "the existence bound α_c(0) = " + ac + " is printed"];
    } },
  { id: "alpha", key: "beta", value: "1.5", invalid: { key: "beta", value: "3.5" },
    want: (reqs) => reqs.some((r) => r.url === "/v1/alpha?beta=1.5") && reqs.some((r) => r.url.startsWith("/v1/alpha/curve?")),
    async expected(reqs) {
      const c = (await api(reqs.find((r) => r.url.startsWith("/v1/alpha/curve?")).url)).body;
      return [[c.beta, positive(c.alpha), positive(c.sqrt_alpha)]];
    },
    async extra(page) {
      const a = (await api("/v1/alpha?beta=1.5")).body;
      const note = await page.textContent("#panel-alpha .note");
      const spec = await page.evaluate(() => { const s = buckle.panels.alpha.charts[0].spec; return { marks: s.marks, bands: s.bands.map((b) => b.label) }; });
      return [note.includes(String(a.alpha)) && spec.marks.length === 1 && spec.marks[0].x === 1.5 && spec.marks[0].y === a.alpha &&
              spec.bands.length === 3,
              "the chosen β = 1.5 is marked at α_β = " + a.alpha + " (printed) over " + spec.bands.length + " regime bands"];
    } },
  { id: "bulk", key: "N", value: "10, 1e20", invalid: { key: "N", value: "0.5" }, drop: 1,
    want: (reqs) => reqs.length === 2 && param(reqs[0].url, "n_max") === "10" && param(reqs[1].url, "n_max") === "1e20",
    async expected(reqs) {
      const bs = [];
      for (const r of reqs) bs.push((await api(r.url)).body);
      return [[bs[0].tau].concat(bs.map((b) => positive(b.tension_over_phi1)))];
    } },
  { id: "modes", key: "tau", value: "1e-6", invalid: { key: "tau", value: "-1" },
    want: (reqs) => reqs.length === 1 && param(reqs[0].url, "tau") === "1e-6",
    async expected(reqs) {
      const b = (await api(reqs[0].url)).body;
      return [[b.mode_number, positive(b.eps), positive(b.eps0)]];
    } },
  { id: "ampl", key: "alphas", value: "3", invalid: { key: "alphas", value: "-1" },
    want: (reqs) => reqs.length === 1 && param(reqs[0].url, "alpha") === "3",
    async expected(reqs) {
      const b = (await api(reqs[0].url)).body;
      return [[b.u, positive(b.A)]];
    } },
];

/* ---- the page ---- */

const watch = { errors: [], failed: [], outside: [], bad: [] };

function observe(page) {
  page.on("console", (m) => { if (m.type() === "error") watch.errors.push({ text: m.text(), url: m.location().url }); });
  page.on("pageerror", (e) => watch.errors.push({ text: String(e), url: "" }));
  page.on("requestfailed", (r) => watch.failed.push(r.url() + " " + (r.failure() || {}).errorText));
  page.on("request", (r) => { if (!r.url().startsWith(base + "/") && !/^(data|blob):/.test(r.url())) watch.outside.push(r.url()); });
  page.on("response", (r) => { if (r.status() >= 400) watch.bad.push(r.url()); });
}

/* the API requests the page makes while fn runs */
async function recording(page, fn) {
  const reqs = [];
  const on = (r) => {
    const u = r.url().slice(base.length);
    if (r.resourceType() === "fetch") reqs.push({ url: u, method: r.method(), body: r.postData() });
  };
  page.on("request", on);
  try { await fn(); } finally { page.off("request", on); }
  return reqs;
}

const runs = (page, id) => page.evaluate((id) => buckle.panels[id].runs, id);
const waitRun = (page, id, n) => page.waitForFunction(([id, n]) => buckle.panels[id].runs > n && !buckle.panels[id].busy,
                                                      [id, n], { timeout: STEP_MS });
const allIdle = (page) => page.waitForFunction(() => window.buckle && buckle.busy === 0 &&
  Object.values(buckle.panels).every((p) => p.runs >= 1), null, { timeout: STEP_MS });
const plotted = (page, id) => page.evaluate((id) => buckle.panels[id].charts.map((u) => u.data.map((a) => Array.from(a))), id);

async function setControl(page, p, key, value, select) {
  const sel = "#" + p.id + "-" + key;
  const n = await runs(page, p.id);
  if (select) await page.selectOption(sel, value);
  else { await page.fill(sel, value); await page.press(sel, "Enter"); }
  await waitRun(page, p.id, n);
}

function sameData(got, want, drop) {
  if (got.length !== want.length) return false;
  return want.every((w, i) => isDeepStrictEqual(got[i].slice(0, got[i].length - (i === 0 ? drop || 0 : 0)), w));
}

async function csvRows(page, id) {
  return page.evaluate(async (id) => {
    const a = document.querySelector("#panel-" + id + " a.csv");
    return a ? (await (await fetch(a.href)).text()).trim().split("\n").length : -1;
  }, id);
}

async function testPanel(ctx, page, p) {
  const reqs = await recording(page, () => setControl(page, p, p.key, p.value, p.select));
  ok(reqs.length > 0 && p.want(reqs), p.id + ": changing " + p.key + " to " + p.value + " made the expected request(s) (" +
     reqs.length + ": " + (reqs[0] ? reqs[0].method + " " + reqs[0].url : "none") + ")");
  const got = await plotted(page, p.id);
  const want = await p.expected(reqs);
  ok(sameData(got, want, p.drop), p.id + ": the plotted data equal the API's answer (" + want.length + " chart(s), " +
     want.map((w) => w.length - 1 + " series × " + w[0].length).join(", ") + " points)");
  if (p.extra) {
    const [cond, msg] = await p.extra(page, reqs);
    ok(cond, p.id + ": " + msg);
  }
  const meta = await page.textContent("#panel-" + p.id + " .meta");
  ok(/compute [0-9.e+-]+ ms/.test(meta) && /(error estimate|relative error|closed form)/.test(meta) &&
     (await page.$("#panel-" + p.id + " a.api-url")) !== null,
     p.id + ": shows the API URL, the accuracy and Server-Timing (" + meta.slice(0, 90).replace(/\s+/g, " ") + "…)");
  const rows = await csvRows(page, p.id);
  ok(rows === want[0][0].length + 1, p.id + ": the CSV has a header and one row per point (" + rows + " lines)");
  await page.locator("#panel-" + p.id).screenshot({ path: outDir + "/" + p.id + ".png" });

  const href = await page.getAttribute("#panel-" + p.id + " a.permalink", "href");
  const fresh = await ctx.newPage();
  observe(fresh);
  await fresh.goto(base + href);
  await allIdle(fresh);
  const restored = await fresh.inputValue("#" + p.id + "-" + p.key);
  const again = await plotted(fresh, p.id);
  ok(restored === p.value && isDeepStrictEqual(again, got), p.id + ": the permalink " + href.slice(0, 60) +
     "… restores " + p.key + " = " + restored + " and the same data");
  await fresh.close();

  const before = await page.inputValue("#" + p.id + "-" + p.invalid.key);
  const bad = await recording(page, () => setControl(page, p, p.invalid.key, p.invalid.value, false));
  let prob = null;
  for (const r of bad) {
    const a = await api(r.url, r.method === "POST" ? { method: "POST", headers: { "Content-Type": "application/json" }, body: r.body } : undefined);
    if (a.status >= 400) { prob = a; break; }
  }
  const shown = await page.textContent("#" + p.id + "-" + p.invalid.key + "-err");
  const charts = await page.evaluate((id) => buckle.panels[id].charts.length, p.id);
  const cleared = await page.$("#panel-" + p.id + " .cleared");
  ok(prob && shown.includes(prob.body.detail) && charts === 0 && cleared !== null,
     p.id + ": " + p.invalid.key + " = " + p.invalid.value + " → " + (prob && prob.status) + " \"" + (prob && prob.body.detail) +
     "\" shown next to that control, curve cleared");
  if (p.id === "bl1") await page.locator("#panel-" + p.id).screenshot({ path: outDir + "/" + p.id + "-error.png" });
  await setControl(page, p, p.invalid.key, before, false);
  return bad.map((r) => base + r.url);
}

/* the fragment is input too: bad parts are skipped, an edited one redraws */
async function fragment(ctx) {
  const before = watch.errors.length;
  const hp = await ctx.newPage();
  observe(hp);
  await hp.goto(base + "/#tension.L=%E0%A4%A&nosuch.x=1&__proto__.x=2&=3&bl2.constructor=4&bl2.betas=1.7");
  await allIdle(hp);
  const betas = await hp.inputValue("#bl2-betas"), L = await hp.inputValue("#tension-L");
  ok(watch.errors.length === before && betas === "1.7" && L === "10",
     "a fragment with a malformed escape and unknown or prototype names is applied part by part (bl2.betas = " +
     betas + ", tension.L = " + L + ")");
  const n = await runs(hp, "ampl");
  await hp.evaluate(() => { location.hash = "#ampl.alphas=4"; });
  await waitRun(hp, "ampl", n);
  const got = await plotted(hp, "ampl");
  const want = (await api("/v1/amplification?alpha=4&u_max=2&n=201")).body;
  ok(isDeepStrictEqual(got, [[want.u, positive(want.A)]]) && (await hp.inputValue("#bl2-betas")) === "1.5, 2, 2.5",
     "editing the fragment (#ampl.alphas=4) redraws with that state and the others at their defaults");
  await hp.close();
}

async function layout(page, w, h, name) {
  await page.setViewportSize({ width: w, height: h });
  await page.waitForTimeout(300); // the charts follow the ResizeObserver
  const m = await page.evaluate(() => ({ sw: document.documentElement.scrollWidth, iw: innerWidth,
    narrow: Math.min(...Object.values(buckle.panels).flatMap((p) => p.charts.map((u) => u.width))) }));
  await page.screenshot({ path: outDir + "/" + name + ".png", fullPage: true });
  ok(m.sw <= m.iw && m.narrow >= 280, name + " " + w + "×" + h + ": no horizontal overflow (" + m.sw + " ≤ " + m.iw +
     "), narrowest chart " + m.narrow + " px");
}

async function main() {
  mkdirSync(outDir, { recursive: true });
  const { d, base: b } = await startDaemon();
  base = b;
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ["--no-sandbox", "--disable-dev-shm-usage"] });
  try {
    const ctx = await browser.newContext({ viewport: { width: 1600, height: 1000 } });
    const page = await ctx.newPage();
    observe(page);
    const icon = page.waitForResponse((r) => r.url() === base + "/favicon.svg", { timeout: STEP_MS });
    await page.goto(base + "/");
    await allIdle(page);
    ok((await icon).status() === 200, "the favicon (/favicon.svg, linked by the page) is 200");
    const ico = await page.evaluate(async () => { const r = await fetch("/favicon.ico"); return r.status + " " + r.headers.get("Content-Type"); });
    ok(ico === "200 image/svg+xml", "/favicon.ico is " + ico);
    const n = await page.evaluate(() => Object.keys(buckle.panels).length);
    ok(n === PANELS.length, "the page has " + n + " panels, the test covers " + PANELS.length);
    await page.screenshot({ path: outDir + "/dashboard.png", fullPage: true });
    const provoked = new Set();
    for (const p of PANELS) for (const u of await testPanel(ctx, page, p)) provoked.add(u);
    await fragment(ctx);
    await layout(page, 1280, 800, "laptop");
    await layout(page, 3840, 2160, "wall");
    /* chromium logs every 4xx fetch; those of the provoked problems are expected */
    const provokedLog = (e) => /^Failed to load resource: the server responded with a status of 4\d\d/.test(e.text) &&
                               watch.bad.includes(e.url);
    const errors = watch.errors.filter((e) => !provokedLog(e));
    ok(errors.length === 0, "no console errors (" + errors.length + "; " + (watch.errors.length - errors.length) +
       " logs of the provoked 4xx)" + (errors[0] ? ": " + errors[0].text : ""));
    ok(watch.failed.length === 0, "no failed requests (" + watch.failed.length + ")" + (watch.failed[0] ? ": " + watch.failed[0] : ""));
    ok(watch.outside.length === 0, "nothing loaded from outside the daemon (" + watch.outside.length + ")" +
       (watch.outside[0] ? ": " + watch.outside[0] : ""));
    const stray = watch.bad.filter((u) => !provoked.has(u));
    ok(watch.bad.length >= PANELS.length && stray.length === 0, "the only 4xx answers (" + watch.bad.length +
       ") are those provoked by the invalid values" + (stray[0] ? "; not: " + stray[0] : ""));
  } finally {
    await browser.close();
    d.kill("SIGTERM");
  }
}

const guard = setTimeout(() => { console.log("FAIL the test took over 540 s"); process.exit(1); }, 540000);
main().catch((e) => { failed++; console.log("FAIL " + (e.stack || e)); }).finally(() => {
  clearTimeout(guard);
  console.log(passed + " passed, " + failed + " failed");
  process.exit(failed ? 1 : 0);
});
