// bench_cases.hpp — the satellites every benchmark, count and table of host/bench runs.
//
// All cases start from the built-in default satellite (host/src/default_satellite.hpp: 3U CubeSat,
// 500 km, equatorial, magnet + shell + gravity gradient + drag, dt = 0.1 s) and differ only in which
// torques are on and in the inclination. Names are those of out/bench.json ("double_all", ...).
#pragma once

#include "attsim/core/constants.hpp"
#include "attsim/sim/model_sets.hpp"
#include "attsim/sim/simulator.hpp"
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

/// The passive-magnetic cases (PassiveMagneticModels, rod capacity 8): all four standard torques plus
/// four hysteresis rods (two along body x, two along body y: two identical pairs, each evaluated once),
/// with or without eddy-current damping; and four rods on four different axes (each evaluated).
enum class PassiveMix {
  rods4,           //!< all four torques and four rods, equatorial orbit
  rods4_eddy,      //!< the same with eddy-current damping
  rods4_inclined,  //!< all four torques and four rods on the 51.6° orbit (the field rotates in O)
  rods4_distinct,  //!< all four torques and four rods on four axes, equatorial orbit
};

/// Every passive case, in the order the benches run and print them.
inline constexpr PassiveMix passive_mixes[] = {PassiveMix::rods4, PassiveMix::rods4_eddy, PassiveMix::rods4_inclined,
                                               PassiveMix::rods4_distinct};

constexpr const char* passive_mix_name(PassiveMix mix) noexcept {
  switch (mix) {
    case PassiveMix::rods4: return "rods4";
    case PassiveMix::rods4_eddy: return "rods4_eddy";
    case PassiveMix::rods4_inclined: return "rods4_inclined";
    case PassiveMix::rods4_distinct: return "rods4_distinct";
  }
  return "?";
}

/// Four rods of 1 mm diameter and 95 mm length (V = 7.46e-8 m³) with the first material of Gerhardt &
/// Palo 2016, Table 2 (H_c 1.59 A/m, B_r 0.35 T, B_s 0.73 T): two along body x, two along body y, or
/// (distinct) along x, y, z and (1, 1, 1); in a set of Capacity rods (at least 4).
template <typename T, int Capacity = 8> HysteresisRods<T, Capacity> bench_rods(PassiveMix mix) {
  static_assert(Capacity >= 4, "the bench flies four rods");
  HysteresisRods<T, Capacity> r;
  r.enabled = true;
  r.count = 4;
  for (int i = 0; i < 4; ++i) {
    HysteresisRod<T>& rod = r.rods[i];
    if (mix == PassiveMix::rods4_distinct) {
      rod.axis_B = i < 3 ? Vec3<T>(T(i == 0), T(i == 1), T(i == 2)) : Vec3<T>(T(1), T(1), T(1));
    } else {
      rod.axis_B = i < 2 ? Vec3<T>(T(1), T(0), T(0)) : Vec3<T>(T(0), T(1), T(0));
    }
    rod.volume = T(7.46e-8);
    rod.coercivity = T(1.59);
    rod.remanence = T(0.35);
    rod.saturation = T(0.73);
  }
  return r;
}

/// Eddy-current damping of the passive case with eddy currents: M = m I, m = 1e-3 S m^4.
template <typename T> EddyCurrentDamping<T> bench_eddy(PassiveMix mix) {
  EddyCurrentDamping<T> e;
  e.enabled = mix == PassiveMix::rods4_eddy;
  e.set_isotropic(T(1e-3));
  return e;
}

/// The standard parameters of a passive case (the default satellite, all four torques).
template <typename T> SimulatorParams<T> passive_params(PassiveMix mix) {
  return bench_params<T>(mix == PassiveMix::rods4_inclined ? TorqueMix::all_inclined : TorqueMix::all);
}

/// Initialises a passive-magnetic simulator (PassiveMagneticModels<T, Capacity>) with case `mix`.
template <typename T, int Capacity>
Status init_passive(Simulator<T, PassiveMagneticModels<T, Capacity>>& sim, PassiveMix mix) noexcept {
  return sim.init(passive_params<T>(mix), bench_rods<T, Capacity>(mix), bench_eddy<T>(mix));
}

}  // namespace attsim::host::bench
