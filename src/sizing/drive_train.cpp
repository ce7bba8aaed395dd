#include "gantry/sizing/drive_train.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "gantry/core/error.hpp"

namespace gantry {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

void require_transmission(const Transmission& t) {
  GANTRY_THROW_UNLESS(std::isfinite(t.travel_per_motor_rev) && t.travel_per_motor_rev > 0,
                      "the travel per motor revolution must be > 0");
  GANTRY_THROW_UNLESS(t.efficiency > 0 && t.efficiency <= 1 && t.back_efficiency >= 0 && t.back_efficiency <= 1,
                      "the efficiency must be in (0, 1], the back efficiency in [0, 1]");
  GANTRY_THROW_UNLESS(std::isfinite(t.inertia_at_motor) && t.inertia_at_motor >= 0,
                      "the transmission's inertia must be >= 0");
}

}  // namespace

double pinion_pitch_diameter(double normal_module, int teeth, double helix_angle) {
  GANTRY_THROW_UNLESS(normal_module > 0 && teeth > 0 && std::abs(helix_angle) < std::numbers::pi / 2,
                      "a pinion needs a module > 0, teeth > 0 and a helix angle below 90 deg");
  return normal_module * teeth / std::cos(helix_angle);
}

double motor_torque_for_load(double load, double velocity, const Transmission& t) {
  require_transmission(t);
  const double ideal = load * t.travel_per_motor_rev / kTwoPi;
  const bool driving = load * velocity >= 0;
  return driving ? ideal / t.efficiency : ideal * (t.back_efficiency > 0 ? t.back_efficiency : t.efficiency);
}

double motor_speed(double axis_speed, const Transmission& t) {
  require_transmission(t);
  return kTwoPi * axis_speed / t.travel_per_motor_rev;
}

double motor_torque(double load_torque, double rotor_inertia, double alpha_motor, const Transmission& t) {
  require_transmission(t);
  GANTRY_THROW_UNLESS(rotor_inertia >= 0, "the rotor inertia must be >= 0");
  return load_torque + (rotor_inertia + t.inertia_at_motor) * alpha_motor;
}

double rms_torque(const std::vector<double>& torques, const std::vector<double>& durations) {
  GANTRY_THROW_UNLESS(torques.size() == durations.size() && !torques.empty(), "one duration per torque is needed");
  double sum = 0, total = 0;
  for (size_t i = 0; i < torques.size(); ++i) {
    GANTRY_THROW_UNLESS(durations[i] >= 0, "durations must be >= 0");
    sum += torques[i] * torques[i] * durations[i];
    total += durations[i];
  }
  GANTRY_THROW_UNLESS(total > 0, "the durations must add up to more than zero");
  return std::sqrt(sum / total);
}

double reflected_inertia(double mass_or_inertia, const Transmission& t) {
  require_transmission(t);
  const double r = t.travel_per_motor_rev / kTwoPi;
  return mass_or_inertia * r * r;
}

double resolution_at_axis(long counts_per_rev, const Transmission& t) {
  require_transmission(t);
  GANTRY_THROW_UNLESS(counts_per_rev > 0, "an encoder needs counts per revolution > 0");
  return t.travel_per_motor_rev / static_cast<double>(counts_per_rev);
}

double permissible_rack_force(const RackRating& r) {
  GANTRY_THROW_UNLESS(
      r.table_force > 0 && r.application_factor > 0 && r.safety > 0 && r.life_factor > 0 && r.load_distribution > 0,
      "a rack rating needs a table force and factors > 0");
  return r.table_force / (r.application_factor * r.safety * r.life_factor * r.load_distribution);
}

double pinion_torque(double force, double pitch_diameter) {
  GANTRY_THROW_UNLESS(pitch_diameter > 0, "the pitch diameter must be > 0");
  return force * pitch_diameter / 2;
}

double brake_stopping_distance(double axis_speed, double brake_torque, double load_torque, double inertia_at_motor,
                               const Transmission& t) {
  GANTRY_THROW_UNLESS(inertia_at_motor > 0, "the inertia at the motor must be > 0");
  const double net = brake_torque - std::abs(load_torque);
  if (!(net > 0)) return std::numeric_limits<double>::infinity();
  const double a = net / inertia_at_motor * t.travel_per_motor_rev / (2 * std::numbers::pi);
  return axis_speed * axis_speed / (2 * a);
}

double motor_current(double torque, double torque_constant) {
  GANTRY_THROW_UNLESS(torque_constant > 0, "the torque constant must be > 0");
  return torque / torque_constant;
}

}  // namespace gantry
