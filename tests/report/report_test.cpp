// The report of the FP 4 reference: self-contained (no script, no external resource), every section
// there with its figures and values, and in headless Chromium (Debian's chromium) it renders without
// console errors to a screenshot that is not blank.
#include "gantry/report/report.hpp"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "gantry/io/scenario.hpp"
#include "gantry/report/plots.hpp"
#include "sizing/sizing_fixture.hpp"

namespace gantry {
namespace {

namespace fs = std::filesystem;

const std::string& fp4_report() {
  static const std::string html = report_html(load_reference(), shipped_catalogs());
  return html;
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(Report, HoldsEverySectionWithItsValues) {
  const std::string& html = fp4_report();
  for (const char* h :
       {"Summary: ", "Bill of materials", "Input data", "Calculus scheme", "Reduced loads at the calculus centres",
        "Rollers and drives", "Load envelope", "Motion cycle and load history", "Component sizing", "Formulas used"})
    EXPECT_NE(html.find(h), std::string::npos) << h;
  // the six scheme views, inline
  for (const char* v :
       {"scheme-front", "scheme-side", "scheme-top", "scheme-rollers-X", "scheme-rollers-Y", "scheme-rollers-Z"})
    EXPECT_NE(html.find(v), std::string::npos) << v;
  // both methods side by side: O3's My, corrected 2318.3 and printed 1985.7 (README)
  EXPECT_NE(html.find("<td>2318.3</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>1985.7</td>"), std::string::npos);
  // the body table: the object's 80 kg
  EXPECT_NE(html.find("<td>80.0</td>"), std::string::npos);
  // charts from PLplot and the verdicts coloured
  EXPECT_GE(count(html, "<svg"), 6u + 4u + 4u + 3u);
  EXPECT_NE(html.find("class=\"pass\""), std::string::npos);
  EXPECT_NE(html.find("Cycle time 10.940 s"), std::string::npos);
  EXPECT_NE(html.find("configuration of the min"), std::string::npos);
  // page breaks never cut a table or a figure
  EXPECT_NE(html.find("table { border-collapse: collapse; margin: 0.5em 0 1em; page-break-inside: avoid;"),
            std::string::npos);
}

// The structure section on examples/structure_axis.toml, whose comment derives by hand the
// cantilever's F L^3 / 3EI = 0.0857 mm under X's 5 m/s^2 and its first frequency 37.8 Hz
TEST(Report, ShowsTheMembersDeflectionAndFrequency) {
  const std::string html = report_html(
      load_scenario_file(std::string(GANTRY_SOURCE_DIR) + "/examples/structure_axis.toml"), shipped_catalogs());
  const size_t at = html.find("<h2>Structure: deflection of the tool point");
  ASSERT_NE(at, std::string::npos);
  const std::string section = html.substr(at, html.find("<h2>", at + 4) - at);
  EXPECT_NE(section.find("largest displacement of the tool point is 0.0857 mm"), std::string::npos) << section;
  EXPECT_NE(section.find("<td>37.8</td>"), std::string::npos) << section;
  EXPECT_NE(section.find("--accel X=5m/s^2"), std::string::npos) << section;
  // the residual vibration after X's last move (the full-stroke cycle's return at 5 m/s^2): its
  // settling time is the amplitude's decay e^(-zeta w t) to the 0.01 mm band
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(section, r,
                      std::regex("member Z after move 2 of X: 37\\.78 Hz, amplitude ([0-9.]+) mm, within 0\\.01 mm "
                                 "after ([0-9.]+) s"));
    return r;
  }();
  ASSERT_EQ(m.size(), 3u) << section;
  const double amplitude = std::stod(m[1].str()), t = std::stod(m[2].str());
  EXPECT_NEAR(t, std::log(amplitude / 0.01) / (0.02 * 2 * M_PI * 37.7775), 2e-3);
  EXPECT_NE(section.find("<figure><svg"), std::string::npos);  // the chart
  // a scenario without [axis.structure] has no such section
  EXPECT_EQ(fp4_report().find("<h2>Structure"), std::string::npos);
}

TEST(Report, IsSelfContained) {
  const std::string& html = fp4_report();
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  // the only URLs are the SVG namespaces
  const std::regex url(R"((href|src)\s*=\s*"(http|//))");
  EXPECT_FALSE(std::regex_search(html, url));
}

// PLplot's SVG device writes each character of a text as a numeric entity
std::string plplot_text(const std::string& s) {
  std::string out;
  for (char c : s) out += "&#x" + (std::stringstream() << std::hex << static_cast<int>(c)).str() + ";";
  return out;
}

TEST(Plots, ChartsAreSvgWithTheirLabels) {
  const std::string line = line_chart_svg("", "t [s]", "N", {0, 1, 2}, {{"drive", {0, 5, 2}}});
  EXPECT_EQ(line.rfind("<svg", 0), 0u);
  EXPECT_NE(line.find(plplot_text("drive")), std::string::npos);
  EXPECT_NE(line.find("<polyline"), std::string::npos);
  const std::string bars = range_chart_svg("", "N", {"rollers.Z.T1.radial_N"}, {-1}, {2});
  EXPECT_NE(bars.find(plplot_text("rollers.Z.T1.radial_N")), std::string::npos);
}

TEST(Plots, OperatingPointsOverTheCurves) {
  const std::string svg = operating_points_svg("", {0, 3000, 5000}, {{"peak", {9, 9, 4}}, {"continuous", {3, 3, 2}}},
                                               {0, 1000, -2000}, {1, -5, 2});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const char* label : {"peak", "continuous", "cycle", "n [rpm]", "N*m"})
    EXPECT_NE(svg.find(plplot_text(label)), std::string::npos) << label;
}

// a slide whose named motor has torque-speed curves (catalogs/motor_curves.csv) shows its cycle's
// operating points over them; so does the FP 4's Z, whose searched motor has curves
TEST(Report, PlotsAMotorsOperatingPointsOverItsCurves) {
  std::string train = testing::kInlineTrain;
  train.erase(train.find("[axis.motor]"));
  const std::string text = std::string(testing::kSlideAxis) + train +
                           "[axis.motor]\ncatalog = \"motors\"\nid = \"ILL-BRAKE-3NM\"\n" + testing::kSlideBodyAndCycle;
  const std::string html = report_html(compile_scenario(text, "slide.toml"), shipped_catalogs());
  EXPECT_NE(html.find("Motors: operating points over the torque-speed curves"), std::string::npos);
  EXPECT_NE(html.find("axis X: motor ILL-BRAKE-3NM"), std::string::npos);
  EXPECT_NE(fp4_report().find("axis Z: motor ILL-BRAKE-6NM"), std::string::npos);
  EXPECT_EQ(fp4_report().find("axis X: motor "), std::string::npos);  // no curve for its motor
}

// the share of the screenshot's pixels that are not white
double inked(const std::string& png) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  double share = 0;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s),
              stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    long ink = 0;
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        if (d[r * stride + 4 * c] < 200 || d[r * stride + 4 * c + 1] < 200 || d[r * stride + 4 * c + 2] < 200) ++ink;
    share = static_cast<double>(ink) / (static_cast<double>(w) * h);
  }
  cairo_surface_destroy(s);
  return share;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Report, RendersInHeadlessChromiumWithoutConsoleErrors) {
  ASSERT_EQ(std::system("command -v chromium >/dev/null 2>&1"), 0)
      << "the report test needs Debian's chromium (scripts/test.sh installs it)";
  const fs::path dir = fs::temp_directory_path() / ("gantry_report_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "profile");
  const fs::path html = dir / "report.html", png = dir / "shot.png", log = dir / "console.log";
  std::ofstream(html) << fp4_report();
  const std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --user-data-dir=" + (dir / "profile").string() +
      " --enable-logging=stderr --log-level=0 --window-size=1200,1600 --screenshot=" + png.string() + " file://" +
      html.string() + " 2>" + log.string() + " >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(log);
  // console messages come as "CONSOLE(line)" or "INFO:CONSOLE" lines of the log
  const std::string console = read(log);
  EXPECT_EQ(console.find("CONSOLE"), std::string::npos) << console;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(inked(png.string()), 0.02) << "the screenshot is blank";
  // and it prints to PDF, as gantry report --pdf does
  const std::string pdf = (dir / "report.pdf").string();
  const std::string print =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --user-data-dir=" + (dir / "profile").string() +
      " --no-pdf-header-footer --print-to-pdf=" + pdf + " file://" + html.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(print.c_str()), 0);
  EXPECT_EQ(read(pdf).substr(0, 5), "%PDF-");
  fs::remove_all(dir);
}

// What Chromium shows of the charts, measured in the page by a script added to a copy of the
// report (the report itself has none): every PLplot chart's axis unit label must be the element
// a click at its centre hits (a clipped text is not hit), no tick label may carry a "(x10^n)"
// multiplier, and no id may repeat (url(#id) resolves to the first in the document).
constexpr const char* kChartProbe = R"(<script>
window.addEventListener('load', () => {
  const out = {charts: 0, labelled: 0, hidden: [], multipliers: 0, duplicate_ids: 0, units: []};
  const ids = new Map();
  document.querySelectorAll('[id]').forEach(e => ids.set(e.id, (ids.get(e.id) || 0) + 1));
  ids.forEach(c => { if (c > 1) out.duplicate_ids++; });
  const unit = /^([mkM]?(N|N\*m)|m|m\/s|m\/s\^2|deg|deg\/s|deg\/s\^2)$/;
  document.querySelectorAll('figure svg').forEach((svg, i) => {
    if (!svg.querySelector('clipPath')) return;  // the scheme views are not PLplot's
    out.charts++;
    let labelled = false;
    svg.querySelectorAll('text').forEach(t => {
      const s = t.textContent.trim();
      if (/x10/.test(s)) out.multipliers++;
      if (!unit.test(s)) return;
      labelled = true;
      out.units.push(s);
      t.scrollIntoView({block: 'center', inline: 'center'});
      const r = t.getBoundingClientRect();
      const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
      if (!(hit && (hit === t || t.contains(hit)))) out.hidden.push(i + ': ' + s);
    });
    if (labelled) out.labelled++;
  });
  const pre = document.createElement('pre');
  pre.id = 'chart-probe';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>)";

TEST(Report, EveryChartShowsItsUnitUnclippedInChromium) {
  ASSERT_EQ(std::system("command -v chromium >/dev/null 2>&1"), 0)
      << "the report test needs Debian's chromium (scripts/test.sh installs it)";
  const fs::path dir = fs::temp_directory_path() / ("gantry_report_probe_" + std::to_string(::getpid()));
  fs::create_directories(dir / "profile");
  std::string html = fp4_report();
  html.insert(html.rfind("</body>"), kChartProbe);
  const fs::path page = dir / "probe.html", dom = dir / "dom.html";
  std::ofstream(page) << html;
  const std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --user-data-dir=" + (dir / "profile").string() +
      " --window-size=1200,1600 --dump-dom file://" + page.string() + " >" + dom.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string text = read(dom);
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(text, r, std::regex(R"(<pre id="chart-probe">([^<]*)</pre>)"));
    return r;
  }();
  ASSERT_EQ(m.size(), 2u) << "the probe wrote nothing: " << text.substr(0, 300);
  const std::string result = m[1].str();
  const auto number = [&](const std::string& key) {
    std::smatch r;
    EXPECT_TRUE(std::regex_search(result, r, std::regex("\"" + key + "\":([0-9]+)"))) << key << " in " << result;
    return r.size() == 2 ? std::stoi(r[1].str()) : -1;
  };
  const int charts = number("charts");
  EXPECT_GE(charts, 10) << result;
  EXPECT_EQ(number("labelled"), charts) << "a chart without its unit label: " << result;
  EXPECT_NE(result.find("\"hidden\":[]"), std::string::npos) << "clipped labels: " << result;
  EXPECT_EQ(number("multipliers"), 0) << result;
  EXPECT_EQ(number("duplicate_ids"), 0) << result;
  // the FP 4's forces and moments are shown in kN and kN*m
  EXPECT_NE(result.find("\"kN\""), std::string::npos) << result;
  EXPECT_NE(result.find("\"kN*m\""), std::string::npos) << result;
  fs::remove_all(dir);
}

TEST(Plots, SiPrefixesForForcesAndTorques) {
  EXPECT_EQ(si_scaled(1111, "N").unit, "kN");
  EXPECT_EQ(si_scaled(1111, "N").factor, 1e3);
  EXPECT_EQ(si_scaled(999, "N").unit, "N");
  EXPECT_EQ(si_scaled(2.5e6, "N*m").unit, "MN*m");
  EXPECT_EQ(si_scaled(0.02, "N").unit, "mN");
  EXPECT_EQ(si_scaled(0, "N").unit, "N");
  EXPECT_EQ(si_scaled(5000, "m/s").unit, "m/s");  // only forces and torques take a prefix
  // one chart's ids are its own: two charts share none
  const std::string a = line_chart_svg("", "t [s]", "N", {0, 1}, {{"a", {0, 1}}});
  const std::string b = line_chart_svg("", "t [s]", "N", {0, 1}, {{"b", {0, 2000}}});
  const std::regex id("id=\"([^\"]+)\"");
  for (std::sregex_iterator i(a.begin(), a.end(), id), e; i != e; ++i)
    EXPECT_EQ(b.find("id=\"" + (*i)[1].str() + "\""), std::string::npos) << (*i)[1].str();
  EXPECT_NE(b.find(plplot_text("kN")), std::string::npos);
  EXPECT_EQ(b.find(plplot_text("x10")), std::string::npos);
}

}  // namespace
}  // namespace gantry
