// auv_monitor's page: draws each snapshot the server sends (server-sent events on /events; a
// fetch of /api/state once a second while the stream is down). No library, nothing from the network.
"use strict";

const COLOURS = ["#58a6ff", "#f778ba", "#3fb950", "#d29922", "#a371f7", "#39c5cf", "#ff7b72", "#e3b341"];
let latest = null;
let selected = null;

function colour(id) { return COLOURS[id % COLOURS.length]; }
function fmt(v, digits) { return v === null || v === undefined || Number.isNaN(v) ? "–" : Number(v).toFixed(digits); }

function setConnection(state, text) {
  const el = document.getElementById("connection");
  el.dataset.state = state;
  el.textContent = text;
}

// ---- map: north (x) up, east (y) right, one scale for both ----
function drawMap(snap) {
  const canvas = document.getElementById("map");
  const ctx = canvas.getContext("2d");
  const W = canvas.width, H = canvas.height, pad = 30;
  ctx.clearRect(0, 0, W, H);
  const pts = [];
  for (const v of snap.vehicles) {
    for (const p of v.track) pts.push(p);
    for (const p of v.cable) pts.push(p);
    for (const p of (v.waypoints || [])) pts.push(p);
  }
  if (pts.length === 0) return;
  let minN = Infinity, maxN = -Infinity, minE = Infinity, maxE = -Infinity;
  for (const [n, e] of pts) { minN = Math.min(minN, n); maxN = Math.max(maxN, n); minE = Math.min(minE, e); maxE = Math.max(maxE, e); }
  const span = Math.max(maxN - minN, maxE - minE, 20);
  const s = Math.min((W - 2 * pad) / Math.max(maxE - minE, 20), (H - 2 * pad) / Math.max(maxN - minN, 20));
  const cE = (minE + maxE) / 2, cN = (minN + maxN) / 2;
  const X = (e) => W / 2 + (e - cE) * s;
  const Y = (n) => H / 2 - (n - cN) * s;

  // grid: a round step of about 8 lines across
  const step = Math.pow(10, Math.floor(Math.log10(span / 4)));
  ctx.strokeStyle = "#1b2631"; ctx.lineWidth = 1; ctx.fillStyle = "#556677"; ctx.font = "10px sans-serif";
  for (let e = Math.ceil((cE - W / 2 / s) / step) * step; X(e) < W; e += step) {
    ctx.beginPath(); ctx.moveTo(X(e), 0); ctx.lineTo(X(e), H); ctx.stroke(); ctx.fillText(e.toFixed(0) + " E", X(e) + 2, H - 4);
  }
  for (let n = Math.ceil((cN - H / 2 / s) / step) * step; Y(n) > 0; n += step) {
    ctx.beginPath(); ctx.moveTo(0, Y(n)); ctx.lineTo(W, Y(n)); ctx.stroke(); ctx.fillText(n.toFixed(0) + " N", 2, Y(n) - 2);
  }
  for (const v of snap.vehicles) {
    // cable: the echoes
    ctx.fillStyle = "#6e7781";
    for (const [n, e] of v.cable) ctx.fillRect(X(e) - 1, Y(n) - 1, 2, 2);
    // waypoints and their circles of acceptance
    if (v.waypoints) {
      ctx.strokeStyle = "#e3b341"; ctx.setLineDash([4, 4]);
      ctx.beginPath();
      v.waypoints.forEach(([n, e], i) => (i ? ctx.lineTo(X(e), Y(n)) : ctx.moveTo(X(e), Y(n))));
      ctx.stroke(); ctx.setLineDash([]);
      v.waypoints.forEach(([n, e], i) => {
        ctx.beginPath(); ctx.arc(X(e), Y(n), Math.max(3, v.acceptance_m * s), 0, 2 * Math.PI); ctx.stroke();
        ctx.fillStyle = "#e3b341"; ctx.fillText(String(i), X(e) + 4, Y(n) - 4);
      });
    }
    // track
    ctx.strokeStyle = colour(v.id); ctx.lineWidth = 2; ctx.globalAlpha = v.silent ? 0.5 : 1;
    ctx.beginPath();
    v.track.forEach(([n, e], i) => (i ? ctx.lineTo(X(e), Y(n)) : ctx.moveTo(X(e), Y(n))));
    ctx.stroke(); ctx.lineWidth = 1;
    // the vehicle: a triangle along its heading
    if (v.x !== undefined) {
      const psi = v.psi_deg * Math.PI / 180;
      const px = X(v.y), py = Y(v.x);
      const dx = Math.sin(psi), dy = -Math.cos(psi);
      ctx.fillStyle = colour(v.id);
      ctx.beginPath();
      ctx.moveTo(px + 12 * dx, py + 12 * dy);
      ctx.lineTo(px - 6 * dx + 5 * dy, py - 6 * dy - 5 * dx);
      ctx.lineTo(px - 6 * dx - 5 * dy, py - 6 * dy + 5 * dx);
      ctx.closePath(); ctx.fill();
      ctx.fillText("vehicle " + v.id + (v.silent ? " (silent)" : ""), px + 10, py + 14);
    }
    if (v.target) { ctx.strokeStyle = "#ffffff"; ctx.strokeRect(X(v.target[1]) - 3, Y(v.target[0]) - 3, 6, 6); }
    ctx.globalAlpha = 1;
  }
}

// ---- charts of the selected vehicle ----
function drawChart(id, series, limits, title) {
  const canvas = document.getElementById(id);
  const ctx = canvas.getContext("2d");
  const W = canvas.width, H = canvas.height, pad = 24;
  ctx.clearRect(0, 0, W, H);
  ctx.fillStyle = "#8899a8"; ctx.font = "11px sans-serif"; ctx.fillText(title, 6, 12);
  const n = series.length ? series[0].values.length : 0;
  if (n < 2) return;
  let lo = limits ? limits[0] : Infinity, hi = limits ? limits[1] : -Infinity;
  for (const s of series) for (const v of s.values) if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!(hi > lo)) { hi = lo + 1; }
  const m = (hi - lo) * 0.08; lo -= m; hi += m;
  const X = (i) => pad + i * (W - 2 * pad) / (n - 1);
  const Y = (v) => H - pad + 8 - (v - lo) * (H - 2 * pad) / (hi - lo);
  if (limits) {
    ctx.strokeStyle = "#f85149"; ctx.setLineDash([5, 3]);
    for (const l of limits) { ctx.beginPath(); ctx.moveTo(pad, Y(l)); ctx.lineTo(W - pad, Y(l)); ctx.stroke(); }
    ctx.setLineDash([]);
  }
  ctx.fillStyle = "#556677";
  ctx.fillText(hi.toFixed(1), 0, Y(hi) + 10); ctx.fillText(lo.toFixed(1), 0, Y(lo));
  series.forEach((s, k) => {
    ctx.strokeStyle = s.colour; ctx.beginPath();
    let pen = false;
    s.values.forEach((v, i) => {
      if (v === null) { pen = false; return; }
      if (pen) ctx.lineTo(X(i), Y(v)); else ctx.moveTo(X(i), Y(v));
      pen = true;
    });
    ctx.stroke();
    ctx.fillStyle = s.colour; ctx.fillText(s.name, W - 150 + 75 * k, 12);
  });
}

function drawCharts(snap) {
  const v = snap.vehicles.find((x) => x.id === selected) || snap.vehicles[0];
  if (!v) return;
  document.getElementById("chart-legend").textContent =
    "charts: vehicle " + v.id + ", last " + v.history.seq.length + " ticks (click a card to choose)";
  drawChart("heading-chart", [
    { name: "heading", colour: colour(v.id), values: v.history.psi_deg },
    { name: "reference", colour: "#e3b341", values: v.history.psi_ref_deg },
  ], null, "heading against reference [deg]");
  const lim = v.rudder_limit_deg;
  drawChart("rudder-chart", [
    { name: "actual", colour: "#58a6ff", values: v.history.rudder_deg },
    { name: "command", colour: "#e3b341", values: v.history.delta_deg },
  ], [-lim, lim], "rudder against ±" + fmt(lim, 0) + "° [deg]");
}

// ---- one card per vehicle ----
function card(v) {
  let el = document.getElementById("vehicle-" + v.id);
  if (!el) {
    el = document.createElement("article");
    el.id = "vehicle-" + v.id;
    el.className = "vehicle";
    el.style.setProperty("--colour", colour(v.id));
    el.innerHTML =
      '<h2><span>vehicle ' + v.id + ' <span class="mission"></span></span><span class="liveness"></span></h2>' +
      "<dl>" +
      '<dt>tick</dt><dd class="tick"></dd>' +
      '<dt>tick rate</dt><dd class="rate"></dd>' +
      '<dt>position N, E</dt><dd class="position"></dd>' +
      '<dt>heading / ref</dt><dd class="heading"></dd>' +
      '<dt>mode</dt><dd class="mode"></dd>' +
      '<dt>cross-track</dt><dd class="xtrack"></dd>' +
      '<dt>rudder / cmd</dt><dd><span class="rudder"></span><div class="gauge"><span class="limit lo"></span>' +
      '<span class="limit hi"></span><span class="zero"></span><span class="needle actual"></span>' +
      '<span class="needle command"></span></div></dd>' +
      '<dt>GA / optimum</dt><dd class="ratio"></dd>' +
      '<dt>flags</dt><dd class="flags"></dd>' +
      "</dl>" +
      '<ul class="events"></ul>';
    el.addEventListener("click", () => { selected = v.id; if (latest) render(latest); });
    document.getElementById("vehicles").appendChild(el);
  }
  return el;
}

function renderVehicle(v, snap) {
  const el = card(v);
  const q = (c) => el.querySelector("." + c);
  el.dataset.silent = String(v.silent);
  el.dataset.tick = v.seq === null ? "" : String(v.seq);
  el.dataset.x = v.x === undefined ? "" : String(v.x);
  el.dataset.y = v.y === undefined ? "" : String(v.y);
  el.classList.toggle("selected", v.id === (selected === null ? snap.vehicles[0].id : selected));
  q("mission").textContent = v.mission ? "· " + v.mission : "";
  q("liveness").textContent = v.seq === null ? "no state yet"
    : v.silent ? "silent for " + fmt(v.age_s, 1) + " s" : v.mission_complete ? "mission complete" : "live";
  q("tick").textContent = v.seq === null ? "–" : v.seq + "  (t = " + fmt(v.stamp, 1) + " s)";
  q("rate").textContent = fmt(v.tick_rate_hz, 1) + " ticks/s";
  q("position").textContent = v.x === undefined ? "–" : fmt(v.x, 1) + " m, " + fmt(v.y, 1) + " m";
  q("heading").textContent = fmt(v.psi_deg, 1) + "° / " + fmt(v.psi_ref_deg, 1) + "°  (error " + fmt(v.heading_error_deg, 1) + "°)";
  q("mode").textContent = (v.mode || "–") + (v.waypoint_index >= 0 ? ", waypoint " + v.waypoint_index + ", reached " + v.waypoints_reached : "");
  q("xtrack").textContent = fmt(v.cross_track_m, 2) + " m";
  const lim = v.rudder_limit_deg;
  q("rudder").textContent = fmt(v.rudder_deg, 1) + "° / " + fmt(v.delta_deg, 1) + "°  (limit ±" + fmt(lim, 0) + "°)";
  const pos = (deg) => 50 + 45 * Math.max(-1.1, Math.min(1.1, deg / lim)) + "%";
  el.querySelector(".limit.lo").style.left = pos(-lim);
  el.querySelector(".limit.hi").style.left = pos(lim);
  if (v.rudder_deg !== undefined) el.querySelector(".needle.actual").style.left = pos(v.rudder_deg);
  if (v.delta_deg !== undefined) el.querySelector(".needle.command").style.left = pos(v.delta_deg);
  q("ratio").textContent = v.cost_ratio === undefined ? "–"
    : fmt(v.cost_ratio, 3) + "  (median of the last 100: " + fmt(v.cost_ratio_p50, 3) + ", " + (v.solver || "") + ")";
  const flags = q("flags");
  flags.innerHTML = "";
  const chips = [];
  if (v.silent) chips.push(["silent", "bad"]);
  for (const f of (v.flags || [])) chips.push([f, f === "failsafe_rudder" || f === "link_lost" || f === "implausible" ? "bad" : "warn"]);
  if (v.command_failsafe) chips.push(["command failsafe", "bad"]);
  if (chips.length === 0) chips.push(["ok", "ok"]);
  for (const [t, c] of chips) { const s = document.createElement("span"); s.className = "flag " + c; s.textContent = t; flags.appendChild(s); }
  const list = q("events");
  list.innerHTML = "";
  for (const e of v.events.slice().reverse()) {
    const li = document.createElement("li");
    li.className = e.severity;
    li.textContent = "tick " + e.seq + " " + e.source + " " + e.severity + " " + e.code + ": " + e.text;
    list.appendChild(li);
  }
}

function render(snap) {
  latest = snap;
  document.getElementById("no-vehicles").style.display = snap.vehicles.length ? "none" : "";
  for (const v of snap.vehicles) renderVehicle(v, snap);
  drawMap(snap);
  drawCharts(snap);
  document.getElementById("updated").textContent = "updated " + new Date().toLocaleTimeString();
  document.body.dataset.vehicles = String(snap.vehicles.length);
}

// ---- the stream, with a polling fallback while it is down ----
let pollTimer = null;
function poll() {
  fetch("/api/state", { cache: "no-store" }).then((r) => r.json()).then(render).catch(() => {});
}
function connect() {
  const source = new EventSource("/events");
  source.onopen = () => {
    setConnection("live", "live (server-sent events)");
    if (pollTimer) { clearInterval(pollTimer); pollTimer = null; }
  };
  source.onmessage = (e) => render(JSON.parse(e.data));
  source.onerror = () => {
    setConnection("lost", "connection lost: retrying");
    if (!pollTimer) pollTimer = setInterval(poll, 1000);
  };
}
poll();
connect();
