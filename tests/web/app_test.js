// The page (web/) in headless Chromium, opened from file://: a copy of build/web with a probe
// script added runs the user's steps and writes what it saw into the page, which Chromium dumps.
// It loads without console errors; its FP 4 table and loads JSON equal gantry loads --format
// json; a mass typed changes the table to the command's numbers for that text; a bad unit is
// marked at its line with the command's message; a slider moves the scheme; the report downloads.
// Usage: node app_test.js GANTRY WEB_DIR SOURCE_DIR
"use strict";
const fs = require("fs"), os = require("os"), path = require("path"), {spawnSync} = require("child_process");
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
  seen.slider = {axis: slider.dataset.axis, moved: document.getElementById("scheme").innerHTML !== before};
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

const dir = fs.mkdtempSync(path.join(os.tmpdir(), "gantry-page-"));
fs.cpSync(webDir, path.join(dir, "web"), {recursive: true});
const index = path.join(dir, "web", "index.html");
fs.writeFileSync(index, fs.readFileSync(index, "utf8").replace("</body>", probe + "\n</body>"));
const r = spawnSync("timeout", ["180", "chromium", "--headless", "--no-sandbox", "--disable-gpu",
  `--user-data-dir=${path.join(dir, "profile")}`, "--enable-logging=stderr", "--log-level=0",
  "--window-size=1400,900", "--virtual-time-budget=60000", "--dump-dom", "file://" + index],
  {encoding: "utf8", maxBuffer: 1 << 28});
const m = /<pre id="probe">([^<]*)<\/pre>/.exec(r.stdout || "");
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) ++failures;
}
check(m, "the probe ran to its end" + (m ? "" : `: ${(r.stderr || "").split("\n").filter(l => /CONSOLE|rror/.test(l)).slice(0, 5).join(" | ")}`));
if (m) {
  const seen = JSON.parse(m[1].replace(/&quot;/g, '"').replace(/&lt;/g, "<").replace(/&gt;/g, ">").replace(/&amp;/g, "&"));
  const consoleErrors = (r.stderr || "").split("\n").filter(l => /CONSOLE\(\d+\)|Uncaught/.test(l) && /rror/.test(l));
  check(seen.errors.length === 0 && consoleErrors.length === 0, `no console errors ${seen.errors.concat(consoleErrors).join(" | ")}`);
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
  check(seen.slider.moved, `moving the ${seen.slider.axis} slider redraws the scheme`);
  check(seen.report.html && seen.report.length > 10000 && /\.html$/.test(seen.report.name || ""),
        `the report downloads: ${JSON.stringify(seen.report)}`);
  console.log(`the page's timing: ${seen.timing}`);
}
fs.rmSync(dir, {recursive: true, force: true});
console.log(failures ? `${failures} failed` : "all passed");
process.exit(failures ? 1 : 0);
