// The engine of the page (web/bindings.cpp, build/web/gantry.js) run by Node against the gantry
// command: for the FP 4 reference and every example, the JSON of loads, envelope, cycle and size
// equals the command's (numbers to 1e-12 relative), and a bad unit gives the command's message at
// the command's line and column. Usage: node bindings_test.js GANTRY WEB_DIR SOURCE_DIR
"use strict";
const fs = require("fs"), os = require("os"), path = require("path"), {spawnSync} = require("child_process");
const {compare, acceptTies} = require("./compare.js");

const [gantry, webDir, sourceDir] = process.argv.slice(2).map(p => path.resolve(p));
const engineJs = path.resolve(webDir, "gantry.js");
if (!fs.existsSync(engineJs)) {
  console.log(`skipped: ${engineJs} is missing (bash scripts/build-web.sh builds it)`);
  process.exit(77);
}

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) ++failures;
}

// the command's output, run in `cwd` so that the file names it prints are those the page gives
const fp4Dir = fs.mkdtempSync(path.join(os.tmpdir(), "gantry-web-fp4-"));
function cli(args, cwd) {
  const r = spawnSync(gantry, args, {cwd: cwd || sourceDir, encoding: "utf8", maxBuffer: 1 << 28});
  return {status: r.status, stdout: r.stdout, stderr: r.stderr};
}

require(engineJs)().then(engine => {
  const run = (command, text, file, options) => JSON.parse(engine.run(command, text, file, JSON.stringify(options || {})));
  const fp4 = engine.example();
  check(fp4 === cli(["example"]).stdout, "example() is gantry example");
  // the page names the FP 4 text fp4.toml, as the command names the file of that name
  fs.writeFileSync(path.join(fp4Dir, "fp4.toml"), fp4);

  // loads at the reference pose and at another state
  const states = [{}, {at: "X=1.2m,Y=-0.3m,Z=0.5m,C=1.5707963267948966rad", accel: "X=-,Y=+,Z=-,C=0"}];
  for (const s of states) {
    const args = ["loads", "--format", "json"].concat(s.at ? ["--at", s.at, "--accel", s.accel] : []);
    const r = run("loads", fp4, "fp4.toml", s);
    const diffs = r.ok ? compare(JSON.parse(r.output), JSON.parse(cli(args).stdout), 1e-12) : ["error"];
    check(diffs.length === 0, `FP 4 loads ${s.at || "reference pose"}: ${r.ok ? diffs.slice(0, 3).join("; ") : r.error.message}`);
  }

  // every example through loads, envelope and cycle; size on the FP 4 reference and one example
  const examples = fs.readdirSync(path.join(sourceDir, "examples")).filter(f => f.endsWith(".toml")).sort();
  for (const name of ["fp4.toml"].concat(examples)) {
    const file = name === "fp4.toml" ? name : "examples/" + name;
    const text = name === "fp4.toml" ? fp4 : fs.readFileSync(path.join(sourceDir, file), "utf8");
    const withFile = [file], cwd = name === "fp4.toml" ? fp4Dir : sourceDir;
    const cases = [["loads", ["loads", "--format", "json"]], ["envelope", ["envelope", "--format", "json"]]];
    if (/\[cycle\]/.test(text) || name === "fp4.toml") cases.push(["cycle", ["cycle", "--format", "json", "--rate", "100Hz"]]);
    if (name === "fp4.toml" || name === "sized_pick_place.toml") cases.push(["size", ["size", "--format", "json"]]);
    for (const [command, args] of cases) {
      const expected = cli(args.slice(0, 1).concat(withFile, args.slice(1)), cwd);
      const r = run(command, text, file, command === "cycle" ? {rate: "100Hz"} : {});
      let diffs;
      if (!r.ok) diffs = [`the page's engine failed: ${r.error.message}`];
      else if (expected.status !== 0 && expected.status !== 1) diffs = [`the command failed: ${expected.stderr}`];
      else {
        const page = JSON.parse(r.output), command_ = JSON.parse(expected.stdout);
        const ties = acceptTies(page, command_, 1e-12);
        diffs = compare(page, command_, 1e-12);
        if (ties) diffs.note = ` (${ties} maxima attained at several points: the command's taken)`;
      }
      check(diffs.length === 0, `${name} ${command}${diffs.note || ""}: ${diffs.slice(0, 3).join("; ")}`);
    }
  }

  // a bad unit: the command's message, line and column
  const lines = fp4.split("\n");
  const at = lines.findIndex(l => /^object = "80 kg"/.test(l));
  lines[at] = lines[at].replace("80 kg", "80 kgg");
  const bad = lines.join("\n");
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "gantry-web-"));
  fs.writeFileSync(path.join(dir, "fp4.toml"), bad);
  const expected = cli(["loads", "fp4.toml"], dir);
  const r = run("loads", bad, "fp4.toml");
  check(!r.ok && expected.status === 2 && r.error.message === expected.stderr.trim() && r.error.line === at + 1,
        `a bad unit: ${r.ok ? "no error" : r.error.message} (the command: ${expected.stderr.trim()})`);
  fs.rmSync(dir, {recursive: true});

  // the scheme is SVG with the command's arrows; the report a whole page
  const svg = run("scheme", fp4, "fp4.toml", {view: "front"});
  check(svg.ok && svg.output.includes("<svg") && svg.output.includes('class="arrow'), "scheme is SVG with arrows");
  const report = run("report", fp4, "fp4.toml");
  check(report.ok && /^<!doctype html>/i.test(report.output) && report.output.includes("</html>"), "report is HTML");
  const time = run("time", fp4, "fp4.toml");
  check(time.ok && time.evaluation_ms > 0 && time.evaluation_ms < 1, `one FP 4 evaluation: ${time.evaluation_ms} ms`);

  fs.rmSync(fp4Dir, {recursive: true});
  console.log(failures ? `${failures} failed` : "all passed");
  process.exit(failures ? 1 : 0);
});
