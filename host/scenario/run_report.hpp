// run_report.hpp — the firmware simulator at one report, in double: what the verbs and campaigns read.
//
// A run (cli/firmware_run.hpp, campaign/run.hpp) hands its observers a RunReport rather than the
// simulator, so that the four simulators of a scenario (scenario_simulator.hpp) in float and double are
// compiled in the runners only. Every figure is the simulator's own, computed in its scalar T and then
// converted to double (exactly: double holds every float): the CSV rows, settle angles and comparisons
// are those of the simulator itself. C_OB is row-major (row i = orbital axis i in body components,
// v_O = C_OB v_B).
#pragma once

#include <array>
#include <cstdint>
#include <type_traits>

#include "attsim/field/dipole_field.hpp"
#include "attsim/sim/model_sets.hpp"
#include "scenario/scenario.hpp"

namespace attsim::host {

/// The simulator's state at a report.
struct RunReport {
  int digits = 17;                              //!< round-trip digits of the run's scalar (9 float, 17 double)
  std::uint64_t ticks = 0;                      //!< [-] steps since init
  double t_s = 0;                               //!< [s] the simulator's time t0 + ticks·dt
  std::array<double, 4> q_OB{};                 //!< attitude quaternion (w, x, y, z), read out normalised
  std::array<double, 3> angles_rad{};           //!< [rad] (α, β, γ)
  std::array<double, 3> omega_BN_B{};           //!< [rad/s] inertial rate, body axes
  double rate_BO_rad_s = 0;                     //!< [rad/s] |omega_BO_B|, computed in T
  std::array<std::array<double, 3>, 3> C_OB{};  //!< attitude matrix
  std::array<double, 3> B_B{};                  //!< [T] the field policy's field at t, body axes (C_OBᵀ B_O)
  bool energy_defined = false;                  //!< the Jacobi integral E is defined (Simulator::energy)
  double energy_J = 0;                          //!< [J] E, when defined
  bool csv_energy_defined = false;              //!< the trajectory CSV's energy column is filled
  double csv_energy_J = 0;                      //!< [J] what it holds: E, or the conservative models' part with rods
  int rods = 0;                                 //!< hysteresis rods in the model (0 without)
  std::array<double, kMaxRods> rod_B_T{};       //!< [T] each rod's flux density
};

/// The report of simulator sim (any of scenario_simulator.hpp's, or any Simulator<T, Models, Field>).
template <typename Sim> RunReport report_of(const Sim& sim) {
  using T = typename Sim::ModelSetType::Scalar;
  RunReport r;
  r.digits = sizeof(T) == sizeof(float) ? 9 : 17;
  r.ticks = sim.ticks();
  r.t_s = double(sim.time());
  const Vec4<T> q = sim.q_OB();
  const Vec3<T> a = sim.angles();
  const Vec3<T> w = sim.omega_BN_B();
  for (int i = 0; i < 4; ++i) r.q_OB[std::size_t(i)] = double(q(i));
  for (int i = 0; i < 3; ++i) {
    r.angles_rad[std::size_t(i)] = double(a(i));
    r.omega_BN_B[std::size_t(i)] = double(w(i));
  }
  r.rate_BO_rad_s = double(sim.omega_BO_B().norm());
  const auto& sys = sim.dynamics();
  const Mat3<T> C = sim.C_OB();
  const Vec3<T> B_O = sys.field.orbital(sys.arg_latitude0 + sys.omega0 * sim.time(), sim.time());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.C_OB[std::size_t(i)][std::size_t(j)] = double(C(i, j));
  for (std::size_t j = 0; j < 3; ++j)
    r.B_B[j] = r.C_OB[0][j] * double(B_O(0)) + r.C_OB[1][j] * double(B_O(1)) + r.C_OB[2][j] * double(B_O(2));
  T e = T(0);
  r.energy_defined = sim.energy(e) == Status::ok;
  r.energy_J = r.energy_defined ? double(e) : 0.0;
  // In the IGRF field (a policy other than the dipole) E is not defined and the CSV column stays empty.
  constexpr bool dipole = std::is_same_v<typename Sim::FieldType, DipoleField<T>>;
  if constexpr (Sim::model_state_size > 0) {
    T c = T(0);
    r.csv_energy_defined = dipole && sim.conservative_energy(c) == Status::ok;
    r.csv_energy_J = r.csv_energy_defined ? double(c) : 0.0;
    using Rods = HysteresisRods<T, kMaxRods>;
    const T* B = sim.template state_of<Rods>();
    r.rods = sim.models().template get<Rods>().count;
    for (int i = 0; i < r.rods; ++i) r.rod_B_T[std::size_t(i)] = double(B[i]);
  } else {
    r.csv_energy_defined = dipole && r.energy_defined;
    r.csv_energy_J = r.energy_J;
  }
  return r;
}

}  // namespace attsim::host
