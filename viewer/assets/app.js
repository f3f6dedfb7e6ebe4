// uam view: the page. Poses are dragged here; every motion comes from the server (api.js), so
// what is drawn is what `uam eval` answers on the same poses.
import * as api from "./api.js";
import {
  METHOD_COLOURS, decode, definedOn, encode, keyTimes, motionLine, poses,
} from "./config.js";
import { View2D, View3D, fitView } from "./view.js";
import { animationSvg, fitted, loadShape, shapeSvg } from "./shape.js";

const TRAIL_SAMPLES = 121; // frames per trail over the t range
const READOUT_SAMPLES = 9; // times at which K(t) is compared with K at the current t
const EXISTENCE_CELLS = [64, 48]; // existence grid over the view window (config.existenceCells)
const svgNS = "http://www.w3.org/2000/svg";

const app = {
  config: decode(window.location.hash),
  kinds: [],
  results: {}, // name -> {trail: {times, frames}, frame, state, readout, failure, unavailable}
  existence: null, // the last /api/existence answer, with the drag it maps
  window: {}, // per dimension: {center, half} (world), so that panels share one view
  drag: null,
  playing: false,
  inFlight: 0,
  pending: null, // the next refresh asked for while one runs: "all" or "time"
  waiters: [],
  panelViews: [],
  shape: null, // a shape carried by the shown motions (/api/shape's answer), or null
  shapeFile: null, // the file it was read from, sent as it is with an animation download
  shapeFitted: false, // whether it was fitted into the first pose as it was loaded
};

const $ = (id) => document.getElementById(id);
const kindNamed = (name) => app.kinds.find((k) => k.name === name);
const shown = () => app.config.methods.map(kindNamed).filter(Boolean);

// ---------- time ----------

function trailTimes(kind) {
  const [a, b] = app.config.range;
  const lo = definedOn(kind, a) ? a : Math.max(a, 0), hi = definedOn(kind, b) ? b : Math.min(b, 1);
  if (!(hi > lo)) return [];
  return Array.from({ length: TRAIL_SAMPLES }, (_, i) => lo + ((hi - lo) * i) / (TRAIL_SAMPLES - 1));
}

function readoutTimes(kind) {
  const ts = trailTimes(kind);
  if (ts.length === 0) return [];
  return Array.from({ length: READOUT_SAMPLES }, (_, i) =>
    ts[Math.round((i * (ts.length - 1)) / (READOUT_SAMPLES - 1))]);
}

// ---------- requests ----------

// Asks for new answers: "all" after the poses or the motions changed, "time" after t alone did.
function refresh(what = "all") {
  if (app.inFlight > 0) {
    app.pending = app.pending === "all" || what === "all" ? "all" : "time";
    return;
  }
  app.inFlight++;
  fetchAnswers(what)
    .catch((e) => setStatus(String(e.message || e)))
    .finally(() => {
      app.inFlight--;
      render();
      const next = app.pending;
      app.pending = null;
      if (next) refresh(next);
      else if (app.inFlight === 0) app.waiters.splice(0).forEach((w) => w());
    });
}

async function fetchAnswers(what) {
  setStatus("");
  const t = app.config.t;
  const kinds = shown();
  const jobs = [];
  const next = {};
  for (const kind of kinds) {
    const old = app.results[kind.name] || {};
    const r = (next[kind.name] = what === "all" ? {} : { ...old });
    const made = motionLine(app.config, kind, []);
    if (made.unavailable) {
      r.unavailable = made.unavailable;
      continue;
    }
    const line = made.line;
    if (what === "all") {
      const times = trailTimes(kind);
      jobs.push(api.evalLines([{ ...line, times }]).then(([a]) => {
        if (a.exists) r.trail = { times, frames: a.frames };
        else r.failure = a;
      }));
      // Every real UAM through the poses (docs/math.md, "Every real UAM"), when asked for.
      if (app.config.branches && kind.takes_branches)
        jobs.push(api.evalLines([{ ...line, times, branches: "all" }]).then(([a]) => {
          r.branches = a.exists ? { motions: a.motions, complete: a.complete } : null;
        }));
      // The measures of `uam compare`, once the drag is over (they take longer than a frame).
      if (!app.drag) {
        jobs.push(api.measures({ ...line, times: [] }).then((m) => {
          r.measures = m.exists ? m : null;
        }));
      } else {
        r.measures = old.measures;
        r.measuresStale = true;
      }
      const rt = readoutTimes(kind);
      if (rt.length > 0)
        jobs.push(api.state({ ...line, times: rt }).then((s) => {
          r.readoutStates = s.exists ? s.states : null;
        }));
    }
    r.frameFailure = null;
    r.outside = null;
    if (definedOn(kind, t)) {
      jobs.push(api.evalLines([{ ...line, times: [t] }]).then(([a]) => {
        r.frame = a.exists ? { t, vertices: a.frames[0] } : null;
        if (!a.exists) r.frameFailure = a;
      }));
      jobs.push(api.state({ ...line, times: [t] }).then((s) => {
        r.state = s.exists ? s.states[0] : null;
      }));
    } else {
      r.frame = null;
      r.state = null;
      r.outside = `${kind.name} is defined on [0, 1] only`;
    }
  }
  if (what === "all") jobs.push(fetchExistence());
  await Promise.all(jobs);
  app.results = next;
}

async function fetchExistence() {
  const drag = app.drag && app.drag.kind === "vertex" ? app.drag : app.lastVertexDrag;
  const kind = kindNamed(app.config.overlayMethod);
  if (!app.config.existence || !drag || !kind) {
    app.existence = null;
    return;
  }
  const made = motionLine(app.config, kind, []);
  if (made.unavailable) {
    app.existence = null;
    return;
  }
  // The dragged vertex's place among the line's poses (motionLine picks some of them).
  const all = poses(app.config);
  const index = made.line.poses.indexOf(all[drag.pose]);
  if (index < 0) {
    app.existence = null;
    return;
  }
  const panels = $("panels").children;
  const view = viewFor(panels[drag.panel] || panels[0]); // this dimension's, whatever was drawn
  const request = {
    ...made.line,
    drag: { pose: index, vertex: drag.vertex },
    grid: view.grid(...(app.config.existenceCells || EXISTENCE_CELLS)),
  };
  if (app.config.dim === 3) request.plane = view.plane(all[drag.pose][drag.vertex]);
  const answer = await api.existence(request);
  app.existence = answer.cells ? { ...answer, dim: app.config.dim, plane: request.plane } : null;
}

function idle() {
  if (app.inFlight === 0 && !app.pending) return Promise.resolve();
  return new Promise((resolve) => app.waiters.push(resolve));
}

// ---------- drawing ----------

function panelSpecs() {
  const kinds = shown();
  if (app.config.layout === "side" && kinds.length > 1) return kinds.map((k) => [k]);
  return [kinds];
}

function viewFor(svg) {
  const width = svg.clientWidth || 600, height = svg.clientHeight || 400;
  const dim = app.config.dim;
  if (!app.window[dim]) fitWindow();
  const w = app.window[dim];
  const ppu = Math.min(width, height) / (2 * w.half);
  return dim === 2
    ? new View2D(w.center, ppu, width, height)
    : new View3D(w.center, ppu, width, height, app.config.camera.yaw, app.config.camera.pitch);
}

function fitWindow() {
  const dim = app.config.dim;
  const pts = poses(app.config).flat();
  const v = fitView(dim, pts, 1000, 1000, app.config.camera);
  app.window[dim] = { center: dim === 2 ? v.center : v.target, half: 1000 / 2 / v.ppu };
}

const fmt = (x) => (Math.abs(x) < 1e-12 ? "0" : Number(x.toPrecision(4)).toString());
const pointsAttr = (view, pts) => pts.map((p) => view.toScreen(p).map((x) => x.toFixed(2)).join(",")).join(" ");

// A round scale: arrows of the longest length `longest` (world per unit t) drawn ~80 px long.
function arrowScale(longest, ppu) {
  if (!(longest > 0)) return null;
  const raw = 80 / (longest * ppu);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const s = [1, 2, 5, 10].map((m) => m * p).filter((m) => m <= raw).pop() || p;
  return s;
}

function edges(dim) {
  return dim === 2 ? [[0, 1], [1, 2], [2, 0]] : [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];
}

function simplexSvg(view, vertices, colour, attrs = "") {
  if (app.config.dim === 2)
    return `<polygon points="${pointsAttr(view, vertices)}" fill="${colour}" fill-opacity="0.18" stroke="${colour}" stroke-width="2" ${attrs}/>`;
  const faces = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]
    .map((f) => ({ f, d: f.reduce((s, i) => s + view.depth(vertices[i]), 0) }))
    .sort((a, b) => a.d - b.d);
  return faces
    .map(({ f }) => `<polygon points="${pointsAttr(view, f.map((i) => vertices[i]))}" fill="${colour}" fill-opacity="0.12" stroke="${colour}" stroke-width="1.5" ${attrs}/>`)
    .join("");
}

function arrowSvg(view, from, vector, s, colour, cls) {
  const to = from.map((x, k) => x + vector[k] * s);
  const [x1, y1] = view.toScreen(from), [x2, y2] = view.toScreen(to);
  return `<line class="${cls}" x1="${x1.toFixed(2)}" y1="${y1.toFixed(2)}" x2="${x2.toFixed(2)}" y2="${y2.toFixed(2)}" stroke="${colour}" stroke-width="1.6" marker-end="url(#arrow-${cls})"/>`;
}

function existenceSvg(view) {
  const e = app.existence;
  if (!e || e.dim !== app.config.dim || !app.config.existence) return "";
  const canvas = document.createElement("canvas");
  canvas.width = e.grid.nx;
  canvas.height = e.grid.ny;
  const ctx = canvas.getContext("2d");
  const image = ctx.createImageData(e.grid.nx, e.grid.ny);
  for (let row = 0; row < e.grid.ny; ++row)
    for (let col = 0; col < e.grid.nx; ++col) {
      const code = e.cells[row * e.grid.nx + col];
      const o = 4 * ((e.grid.ny - 1 - row) * e.grid.nx + col); // row 0 is the lowest
      const rgb = code === 0 ? [120, 200, 120] : [150, 150, 150];
      image.data.set([...rgb, code === 0 ? 70 : 110], o);
    }
  ctx.putImageData(image, 0, 0);
  let x, y, w, h;
  if (e.dim === 2) {
    const a = view.toScreen([e.grid.x[0], e.grid.y[1]]), b = view.toScreen([e.grid.x[1], e.grid.y[0]]);
    [x, y, w, h] = [a[0], a[1], b[0] - a[0], b[1] - a[1]];
  } else {
    [x, y, w, h] = [0, 0, view.width, view.height];
  }
  return `<image class="existence" href="${canvas.toDataURL()}" x="${x}" y="${y}" width="${w}" height="${h}" preserveAspectRatio="none" style="image-rendering: pixelated"/>`;
}

function handlesSvg(view, p, i) {
  const dim = app.config.dim;
  let out = "";
  const c = p[0].map((_, k) => p.reduce((s, q) => s + q[k], 0) / p.length);
  const [cx, cy] = view.toScreen(c);
  out += `<rect class="handle translate" data-pose="${i}" x="${cx - 5}" y="${cy - 5}" width="10" height="10" fill="#444"/>`;
  // The turn (in 3D about the view direction) and the scale, both about the centroid.
  out += `<circle class="handle rotate" data-pose="${i}" cx="${cx}" cy="${cy - 28}" r="5" fill="none" stroke="#444" stroke-width="2" pointer-events="all"/>`;
  out += `<path class="handle scale" data-pose="${i}" d="M ${cx + 28} ${cy - 6} l 6 6 l -6 6 l -6 -6 z" fill="#444"/>`;
  out += `<text x="${cx + 8}" y="${cy + 16}" font-size="12" fill="#333">P${i} (t = ${fmt(keyTimes(app.config)[i])})</text>`;
  p.forEach((q, j) => {
    const [x, y] = view.toScreen(q);
    out += `<circle class="vertex" data-pose="${i}" data-vertex="${j}" data-x="${q[0]}" data-y="${q[1]}"${dim === 3 ? ` data-z="${q[2]}"` : ""} cx="${x.toFixed(2)}" cy="${y.toFixed(2)}" r="6" fill="white" stroke="#000" stroke-width="1.5"/>`;
  });
  return out;
}

function panelSvg(svg, kinds, index) {
  const view = viewFor(svg);
  app.panelViews[index] = view;
  const dim = app.config.dim;
  const ps = poses(app.config);
  let longestV = 0, longestA = 0;
  for (const k of kinds) {
    const s = app.results[k.name] && app.results[k.name].state;
    if (!s) continue;
    for (const v of s.velocities) longestV = Math.max(longestV, Math.hypot(...v));
    for (const a of s.accelerations) longestA = Math.max(longestA, Math.hypot(...a));
  }
  const sv = arrowScale(longestV, view.ppu), sa = arrowScale(longestA, view.ppu);
  app.arrowScales = { velocity: sv, acceleration: sa };
  let out = `<defs>${["velocity", "acceleration"].map((c) => `<marker id="arrow-${c}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="6" markerHeight="6" orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" fill="${c === "velocity" ? "#0a0" : "#c0c"}"/></marker>`).join("")}</defs>`;
  out += existenceSvg(view);
  ps.forEach((p) => {
    out += `<polygon points="${pointsAttr(view, edges(dim).flatMap(([a, b]) => [p[a], p[b]]))}" fill="none" stroke="#000" stroke-dasharray="4 3" stroke-width="1"/>`;
  });
  let missing = 0;
  for (const k of kinds) {
    const r = app.results[k.name] || {};
    const colour = METHOD_COLOURS[k.name] || "#000";
    const why = whyMissing(r);
    if (why) {
      const [x, y] = view.toScreen(ps[0][0]);
      out += `<text class="missing" data-method="${k.name}" x="${Math.max(8, x)}" y="${20 + 16 * missing++}" fill="${colour}">${k.name}: ${escapeXml(why)}</text>`;
    }
    if (app.config.trails && r.trail)
      for (let v = 0; v <= dim; ++v)
        out += `<polyline class="trail" data-method="${k.name}" data-vertex="${v}" points="${pointsAttr(view, r.trail.frames.map((f) => f[v]))}" fill="none" stroke="${colour}" stroke-width="1" stroke-opacity="0.7"/>`;
    if (app.config.branches && r.branches)
      r.branches.motions.forEach((m, i) => {
        if (m.default) return; // drawn as the motion's own trail
        for (let v = 0; v <= dim; ++v)
          out += `<polyline class="branch-trail" data-method="${k.name}" data-branch="${i}" data-vertex="${v}" points="${pointsAttr(view, m.frames.map((f) => f[v]))}" fill="none" stroke="${colour}" stroke-width="0.5" stroke-opacity="0.5"/>`;
      });
    if (r.frame) out += simplexSvg(view, r.frame.vertices, colour, `class="frame" data-method="${k.name}"`);
    if (r.frame && app.shape && app.shape.dimension === dim)
      out += shapeSvg(view, app.shape, ps[0], r.frame.vertices, colour, k.name);
    if (r.state && r.frame) {
      r.state.vertices.forEach((x, v) => {
        if (app.config.velocities && sv) out += arrowSvg(view, x, r.state.velocities[v], sv, "#0a0", "velocity");
        if (app.config.accelerations && sa) out += arrowSvg(view, x, r.state.accelerations[v], sa, "#c0c", "acceleration");
      });
    }
  }
  ps.forEach((p, i) => (out += handlesSvg(view, p, i)));
  const legend = [];
  if (app.config.velocities && sv) legend.push(`<tspan fill="#0a0">velocity &#215; ${fmt(sv)}</tspan>`);
  if (app.config.accelerations && sa) legend.push(`<tspan fill="#c0c">acceleration &#215; ${fmt(sa)}</tspan>`);
  out += `<text x="8" y="${view.height - 8}" font-size="11">${kinds.map((k) => `<tspan fill="${METHOD_COLOURS[k.name]}">${k.name}</tspan>`).join(" ")}  ${legend.join(" ")}  (arrows: world units per unit t, scaled)</text>`;
  svg.innerHTML = out;
}

// Why a motion is not drawn (at the current t), or nothing: not available on these poses, no
// real motion (the reason and the eigenvalue on the cut, as the solver words it), or t outside
// where it is defined.
function whyMissing(r) {
  const failure = r.failure || r.frameFailure;
  if (r.unavailable) return r.unavailable;
  if (failure) return `${failure.reason}: ${failure.message}`;
  if (!r.frame && r.outside) return r.outside;
  return null;
}

function escapeXml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
}

function readoutHtml() {
  let out = "<h3>Local acceleration K(t) = F<sup>-1</sup> F''</h3>";
  out += `<p>at t = ${fmt(app.config.t)}; spread: max over ${READOUT_SAMPLES} times in the range of |K(s) - K(t)|, constant (0) for the UAMs and the SAM</p>`;
  for (const k of shown()) {
    const r = app.results[k.name] || {};
    out += `<h3 style="color:${METHOD_COLOURS[k.name]}">${k.name}</h3>`;
    if (app.config.branches && r.branches) {
      const families = r.branches.motions.filter((m) => m.family).length;
      out += `<div class="branch-count" data-method="${k.name}" data-count="${r.branches.motions.length}">${r.branches.motions.length} ${k.name.startsWith("uam") ? "real UAM" : "real motion"}${r.branches.motions.length === 1 ? "" : "s"} through the poses${families ? ` (${families} representing families)` : ""}${r.branches.complete ? "" : " (list incomplete)"}</div>`;
    }
    if (!r.state) {
      out += `<div>${escapeXml(whyMissing(r) || "no motion")}</div>`;
      continue;
    }
    const K = r.state.local_acceleration;
    out += `<table data-method="${k.name}">${K.slice(0, -1).map((row) => `<tr>${row.map((x) => `<td>${fmt(x)}</td>`).join("")}</tr>`).join("")}</table>`;
    if (r.readoutStates) {
      let spread = 0;
      for (const s of r.readoutStates)
        s.local_acceleration.forEach((row, i) => row.forEach((x, j) => (spread = Math.max(spread, Math.abs(x - K[i][j])))));
      out += `<div class="spread" data-method="${k.name}" data-spread="${spread}">spread ${spread.toExponential(2)}</div>`;
    }
  }
  out += measuresHtml();
  return out;
}

// uam compare's measures of each shown motion over [0, 1] (analysis/measures.hpp).
function measuresHtml() {
  const rows = shown()
    .map((k) => [k, (app.results[k.name] || {}).measures])
    .filter(([, m]) => m);
  if (rows.length === 0) return "";
  const stale = shown().some((k) => (app.results[k.name] || {}).measuresStale);
  let out = `<h3>Measures over [0, 1]${stale ? " (before the drag)" : ""}</h3>`;
  out += "<table><tr><td>method</td><td>|dK|max</td><td>&#8747;|W'|</td><td>arc</td><td>cusps</td><td>flips</td></tr>";
  for (const [k, m] of rows) {
    const arc = m.vertices.reduce((s, v) => s + v.arc_length, 0);
    const cusps = m.vertices.reduce((s, v) => s + v.cusps, 0);
    const unsteady = typeof m.unsteadiness_integral === "number" ? fmt(m.unsteadiness_integral) : m.unsteadiness_integral;
    out += `<tr class="measures" data-method="${k.name}"><td style="color:${METHOD_COLOURS[k.name]}">${k.name}</td><td>${fmt(m.local_acceleration_deviation_max)}</td><td>${unsteady}</td><td>${fmt(arc)}</td><td>${cusps}</td><td>${m.volume_sign_changes}</td></tr>`;
  }
  return out + "</table><p>|dK|max: largest |K(t) - mean K|; &#8747;|W'|: unsteadiness; arc: summed over the vertices; flips: sign changes of the area (volume).</p>";
}

function render() {
  const container = $("panels");
  const specs = panelSpecs();
  while (container.children.length > specs.length) container.lastChild.remove();
  while (container.children.length < specs.length) {
    const svg = document.createElementNS(svgNS, "svg");
    svg.setAttribute("xmlns", svgNS);
    container.appendChild(svg);
    attachPointer(svg);
  }
  specs.forEach((kinds, i) => {
    const svg = container.children[i];
    svg.dataset.panel = i;
    panelSvg(svg, kinds, i);
  });
  $("readout").innerHTML = readoutHtml();
  syncControls();
  saveToUrl();
}

// The configuration into the address, at most twice a second (browsers limit how often a page
// may rewrite its history entry).
function saveToUrl() {
  if (app.urlTimer) return;
  app.urlTimer = setTimeout(() => {
    app.urlTimer = null;
    history.replaceState(null, "", encode(app.config));
  }, 500);
}

// ---------- controls ----------

function syncControls() {
  const c = app.config;
  $("t-value").textContent = fmt(c.t);
  $("scrubber").value = String(Math.round(((c.t - c.range[0]) / (c.range[1] - c.range[0])) * 1000));
  $("range-from").value = c.range[0];
  $("range-to").value = c.range[1];
  $("speed").value = c.speed;
  $("play").textContent = app.playing ? "pause" : "play";
  $("dim").textContent = c.dim === 2 ? "3D" : "2D";
  $("layout").textContent = c.layout === "overlay" ? "side by side" : "overlaid";
  $("show-trails").checked = c.trails;
  $("show-velocities").checked = c.velocities;
  $("show-accelerations").checked = c.accelerations;
  $("show-existence").checked = c.existence;
  $("show-branches").checked = c.branches;
  $("overlay-method").value = c.overlayMethod;
  for (const box of document.querySelectorAll("#methods input"))
    box.checked = c.methods.includes(box.value);
  drawKeyTimes();
}

function drawKeyTimes() {
  const svg = $("key-times");
  const width = svg.clientWidth || 400;
  const [a, b] = app.config.range;
  const k = keyTimes(app.config);
  svg.innerHTML = k
    .map((t, i) => {
      const x = ((t - a) / (b - a)) * width;
      const inner = i > 0 && i < k.length - 1;
      return `<path class="key-time${inner ? " inner" : ""}" data-pose="${i}" d="M ${x} 2 l 6 12 l -12 0 z" fill="${inner ? "#444" : "#aaa"}"><title>P${i} at t = ${fmt(t)}</title></path>`;
    })
    .join("");
}

function setT(t) {
  app.config.t = t;
  refresh("time");
  syncControls();
}

function setStatus(text) {
  $("status").textContent = text;
}

function toggleMethod(name) {
  const m = app.config.methods;
  app.config.methods = m.includes(name) ? m.filter((x) => x !== name) : [...m, name];
  refresh();
}

function addPose() {
  const ps = poses(app.config);
  const last = ps[ps.length - 1], before = ps[ps.length - 2];
  // The next pose continues the last step's translation of the centroid.
  const centroid = (p) => p[0].map((_, k) => p.reduce((s, q) => s + q[k], 0) / p.length);
  const step = centroid(last).map((x, k) => x - centroid(before)[k]);
  ps.push(last.map((q) => q.map((x, k) => x + step[k])));
  app.config.keyTimes = null;
  app.lastVertexDrag = null;
  refresh();
}

function removePose() {
  const ps = poses(app.config);
  if (ps.length <= 2) return setStatus("two poses are the fewest a motion takes");
  ps.pop();
  app.config.keyTimes = null;
  app.lastVertexDrag = null;
  refresh();
}

function download(name, type, data) {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// The configuration as `uam eval` lines: one per shown motion, at the trail's times.
function evalLinesText() {
  return shown()
    .map((k) => motionLine(app.config, k, trailTimes(k)).line)
    .filter(Boolean)
    .map((l) => JSON.stringify(l))
    .join("\n") + "\n";
}

function svgText() {
  const svg = $("panels").children[0];
  const clone = svg.cloneNode(true);
  clone.setAttribute("width", svg.clientWidth);
  clone.setAttribute("height", svg.clientHeight);
  return new XMLSerializer().serializeToString(clone);
}

// The shape riding each shown motion along its trail, as an SVG animation (2D; the time range
// played at the page's speed), or null with the reason in the status bar.
function animationText() {
  if (!app.shape || app.shape.dimension !== 2 || app.config.dim !== 2) {
    setStatus("the animation download carries a 2D shape on 2D poses (load one: shape); " +
              "uam animate writes 3D ones as .glb");
    return null;
  }
  const motions = shown().map((k) => ({ k, r: app.results[k.name] || {} }))
    .filter(({ r }) => r.trail)
    .map(({ k, r }) => ({ name: k.name, colour: METHOD_COLOURS[k.name] || "#000", ...r.trail }));
  if (motions.length === 0) {
    setStatus("no shown motion has a trail to animate");
    return null;
  }
  const [a, b] = app.config.range;
  return animationSvg(app.panelViews[0], app.shape, poses(app.config)[0], poses(app.config),
                      motions, (b - a) / app.config.speed);
}

// Frames a second of the server's animations (glb, gif, mp4), and most frames asked for (the
// server's limit, viewer/api.hpp).
const ANIMATION_FPS = 30;
const ANIMATION_MAX_FRAMES = 1200;

// The shown motions carrying the loaded shape, as a Blob in `format` (glb, gif, mp4; any
// dimension the format draws), over each motion's trail times and played at the page's speed;
// written by the server (POST /api/animate), as `uam animate` writes it.
async function animationBlob(format) {
  if (!app.shapeFile || !app.shape || app.shape.dimension !== app.config.dim)
    throw new Error("the animation download carries a shape: load one (shape) of the poses' dimension");
  const entries = shown().map((k) => ({ k, times: trailTimes(k) }))
    .filter(({ k, times }) => times.length > 1 && (app.results[k.name] || {}).trail);
  if (entries.length === 0) throw new Error("no shown motion has a trail to animate");
  const [a, b] = app.config.range;
  const frames = Math.min(ANIMATION_MAX_FRAMES,
                          Math.max(2, Math.round(((b - a) / app.config.speed) * ANIMATION_FPS) + 1));
  return api.animation(app.shapeFile, app.shapeFile.name, {
    format,
    frames,
    fps: ANIMATION_FPS,
    fit: app.shapeFitted,
    lines: entries.map(({ k, times }) => motionLine(app.config, k, times).line),
    ranges: entries.map(({ times }) => [times[0], times[times.length - 1]]),
  });
}

async function exportAnimation() {
  const format = $("animation-format").value;
  if (format === "svg") {
    const text = animationText();
    if (text) download("uam-animation.svg", "image/svg+xml", text);
    return;
  }
  setStatus(`writing the .${format} animation...`);
  try {
    const blob = await animationBlob(format);
    download(`uam-animation.${format}`, blob.type, blob);
    setStatus(`uam-animation.${format}: ${blob.size} bytes`);
  } catch (e) {
    setStatus(String(e.message || e));
  }
}

// The first panel as PNG (a Blob): its SVG drawn on a white canvas of the panel's size.
function pngBlob() {
  const svg = $("panels").children[0];
  return new Promise((resolve, reject) => {
    const image = new Image();
    image.onload = () => {
      const canvas = document.createElement("canvas");
      canvas.width = svg.clientWidth;
      canvas.height = svg.clientHeight;
      const ctx = canvas.getContext("2d");
      ctx.fillStyle = "white";
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      ctx.drawImage(image, 0, 0);
      canvas.toBlob(resolve, "image/png");
    };
    image.onerror = () => reject(new Error("the view could not be drawn as PNG"));
    image.src = "data:image/svg+xml;charset=utf-8," + encodeURIComponent(svgText());
  });
}

function exportPng() {
  pngBlob()
    .then((blob) => download("uam-view.png", "image/png", blob))
    .catch((e) => setStatus(e.message));
}

const KEYS = [
  [" ", "Space", "show / hide this help", () => ($("help").hidden = !$("help").hidden)],
  ["p", "P", "play / pause", () => togglePlay()],
  ["ArrowRight", "→", "t + 0.01 (with Shift: + 0.1)", (e) => setT(app.config.t + (e.shiftKey ? 0.1 : 0.01))],
  ["ArrowLeft", "←", "t - 0.01 (with Shift: - 0.1)", (e) => setT(app.config.t - (e.shiftKey ? 0.1 : 0.01))],
  ["Home", "Home", "t at the start of the range", () => setT(app.config.range[0])],
  ["End", "End", "t at the end of the range", () => setT(app.config.range[1])],
  ["o", "O", "t range [0, 1] or [-0.5, 1.5] (past the poses)", () => {
    app.config.range = app.config.range[0] === 0 && app.config.range[1] === 1 ? [-0.5, 1.5] : [0, 1];
    refresh();
  }],
  ["[", "[", "slower", () => { app.config.speed = Math.max(0.01, app.config.speed / 1.5); syncControls(); }],
  ["]", "]", "faster", () => { app.config.speed *= 1.5; syncControls(); }],
  ["d", "D", "2D / 3D", () => {
    app.config.dim = app.config.dim === 2 ? 3 : 2;
    app.config.keyTimes = null;
    app.lastVertexDrag = null; // the overlay maps a vertex of the shown poses only
    refresh();
  }],
  ["l", "L", "overlaid / side by side", () => { app.config.layout = app.config.layout === "overlay" ? "side" : "overlay"; refresh(); }],
  ["a", "A", "add a pose", () => addPose()],
  ["r", "R", "remove the last pose", () => removePose()],
  ["u", "U", "uniform key times", () => { app.config.keyTimes = null; refresh(); }],
  ["f", "F", "fit the view to the poses", () => { fitWindow(); render(); }],
  ["t", "T", "trails", () => { app.config.trails = !app.config.trails; render(); }],
  ["v", "V", "velocity arrows", () => { app.config.velocities = !app.config.velocities; render(); }],
  ["c", "C", "acceleration arrows", () => { app.config.accelerations = !app.config.accelerations; render(); }],
  ["b", "B", "every real motion found: uam-rest, uam-mid, order-3, order-n-rest, jerk-rest (thin trails)", () => { app.config.branches = !app.config.branches; refresh(); }],
  ["n", "N", "order-n-rest's order: 1 to 6", () => { app.config.order = (app.config.order % 6) + 1; setStatus(`order-n-rest: order ${app.config.order}`); refresh(); }],
  ["e", "E", "existence overlay", () => { app.config.existence = !app.config.existence; refresh(); }],
  ["m", "M", "next motion for the existence overlay", () => {
    const names = app.kinds.map((k) => k.name);
    app.config.overlayMethod = names[(names.indexOf(app.config.overlayMethod) + 1) % names.length];
    refresh();
  }],
  ["x", "X", "export the configuration as uam eval lines", () => download("uam-view.jsonl", "application/x-ndjson", evalLinesText())],
  ["s", "S", "export the view as SVG", () => download("uam-view.svg", "image/svg+xml", svgText())],
  ["g", "G", "export the view as PNG", () => exportPng()],
  ["w", "W", "download the shape riding the shown motions as an animation (.svg, .glb, .gif or .mp4: the format beside the button)", () => exportAnimation()],
];

function togglePlay() {
  app.playing = !app.playing;
  app.lastTick = null;
  if (app.playing) requestAnimationFrame(tick);
  syncControls();
}

function tick(now) {
  if (!app.playing) return;
  if (app.lastTick != null && app.inFlight === 0) {
    const [a, b] = app.config.range;
    let t = app.config.t + (app.config.speed * (now - app.lastTick)) / 1000;
    if (t > b) t = a + ((t - a) % (b - a));
    setT(t);
  }
  if (app.inFlight === 0) app.lastTick = now;
  requestAnimationFrame(tick);
}

// ---------- pointer ----------

function attachPointer(svg) {
  svg.addEventListener("pointerdown", (e) => {
    const target = e.target;
    const panel = Number(svg.dataset.panel);
    const view = app.panelViews[panel];
    const ps = poses(app.config);
    const start = { x: e.clientX, y: e.clientY };
    if (target.classList.contains("vertex")) {
      const i = Number(target.dataset.pose), j = Number(target.dataset.vertex);
      app.drag = { kind: "vertex", pose: i, vertex: j, panel, start, origin: ps[i][j].slice() };
      app.lastVertexDrag = app.drag;
    } else if (target.classList.contains("handle")) {
      const i = Number(target.dataset.pose);
      const kind = target.classList.contains("rotate") ? "rotate" : target.classList.contains("scale") ? "scale" : "translate";
      app.drag = { kind, pose: i, panel, start, origin: structuredClone(ps[i]) };
    } else {
      app.drag = { kind: app.config.dim === 2 ? "pan" : "orbit", panel, start,
        center: app.window[app.config.dim].center.slice(), camera: { ...app.config.camera } };
    }
    svg.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  svg.addEventListener("pointermove", (e) => {
    const d = app.drag;
    if (!d) return;
    const view = app.panelViews[d.panel];
    const dx = e.clientX - d.start.x, dy = e.clientY - d.start.y;
    const delta = view.worldDelta(dx, dy);
    const ps = poses(app.config);
    if (d.kind === "vertex") {
      ps[d.pose][d.vertex] = d.origin.map((x, k) => x + delta[k]);
    } else if (d.kind === "translate") {
      ps[d.pose] = d.origin.map((q) => q.map((x, k) => x + delta[k]));
    } else if (d.kind === "rotate" || d.kind === "scale") {
      const c = d.origin[0].map((_, k) => d.origin.reduce((s, q) => s + q[k], 0) / d.origin.length);
      const rect = e.currentTarget.getBoundingClientRect();
      const [sx, sy] = view.toScreen(c);
      const from = [d.start.x - rect.left - sx, d.start.y - rect.top - sy];
      const to = [e.clientX - rect.left - sx, e.clientY - rect.top - sy];
      if (d.kind === "rotate") {
        const angle = -(Math.atan2(to[1], to[0]) - Math.atan2(from[1], from[0])); // y is down on screen
        const cs = Math.cos(angle), sn = Math.sin(angle);
        if (app.config.dim === 2) {
          ps[d.pose] = d.origin.map((q) => [c[0] + cs * (q[0] - c[0]) - sn * (q[1] - c[1]), c[1] + sn * (q[0] - c[0]) + cs * (q[1] - c[1])]);
        } else {
          // Rodrigues about the axis towards the eye (right x up): counterclockwise on screen.
          const k = view.forward;
          ps[d.pose] = d.origin.map((q) => {
            const v = q.map((x, i) => x - c[i]);
            const kv = [k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]];
            const along = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
            return v.map((x, i) => c[i] + x * cs + kv[i] * sn + k[i] * along * (1 - cs));
          });
        }
      } else {
        const s = Math.max(0.05, Math.hypot(...to) / Math.max(1, Math.hypot(...from)));
        ps[d.pose] = d.origin.map((q) => q.map((x, k) => c[k] + s * (x - c[k])));
      }
    } else if (d.kind === "pan") {
      app.window[2].center = d.center.map((x, k) => x - delta[k]);
      render();
      return;
    } else if (d.kind === "orbit") {
      app.config.camera = { yaw: d.camera.yaw - dx * 0.01, pitch: Math.max(-1.5, Math.min(1.5, d.camera.pitch + dy * 0.01)) };
      render();
      return;
    }
    render();
    refresh();
  });
  const end = () => {
    const moved = app.drag && !["pan", "orbit"].includes(app.drag.kind);
    app.drag = null;
    if (moved) refresh();
  };
  svg.addEventListener("pointerup", end);
  svg.addEventListener("pointercancel", end);
  svg.addEventListener("wheel", (e) => {
    app.window[app.config.dim].half *= Math.exp(e.deltaY * 0.001);
    e.preventDefault();
    render();
  }, { passive: false });
}

function attachKeyTimes() {
  const svg = $("key-times");
  let dragging = null;
  svg.addEventListener("pointerdown", (e) => {
    if (!e.target.classList.contains("inner")) return;
    dragging = Number(e.target.dataset.pose);
    svg.setPointerCapture(e.pointerId);
  });
  svg.addEventListener("pointermove", (e) => {
    if (dragging == null) return;
    const rect = svg.getBoundingClientRect();
    const [a, b] = app.config.range;
    const k = keyTimes(app.config).slice();
    const t = a + ((e.clientX - rect.left) / rect.width) * (b - a);
    const gap = 0.01; // key times stay this far apart, in t
    k[dragging] = Math.min(k[dragging + 1] - gap, Math.max(k[dragging - 1] + gap, t));
    app.config.keyTimes = k;
    drawKeyTimes();
    refresh();
  });
  svg.addEventListener("pointerup", () => (dragging = null));
}

// ---------- start ----------

// Reads a shape file (picked or dropped) and carries it by the shown motions.
async function useShape(file) {
  try {
    app.shape = await loadShape(file);
    app.shapeFile = file;
    const first = poses({ ...app.config, dim: app.shape.dimension })[0];
    app.shapeFitted = $("shape-fit").checked && !!first;
    if (app.shapeFitted) app.shape = fitted(app.shape, first);
    const other = app.shape.dimension !== app.config.dim;
    setStatus(`shape ${app.shape.name} (${app.shape.dimension}D)` +
              (other ? `: shown with ${app.shape.dimension}D poses (D switches)` : ""));
  } catch (e) {
    app.shape = null;
    app.shapeFile = null;
    setStatus(String(e.message || e));
  }
  render();
}

function buildControls() {
  const methods = $("methods");
  app.kinds.forEach((k, i) => {
    const label = document.createElement("label");
    label.className = "method-toggle";
    label.style.background = (METHOD_COLOURS[k.name] || "#000") + "22";
    label.title = `${k.summary} (key ${i < 9 ? i + 1 : i === 9 ? 0 : "-"})`;
    label.innerHTML = `<input type="checkbox" value="${k.name}">${k.name}`;
    label.querySelector("input").addEventListener("change", () => toggleMethod(k.name));
    methods.appendChild(label);
    const option = document.createElement("option");
    option.value = option.textContent = k.name;
    $("overlay-method").appendChild(option);
  });
  const keyOf = (i) => (i < 9 ? String(i + 1) : i === 9 ? "0" : i === 10 ? "-" : null);
  app.kinds.forEach((k, i) => {
    if (keyOf(i)) KEYS.push([keyOf(i), keyOf(i), `show / hide ${k.name}`, () => toggleMethod(k.name)]);
  });
  $("keys").innerHTML = KEYS.map(([, label, what]) => `<tr><td>${escapeXml(label)}</td><td>${escapeXml(what)}</td></tr>`).join("");
  const byKey = (key) => KEYS.find(([k]) => k === key);
  const press = (key) => () => byKey(key)[3]({});
  $("dim").onclick = press("d");
  $("layout").onclick = press("l");
  $("add-pose").onclick = press("a");
  $("remove-pose").onclick = press("r");
  $("fit").onclick = press("f");
  $("play").onclick = press("p");
  $("export-lines").onclick = press("x");
  $("export-svg").onclick = press("s");
  $("export-png").onclick = press("g");
  $("export-animation").onclick = press("w");
  $("help-button").onclick = press(" ");
  $("shape-file").onchange = (e) => { if (e.target.files[0]) useShape(e.target.files[0]); };
  $("shape-clear").onclick = () => { app.shape = null; app.shapeFile = null; $("shape-file").value = ""; render(); };
  // A shape file dropped anywhere on the page.
  document.addEventListener("dragover", (e) => e.preventDefault());
  document.addEventListener("drop", (e) => {
    e.preventDefault();
    if (e.dataTransfer.files[0]) useShape(e.dataTransfer.files[0]);
  });
  $("show-trails").onchange = press("t");
  $("show-branches").onchange = press("b");
  $("show-velocities").onchange = press("v");
  $("show-accelerations").onchange = press("c");
  $("show-existence").onchange = press("e");
  $("overlay-method").onchange = (e) => { app.config.overlayMethod = e.target.value; refresh(); };
  $("scrubber").oninput = (e) => {
    const [a, b] = app.config.range;
    setT(a + (Number(e.target.value) / 1000) * (b - a));
  };
  const range = () => {
    const a = Number($("range-from").value), b = Number($("range-to").value);
    if (!(b > a)) return setStatus("the t range must run from a lower to a higher time");
    app.config.range = [a, b];
    app.config.t = Math.min(b, Math.max(a, app.config.t));
    refresh();
  };
  $("range-from").onchange = range;
  $("range-to").onchange = range;
  $("speed").onchange = (e) => { app.config.speed = Math.max(0.01, Number(e.target.value) || 0.25); };
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT" && e.target.type !== "checkbox" && e.target.type !== "range") return;
    const entry = byKey(e.key) || byKey(e.key.toLowerCase());
    if (!entry || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();
    entry[3](e);
  });
  window.addEventListener("resize", () => render());
  // An address edited or pasted by hand: its configuration replaces the shown one.
  window.addEventListener("hashchange", () => {
    app.config = decode(window.location.hash);
    refresh();
  });
  attachKeyTimes();
}

// The page's state for tests and scripts: what is drawn, in pose coordinates.
window.uam = {
  get config() { return app.config; },
  results: () => app.results,
  existence: () => app.existence,
  views: () => app.panelViews,
  shape: () => app.shape,
  arrowScales: () => app.arrowScales,
  evalLines: evalLinesText,
  svg: svgText,
  animationSvg: animationText,
  // The server's animation of what is shown, base64 (for tests: the file W downloads when the
  // format is glb, gif or mp4).
  animationFile: (format) => animationBlob(format).then((blob) => new Promise((resolve) => {
    const reader = new FileReader();
    reader.onload = () => resolve(reader.result);
    reader.readAsDataURL(blob);
  })),
  // The PNG export's bytes, base64 (for tests: the file the G key downloads).
  png: () => pngBlob().then((blob) => new Promise((resolve) => {
    const reader = new FileReader();
    reader.onload = () => resolve(reader.result);
    reader.readAsDataURL(blob);
  })),
  setT,
  idle,
  get playing() { return app.playing; },
  ready: null,
};

window.uam.ready = (async () => {
  app.kinds = await api.methods();
  buildControls();
  render();
  refresh();
  await idle();
})();
