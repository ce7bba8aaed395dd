// The page: the scenario's TOML on the left, the engine's results on the right, recomputed as the
// user types. Every number comes from the engine (gantry.js, the commands of apps/gantry compiled
// to WebAssembly); the page only lays them out.
"use strict";

const $ = id => document.getElementById(id);
const page = {
  engine: null,
  file: "fp4.toml",    // the name the messages give the text
  axes: [],            // [{name, rotary, range: [lo, hi], range_text}]
  state: {},           // per axis: {pos [m or rad], accel: "+" | "-" | "0" | a number [SI], vel [SI]}
  view: "front",
  tab: "loads",
  stale: {envelope: true, cycle: true, sizing: true},
  timer: null,
  lastError: null,
};

// one command of the engine; its answer parsed
function run(command, options) {
  return JSON.parse(page.engine.run(command, $("editor").value, page.file, JSON.stringify(options || {})));
}

function unitOf(axis, what) {
  const u = axis.rotary ? "rad" : "m";
  return what === "accel" ? u + "/s^2" : what === "vel" ? u + "/s" : u;
}

// the state as gantry loads' options: --at, --accel, --vel
function stateOptions() {
  const at = [], accel = [], vel = [];
  for (const a of page.axes) {
    const s = page.state[a.name];
    at.push(`${a.name}=${s.pos}${unitOf(a)}`);
    accel.push(`${a.name}=${typeof s.accel === "number" ? s.accel + unitOf(a, "accel") : s.accel}`);
    if (s.vel) vel.push(`${a.name}=${s.vel}${unitOf(a, "vel")}`);
  }
  return {at: at.join(","), accel: accel.join(","), vel: vel.join(",")};
}

// ---- the editor: line numbers and the error's mark

function drawGutter() {
  const n = $("editor").value.split("\n").length;
  const err = page.lastError && page.lastError.line > 0 ? page.lastError.line : 0;
  let html = "";
  for (let i = 1; i <= n; ++i) html += i === err ? `<span class="error" data-line="${i}">${i}</span>\n` : i + "\n";
  $("gutter").innerHTML = html;
  syncScroll();
}

function syncScroll() {
  const ed = $("editor");
  $("gutter").scrollTop = ed.scrollTop;
  const marks = $("marks");
  marks.innerHTML = "";
  const e = page.lastError;
  if (!e || !(e.line > 0)) return;
  const lh = 16, top = 4 + (e.line - 1) * lh - ed.scrollTop;
  const line = document.createElement("div");
  line.className = "line";
  line.style.top = top + "px";
  line.dataset.line = e.line;
  line.title = e.message;
  marks.appendChild(line);
  if (e.column > 0) {
    const col = document.createElement("div");
    col.className = "col";
    col.style.top = top + "px";
    col.style.left = (4 + (e.column - 1) * charWidth() - ed.scrollLeft) + "px";
    marks.appendChild(col);
  }
}

function charWidth() {
  const probe = document.createElement("span");
  probe.style.font = getComputedStyle($("editor")).font;
  probe.style.visibility = "hidden";
  probe.textContent = "0".repeat(100);
  document.body.appendChild(probe);
  const w = probe.getBoundingClientRect().width / 100;
  probe.remove();
  return w;
}

function showMessages(error, warnings) {
  const box = $("messages");
  box.innerHTML = "";
  if (error) {
    const d = document.createElement("div");
    d.className = "error";
    d.textContent = error.message;
    d.dataset.line = error.line || 0;
    d.onclick = () => goToLine(error.line, error.column);
    box.appendChild(d);
  }
  for (const w of warnings || []) {
    const d = document.createElement("div");
    d.className = "warning";
    d.textContent = w;
    box.appendChild(d);
  }
}

function goToLine(line, column) {
  if (!(line > 0)) return;
  const ed = $("editor"), lines = ed.value.split("\n");
  let at = 0;
  for (let i = 0; i < line - 1 && i < lines.length; ++i) at += lines[i].length + 1;
  at += Math.max(0, (column || 1) - 1);
  ed.focus();
  ed.setSelectionRange(at, at);
  ed.scrollTop = Math.max(0, (line - 5) * 16);
  syncScroll();
}

// ---- the state's sliders

function buildSliders() {
  const box = $("state");
  box.innerHTML = "<b>axis</b><b>position</b><b></b><b>accel.</b><b></b>";
  for (const a of page.axes) {
    const s = page.state[a.name];
    const name = document.createElement("span");
    name.textContent = a.name;
    const pos = document.createElement("input");
    Object.assign(pos, {type: "range", className: "pos", min: a.range[0], max: a.range[1],
                        step: (a.range[1] - a.range[0]) / 1000 || 1, value: s.pos, title: a.range_text});
    pos.dataset.axis = a.name;
    pos.disabled = !(a.range[1] > a.range[0]);
    const posText = document.createElement("span");
    posText.className = "value";
    const sense = document.createElement("input");
    Object.assign(sense, {type: "range", className: "sense", min: -1, max: 1, step: 1,
                          title: "acceleration: - (its limit braking), 0, + (its limit)"});
    sense.dataset.axis = a.name;
    const accelText = document.createElement("span");
    accelText.className = "value";
    const show = () => {
      const st = page.state[a.name];
      pos.value = st.pos;
      posText.textContent = a.rotary ? `${(st.pos * 180 / Math.PI).toFixed(1)} deg` : `${(st.pos * 1000).toFixed(1)} mm`;
      sense.value = typeof st.accel === "number" ? Math.sign(st.accel) : st.accel === "+" ? 1 : st.accel === "-" ? -1 : 0;
      accelText.textContent = typeof st.accel === "number" ? `${+st.accel.toPrecision(6)} ${unitOf(a, "accel")}` : st.accel;
    };
    show();
    a.show = show;
    pos.oninput = () => { page.state[a.name].pos = +pos.value; show(); scheduleState(); };
    sense.oninput = () => {
      page.state[a.name].accel = sense.value === "1" ? "+" : sense.value === "-1" ? "-" : "0";
      show();
      scheduleState();
    };
    box.append(name, pos, posText, sense, accelText);
  }
}

function resetState(axes, views) {
  const same = axes.length === page.axes.length && axes.every((a, i) => a.name === page.axes[i].name) &&
               views.join() === (page.views || []).join();
  const old = page.state;
  page.axes = axes;
  page.state = {};
  for (const a of axes) {
    const keep = same && old[a.name];
    const pos = keep ? Math.min(Math.max(old[a.name].pos, a.range[0]), a.range[1]) : 0;
    page.state[a.name] = {pos, accel: keep ? old[a.name].accel : "+", vel: keep ? old[a.name].vel : 0};
  }
  if (!same) {
    page.views = views;
    if (!views.includes(page.view)) page.view = "front";
    $("views").innerHTML = "";
    for (const v of views) {
      const b = document.createElement("button");
      b.textContent = v;
      b.dataset.view = v;
      b.className = v === page.view ? "active" : "";
      b.onclick = () => {
        page.view = v;
        for (const o of $("views").children) o.className = o.dataset.view === v ? "active" : "";
        evaluateState();
      };
      $("views").appendChild(b);
    }
  }
  buildSliders();
}

// ---- the results

function fmt(v, digits) {
  return typeof v === "number" ? v.toFixed(digits === undefined ? 1 : digits) : "";
}

function loadsTable(j) {
  let h = "<h3>Reduced loads at the calculus centres</h3><table id='centres'><tr><th class='name'>axis</th>" +
          "<th class='name'>centre</th><th>x [mm]</th><th>y [mm]</th><th>z [mm]</th><th>Fx [N]</th><th>Fy [N]</th>" +
          "<th>Fz [N]</th><th>Mx [N*m]</th><th>My [N*m]</th><th>Mz [N*m]</th></tr>";
  for (const axis in j.centres) {
    const c = j.centres[axis];
    h += `<tr data-axis="${axis}"><td class="name">${axis}</td><td class="name">${c.name}</td>` +
         c.point_m.map(v => `<td>${fmt(v * 1000)}</td>`).join("") +
         c.force_N.map(v => `<td>${fmt(v)}</td>`).join("") + c.moment_Nm.map(v => `<td>${fmt(v)}</td>`).join("") + "</tr>";
  }
  h += "</table><h3>Drives</h3><table id='drives'><tr><th class='name'>axis</th><th>force [N] / torque [N*m]</th>" +
       "<th>per drive [N]</th><th>friction [N]</th></tr>";
  for (const axis in j.drives) {
    const d = j.drives[axis];
    h += `<tr><td class="name">${axis}</td><td>${fmt("force_N" in d ? d.force_N : d.torque_Nm)}</td>` +
         `<td>${fmt(d.max_per_drive_N)}</td><td>${fmt(d.friction_N)}</td></tr>`;
  }
  h += "</table><h3>Rollers</h3><table id='rollers'><tr><th class='name'>axis</th><th class='name'>roller</th>" +
       "<th>radial [N]</th><th>axial [N]</th><th class='name'></th></tr>";
  for (const axis in j.rollers)
    for (const r of j.rollers[axis])
      h += `<tr class="${r.lift_off ? "lift-off" : ""}"><td class="name">${axis}</td><td class="name">${r.name}</td>` +
           `<td>${fmt(r.radial_N)}</td><td>${fmt(r.axial_N)}</td><td class="name">${r.lift_off ? "lifts off" : ""}</td></tr>`;
  h += "</table>";
  for (const axis in j.guides)
    if (!j.guides[axis].balanced) h += `<p class="fail">the rollers of axis ${axis} cannot hold the load: it tips</p>`;
  return h;
}

// a slider's moves that arrive while an evaluation runs: one evaluation after it, at the latest state
function scheduleState() {
  if (page.pending) return;
  page.pending = setTimeout(() => { page.pending = 0; evaluateState(); }, 0);
}

// loads and scheme at the sliders' state: what a slider's move recomputes
function evaluateState() {
  if (page.lastError && !page.axes.length) return;
  const t0 = performance.now();
  const options = Object.assign(stateOptions(), {allow_outside_range: true});
  const loads = run("loads", options);
  if (!loads.ok) { setError(loads.error); return; }
  const scheme = run("scheme", Object.assign({view: page.view}, options));
  const t1 = performance.now();
  const j = JSON.parse(loads.output);
  page.loadsJson = loads.output;
  $("loads").innerHTML = loadsTable(j);
  if (scheme.ok) $("scheme").innerHTML = scheme.output.replace(/^<\?xml[^>]*>\s*/, "");
  setError(null, loads.warnings);
  page.engineMs = t1 - t0;
  page.redrawMs = performance.now() - t0;
  showTiming();
}

function showTiming() {
  const ms = v => (v !== undefined ? v.toFixed(1) + " ms" : "–");
  $("timing").textContent = `evaluation ${page.evalMs !== undefined ? (page.evalMs * 1000).toFixed(1) + " µs" : "–"}` +
                            ` · redraw ${ms(page.redrawMs)} (engine ${ms(page.engineMs)})`;
}

function setError(error, warnings) {
  const changed = JSON.stringify(error) !== JSON.stringify(page.lastError);
  page.lastError = error;
  showMessages(error, warnings);
  if (changed) drawGutter();
  $("status").textContent = error ? "error" : "ok";
  $("right").style.opacity = error ? 0.5 : 1;
}

function envelopeTable(j) {
  let h = "<table id='envelope-table'><tr><th class='name'>quantity</th><th>unit</th><th>min</th><th>max</th>" +
          "<th class='name'></th></tr>";
  j.quantities.forEach((q, i) => {
    const flag = q.lift_off ? "lifts off" : q.reverses ? "reverses" : q.exact === false ? "gap" : "";
    h += `<tr><td class="name">${q.quantity}</td><td>${q.unit}</td>` +
         `<td class="pick" data-i="${i}" data-end="min">${fmt(q.min, 2)}</td>` +
         `<td class="pick" data-i="${i}" data-end="max">${fmt(q.max, 2)}</td><td class="name">${flag}</td></tr>`;
  });
  return h + "</table>";
}

function showEnvelope() {
  const r = run("envelope");
  if (!r.ok) return setError(r.error);
  const j = JSON.parse(r.output);
  $("envelope").innerHTML = envelopeTable(j);
  for (const td of $("envelope").querySelectorAll("td.pick"))
    td.onclick = () => {
      const q = j.quantities[+td.dataset.i], at = td.dataset.end === "min" ? q.min_at : q.max_at;
      for (const a of page.axes) {
        const s = page.state[a.name];
        s.pos = at.at[a.name];
        s.accel = at.accel[a.name];
        s.vel = at.vel[a.name];
        a.show();
      }
      showTab("loads");
      evaluateState();
    };
}

function showCycle() {
  const r = run("cycle", {rate: "200 Hz"});
  const box = $("cycle");
  box.innerHTML = "";
  if (!r.ok) { box.textContent = r.error.message; return; }
  const j = JSON.parse(r.output), h = j.history, t = h["t_s"];
  const pick = re => j.columns.filter(c => re.test(c)).map(c => ({name: c, y: h[c]}));
  const summary = document.createElement("p");
  summary.textContent = `cycle time ${j.cycle_time_s.toFixed(3)} s, ${j.samples} samples at ${j.rate_Hz} Hz`;
  box.appendChild(summary);
  box.appendChild(lineChart("positions (linear axes)", t, pick(/\.position_m$/), "m"));
  const rot = pick(/\.position_rad$/);
  if (rot.length) box.appendChild(lineChart("positions (rotary axes)", t, rot, "rad"));
  box.appendChild(lineChart("drive forces", t, pick(/^drives\.[^.]+\.force_N$/), "N"));
  box.appendChild(lineChart("roller loads (radial)", t, pick(/^rollers\..*\.radial_N$/), "N"));
}

function showSizing() {
  const r = run("size");
  const box = $("sizing");
  if (!r.ok) { box.textContent = r.error.message; return; }
  const j = JSON.parse(r.output);
  let h = `<p>robot: <b class="${j.verdict}">${j.verdict}</b>, cycle ${fmt(j.cycle_time_s, 3)} s</p>` +
          "<table id='verdicts'><tr><th class='name'>axis</th><th class='name'>component</th><th class='name'>check</th>" +
          "<th>value</th><th>limit</th><th>unit</th><th>margin</th><th class='name'>verdict</th></tr>";
  for (const axis in j.axes)
    for (const c of j.axes[axis].components)
      for (const k of c.checks)
        h += `<tr><td class="name">${axis}</td><td class="name">${c.kind} ${c.id}</td><td class="name">${k.check}</td>` +
             `<td>${fmt(k.value, 3)}</td><td>${fmt(k.limit, 3)}</td><td>${k.unit}</td>` +
             `<td>${typeof k.margin === "number" ? fmt(k.margin * 100) + " %" : ""}</td>` +
             `<td class="name ${k.pass ? "pass" : "fail"}">${k.pass ? "pass" : "fail"}</td></tr>`;
  h += "</table><h3>Bill of materials</h3><table id='bom'><tr><th class='name'>axis</th><th class='name'>kind</th>" +
       "<th class='name'>id</th><th class='name'>catalog</th><th>qty</th><th>mass [kg]</th></tr>";
  for (const b of j.bom)
    h += `<tr><td class="name">${b.axis}</td><td class="name">${b.kind}</td><td class="name">${b.id}</td>` +
         `<td class="name">${b.catalog}</td><td>${b.quantity}</td><td>${fmt(b.mass_kg, 2)}</td></tr>`;
  box.innerHTML = h + "</table>";
}

function showTab(tab) {
  page.tab = tab;
  for (const b of $("tabs").children) b.className = b.dataset.tab === tab ? "active" : "";
  for (const d of document.querySelectorAll(".tab")) d.className = d.id === "tab-" + tab ? "tab active" : "tab";
  refreshTab();
}

// the heavier results only on their tab, once per text
function refreshTab() {
  if (page.lastError || !page.stale[page.tab]) return;
  page.stale[page.tab] = false;
  if (page.tab === "envelope") showEnvelope();
  if (page.tab === "cycle") showCycle();
  if (page.tab === "sizing") showSizing();
}

// the text changed: compile it, rebuild the sliders when the axes changed, evaluate
function recompute() {
  const axes = run("axes");
  if (!axes.ok) { setError(axes.error); return; }
  resetState(JSON.parse(axes.output), axes.views);
  // the engine's time, and again once the browser has compiled its hot code fully
  const measure = () => {
    const t = run("time");
    if (t.ok) page.evalMs = t.evaluation_ms;
    showTiming();
  };
  measure();
  clearTimeout(page.remeasure);
  page.remeasure = setTimeout(measure, 2000);
  page.stale = {envelope: true, cycle: true, sizing: true};
  evaluateState();
  refreshTab();
}

function setText(text, file) {
  $("editor").value = text;
  page.file = file;
  drawGutter();
  recompute();
}

function download(name, text, type) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], {type}));
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
}

function start(engine) {
  page.engine = engine;
  const ed = $("editor");
  ed.addEventListener("input", () => {
    drawGutter();
    clearTimeout(page.timer);
    page.timer = setTimeout(recompute, 150);
  });
  ed.addEventListener("scroll", syncScroll);
  for (const b of $("tabs").children) b.onclick = () => showTab(b.dataset.tab);
  const menu = $("examples");
  for (const e of typeof GANTRY_EXAMPLES === "undefined" ? [] : GANTRY_EXAMPLES) {
    const o = document.createElement("option");
    o.value = e.name;
    o.textContent = e.name;
    menu.appendChild(o);
  }
  menu.onchange = () => {
    const e = GANTRY_EXAMPLES.find(x => x.name === menu.value);
    if (e) setText(e.text, e.name);
    else setText(engine.example(), "fp4.toml");
  };
  $("open").onclick = () => $("file").click();
  $("file").onchange = async () => {
    const f = $("file").files[0];
    if (f) setText(await f.text(), f.name);
  };
  $("save").onclick = () => download(page.file, ed.value, "text/plain");
  $("report").onclick = () => {
    const r = run("report");
    if (!r.ok) return setError(r.error);
    download(page.file.replace(/\.toml$/, "") + "_report.html", r.output, "text/html");
  };
  setText(engine.example(), "fp4.toml");
  document.body.dataset.ready = "1";
}

GantryModule().then(start);
