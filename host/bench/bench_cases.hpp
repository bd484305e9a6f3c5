// bench_cases.hpp — the satellites every benchmark, count and table of host/bench runs.
//
// All cases start from the built-in default satellite (host/src/default_satellite.hpp: 3U CubeSat,
// 500 km, equatorial, magnet + shell + gravity gradient + drag, dt = 0.1 s) and differ only in which
// torques are on and in the inclination. Names are those of out/bench.json ("double_all", ...).
#pragma once

#include "attsim/core/constants.hpp"
#include "attsim/sim/simulator_params.hpp"
#include "default_satellite.hpp"

namespace attsim::host::bench {

/// Which torques are on (and on which orbit) in a benchmark case.
enum class TorqueMix {
  none,          //!< torque-free: kinematics and Euler's equations only
  gg,            //!< gravity gradient alone
  magnet,        //!< permanent dipole alone
  shell,         //!< induced magnetization alone
  aero,          //!< drag alone
  all,           //!< all four, equatorial orbit (the default satellite)
  all_inclined,  //!< all four on a 51.6° orbit: the field rotates in O, so every stage needs sin u, cos u
};

/// Short name of a mix, as used in benchmark and JSON keys.
constexpr const char* mix_name(TorqueMix mix) noexcept {
  switch (mix) {
    case TorqueMix::none: return "none";
    case TorqueMix::gg: return "gg";
    case TorqueMix::magnet: return "magnet";
    case TorqueMix::shell: return "shell";
    case TorqueMix::aero: return "aero";
    case TorqueMix::all: return "all";
    case TorqueMix::all_inclined: return "all_inclined";
  }
  return "?";
}

/// Inclination of the inclined case [deg] (the ISS's).
inline constexpr double inclined_case_deg = 51.6;

/// The default satellite with the torques of `mix` [SI units, scalar T].
template <typename T> SimulatorParams<T> bench_params(TorqueMix mix) {
  SimulatorParams<T> p = default_satellite<T>();
  const bool all = mix == TorqueMix::all || mix == TorqueMix::all_inclined;
  p.gravity_gradient.enabled = all || mix == TorqueMix::gg;
  p.magnet.enabled = all || mix == TorqueMix::magnet;
  p.shell.enabled = all || mix == TorqueMix::shell;
  p.aero.enabled = all || mix == TorqueMix::aero;
  if (mix == TorqueMix::all_inclined) {
    p.orbit.inclination = T(inclined_case_deg) * Constants<T>::pi / T(180);
  }
  return p;
}

}  // namespace attsim::host::bench
