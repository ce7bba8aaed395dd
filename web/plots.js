// Line charts as SVG, drawn by the page from the cycle's history: y(t) of several series, a
// legend, and the values of every series at the time under the pointer.
"use strict";

const PLOT_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                     "#bcbd22", "#17becf"];
const SVG_NS = "http://www.w3.org/2000/svg";

function svgElement(name, attrs) {
  const e = document.createElementNS(SVG_NS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  return e;
}

// a tick step of 1, 2 or 5 times a power of ten giving about `count` ticks over `span`
function tickStep(span, count) {
  const raw = span / count, p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

// title, x values, series [{name, y}], unit of y; returns a div holding the chart
function lineChart(title, x, series, unit, xUnit) {
  const W = 720, H = 260, L = 64, R = 560, T = 24, B = 220;
  let lo = 0, hi = 0;
  for (const s of series) for (const v of s.y) { if (v < lo) lo = v; if (v > hi) hi = v; }
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const pad = 0.05 * (hi - lo);
  lo -= pad; hi += pad;
  const x0 = x.length ? x[0] : 0, x1 = x.length ? Math.max(x[x.length - 1], x0 + 1e-9) : 1;
  const px = v => L + (v - x0) / (x1 - x0) * (R - L), py = v => B - (v - lo) / (hi - lo) * (B - T);
  const svg = svgElement("svg", {width: W, height: H, viewBox: `0 0 ${W} ${H}`, "font-size": 11,
                                 "font-family": "DejaVu Sans, sans-serif", class: "chart"});
  const text = (x_, y_, s, anchor, extra) => {
    const t = svgElement("text", Object.assign({x: x_, y: y_, "text-anchor": anchor || "start"}, extra || {}));
    t.textContent = s;
    svg.appendChild(t);
  };
  text(W / 2, 14, title, "middle", {"font-weight": "bold"});
  svg.appendChild(svgElement("rect", {x: L, y: T, width: R - L, height: B - T, fill: "none", stroke: "#000"}));
  const ys = tickStep(hi - lo, 6);
  for (let v = Math.ceil(lo / ys) * ys; v <= hi; v += ys) {
    svg.appendChild(svgElement("line", {x1: L, x2: R, y1: py(v), y2: py(v), stroke: "#e3e3e3"}));
    text(L - 4, py(v) + 4, +v.toPrecision(6) + "", "end");
  }
  const xs = tickStep(x1 - x0, 8);
  for (let v = Math.ceil(x0 / xs) * xs; v <= x1 + 1e-12; v += xs) {
    svg.appendChild(svgElement("line", {x1: px(v), x2: px(v), y1: T, y2: B, stroke: "#e3e3e3"}));
    text(px(v), B + 14, +v.toPrecision(6) + "", "middle");
  }
  text((L + R) / 2, B + 32, xUnit || "t [s]", "middle");
  text(14, (T + B) / 2, unit, "middle", {transform: `rotate(-90 14 ${(T + B) / 2})`});
  series.forEach((s, i) => {
    const c = PLOT_COLORS[i % PLOT_COLORS.length];
    let pts = "";
    for (let j = 0; j < Math.min(x.length, s.y.length); ++j) pts += px(x[j]).toFixed(1) + "," + py(s.y[j]).toFixed(1) + " ";
    svg.appendChild(svgElement("polyline", {points: pts, fill: "none", stroke: c, "stroke-width": 1.5}));
    text(R + 10, T + 12 + 14 * i, s.name, "start", {fill: c});
  });
  // the values under the pointer
  const cursor = svgElement("line", {x1: 0, x2: 0, y1: T, y2: B, stroke: "#555", "stroke-dasharray": "3 3",
                                     visibility: "hidden"});
  svg.appendChild(cursor);
  const div = document.createElement("div");
  div.className = "plot";
  const tip = document.createElement("div");
  tip.className = "tip";
  div.appendChild(svg);
  div.appendChild(tip);
  svg.addEventListener("mousemove", ev => {
    const r = svg.getBoundingClientRect(), sx = (ev.clientX - r.left) * W / r.width;
    if (sx < L || sx > R || !x.length) { cursor.setAttribute("visibility", "hidden"); tip.style.display = "none"; return; }
    const t = x0 + (sx - L) / (R - L) * (x1 - x0);
    let j = 0;
    while (j + 1 < x.length && x[j + 1] <= t) ++j;
    cursor.setAttribute("x1", px(x[j]));
    cursor.setAttribute("x2", px(x[j]));
    cursor.setAttribute("visibility", "visible");
    tip.textContent = `t = ${x[j].toFixed(4)} s\n` + series.map(s => `${s.name}: ${+s.y[j].toPrecision(6)} ${unit}`).join("\n");
    tip.style.display = "block";
    tip.style.left = (ev.clientX - r.left + 12) + "px";
    tip.style.top = (ev.clientY - r.top + 12) + "px";
  });
  svg.addEventListener("mouseleave", () => { cursor.setAttribute("visibility", "hidden"); tip.style.display = "none"; });
  return div;
}
