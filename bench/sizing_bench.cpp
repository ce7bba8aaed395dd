// Speed of the drive-train search (issue 15's design loop), with Google Benchmark: the FP 4's X
// axis (two racks) over its full-stroke cycle at 1 kHz, against generated catalogs of motors x
// gearboxes x pinions whose rows spread around what the axis needs, pruned (the speed prune and
// the exact screen of drive_check.hpp) and, on the smaller catalogs, every combination checked in
// full. Results and the command: docs/performance.md.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "gantry/gantry.hpp"

namespace {

using namespace gantry;

std::string num(double v) { return std::to_string(v); }

// rows log-uniform over a factor of 10 around each column's middle, reproducible
Catalog generated(const std::string& kind, int rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> e(-1.15, 1.15);  // 10^x: 0.07 to 14
  const auto spread = [&](double mid) { return mid * std::pow(10.0, e(rng) / 1.15); };
  std::string t;
  if (kind == "motors") {
    t = "id,rated_torque [N*m],peak_torque [N*m],max_speed [rpm],inertia [kg*cm^2],source\n";
    for (int i = 0; i < rows; ++i) {
      const double rated = spread(5);
      t += "M" + std::to_string(i) + "," + num(rated) + "," + num(3 * rated) + "," + num(2000 + 4000 * (i % 3)) + "," +
           num(rated * 1.2) + ",generated\n";
    }
  } else if (kind == "gearboxes") {
    t = "id,ratio,efficiency,accel_torque [N*m],stop_torque [N*m],input_speed_max [rpm],inertia [kg*cm^2],source\n";
    const double ratios[] = {3, 4, 5, 7, 8, 10};
    for (int i = 0; i < rows; ++i) {
      const double t2b = spread(100);
      t += "G" + std::to_string(i) + "," + num(ratios[i % 6]) + ",0.95," + num(t2b) + "," + num(2.5 * t2b) + ",6000," +
           num(t2b / 50) + ",generated\n";
    }
  } else {
    t = "id,module [mm],teeth,helix_angle [deg],force_table [N],source\n";
    for (int i = 0; i < rows; ++i)
      t += "R" + std::to_string(i) + "," + num(2 + i % 3) + "," + num(18 + i % 10) + ",19.5283," + num(spread(5000)) +
           ",generated\n";
  }
  return read_catalog(t, kind + ".csv", kind);
}

struct Fp4X {
  Model model = load_reference();
  Envelope envelope = compute_envelope(model);
  CyclePlan plan = plan_cycle(model, full_stroke_cycle(model));
  LoadHistory history = compute_load_history(model, plan, 1000);
};

void search(benchmark::State& st, bool prune) {
  static const Fp4X fp4;
  const Catalog motors = generated("motors", static_cast<int>(st.range(0)), 1);
  const Catalog gearboxes = generated("gearboxes", static_cast<int>(st.range(1)), 2);
  const Catalog racks = generated("racks", static_cast<int>(st.range(2)), 3);
  DriveTrainSpec base;
  base.pinion = PinionRating{"", 0, 0, 0, RackRating{}};
  size_t passing = 0;
  for (auto _ : st) {
    // the top 5, as gantry size lists them
    const std::vector<DriveCandidate> c = search_drive_trains(fp4.model, 0, base, motors, gearboxes, &racks,
                                                              fp4.envelope, fp4.plan, fp4.history, 5, prune);
    passing = c.size();
    benchmark::DoNotOptimize(passing);
  }
  st.counters["combinations"] = static_cast<double>(st.range(0) * st.range(1) * st.range(2));
  st.counters["passing"] = static_cast<double>(passing);
}

void BM_DriveSearchPrunedFp4X(benchmark::State& st) { search(st, true); }
void BM_DriveSearchExhaustiveFp4X(benchmark::State& st) { search(st, false); }

// Catalogs with masses for the design search: the mass of a row grows with its rating (a 5 N*m
// motor weighs about 5 kg), spread by +-30 %, so that the lightest passing train is not simply the
// smallest one. Cam followers spread around what the FP 4's rollers carry.
CatalogSet design_catalogs(int motors, int gearboxes, int racks, int guides) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> e(-1.0, 1.0), noise(0.7, 1.3);
  const auto spread = [&](double mid) { return mid * std::pow(10.0, e(rng)); };
  CatalogSet set;
  // every motor with a brake of its rated torque: the FP 4's Z must hold its load
  std::string t =
      "id,rated_torque [N*m],peak_torque [N*m],max_speed [rpm],inertia [kg*cm^2],holding_torque [N*m],mass "
      "[kg],source\n";
  for (int i = 0; i < motors; ++i) {
    const double rated = spread(3);
    t += "M" + std::to_string(i) + "," + num(rated) + "," + num(3 * rated) + "," + num(2000 + 2000 * (i % 3)) + "," +
         num(rated * 1.2) + "," + num(rated) + "," + num(rated * noise(rng)) + ",generated\n";
  }
  set.catalogs["motors"] = read_catalog(t, "motors.csv", "motors");
  t = "id,ratio,efficiency,accel_torque [N*m],stop_torque [N*m],input_speed_max [rpm],inertia [kg*cm^2],mass "
      "[kg],source\n";
  const double ratios[] = {3, 4, 5, 7, 8, 10};
  for (int i = 0; i < gearboxes; ++i) {
    const double t2b = spread(60);
    t += "G" + std::to_string(i) + "," + num(ratios[i % 6]) + ",0.95," + num(t2b) + "," + num(2.5 * t2b) + ",6000," +
         num(t2b / 50) + "," + num(0.05 * t2b * noise(rng)) + ",generated\n";
  }
  set.catalogs["gearboxes"] = read_catalog(t, "gearboxes.csv", "gearboxes");
  t = "id,module [mm],teeth,helix_angle [deg],force_table [N],mass [kg],source\n";
  for (int i = 0; i < racks; ++i) {
    const double force = spread(4000);
    t += "R" + std::to_string(i) + "," + num(2 + i % 3) + "," + num(18 + i % 10) + ",19.5283," + num(force) + "," +
         num(force / 4000 * noise(rng)) + ",generated\n";
  }
  set.catalogs["racks"] = read_catalog(t, "racks.csv", "racks");
  t = "id,outer_diameter [mm],C [kN],C0 [kN],fr_max [kN],track_capacity [kN],mass [kg],source\n";
  for (int i = 0; i < guides; ++i) {
    const double c0 = spread(20);
    t += "CF" + std::to_string(i) + "," + num(20 + 2 * c0) + "," + num(0.6 * c0) + "," + num(c0) + "," + num(c0) + "," +
         num(c0 / 4) + "," + num(0.02 * c0 * noise(rng)) + ",generated\n";
  }
  set.catalogs["cam_followers"] = read_catalog(t, "cam_followers.csv", "cam_followers");
  // the FP 4's encoders and servo drives, as shipped
  const CatalogSet shipped = shipped_catalogs();
  for (const auto& [name, c] : shipped.catalogs)
    if (name == "encoders" || name == "servo_drives") set.catalogs[name] = c;
  return set;
}

// gantry design's search (design 1: every axis' lightest passing guide and drive train from the
// outside in, the parts' masses fed back until nothing changes), on the FP 4 over catalogs of
// motors x gearboxes x pinions x cam followers (args), pruned or checking every combination.
void design(benchmark::State& st, bool prune) {
  static const Model fp4 = load_reference();
  const CatalogSet set = design_catalogs(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)),
                                         static_cast<int>(st.range(2)), static_cast<int>(st.range(3)));
  SizingRunOptions run;
  run.sizing.ranking = PartRanking::mass;
  run.sizing.prune = prune;
  int iterations = 0;
  bool pass = false;
  for (auto _ : st) {
    const SizedRobot r = size_robot(fp4, set, run);
    iterations = r.sizing.iterations, pass = r.sizing.pass;
    benchmark::DoNotOptimize(iterations);
  }
  st.counters["passes"] = iterations;
  st.counters["pass"] = pass ? 1 : 0;
  st.counters["combinations_per_axis"] = static_cast<double>(st.range(0) * st.range(1) * st.range(2));
}

void BM_DesignSearchPrunedFp4(benchmark::State& st) { design(st, true); }
void BM_DesignSearchExhaustiveFp4(benchmark::State& st) { design(st, false); }

BENCHMARK(BM_DesignSearchPrunedFp4)->Args({20, 10, 5, 20})->Args({100, 30, 20, 20})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DesignSearchExhaustiveFp4)->Args({20, 10, 5, 20})->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK(BM_DriveSearchPrunedFp4X)->Args({20, 10, 5})->Args({100, 30, 20})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DriveSearchExhaustiveFp4X)->Args({20, 10, 5})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
