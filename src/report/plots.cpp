#include "gantry/report/plots.hpp"

#include <fmt/format.h>
#ifndef GANTRY_NO_PLPLOT
#include <plplot.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace gantry {
namespace {

#ifndef GANTRY_NO_PLPLOT
// the palette: black axes, then distinguishable line colours
constexpr int kPalette[][3] = {{255, 255, 255}, {0, 0, 0},       {31, 119, 180}, {255, 127, 14},  {44, 160, 44},
                               {214, 39, 40},   {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127},
                               {188, 189, 34},  {23, 190, 207},  {200, 200, 200}};

// PLplot's SVG device names its clip paths and groups with the same ids in every chart
// ("text-clipping0", ...), and in one HTML page the browser resolves url(#id) to the first
// element of that id in the document: every chart would be clipped by the first chart's
// rectangles. Each chart's ids get a prefix of their own, made from the chart's text so that the
// same report is written byte for byte again.
std::string with_unique_ids(const std::string& svg) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a
  for (const unsigned char c : svg) h = (h ^ c) * 1099511628211ull;
  const std::string prefix = fmt::format("p{:016x}-", h);
  std::string out;
  out.reserve(svg.size() + svg.size() / 20);
  // id="...", url(#...) and href="#..." are the only places an id is named
  static constexpr const char* kOpeners[] = {"id=\"", "url(#", "href=\"#"};
  size_t i = 0;
  while (i < svg.size()) {
    size_t best = std::string::npos, len = 0;
    for (const char* o : kOpeners) {
      const size_t at = svg.find(o, i);
      if (at < best) best = at, len = std::strlen(o);
    }
    if (best == std::string::npos) break;
    out.append(svg, i, best + len - i);
    out += prefix;
    i = best + len;
  }
  out.append(svg, i, std::string::npos);
  return out;
}

// One chart on PLplot's SVG device, written to a temporary file and read back: PLplot's devices
// write files. The XML prologue is dropped so that the SVG can sit inside HTML.
template <class Draw>
std::string plot(double width, double height, Draw draw) {
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / fmt::format("gantry-plot-{}-{}.svg", ::getpid(), std::rand());
  plsstrm(0);
  plsdev("svg");
  plsfnam(tmp.string().c_str());
  plspage(0, 0, static_cast<PLINT>(width), static_cast<PLINT>(height), 0, 0);
  plscmap0n(static_cast<PLINT>(std::size(kPalette)));
  for (int i = 0; i < static_cast<int>(std::size(kPalette)); ++i)
    plscol0(i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
  plinit();
  plfontld(1);
  draw();
  plend1();
  std::ifstream in(tmp, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  std::string svg = ss.str();
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) throw std::runtime_error("PLplot wrote no SVG");
  return with_unique_ids(svg.substr(start));
}
#endif

std::pair<double, double> padded(double lo, double hi) {
  if (!(hi > lo)) lo -= 1, hi += 1;
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

}  // namespace

ScaledUnit si_scaled(double largest, const std::string& unit) {
  // forces and torques span mN (an idle roller) to MN: a prefix keeps the ticks at 1 to 999
  if (unit != "N" && unit != "N*m") return {1, unit};
  static constexpr struct {
    double factor;
    const char* prefix;
  } kPrefixes[] = {{1e6, "M"}, {1e3, "k"}, {1, ""}, {1e-3, "m"}};
  const double a = std::abs(largest);
  if (!(a > 0) || !std::isfinite(a)) return {1, unit};
  for (const auto& p : kPrefixes)
    if (a >= p.factor) return {p.factor, p.prefix + unit};
  return {1e-3, "m" + unit};
}

namespace {

// the smallest and largest value of the series, zero included, and the unit that shows them
struct SeriesRange {
  double lo = 0, hi = 0;
  ScaledUnit unit;
};
SeriesRange series_range(const std::vector<Series>& series, const std::string& unit) {
  double lo = 0, hi = 0;
  for (const Series& s : series)
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
  return {lo, hi, si_scaled(std::max(std::abs(lo), std::abs(hi)), unit)};
}

// the same for the first n bars from min[i] to max[i]
SeriesRange bars_range(size_t n, const std::vector<double>& min, const std::vector<double>& max,
                       const std::string& unit) {
  double lo = 0, hi = 0;
  for (size_t i = 0; i < n; ++i) lo = std::min(lo, min[i]), hi = std::max(hi, max[i]);
  return {lo, hi, si_scaled(std::max(std::abs(lo), std::abs(hi)), unit)};
}

}  // namespace

#ifdef GANTRY_NO_PLPLOT
// Without PLplot (the web build): the same charts as plain SVG, the axes' ends and zero labelled.
namespace {

constexpr const char* kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                   "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

std::string svg_open(double width, double height, const std::string& title) {
  return fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.0f} )"
                     R"({1:.0f}" font-family="DejaVu Sans, sans-serif" font-size="11"><rect width="100%" )"
                     R"(height="100%" fill="#fff"/><text x="{2:.0f}" y="16" text-anchor="middle">{3}</text>)",
                     width, height, width / 2, escaped(title));
}

}  // namespace

std::string line_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<double>& x, const std::vector<Series>& series) {
  // (plain variables: clang 14 lets no lambda capture a structured binding)
  const SeriesRange range = series_range(series, y_label);
  const double lo = range.lo, hi = range.hi;
  const ScaledUnit su = range.unit;
  // (plain values: clang 14 lets no lambda capture a structured binding)
  const std::pair<double, double> ys = padded(lo / su.factor, hi / su.factor);
  const double y0 = ys.first, y1 = ys.second;
  const double x0 = x.empty() ? 0 : x.front(), x1 = x.empty() ? 1 : std::max(x.back(), x0 + 1e-9);
  constexpr double L = 70, R = 560, T = 30, B = 260;
  const auto px = [&](double v) { return L + (v - x0) / (x1 - x0) * (R - L); };
  const auto py = [&](double v) { return B - (v - y0) / (y1 - y0) * (B - T); };
  std::string out = svg_open(720, 300, title);
  out += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000"/>)", L, T, R - L, B - T);
  for (const double v : {y0, 0.0, y1})
    out += fmt::format(R"(<text x="{}" y="{:.1f}" text-anchor="end">{:.4g}</text>)", L - 4, py(v) + 4, v);
  out += fmt::format(R"(<text x="{}" y="{}">{:.4g}</text><text x="{}" y="{}" text-anchor="end">{:.4g}</text>)", L,
                     B + 14, x0, R, B + 14, x1);
  out += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle">{}</text>)", (L + R) / 2, B + 30, escaped(x_label));
  out += fmt::format(R"svg(<text x="14" y="{}" transform="rotate(-90 14 {})" text-anchor="middle">{}</text>)svg",
                     (T + B) / 2, (T + B) / 2, escaped(su.unit));
  for (size_t i = 0; i < series.size(); ++i) {
    std::string pts;
    for (size_t j = 0; j < std::min(x.size(), series[i].y.size()); ++j)
      pts += fmt::format("{:.1f},{:.1f} ", px(x[j]), py(series[i].y[j] / su.factor));
    const char* c = kColors[i % std::size(kColors)];
    out += fmt::format(R"(<polyline points="{}" fill="none" stroke="{}" stroke-width="1.5"/>)", pts, c);
    out += fmt::format(R"(<text x="{}" y="{}" fill="{}">{}</text>)", R + 10, T + 14 * static_cast<double>(i + 1), c,
                       escaped(series[i].name));
  }
  return out + "</svg>";
}

std::string range_chart_svg(const std::string& title, const std::string& unit, const std::vector<std::string>& names,
                            const std::vector<double>& min, const std::vector<double>& max) {
  const size_t n = std::min({names.size(), min.size(), max.size()});
  const SeriesRange range = bars_range(n, min, max, unit);
  const double lo = range.lo, hi = range.hi;
  const ScaledUnit su = range.unit;
  const std::pair<double, double> xs = padded(lo / su.factor, hi / su.factor);
  const double x0 = xs.first, x1 = xs.second;
  const double height = 90 + 18 * static_cast<double>(n), L = 216, R = 662, T = 30;
  const auto px = [&](double v) { return L + (v - x0) / (x1 - x0) * (R - L); };
  std::string out = svg_open(720, height, title);
  for (size_t i = 0; i < n; ++i) {
    const double y = T + 18 * static_cast<double>(i), a = px(min[i] / su.factor), b = px(max[i] / su.factor);
    out += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="12" fill="#1f77b4"/>)", a, y + 3,
                       std::max(b - a, 0.5));
    out += fmt::format(R"(<text x="{}" y="{:.1f}" text-anchor="end">{}</text>)", L - 6, y + 13, escaped(names[i]));
  }
  const double bottom = T + 18 * static_cast<double>(n);
  out += fmt::format(R"(<line x1="{0:.1f}" x2="{0:.1f}" y1="{1}" y2="{2}" stroke="#d62728"/>)", px(0), T, bottom);
  out += fmt::format(R"(<text x="{}" y="{}">{:.4g}</text><text x="{}" y="{}" text-anchor="end">{:.4g}</text>)", L,
                     bottom + 14, x0, R, bottom + 14, x1);
  out +=
      fmt::format(R"(<text x="{}" y="{}" text-anchor="middle">{}</text>)", (L + R) / 2, bottom + 30, escaped(su.unit));
  return out + "</svg>";
}
std::string operating_points_svg(const std::string& title, const std::vector<double>& curve_speed,
                                 const std::vector<Series>& curves, const std::vector<double>& speed,
                                 const std::vector<double>& torque, size_t max_points) {
  const size_t n = std::min(speed.size(), torque.size());
  const size_t step = std::max<size_t>(1, (n + max_points - 1) / std::max<size_t>(1, max_points));
  double x1 = 0, y1 = 0;
  for (const double x : curve_speed) x1 = std::max(x1, x);
  for (size_t i = 0; i < n; i += step) x1 = std::max(x1, std::abs(speed[i])), y1 = std::max(y1, std::abs(torque[i]));
  for (const Series& c : curves)
    for (const double y : c.y) y1 = std::max(y1, y);
  const ScaledUnit su = si_scaled(y1, "N*m");
  x1 = x1 > 0 ? 1.05 * x1 : 1, y1 = y1 > 0 ? 1.05 * y1 / su.factor : 1;
  constexpr double L = 70, R = 560, T = 30, B = 260;
  const auto px = [&](double v) { return L + v / x1 * (R - L); };
  const auto py = [&](double v) { return B - v / y1 * (B - T); };
  std::string out = svg_open(720, 300, title);
  out += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000"/>)", L, T, R - L, B - T);
  out += fmt::format(R"(<text x="{}" y="{}" text-anchor="end">{:.4g}</text>)", L - 4, T + 4, y1);
  out += fmt::format(R"(<text x="{}" y="{}" text-anchor="end">{:.4g}</text>)", R, B + 14, x1);
  out += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle">speed [rpm]</text>)", (L + R) / 2, B + 30);
  out += fmt::format(R"svg(<text x="14" y="{}" transform="rotate(-90 14 {})" text-anchor="middle">{}</text>)svg",
                     (T + B) / 2, (T + B) / 2, escaped(su.unit));
  for (size_t i = 0; i < curves.size(); ++i) {
    std::string pts;
    for (size_t j = 0; j < std::min(curve_speed.size(), curves[i].y.size()); ++j)
      pts += fmt::format("{:.1f},{:.1f} ", px(curve_speed[j]), py(curves[i].y[j] / su.factor));
    const char* c = kColors[i % std::size(kColors)];
    out += fmt::format(R"(<polyline points="{}" fill="none" stroke="{}" stroke-width="1.5"/>)", pts, c);
    out += fmt::format(R"(<text x="{}" y="{}" fill="{}">{}</text>)", R + 10, T + 14 * static_cast<double>(i + 1), c,
                       escaped(curves[i].name));
  }
  for (size_t i = 0; i < n; i += step)
    out += fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="1.5" fill="#000"/>)", px(std::abs(speed[i])),
                       py(std::abs(torque[i]) / su.factor));
  return out + "</svg>";
}

std::string grid_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<std::vector<std::optional<double>>>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : values)
    for (const std::optional<double>& v : row)
      if (v) lo = std::min(lo, *v), hi = std::max(hi, *v);
  constexpr double L = 70, T = 30, W = 420, H = 360;
  const double cw = W / std::max<size_t>(1, x.size()), ch = H / std::max<size_t>(1, y.size());
  std::string out = svg_open(560, 460, title);
  for (size_t j = 0; j < y.size() && j < values.size(); ++j)
    for (size_t i = 0; i < x.size() && i < values[j].size(); ++i) {
      const std::optional<double>& v = values[j][i];
      const double f = v && hi > lo ? (*v - lo) / (hi - lo) : 1.0;
      const std::string fill =
          v ? fmt::format("rgb({:.0f},{:.0f},{:.0f})", 214 + f * (44 - 214), 38 + f * (160 - 38), 40 + f * (44 - 40))
            : std::string("#c8c8c8");
      // the first row of values at the bottom, as the PLplot chart draws it
      const double cx = L + cw * static_cast<double>(i), cy = T + H - ch * static_cast<double>(j + 1);
      out += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="{}"/>)", cx, cy, cw, ch,
                         fill);
      out += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" text-anchor="middle">{}</text>)", cx + cw / 2, cy + ch / 2 + 4,
                         v ? fmt::format("{:.1f}", *v) : "-");
    }
  for (size_t i = 0; i < x.size(); ++i)
    out += fmt::format(R"(<text x="{:.1f}" y="{}" text-anchor="middle">{:.4g}</text>)",
                       L + cw * (static_cast<double>(i) + 0.5), T + H + 14, x[i]);
  for (size_t j = 0; j < y.size(); ++j)
    out += fmt::format(R"(<text x="{}" y="{:.1f}" text-anchor="end">{:.4g}</text>)", L - 4,
                       T + H - ch * (static_cast<double>(j) + 0.5) + 4, y[j]);
  out += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle">{}</text>)", L + W / 2, T + H + 30, escaped(x_label));
  out += fmt::format(R"svg(<text x="14" y="{}" transform="rotate(-90 14 {})" text-anchor="middle">{}</text>)svg",
                     T + H / 2, T + H / 2, escaped(y_label));
  return out + "</svg>";
}
#else
std::string line_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<double>& x, const std::vector<Series>& series) {
  // (plain variables: clang 14 lets no lambda capture a structured binding)
  const SeriesRange range = series_range(series, y_label);
  const double lo = range.lo, hi = range.hi;
  const ScaledUnit su = range.unit;
  std::vector<Series> scaled = series;
  for (Series& s : scaled)
    for (double& v : s.y) v /= su.factor;
  return plot(720, 300, [&] {
    const auto [y0, y1] = padded(lo / su.factor, hi / su.factor);
    const double x0 = x.empty() ? 0 : x.front(), x1 = x.empty() ? 1 : std::max(x.back(), x0 + 1e-9);
    plcol0(1);
    plschr(0, 0.8);
    // the legend goes right of the plot, inside the page
    pladv(0);
    plvpor(0.09, 0.80, 0.14, 0.90);
    plwind(x0, x1, y0, y1);
    // f: fixed-point tick labels, never a "(x10^3)" multiplier apart from the axis
    plbox("bcfgnst", 0, 0, "bcfgnstv", 0, 0);
    pllab(x_label.c_str(), su.unit.c_str(), title.c_str());
    std::vector<PLINT> colors, line_styles, text_colors;
    std::vector<PLFLT> widths;
    std::vector<const char*> texts;
    std::vector<PLINT> opts;
    for (size_t i = 0; i < scaled.size(); ++i) {
      const PLINT c = static_cast<PLINT>(2 + i % 10);
      plcol0(c);
      plwidth(1.5);
      plline(static_cast<PLINT>(std::min(x.size(), scaled[i].y.size())), x.data(), scaled[i].y.data());
      colors.push_back(c), line_styles.push_back(1), text_colors.push_back(1), widths.push_back(1.5);
      texts.push_back(scaled[i].name.c_str()), opts.push_back(PL_LEGEND_LINE);
    }
    if (!scaled.empty()) {
      PLFLT w = 0, h = 0;
      pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0,
               0.1, 0, 1, 1, 0, 0, static_cast<PLINT>(scaled.size()), opts.data(), 1.0, 0.6, 2.0, 0, text_colors.data(),
               texts.data(), nullptr, nullptr, nullptr, nullptr, colors.data(), line_styles.data(), widths.data(),
               nullptr, nullptr, nullptr, nullptr);
    }
  });
}

std::string operating_points_svg(const std::string& title, const std::vector<double>& curve_speed,
                                 const std::vector<Series>& curves, const std::vector<double>& speed,
                                 const std::vector<double>& torque, size_t max_points) {
  const size_t n = std::min(speed.size(), torque.size());
  const size_t step = std::max<size_t>(1, (n + max_points - 1) / std::max<size_t>(1, max_points));
  std::vector<double> px, py;
  for (size_t i = 0; i < n; i += step) px.push_back(std::abs(speed[i])), py.push_back(std::abs(torque[i]));
  double x1 = 0, y1 = 0;
  for (const double x : curve_speed) x1 = std::max(x1, x);
  for (const double x : px) x1 = std::max(x1, x);
  for (const Series& s : curves)
    for (const double y : s.y) y1 = std::max(y1, y);
  for (const double y : py) y1 = std::max(y1, y);
  // the torques in the SI prefix of the other charts, the unit the y axis' label
  const ScaledUnit su = si_scaled(y1, "N*m");
  std::vector<Series> scaled = curves;
  for (Series& s : scaled)
    for (double& y : s.y) y /= su.factor;
  for (double& y : py) y /= su.factor;
  y1 /= su.factor;
  return plot(720, 360, [&] {
    plcol0(1);
    plschr(0, 0.8);
    pladv(0);
    plvpor(0.09, 0.80, 0.14, 0.90);
    plwind(0, x1 > 0 ? 1.05 * x1 : 1, 0, y1 > 0 ? 1.1 * y1 : 1);
    plbox("bcfgnst", 0, 0, "bcfgnstv", 0, 0);
    pllab("n [rpm]", su.unit.c_str(), title.c_str());
    std::vector<PLINT> colors, styles, text_colors, symbol_colors, opts;
    std::vector<PLFLT> widths, symbol_scales;
    std::vector<PLINT> symbol_numbers;
    std::vector<const char*> texts, symbols;
    for (size_t i = 0; i < scaled.size(); ++i) {
      const PLINT c = static_cast<PLINT>(2 + i % 10);
      plcol0(c);
      plwidth(2);
      plline(static_cast<PLINT>(std::min(curve_speed.size(), scaled[i].y.size())), curve_speed.data(),
             scaled[i].y.data());
      colors.push_back(c), styles.push_back(1), text_colors.push_back(1), widths.push_back(2);
      symbol_colors.push_back(c), symbol_scales.push_back(1), symbol_numbers.push_back(1), symbols.push_back("");
      texts.push_back(scaled[i].name.c_str()), opts.push_back(PL_LEGEND_LINE);
    }
    // the operating points: circles in the colour after the curves'
    const PLINT dots = static_cast<PLINT>(2 + scaled.size() % 10);
    plcol0(dots);
    plwidth(1);
    if (!px.empty()) plstring(static_cast<PLINT>(px.size()), px.data(), py.data(), "o");
    colors.push_back(dots), styles.push_back(1), text_colors.push_back(1), widths.push_back(1);
    symbol_colors.push_back(dots), symbol_scales.push_back(1), symbol_numbers.push_back(1), symbols.push_back("o");
    texts.push_back("cycle"), opts.push_back(PL_LEGEND_SYMBOL);
    PLFLT w = 0, h = 0;
    pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0,
             0.1, 0, 1, 1, 0, 0, static_cast<PLINT>(texts.size()), opts.data(), 1.0, 0.6, 2.0, 0, text_colors.data(),
             texts.data(), nullptr, nullptr, nullptr, nullptr, colors.data(), styles.data(), widths.data(),
             symbol_colors.data(), symbol_scales.data(), symbol_numbers.data(), symbols.data());
  });
}

std::string range_chart_svg(const std::string& title, const std::string& unit, const std::vector<std::string>& names,
                            const std::vector<double>& min, const std::vector<double>& max) {
  const size_t n = std::min({names.size(), min.size(), max.size()});
  const SeriesRange range = bars_range(n, min, max, unit);
  const double lo = range.lo, hi = range.hi;
  const ScaledUnit su = range.unit;
  const double height = 90 + 18 * static_cast<double>(n);
  return plot(720, height, [&] {
    const auto [x0, x1] = padded(lo / su.factor, hi / su.factor);
    plcol0(1);
    plschr(0, 0.7);
    // room on the left for the quantity names
    pladv(0);
    // a fixed band below for the tick labels and the unit, whatever the number of bars: as a share of
    // the page it left a short chart's unit outside its own picture
    plvpor(0.30, 0.92, 48 / height, 1 - 30 / height);
    plwind(x0, x1, 0, static_cast<PLFLT>(n));
    plbox("bcfgnst", 0, 0, "bc", 0, 0);
    pllab(su.unit.c_str(), "", title.c_str());
    for (size_t i = 0; i < n; ++i) {
      const PLFLT y = static_cast<PLFLT>(n - 1 - i);
      const PLFLT a = min[i] / su.factor, b = max[i] / su.factor;
      PLFLT xs[4] = {a, b, b, a}, ys[4] = {y + 0.15, y + 0.15, y + 0.85, y + 0.85};
      plcol0(2);
      plfill(4, xs, ys);
      plcol0(1);
      plmtex("lv", 1.0, (y + 0.5) / static_cast<PLFLT>(n), 1.0, names[i].c_str());
    }
    PLFLT zx[2] = {0, 0}, zy[2] = {0, static_cast<PLFLT>(n)};
    plcol0(5);
    plline(2, zx, zy);
  });
}

std::string grid_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<std::vector<std::optional<double>>>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : values)
    for (const std::optional<double>& v : row)
      if (v) lo = std::min(lo, *v), hi = std::max(hi, *v);
  // each cell spans halfway to its neighbours
  const auto edges = [](const std::vector<double>& c) {
    std::vector<double> e(c.size() + 1);
    if (c.empty()) return e;
    const double half = c.size() > 1 ? 0.5 * (c[1] - c[0]) : 0.5;
    e.front() = c.front() - half;
    for (size_t i = 1; i < c.size(); ++i) e[i] = 0.5 * (c[i - 1] + c[i]);
    e.back() = c.back() + (c.size() > 1 ? 0.5 * (c.back() - c[c.size() - 2]) : 0.5);
    return e;
  };
  const std::vector<double> ex = edges(x), ey = edges(y);
  return plot(560, 460, [&] {
    plcol0(1);
    plschr(0, 0.8);
    pladv(0);
    plvpor(0.14, 0.94, 0.12, 0.90);
    plwind(ex.front(), ex.back(), ey.front(), ey.back());
    // the least value red, the largest green: where the payload's centre may sit
    PLFLT pos[2] = {0, 1}, r[2] = {0.84, 0.17}, g[2] = {0.15, 0.63}, b[2] = {0.16, 0.17};
    plscmap1n(64);
    plscmap1l(1, 2, pos, r, g, b, nullptr);
    for (size_t j = 0; j < y.size() && j < values.size(); ++j)
      for (size_t i = 0; i < x.size() && i < values[j].size(); ++i) {
        PLFLT xs[4] = {ex[i], ex[i + 1], ex[i + 1], ex[i]}, ys[4] = {ey[j], ey[j], ey[j + 1], ey[j + 1]};
        const std::optional<double>& v = values[j][i];
        if (v)
          plcol1(hi > lo ? (*v - lo) / (hi - lo) : 1.0);
        else
          plcol0(12);
        plfill(4, xs, ys);
        plcol0(1);
        const std::string text = v ? fmt::format("{:.1f}", *v) : "-";
        plptex(x[i], y[j], 1, 0, 0.5, text.c_str());
      }
    plcol0(1);
    // one tick at each cell's centre
    plbox("bcnst", x.size() > 1 ? x[1] - x[0] : 0, 1, "bcnstv", y.size() > 1 ? y[1] - y[0] : 0, 1);
    pllab(x_label.c_str(), y_label.c_str(), title.c_str());
  });
}
#endif

}  // namespace gantry
