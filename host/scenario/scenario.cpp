// scenario.cpp — run-length helpers and the built-in default scenario.
#include "scenario/scenario.hpp"

#include <cmath>

#include "default_satellite.hpp"

namespace attsim::host {

const char* scalar_name(Scalar s) noexcept { return s == Scalar::float32 ? "float" : "double"; }

const char* field_model_name(FieldModel m) noexcept { return m == FieldModel::igrf ? "igrf" : "dipole"; }

std::uint64_t total_steps(const Scenario& s) noexcept {
  return static_cast<std::uint64_t>(std::llround(s.run.duration / s.params.dt));
}

std::uint64_t steps_per_output(const Scenario& s) noexcept {
  return static_cast<std::uint64_t>(std::llround(s.run.output_every / s.params.dt));
}

Scenario default_scenario() {
  using D = DefaultSatellite;
  Scenario s;
  s.params = default_satellite<double>();
  s.run.duration = D::duration;
  s.run.output_every = D::output_every;
  s.run.scalar = Scalar::float64;
  s.form.orbit_by_altitude = true;
  s.form.orbit_value = D::altitude;
  s.form.inclination_deg = D::inclination_deg;
  s.form.arg_latitude_deg = D::arg_latitude_deg;
  s.form.attitude = AttitudeForm::angles_deg;
  s.form.angles_deg = {D::angles_deg[0], D::angles_deg[1], D::angles_deg[2]};
  s.form.rate = RateForm::relative;
  s.form.rate_value = {D::rate_rel[0], D::rate_rel[1], D::rate_rel[2]};
  s.form.shell = ShellForm::k_axis;
  s.form.shell_k = D::shell_k;
  s.form.shell_axis = {D::shell_axis[0], D::shell_axis[1], D::shell_axis[2]};
  s.source = "<default>";
  return s;
}

}  // namespace attsim::host
