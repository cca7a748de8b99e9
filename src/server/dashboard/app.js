/* buckled dashboard (issue 14).  Every panel is a form over one or more API
 * requests of this daemon; the answers are plotted with uPlot as they come
 * (no value is computed here except unit changes and a guide slope, both
 * labelled).  The page state lives in location.hash ("panel.key=value&..."),
 * is restored on load, and every panel offers a permalink and a CSV of
 * what it plots.  window.buckle exposes the charts for the browser test. */
"use strict";

const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"];
const SUP = { "-": "⁻", "0": "⁰", "1": "¹", "2": "²", "3": "³", "4": "⁴", "5": "⁵", "6": "⁶", "7": "⁷", "8": "⁸", "9": "⁹" };
/* chart sizes follow the root font size (app.css: 13 px on a phone … 22 px on a wall display) */
const rem = () => parseFloat(getComputedStyle(document.documentElement).fontSize) || 14;
const chartHeight = () => Math.round(21 * rem());

/* ---- numbers and ticks ----------------------------------------------------------------- */

function fmt(v, digits = 4) {
  if (v === null || v === undefined) return "—";
  if (typeof v !== "number") return String(v);
  if (!isFinite(v)) return String(v);
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e-3 && a < 1e5 ? String(+v.toPrecision(digits))
                              : v.toExponential(digits - 1).replace(/\.?0+e/, "e").replace("e+", "e");
}

function pow10(k) {
  if (k >= 0 && k <= 3) return String(10 ** k);
  if (k === -1) return "0.1";
  if (k === -2) return "0.01";
  return "10" + String(k).split("").map((c) => SUP[c]).join("");
}

/* labels at the powers of ten only (uPlot puts the 2..9 minor ticks between) */
function logTicks(u, splits) {
  return splits.map((v) => {
    if (!(v > 0)) return "";
    const k = Math.round(Math.log10(v));
    return Math.abs(v / 10 ** k - 1) < 1e-9 ? pow10(k) : "";
  });
}

/* tick positions on a log axis: the powers of ten (every k-th one over many
 * decades), with the 2..9 multiples over a few; uPlot's own log splits loop
 * without end below ~1e-30 */
function logSplits(u, axisIdx, min, max) {
  if (!(min > 0 && max > min)) return [];
  const k0 = Math.floor(Math.log10(min)), k1 = Math.ceil(Math.log10(max));
  const step = Math.max(1, Math.ceil((k1 - k0) / 10));
  const out = [];
  for (let k = k0; k <= k1 && out.length < 400; k += step)
    for (let m = 1; m <= (step === 1 && k1 - k0 <= 3 ? 9 : 1); m++) {
      const v = m * 10 ** k;
      if (v >= min * (1 - 1e-12) && v <= max * (1 + 1e-12)) out.push(v);
    }
  return out;
}

function linTicks(u, splits) {
  return splits.map((v) => (v === null ? "" : fmt(v, 6)));
}

/* a log axis takes positive values only: others become gaps */
function positive(a) {
  return a.map((v) => (typeof v === "number" && v > 0 && isFinite(v) ? v : null));
}

function logspace(a, b, n) {
  if (n <= 1) return [a];
  const la = Math.log10(a), lb = Math.log10(b);
  return Array.from({ length: n }, (_, i) => +(10 ** (la + (lb - la) * i / (n - 1))).toPrecision(6));
}

function numList(s) {
  return String(s).split(/[\s,;]+/).filter((x) => x !== "");
}

/* ---- API ------------------------------------------------------------------------------------ */

class ApiError extends Error {
  constructor(problem, url) {
    super(problem.detail || problem.title || "request failed");
    this.problem = problem;
    this.url = url;
  }
}

function serverTiming(h) {
  const m = /compute;dur=([0-9.eE+-]+)/.exec(h || "");
  return m ? Number(m[1]) : null;
}

function query(path, params) {
  const q = Object.entries(params).filter(([, v]) => v !== undefined && v !== "")
    .map(([k, v]) => encodeURIComponent(k) + "=" + encodeURIComponent(String(v)).replace(/%2C/g, ","));
  return path + (q.length ? "?" + q.join("&") : "");
}

/* one request; the context records its URL, compute time and accuracy */
function makeContext() {
  const ctx = { requests: [], async call(url, init) {
    const r = await fetch(url, init);
    const text = await r.text();
    let body;
    try { body = JSON.parse(text); } catch (e) { body = { title: r.statusText, detail: text.slice(0, 200) }; }
    const rec = { url, method: (init && init.method) || "GET", body: init && init.body, status: r.status,
                  ms: serverTiming(r.headers.get("Server-Timing")), cache: r.headers.get("Cache-Status"),
                  error: body && body.accuracy ? body.accuracy.error_estimate : null };
    ctx.requests.push(rec);
    if (!r.ok) throw new ApiError(body || {}, url);
    return body;
  } };
  ctx.get = (path, params) => ctx.call(query(path, params));
  ctx.post = (path, body) => ctx.call(path, { method: "POST", headers: { "Content-Type": "application/json" },
                                               body: JSON.stringify(body) });
  /* a 422 at one point of a sweep is a gap, not a failure of the panel */
  ctx.tryGet = async (path, params) => {
    try { return await ctx.get(path, params); } catch (e) {
      if (e instanceof ApiError && e.problem.status === 422) return { problem: e.problem };
      throw e;
    }
  };
  return ctx;
}

/* ---- charts ------------------------------------------------------------------------------- */

/* vertical marks (λ, τ_f, the chosen β) and background bands (regimes), drawn
 * on uPlot's canvas through its hooks in its own coordinates */
function markPlugin(marks, bands) {
  const xpos = (u, x) => u.valToPos(x, "x", true);
  return { hooks: {
    drawClear: [(u) => {
      const ctx = u.ctx, { top, height } = u.bbox;
      for (const b of bands) {
        const x0 = Math.max(xpos(u, b.from), u.bbox.left), x1 = Math.min(xpos(u, b.to), u.bbox.left + u.bbox.width);
        if (!(x1 > x0)) continue;
        ctx.fillStyle = b.color;
        ctx.fillRect(x0, top, x1 - x0, height);
        ctx.fillStyle = "#555";
        ctx.font = Math.round(0.85 * rem() * devicePixelRatio) + "px sans-serif";
        ctx.fillText(b.label, x0 + 4 * devicePixelRatio, top + 14 * devicePixelRatio);
      }
    }],
    draw: [(u) => {
      const ctx = u.ctx, { top, height } = u.bbox;
      for (const m of marks) {
        const x = xpos(u, m.x);
        if (!(x >= u.bbox.left && x <= u.bbox.left + u.bbox.width)) continue;
        ctx.save();
        ctx.strokeStyle = m.color;
        ctx.lineWidth = devicePixelRatio * 1.2;
        ctx.setLineDash([5 * devicePixelRatio, 4 * devicePixelRatio]);
        ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, top + height); ctx.stroke();
        if (m.y !== undefined) {
          ctx.setLineDash([]); ctx.fillStyle = m.color; ctx.beginPath();
          ctx.arc(x, u.valToPos(m.y, "y", true), 4.5 * devicePixelRatio, 0, 2 * Math.PI); ctx.fill();
        }
        if (m.label) {
          ctx.fillStyle = m.color; ctx.font = Math.round(0.8 * rem() * devicePixelRatio) + "px sans-serif";
          ctx.fillText(m.label, x + 3 * devicePixelRatio, top + height - 6 * devicePixelRatio);
        }
        ctx.restore();
      }
    }],
  } };
}

function axisOpts(label, log) {
  const r = rem();
  const a = { label, values: log ? logTicks : linTicks, size: Math.round(4.4 * r), labelSize: Math.round(1.6 * r), gap: 4,
              font: Math.round(0.85 * r) + "px system-ui, sans-serif", labelFont: "bold " + Math.round(0.92 * r) + "px system-ui, sans-serif" };
  if (log) Object.assign(a, { splits: logSplits, filter: (u, splits) => splits });
  return a;
}

/* spec: {title, x: {label, log, range}, y: {label, log}, series: [{label, color, dash, width}],
 *        data: [x, y1, ...], marks, bands} -> a uPlot in host */
function drawChart(host, spec) {
  const series = [{ label: spec.x.label }].concat(spec.series.map((s) => ({
    label: s.label, stroke: s.color, width: s.width || 2, dash: s.dash, spanGaps: false,
    points: { show: !!s.points, size: 6, fill: s.color },
    value: (u, v) => fmt(v, 6) })));
  const xs = { time: false, distr: spec.x.log ? 3 : 1 };
  if (spec.x.range) xs.range = () => spec.x.range;
  const opts = {
    title: spec.title, width: Math.max(280, host.clientWidth), height: chartHeight(),
    scales: { x: xs, y: { distr: spec.y.log ? 3 : 1 } },
    axes: [axisOpts(spec.x.label, spec.x.log), axisOpts(spec.y.label, spec.y.log)],
    series, legend: { live: true },
    plugins: [markPlugin(spec.marks || [], spec.bands || [])],
  };
  const u = new uPlot(opts, spec.data, host);
  u.spec = spec;
  u.rem = rem();
  return u;
}

function csvOf(spec) {
  const head = [spec.x.label].concat(spec.series.map((s) => s.label));
  const rows = [head.map((h) => '"' + h.replace(/"/g, '""') + '"').join(",")];
  for (let i = 0; i < spec.data[0].length; i++)
    rows.push(spec.data.map((col) => (col[i] === null || col[i] === undefined ? "" : String(col[i]))).join(","));
  return rows.join("\n") + "\n";
}

/* ---- panels: controls, state, runs ------------------------------------------------------ */

const PANELS = [];
const buckle = { panels: {}, runsStarted: 0, busy: 0 };
window.buckle = buckle;

function el(tag, attrs = {}, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v; else if (k === "text") e.textContent = v; else e.setAttribute(k, v);
  }
  for (const k of kids) if (k !== null && k !== undefined) e.append(k);
  return e;
}

function buildControl(p, c) {
  const id = p.def.id + "-" + c.key;
  let input;
  if (c.options) {
    input = el("select", { id, name: c.key });
    for (const o of c.options) input.append(el("option", { value: o, text: o }));
  } else {
    input = el("input", { id, name: c.key, type: "text", spellcheck: "false", autocomplete: "off",
                          class: c.list ? "list" : "" });
  }
  input.value = c.value;
  const wrap = el("label", { class: "ctl", "data-key": c.key, title: c.hint || "" },
                  el("span", { class: "name", text: c.label }), input,
                  el("span", { class: "err", id: id + "-err", role: "alert" }));
  if (c.options) input.addEventListener("change", () => { if (c.onchange) c.onchange(p); run(p); });
  p.inputs[c.key] = input;
  p.wraps[c.key] = wrap;
  return wrap;
}

function buildPanel(def) {
  const p = { def, inputs: {}, wraps: {}, charts: [], seq: 0, runs: 0, busy: false };
  const form = el("form", { novalidate: "" });
  for (const c of def.controls) form.append(buildControl(p, c));
  form.append(el("button", { type: "submit", text: "Plot" }));
  form.addEventListener("submit", (ev) => { ev.preventDefault(); run(p); });
  p.err = el("div", { class: "panel-err", role: "alert" });
  p.chartsEl = el("div", { class: "charts" });
  p.note = el("div", { class: "note" });
  p.meta = el("div", { class: "meta" });
  let body = p.chartsEl;
  if (def.table) {
    p.tableEl = el("div", { class: "tablewrap" });
    body = def.table === "beside" ? el("div", { class: "split" }, p.chartsEl, p.tableEl)
                                  : el("div", {}, p.chartsEl, p.tableEl);
  }
  p.el = el("section", { class: "panel" + (def.wide ? " wide" : ""), id: "panel-" + def.id },
            el("h2", { text: def.title }), form, p.err, body, p.note, p.meta);
  PANELS.push(p);
  buckle.panels[def.id] = p;
  return p;
}

function values(p) {
  const v = {};
  for (const c of p.def.controls) v[c.key] = p.inputs[c.key].value.trim();
  return v;
}

function visibleFor(p, v) {
  for (const c of p.def.controls) p.wraps[c.key].hidden = !!(c.when && !c.when(v));
}

/* location.hash = "panel.key=value&..." with the values that differ from the defaults */
function saveState() {
  const parts = [];
  for (const p of PANELS)
    for (const c of p.def.controls) {
      const v = p.inputs[c.key].value.trim();
      if (v !== String(c.value)) parts.push(encodeURIComponent(p.def.id + "." + c.key) + "=" + encodeURIComponent(v));
    }
  const hash = parts.length ? "#" + parts.join("&") : "";
  history.replaceState(null, "", location.pathname + location.search + hash);
  for (const p of PANELS) if (p.permalink) p.permalink.href = location.pathname + hash;
}

/* every field from the fragment, the others at their defaults; a part that
 * does not decode or names no field is ignored */
function loadState() {
  for (const p of PANELS) for (const c of p.def.controls) p.inputs[c.key].value = c.value;
  const h = location.hash.replace(/^#/, "");
  for (const part of h ? h.split("&") : []) {
    const i = part.indexOf("=");
    let name, value;
    try { name = decodeURIComponent(part.slice(0, i)); value = decodeURIComponent(part.slice(i + 1)); } catch (e) { continue; }
    const [pid, key] = name.split(".");
    const p = i > 0 && Object.hasOwn(buckle.panels, pid) ? buckle.panels[pid] : null;
    if (p && Object.hasOwn(p.inputs, key)) p.inputs[key].value = value;
  }
}

function clearErrors(p) {
  p.err.textContent = "";
  for (const c of p.def.controls) {
    p.wraps[c.key].classList.remove("bad");
    p.wraps[c.key].querySelector(".err").textContent = "";
  }
}

/* the control an RFC 9457 problem names (its `param`), or the panel */
function showError(p, e) {
  const prob = e instanceof ApiError ? e.problem : { detail: String(e && e.message || e) };
  const param = prob.param || "";
  const c = p.def.controls.find((c) => (c.params || [c.key]).includes(param));
  const text = (prob.status ? prob.status + " " : "") + (prob.detail || prob.title || "error");
  if (c && !p.wraps[c.key].hidden) {
    p.wraps[c.key].classList.add("bad");
    p.wraps[c.key].querySelector(".err").textContent = text;
  } else {
    p.err.textContent = (param ? param + ": " : "") + text;
  }
}

function destroyCharts(p) {
  for (const u of p.charts) u.destroy();
  p.charts = [];
  p.chartsEl.textContent = "";
}

async function run(p) {
  const v = values(p);
  visibleFor(p, v);
  clearErrors(p);
  const seq = ++p.seq;
  const ctx = makeContext();
  p.busy = true; buckle.busy++; buckle.runsStarted++;
  p.el.classList.add("busy");
  try {
    const out = await p.def.run(v, ctx);
    if (seq === p.seq) render(p, out, ctx);
  } catch (e) {
    if (seq === p.seq) fail(p, e, ctx);
    if (!(e instanceof ApiError)) console.warn(e);
  } finally {
    p.busy = false; buckle.busy--; p.runs++;
    p.el.classList.remove("busy");
    saveState();
  }
}

/* an error: the stale curves go, the message stands next to its control */
function fail(p, e, ctx) {
  destroyCharts(p);
  showError(p, e);
  p.chartsEl.append(el("div", { class: "chart" }, el("div", { class: "cleared",
    text: "No curve: the last request failed (" + (e.message || e) + ")" })));
  if (p.tableEl) p.tableEl.textContent = "";
  p.note.textContent = "";
  p.lastOut = null;
  renderMeta(p, ctx, []);
}

function render(p, out, ctx) {
  destroyCharts(p);
  for (const spec of out.charts) {
    const host = el("div", { class: "chart" });
    p.chartsEl.append(host);
    p.charts.push(drawChart(host, spec));
  }
  if (p.tableEl) { p.tableEl.textContent = ""; if (out.table) p.tableEl.append(out.table); }
  p.note.textContent = out.note || "";
  p.lastOut = out;
  renderMeta(p, ctx, out.charts);
}

function renderMeta(p, ctx, specs) {
  p.meta.textContent = "";
  const reqs = ctx.requests;
  if (reqs.length) {
    const first = reqs[0];
    const api = first.method === "POST"
      ? el("span", {}, "API: POST ", el("a", { href: "/openapi.yaml", class: "api-url", text: first.url }), " with the body ",
           el("a", { href: URL.createObjectURL(new Blob([first.body], { type: "application/json" })),
                     download: p.def.id + ".json", class: "api-body", text: p.def.id + ".json" }))
      : el("span", {}, "API: ", el("a", { href: first.url, class: "api-url", target: "_blank", text: first.url }));
    p.meta.append(api);
    if (reqs.length > 1) {
      const all = el("details", { class: "urls" }, el("summary", { text: "and " + (reqs.length - 1) + " more requests" }));
      for (const r of reqs.slice(1)) all.append(el("div", {}, el("a", { href: r.url, target: "_blank", text: r.url })));
      p.meta.append(all);
    }
    const errs = reqs.map((r) => r.error).filter((x) => typeof x === "number");
    const acc = p.def.accuracy ? p.def.accuracy(p.lastOut) : null;
    p.meta.append(el("span", { class: "accuracy", text: acc !== null && acc !== undefined ? acc :
      errs.length ? "error estimate ≤ " + fmt(Math.max(...errs), 2) + " (accuracy.error_estimate)"
                  : "accuracy: closed form (no estimate)" }));
    const ms = reqs.map((r) => r.ms).filter((x) => typeof x === "number");
    const hits = reqs.filter((r) => /hit/.test(r.cache || "")).length;
    p.meta.append(el("span", { class: "timing", text: ms.length ?
      "compute " + fmt(ms.reduce((a, b) => a + b, 0), 3) + " ms over " + reqs.length + " request" +
      (reqs.length > 1 ? "s" : "") + (hits ? " (" + hits + " cache hit" + (hits > 1 ? "s" : "") + ")" : "") +
      " (Server-Timing)" : "Server-Timing: not sent" }));
  }
  specs.forEach((spec, i) => {
    const url = URL.createObjectURL(new Blob([csvOf(spec)], { type: "text/csv" }));
    p.meta.append(el("a", { href: url, download: p.def.id + (specs.length > 1 ? "-" + (i + 1) : "") + ".csv",
                            class: "csv", text: "CSV: " + spec.title }));
  });
  p.permalink = el("a", { href: location.href, class: "permalink", text: "permalink" });
  p.meta.append(p.permalink);
}

/* ---- the panels ------------------------------------------------------------------------------ */

const isPower = (v) => v.spectrum === "power";
const isThermal = (v) => v.spectrum === "thermal";
const isTable = (v) => v.spectrum === "table";

function tensionSpectrum(v) {
  const q = { spectrum: v.spectrum };
  if (isPower(v)) Object.assign(q, { beta: v.beta, Lambda: v.Lambda });
  if (isThermal(v)) q.lp = v.lp;
  if (isTable(v)) Object.assign(q, { q: numList(v.q).join(","), eps: numList(v.eps).join(",") });
  else Object.assign(q, { qmin: v.qmin, qmax: v.qmax, modes: v.modes });
  return q;
}

/* a number of the wire, or the value of a {value, error} pair (docs/API.md "Names") */
const V = (x) => (x !== null && typeof x === "object" && "value" in x ? x.value : x);

function constant(x, v) { return x.map(() => (typeof V(v) === "number" ? V(v) : null)); }

function tensionProfiles(v, profiles) {
  const L = profiles[0].L, s = profiles[0].s;
  const marks = [];
  profiles.forEach((r, i) => {
    const lam = V(r.lambda);
    if (typeof lam === "number" && lam < L / 2) {
      marks.push({ x: lam, color: COLORS[i % 8], label: "λ" });
      marks.push({ x: L - lam, color: COLORS[i % 8] });
    }
  });
  const sym = { Phi: "Φ", tension: "φ" };
  const one = (key, title, ylabel) => ({
    title, x: { label: "s (reduced length)" }, y: { label: ylabel }, marks,
    series: profiles.flatMap((r, i) => [
      { label: sym[key] + " at τ = " + fmt(r.tau), color: COLORS[i % 8] },
      { label: sym[key] + "_bulk at τ = " + fmt(r.tau), color: COLORS[i % 8], dash: [6, 4], width: 1 }]),
    data: [s].concat(profiles.flatMap((r) => [V(r[key]), constant(s, r[key + "_bulk"])])) });
  return [one("Phi", "Φ(s) = ∫φ dτ along the rod, bulk dashed, λ marked", "Φ (reduced)"),
          one("tension", "φ(s) = ∂Φ/∂τ, tension (compressive > 0), bulk dashed", "φ = f/κ (reduced)")];
}

function tensionSweep(taus, sweep, tau_f) {
  const ok = sweep.filter((r) => !r.problem).length;
  const marks = typeof tau_f === "number" ? [{ x: tau_f, color: "#444", label: "τ_f" }] : [];
  return { ok, spec: {
    title: "δR∥(τ) and δR_G∥(τ), log–log, τ_f marked", x: { label: "τ (reduced time)", log: true },
    y: { label: "δR∥, δR_G∥ (reduced length)", log: true }, marks,
    series: [{ label: "δR∥", color: COLORS[0], points: true }, { label: "δR_G∥", color: COLORS[1], points: true }],
    data: [taus, positive(sweep.map((r) => V(r.delta_R))), positive(sweep.map((r) => V(r.delta_RG)))] } };
}

function tensionTable(rows) {
  const t = el("table", {}, el("tr", {}, ...["τ", "regime", "Φ_bulk", "φ_bulk", "φ(L/2)", "λ", "λ/L", "τ_f",
                                             "δR∥", "δR_G∥"].map((h) => el("th", { text: h, class: h === "regime" ? "" : "num" }))));
  for (const r of rows)
    t.append(el("tr", {}, ...[r.tau, r.regime, V(r.Phi_bulk), V(r.tension_bulk), V(r.tension_mid), V(r.lambda), r.lambda_over_L,
                                r.tau_f === null ? (r.tau_f_detail || "none") : V(r.tau_f), V(r.delta_R), V(r.delta_RG)]
      .map((x) => el("td", { class: typeof x === "number" ? "num" : "", text: fmt(x, 5) }))));
  return t;
}

buildPanel({
  id: "tension", title: "Tension profile of a free rod — GET /tension", wide: true, table: "below",
  controls: [
    { key: "spectrum", label: "spectrum ε⁰(q)", value: "power", options: ["power", "thermal", "table"] },
    { key: "beta", label: "β", value: "2", when: isPower },
    { key: "Lambda", label: "Λ", value: "1", when: isPower },
    { key: "lp", label: "ℓp (reduced)", value: "1", when: isThermal },
    { key: "q", label: "table q", value: "0.1,1,10,100", list: true, when: isTable },
    { key: "eps", label: "table ε⁰", value: "10,1,0.01,1e-4", list: true, when: isTable },
    { key: "qmin", label: "q_min (0 = none)", value: "0", when: (v) => !isTable(v) },
    { key: "qmax", label: "q_max (0 = none)", value: "0", when: (v) => !isTable(v) },
    { key: "modes", label: "modes", value: "continuum", options: ["continuum", "discrete"], when: (v) => !isTable(v) },
    { key: "L", label: "L (reduced)", value: "10" },
    { key: "taus", label: "τ (several, overlaid)", value: "0.1, 1, 10", list: true, params: ["tau"] },
    { key: "n", label: "points along s", value: "201" },
    { key: "sweep", label: "δR sweep τ_min, τ_max, points", value: "1e-4, 1e8, 25", list: true },
    { key: "tol", label: "tol (empty: 1e-10)", value: "" },
  ],
  async run(v, ctx) {
    const base = Object.assign(tensionSpectrum(v), { L: v.L, tol: v.tol });
    const taus = numList(v.taus);
    const profiles = await Promise.all(taus.map((tau) => ctx.get("/v1/tension", Object.assign({}, base, { tau, n: v.n }))));
    const [a, b, k] = numList(v.sweep).map(Number);
    if (!(a > 0 && b > a && k >= 2 && k <= 200))
      throw new ApiError({ detail: "the sweep needs 0 < τ_min < τ_max and 2 to 200 points", param: "sweep" }, "");
    const stau = logspace(a, b, k);
    const sweep = await Promise.all(stau.map((tau) => ctx.tryGet("/v1/tension", Object.assign({}, base, { tau, n: 2 }))));
    const tau_f = V(profiles[0].tau_f);
    const sw = tensionSweep(stau, sweep, tau_f);
    const miss = sweep.find((r) => r.problem);
    const fails = profiles.flatMap((r) => (Array.isArray(r.checks) ? r.checks : []).filter((c) => c && c.holds === false)
      .map((c) => "τ = " + fmt(r.tau) + ": " + c.assumption + " fails (" + c.criterion + ")"));
    return { charts: tensionProfiles(v, profiles).concat([sw.spec]), table: tensionTable(profiles),
             profiles, sweep, note: "τ_f = " + (tau_f === null ? "none (" + profiles[0].tau_f_detail + ")" : fmt(tau_f, 5)) +
             " (λ(τ_f) = L); λ = " + profiles.map((r) => fmt(V(r.lambda))).join(", ") + " (" + profiles[0].lambda_def + "); " +
             "sweep: " + sw.ok + " of " + stau.length + " τ solved" + (miss ? "; the others: " + miss.problem.detail : "") +
             (fails.length ? "; " + fails.join("; ") : "") };
  },
});

/* ---- scene in SI units ---- */

function presets() {
  const out = {};
  for (const name of ["actin", "microtubule"]) out[name] = JSON.parse(document.getElementById("scene-" + name).textContent);
  return out;
}
const PRESETS = presets();
const numText = (x) => (x !== 0 && (Math.abs(x) < 1e-3 || Math.abs(x) >= 1e5) ? x.toExponential() : String(x));

function fillScene(p) {
  const s = PRESETS[p.inputs.preset.value];
  p.inputs.L.value = numText(s.rod.L);
  p.inputs.lp.value = numText(s.rod.lp);
  p.inputs.eta.value = numText(s.solvent.eta);
  p.inputs.T.value = numText(s.solvent.T);
  p.inputs.times.value = s.times.map(numText).join(", ");
}

/* the preset's body with the form's values (numbers as typed; a non-number is sent as text for the API to refuse) */
function sceneBody(v) {
  const body = JSON.parse(JSON.stringify(PRESETS[v.preset]));
  const num = (s) => (s !== "" && isFinite(Number(s)) ? Number(s) : s);
  body.rod.L = num(v.L);
  body.rod.lp = num(v.lp);
  body.solvent.eta = num(v.eta);
  body.solvent.T = num(v.T);
  body.times = numList(v.times).map(num);
  return body;
}

const PN = 1e12, UM = 1e6, NM = 1e9;
const val = (x, scale) => (x && typeof x.value === "number" ? x.value * scale : null);

function effectsCell(t) {
  const td = el("td", { class: "effects" });
  const e = t.effects || {};
  for (const x of e.included || []) td.append(el("div", { class: "inc", text: "✓ " + x.effect + ": " + x.criterion }));
  for (const x of e.skipped || []) td.append(el("div", { class: "skip", text: "– " + x.effect + ": " + x.criterion }));
  for (const c of t.checks || []) if (!c.holds) td.append(el("div", { class: "fails", text: "✗ " + c.assumption + ": " + c.criterion }));
  return td;
}

function sceneTable(res) {
  const t = el("table", {}, el("tr", {}, ...["t (s)", "stage (regime, modes)", "f(L/2) (pN)", "f_bulk (pN)",
    "λ (µm)", "δR∥ (nm)", "τ/τ_f", "effects included ✓ / skipped – (criteria), failed checks ✗"].map((h) => el("th", { text: h }))));
  for (const r of res.times) {
    if (r.error) {
      t.append(el("tr", {}, el("td", { class: "num", text: fmt(r.t) }),
                  el("td", { colspan: "7", class: "fails", text: r.error.type + ": " + r.error.detail })));
      continue;
    }
    const cells = [r.t, r.stage + " (" + r.regime + ", " + r.modes + ")", val(r.tension_mid, PN), val(r.tension_bulk, PN),
                   val(r.lambda, UM), val(r.delta_R, NM), r.tau_over_tau_f];
    t.append(el("tr", {}, ...cells.map((x) => el("td", { class: typeof x === "number" ? "num" : "", text: fmt(x, 4) })),
                effectsCell(r)));
  }
  return t;
}

buildPanel({
  id: "scene", title: "A scene in SI units — POST /scene", wide: true, table: "beside",
  controls: [
    { key: "preset", label: "filament (docs/scene-*.json)", value: "actin", options: ["actin", "microtubule"],
      onchange: fillScene },
    { key: "L", label: "length L (m)", value: numText(PRESETS.actin.rod.L), params: ["rod.L"] },
    { key: "lp", label: "persistence length ℓp (m)", value: numText(PRESETS.actin.rod.lp), params: ["rod.lp", "rod.kappa"] },
    { key: "T", label: "temperature T (K)", value: numText(PRESETS.actin.solvent.T), params: ["solvent.T"] },
    { key: "eta", label: "viscosity η (Pa·s)", value: numText(PRESETS.actin.solvent.eta), params: ["solvent.eta"] },
    { key: "times", label: "times t (s)", value: PRESETS.actin.times.map(numText).join(", "), list: true, params: ["times"] },
  ],
  async run(v, ctx) {
    const res = await ctx.post("/v1/scene", sceneBody(v));
    const ts = res.times.map((r) => r.t);
    const tf = res.t_f && typeof res.t_f.value === "number" ? res.t_f.value : null;
    const spec = {
      title: "tension at mid-rod and in the bulk (pN) against t, log–log, t_f marked",
      x: { label: "t (s)", log: true }, y: { label: "f (pN)", log: true },
      marks: tf !== null ? [{ x: tf, color: "#444", label: "t_f" }] : [],
      series: [{ label: "f(L/2) (pN)", color: COLORS[0], points: true }, { label: "f_bulk (pN)", color: COLORS[1], dash: [6, 4], points: true }],
      data: [ts, positive(res.times.map((r) => val(r.tension_mid, PN))), positive(res.times.map((r) => val(r.tension_bulk, PN)))] };
    const u = res.units || {};
    const withProfile = res.times.filter((r) => r.tension_profile && Array.isArray(r.tension_profile.s));
    const charts = [spec];
    if (withProfile.length) charts.push({
      title: "tension profile f(s) (pN) along the rod, one curve per time", x: { label: "s (µm)" }, y: { label: "f (pN)" },
      series: withProfile.map((r, i) => ({ label: "t = " + fmt(r.t) + " s", color: COLORS[i % 8] })),
      data: [withProfile[0].tension_profile.s.map((x) => x * UM)].concat(withProfile.map((r) => r.tension_profile.tension.value.map((f) => f * PN))) });
    return { charts, table: sceneTable(res), scene: res,
             note: "κ = " + fmt(u.kappa) + " J·m, ζ⊥ = " + fmt(u.zeta_perp) + " Pa·s, t_f = " + (tf === null ? "none" : fmt(tf) + " s") +
                   ", stored length " + fmt(res.stored_length) + " m; errors per value in the JSON ({value, error})" };
  },
  accuracy(out) {
    if (!out) return null;
    let worst = 0;
    for (const r of out.scene.times)
      for (const k of ["tension_mid", "tension_bulk", "lambda", "delta_R", "delta_RG"])
        if (r[k] && r[k].value) worst = Math.max(worst, Math.abs(r[k].error / r[k].value));
    return "largest relative error ≤ " + fmt(worst, 2) + " ({value, error}; tol " + fmt(out.scene.tol, 2) + ")";
  },
});

/* ---- boundary layers ---- */

buildPanel({
  id: "bl2", title: "Boundary layer type II — √α_β χ_β(ξ), GET /profile?type=II",
  controls: [
    { key: "betas", label: "β (several, 1 < β < 3)", value: "1.5, 2, 2.5", list: true, params: ["beta"] },
    { key: "xi_max", label: "ξ_max", value: "10" },
    { key: "n", label: "points", value: "201" },
  ],
  async run(v, ctx) {
    const rs = await Promise.all(numList(v.betas).map((beta) => ctx.get("/v1/profile", { type: "II", beta, xi_max: v.xi_max, n: v.n })));
    return { charts: [{
      title: "√α_β χ_β(ξ) (Eq. identify-alfa), √α_β dashed", x: { label: "ξ = s/λ_β" }, y: { label: "√α_β χ_β" },
      series: rs.flatMap((r, i) => [{ label: "β = " + fmt(r.beta), color: COLORS[i % 8] },
                                    { label: "√α_β, β = " + fmt(r.beta), color: COLORS[i % 8], dash: [6, 4], width: 1 }]),
      data: [rs[0].xi].concat(rs.flatMap((r) => [r.sqrt_alpha_chi, constant(r.xi, r.sqrt_alpha)])) }],
      note: rs.map((r) => "β = " + fmt(r.beta) + ": α_β = " + fmt(r.alpha, 6) + ", δ = " + fmt(r.delta)).join("; ") };
  },
});

buildPanel({
  id: "bl1", title: "Boundary layer type I — χ(ξ), GET /profile?type=I",
  controls: [
    { key: "beta", label: "β (< 1)", value: "0" },
    { key: "alphas", label: "α∞ (several)", value: "0.5, 1, 2, 5", list: true, params: ["alpha_inf"] },
    { key: "xi_max", label: "ξ_max", value: "5" },
    { key: "n", label: "points", value: "201" },
  ],
  async run(v, ctx) {
    const rs = await Promise.all(numList(v.alphas).map((alpha_inf) =>
      ctx.get("/v1/profile", { type: "I", beta: v.beta, alpha_inf, xi_max: v.xi_max, n: v.n })));
    const ac = rs[0].alpha_c;
    return { charts: [{
      title: "χ(ξ) for several α∞ (Sec. ass)", x: { label: "ξ = s/λ" }, y: { label: "χ" },
      series: rs.map((r, i) => ({ label: "α∞ = " + fmt(r.alpha_inf), color: COLORS[i % 8] })),
      data: [rs[0].xi].concat(rs.map((r) => r.chi)) }],
      note: typeof ac === "number" ? "existence bound: a profile needs α∞ > α_c(β = " + fmt(rs[0].beta) + ") = " + fmt(ac, 6) +
                                     " (a smaller α∞ is refused, the message stands at α∞)"
                                   : "no existence bound at this β (α_c applies for −1 < β < 1)" };
  },
});

/* ---- α_β against β ---- */

buildPanel({
  id: "alpha", title: "Similarity amplitude α_β against β — GET /alpha/curve, /alpha",
  controls: [
    { key: "beta", label: "chosen β", value: "2" },
    { key: "beta_min", label: "curve β_min", value: "1.02" },
    { key: "beta_max", label: "curve β_max", value: "2.98" },
    { key: "n", label: "points", value: "97" },
  ],
  async run(v, ctx) {
    const [c, a] = await Promise.all([ctx.get("/v1/alpha/curve", { beta_min: v.beta_min, beta_max: v.beta_max, n: v.n }),
                                      ctx.get("/v1/alpha", { beta: v.beta })]);
    const lo = Math.min(0.5, c.beta[0] - 0.2, a.beta - 0.2), hi = Math.max(3.5, c.beta[c.beta.length - 1] + 0.2, a.beta + 0.2);
    return { charts: [{
      title: "α_β and √α_β (Eq. nondimforce); chosen β marked", x: { label: "β (ε⁰ ∝ q^−β)", range: [lo, hi] },
      y: { label: "α_β, √α_β", log: true },
      bands: [{ from: -1e9, to: 1, color: "rgba(255,193,7,.13)", label: "type I (β < 1)" },
              { from: 1, to: 3, color: "rgba(33,150,243,.08)", label: "type II (1 < β < 3)" },
              { from: 3, to: 1e9, color: "rgba(76,175,80,.13)", label: "ground state (β ≥ 3)" }],
      marks: [{ x: a.beta, y: a.alpha, color: COLORS[3], label: "β = " + fmt(a.beta) }],
      series: [{ label: "α_β", color: COLORS[0] }, { label: "√α_β", color: COLORS[1] }],
      data: [c.beta, positive(c.alpha), positive(c.sqrt_alpha)] }],
      chosen: a,
      note: "β = " + fmt(a.beta) + " (regime " + a.regime + "): α_β = " + a.alpha + ", √α_β = " + a.sqrt_alpha +
            ", ψ∞ = " + fmt(a.psi_inf, 8) + "; exponents: tension " + fmt(a.exponents.tension) + ", boundary layer " +
            fmt(a.exponents.boundary_layer) };
  },
});

/* ---- confined rod ---- */

const confinedControls = (nvalue, nlabel) => [
  { key: "spectrum", label: "spectrum ε⁰_n", value: "flat", options: ["flat", "power", "peaked"] },
  { key: "N", label: nlabel, value: nvalue, list: true, params: ["n_max"] },
  { key: "beta", label: "β", value: "1", when: (v) => v.spectrum === "power" },
  { key: "n0", label: "n0", value: "10", when: (v) => v.spectrum === "peaked" },
  { key: "w", label: "w", value: "2", when: (v) => v.spectrum === "peaked" },
];
function confinedSpectrum(v) {
  const q = { spectrum: v.spectrum };
  if (v.spectrum === "power") q.beta = v.beta;
  if (v.spectrum === "peaked") Object.assign(q, { n0: v.n0, w: v.w });
  return q;
}

buildPanel({
  id: "bulk", title: "Confined rod — φ/φ₁ against τ/τ₀, GET /bulk",
  controls: confinedControls("100, 1e6, 1e20", "N (several, up to 1e300)").concat([
    { key: "tau_min", label: "τ_min", value: "1e-12" },
    { key: "tau_max", label: "τ_max", value: "1e3" },
    { key: "n", label: "points", value: "200" }]),
  async run(v, ctx) {
    const rs = await Promise.all(numList(v.N).map((N) =>
      ctx.get("/v1/bulk", Object.assign(confinedSpectrum(v), { n_max: N, tau_min: v.tau_min, tau_max: v.tau_max, n: v.n }))));
    const tau = rs[0].tau, last = rs[rs.length - 1].tension_over_phi1;
    const i0 = last.findIndex((y) => y > 0);
    const guide = i0 < 0 ? tau.map(() => null) : tau.map((t) => last[i0] * Math.sqrt(tau[i0] / t) * 2);
    return { charts: [{
      title: "φ/φ₁ (τ₀ = l⁴, φ₁ = (π/l)²), log–log: the −1/2 slope and the staircase", x: { label: "τ/τ₀", log: true },
      y: { label: "φ/φ₁", log: true },
      series: rs.map((r, i) => ({ label: "N = " + fmt(r.spectrum.n_max), color: COLORS[i % 8] }))
        .concat([{ label: "guide ∝ τ^−1/2 (not from the API)", color: "#888", dash: [3, 3], width: 1 }]),
      data: [tau].concat(rs.map((r) => positive(r.tension_over_phi1)), [guide]) }] };
  },
});

buildPanel({
  id: "modes", title: "Confined rod — the bow wave ε_n(τ), GET /modes",
  controls: confinedControls("1e6", "N").concat([{ key: "tau", label: "τ/τ₀", value: "1e-8" }]),
  async run(v, ctx) {
    const r = await ctx.get("/v1/modes", Object.assign(confinedSpectrum(v), { n_max: v.N, tau: v.tau }));
    return { charts: [{
      title: "ε_n(τ) at τ = " + fmt(r.tau) + ", ε⁰_n dashed (normalised)", x: { label: "mode n (q_n = nπ/l)", log: true },
      y: { label: "ε_n (stored length per mode)", log: true },
      series: [{ label: "ε_n(τ)", color: COLORS[0] }, { label: "ε⁰_n", color: COLORS[1], dash: [6, 4], width: 1 }],
      data: [r.mode_number, positive(r.eps), positive(r.eps0)] }],
      note: r.mode_number.length + " rows (" + r.rows_rule + "); stride " + fmt(r.stride) + ", dominant mode " + r.dominant_mode +
            ", φ/φ₁ = " + fmt(r.tension_over_phi1, 6) };
  },
});

/* ---- amplification ---- */

buildPanel({
  id: "ampl", title: "Amplification factor A(q/Q) — GET /amplification",
  controls: [
    { key: "alphas", label: "α = τQ⁴ (several)", value: "0.5, 1, 2, 5", list: true, params: ["alpha"] },
    { key: "u_max", label: "u_max = (q/Q)_max", value: "2" },
    { key: "n", label: "points", value: "201" },
  ],
  async run(v, ctx) {
    const rs = await Promise.all(numList(v.alphas).map((alpha) => ctx.get("/v1/amplification", { alpha, u_max: v.u_max, n: v.n })));
    return { charts: [{
      title: "A(u) = exp[2αu²(2 − u²)] (Eq. ampl-scalingform2), log scale", x: { label: "u = q/Q" },
      y: { label: "A", log: true },
      series: rs.map((r, i) => ({ label: "α = " + fmt(r.alpha), color: COLORS[i % 8] })),
      data: [rs[0].u].concat(rs.map((r) => positive(r.A))) }] };
  },
});

/* ---- start ---- */

function start() {
  const main = document.getElementById("panels");
  for (const p of PANELS) main.append(p.el);
  loadState();
  /* an edited address (or Back) redraws with its state */
  addEventListener("hashchange", () => { loadState(); PANELS.forEach(run); });
  /* a new width resizes the charts; a new root font size (app.css scales it
   * with the viewport) remakes them with axes to match */
  new ResizeObserver(() => {
    for (const p of PANELS) p.charts = p.charts.map((u) => {
      const host = u.root.parentElement;
      if (u.rem !== rem()) { u.destroy(); return drawChart(host, u.spec); }
      const w = Math.max(280, host.clientWidth);
      if (Math.abs(w - u.width) > 2) u.setSize({ width: w, height: chartHeight() });
      return u;
    });
  }).observe(main);
  return Promise.all(PANELS.map(run));
}
buckle.ready = start();
