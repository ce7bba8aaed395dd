// The page (web/) in headless Chromium, opened from file://: a copy of build/web with a probe
// script added runs the user's steps and writes what it saw into the page, where the test reads it.
// It loads without console errors; its FP 4 table and loads JSON equal gantry loads --format
// json; a mass typed changes the table to the command's numbers for that text; a bad unit is
// marked at its line with the command's message; a slider moves the scheme; a click on an
// envelope extreme gives the command's loads there; the report downloads.
// Usage: node --experimental-websocket app_test.js GANTRY WEB_DIR SOURCE_DIR
"use strict";
const fs = require("fs"), os = require("os"), path = require("path"), {spawn, spawnSync} = require("child_process");
const {compare} = require("./compare.js");

const [gantry, webDir, sourceDir] = process.argv.slice(2).map(p => path.resolve(p));
if (!fs.existsSync(path.join(webDir, "gantry.js"))) {
  console.log(`skipped: ${webDir}/gantry.js is missing (bash scripts/build-web.sh builds it)`);
  process.exit(77);
}
if (spawnSync("sh", ["-c", "command -v chromium"]).status !== 0) {
  console.log("FAIL the page test needs Debian's chromium (scripts/test.sh installs it)");
  process.exit(1);
}

const probe = `<script>
"use strict";
const seen = {errors: []};
window.addEventListener("error", e => seen.errors.push("uncaught: " + e.message));
const consoleError = console.error;
console.error = (...a) => { seen.errors.push(a.join(" ")); consoleError.apply(console, a); };
const blobs = [];
const createObjectURL = URL.createObjectURL;
URL.createObjectURL = b => { blobs.push(b); return createObjectURL.call(URL, b); };
HTMLAnchorElement.prototype.click = function () { seen.downloaded = this.download; };
const sleep = ms => new Promise(r => setTimeout(r, ms));
const table = () => [...document.querySelectorAll("#centres tr")].slice(1).map(tr => [...tr.children].map(td => td.textContent));
function type(text) {
  const ed = document.getElementById("editor");
  ed.value = text;
  ed.dispatchEvent(new Event("input"));
  return sleep(600);
}
async function steps() {
  while (document.body.dataset.ready !== "1") await sleep(50);
  const ed = document.getElementById("editor"), fp4 = ed.value;
  seen.table = table();
  seen.lineNumbers = document.getElementById("gutter").textContent.split("\\n").filter(x => x).length;
  seen.lines = ed.value.split("\\n").length;
  seen.loads = JSON.parse(page.loadsJson);
  seen.timing = document.getElementById("timing").textContent;
  await type(fp4.replace('object = "80 kg"', 'object = "120 kg"'));
  seen.heavier = table();
  await type(fp4.replace('object = "80 kg"', 'object = "80 kgg"'));
  seen.error = {gutter: (document.querySelector("#gutter .error") || {dataset: {}}).dataset.line,
                mark: (document.querySelector("#marks .line") || {dataset: {}}).dataset.line,
                message: (document.querySelector("#messages .error") || {}).textContent};
  await type(fp4);
  seen.recovered = !document.querySelector("#messages .error") && table().length > 0;
  const before = document.getElementById("scheme").innerHTML;
  const slider = document.querySelector("#state input.pos:not([disabled])");
  slider.value = slider.max;
  slider.dispatchEvent(new Event("input"));
  await sleep(300);  // the page evaluates once the input events are handled
  seen.slider = {axis: slider.dataset.axis, moved: document.getElementById("scheme").innerHTML !== before};
  // an envelope extreme clicked: the sliders go to its configuration, the loads are there
  document.querySelector('#tabs button[data-tab="envelope"]').click();
  const extreme = document.querySelector('#envelope td.pick[data-end="max"]');
  seen.extreme = {command: JSON.parse(run("envelope").output).quantities[+extreme.dataset.i].max_command};
  extreme.click();
  await sleep(300);
  seen.extreme.loads = JSON.parse(page.loadsJson);
  seen.extreme.tab = page.tab;
  document.getElementById("report").click();
  const report = blobs.length ? await blobs[blobs.length - 1].text() : "";
  seen.report = {name: seen.downloaded, length: report.length, html: /^<!doctype html>/i.test(report)};
  const out = document.createElement("pre");
  out.id = "probe";
  out.textContent = JSON.stringify(seen);
  document.body.appendChild(out);
}
steps().catch(e => seen.errors.push("probe: " + e));
</script>`;

// Chromium in real time, driven through its DevTools protocol (Node's WebSocket): a virtual time
// budget can run out while the engine's wasm is still compiling on a busy machine
async function runPage(index, profile) {
  const port = 9300 + (process.pid % 600);
  const chrome = spawn("chromium", ["--headless", "--no-sandbox", "--disable-gpu", `--user-data-dir=${profile}`,
                                    `--remote-debugging-port=${port}`, "--window-size=1400,900", "about:blank"],
                       {stdio: "ignore"});
  const sleep = ms => new Promise(r => setTimeout(r, ms));
  try {
    let url;
    for (let i = 0; i < 200 && !url; ++i) {
      await sleep(300);
      try {
        const list = await (await fetch(`http://127.0.0.1:${port}/json`)).json();
        const p = list.find(x => x.type === "page");
        if (p) url = p.webSocketDebuggerUrl;
      } catch (e) {}
    }
    if (!url) return {error: "chromium did not answer"};
    const sock = new WebSocket(url);
    await new Promise((r, j) => { sock.onopen = r; sock.onerror = j; });
    let id = 0;
    const waiting = {}, errors = [];
    sock.onmessage = m => {
      const d = JSON.parse(m.data);
      if (d.id && waiting[d.id]) waiting[d.id](d);
      if (d.method === "Runtime.exceptionThrown") errors.push("uncaught: " + JSON.stringify(d.params.exceptionDetails.text));
      if (d.method === "Runtime.consoleAPICalled" && d.params.type === "error")
        errors.push("console.error: " + d.params.args.map(a => a.value).join(" "));
      if (d.method === "Log.entryAdded" && d.params.entry.level === "error") errors.push("log: " + d.params.entry.text);
    };
    const send = (method, params) => new Promise(r => { waiting[++id] = r; sock.send(JSON.stringify({id, method, params})); });
    await send("Runtime.enable");
    await send("Log.enable");
    await send("Page.navigate", {url: "file://" + index});
    for (let i = 0; i < 600; ++i) {
      await sleep(250);
      const r = await send("Runtime.evaluate", {expression: 'document.getElementById("probe") ? document.getElementById("probe").textContent : ""', returnByValue: true});
      const text = r.result && r.result.result ? r.result.result.value : "";
      if (text) return {seen: JSON.parse(text), errors};
    }
    return {error: "the probe did not end in 150 s", errors};
  } finally {
    chrome.kill();
  }
}

const dir = fs.mkdtempSync(path.join(os.tmpdir(), "gantry-page-"));
fs.cpSync(webDir, path.join(dir, "web"), {recursive: true});
const index = path.join(dir, "web", "index.html");
fs.writeFileSync(index, fs.readFileSync(index, "utf8").replace("</body>", probe + "\n</body>"));
runPage(index, path.join(dir, "profile")).then(result => {
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) ++failures;
}
check(result.seen, "the probe ran to its end" + (result.seen ? "" : `: ${result.error} ${(result.errors || []).join(" | ")}`));
if (result.seen) {
  const seen = result.seen;
  check(seen.errors.length === 0 && result.errors.length === 0, `no console errors ${seen.errors.concat(result.errors).join(" | ")}`);
  const cli = (args, text) => {
    let cwd = sourceDir;
    if (text !== undefined) {
      cwd = fs.mkdtempSync(path.join(os.tmpdir(), "gantry-page-cli-"));
      fs.writeFileSync(path.join(cwd, "fp4.toml"), text);
      args = args.slice(0, 1).concat(["fp4.toml"], args.slice(1));
    }
    return spawnSync(gantry, args, {cwd, encoding: "utf8"});
  };
  const expected = JSON.parse(cli(["loads", "--format", "json"]).stdout);
  const diffs = compare(seen.loads, expected, 1e-12);
  check(diffs.length === 0, `the page's FP 4 loads equal gantry loads --format json ${diffs.slice(0, 3).join("; ")}`);
  // the table: one decimal of the same numbers
  const rows = j => Object.keys(j.centres).map(a => {
    const c = j.centres[a];
    return [a, c.name].concat(c.point_m.map(v => (v * 1000).toFixed(1)), c.force_N.map(v => v.toFixed(1)),
                              c.moment_Nm.map(v => v.toFixed(1)));
  });
  check(JSON.stringify(seen.table) === JSON.stringify(rows(expected)), "the FP 4 table shows the command's numbers");
  const fp4 = cli(["example"]).stdout;
  const heavier = JSON.parse(cli(["loads", "--format", "json"], fp4.replace('object = "80 kg"', 'object = "120 kg"')).stdout);
  check(JSON.stringify(seen.heavier) === JSON.stringify(rows(heavier)) && JSON.stringify(seen.heavier) !== JSON.stringify(seen.table),
        "a mass typed updates the table to the command's numbers");
  const bad = fp4.replace('object = "80 kg"', 'object = "80 kgg"');
  const message = cli(["loads"], bad).stderr.trim();
  const line = String(bad.split("\n").findIndex(l => l.includes("80 kgg")) + 1);
  check(seen.error.message === message && seen.error.gutter === line && seen.error.mark === line,
        `a bad unit is marked at line ${line}: ${JSON.stringify(seen.error)} (the command: ${message})`);
  check(seen.recovered, "the text put right clears the error");
  check(seen.lineNumbers === seen.lines, `the editor numbers its ${seen.lines} lines (${seen.lineNumbers})`);
  check(seen.slider.moved, `moving the ${seen.slider.axis} slider redraws the scheme`);
  // the loads at the extreme, by the command the page's envelope gives for it
  const args = seen.extreme.command.split(" ").slice(1);
  const atExtreme = JSON.parse(cli(args.slice(0, 1).concat(args.slice(2), ["--format", "json"]), fp4).stdout);
  const extremeDiffs = compare(seen.extreme.loads, atExtreme, 1e-12);
  check(seen.extreme.tab === "loads" && extremeDiffs.length === 0,
        `a click on an envelope maximum gives the loads of ${seen.extreme.command} ${extremeDiffs.slice(0, 2).join("; ")}`);
  check(seen.report.html && seen.report.length > 10000 && /\.html$/.test(seen.report.name || ""),
        `the report downloads: ${JSON.stringify(seen.report)}`);
  console.log(`the page's timing: ${seen.timing}`);
}
fs.rmSync(dir, {recursive: true, force: true});
console.log(failures ? `${failures} failed` : "all passed");
process.exit(failures ? 1 : 0);
});
