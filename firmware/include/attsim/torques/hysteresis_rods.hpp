// attsim/torques/hysteresis_rods.hpp — soft-magnetic hysteresis rods, their flux densities integrated
// with the attitude (docs/model.md, hysteresis rods).
//
// Per rod: unit axis ê (body), volume V, coercivity H_c, remanence B_r, saturation B_s. With μ0 the
// vacuum permeability, H = ê·B_B/μ0 [A/m], Ḣ = ê·(dB_B/dt)/μ0 and p = tan(π B_r/(2 B_s))/H_c [m/A]:
//   limbs       B = (2 B_s/π) atan(p (H − H_c))  ascending (Ḣ > 0),  atan(p (H + H_c))  descending
//   state       dB/dt = (2 p B_s/π) cos²(π B/(2 B_s)) ((H − H_opp)/(2 H_c))² Ḣ,
//               H_opp = tan(π B/(2 B_s))/p − sgn(Ḣ) H_c    (the H of the opposite limb at this B)
//   moment      m = (B V/μ0) ê [A m^2],  torque m × B_B [N m]
// (Flatley & Henretty 1995; Gerhardt & Palo, SSC 2010, eqs. 20–21.) The bracket is 0 on the opposite
// limb (just after a reversal of Ḣ) and 1 on the active one, which gives the minor loops.
// Evaluation: with u = π B/(2 B_s) in (−π/2, π/2), cos²u (H − H_opp)² = (H_rev cos u − sin u/p)² with
// H_rev = H + sgn(Ḣ) H_c, so
//   dB/dt = (2 p B_s/π)/(4 H_c²) · (H_rev cos u − sin u/p)² · Ḣ,
// with sin u and cos u from polynomials in u² (math/quarter_wave.hpp): no division and no library call per
// stage; a stage that overshoots B_s is evaluated at ±B_s (bounded rate and moment). Near |B| = B_s the
// term sin u/p dominates, so the absolute error of cos u there costs no accuracy. The
// ODE is stiff near a limb (attraction rate ≈ |Ḣ|/H_c): the step must keep |ΔH| per step well below
// H_c (max_step_ratio()).
// B stays strictly inside (−B_s, B_s): after each step constrain() holds it at ±(1 − 4ε) B_s and says so.
// Rods with the same axis, loop and initial flux density (a redundant pair along one axis) follow one
// B(t): the state equation is evaluated once per such group, the moment with the group's total volume.
#pragma once

#include <cmath>
#include <cstdint>

#include "attsim/core/constants.hpp"
#include "attsim/core/finite.hpp"
#include "attsim/core/inline.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"
#include "attsim/math/quarter_wave.hpp"

namespace attsim {

/// One rod's parameters.
template <typename T> struct HysteresisRod {
  Vec3<T> axis_B = Vec3<T>(T(1), T(0), T(0));  //!< [-] rod axis, body axes (any non-zero length)
  T volume = T(0);                             //!< [m^3] V > 0
  T coercivity = T(0);                         //!< [A/m] H_c > 0
  T remanence = T(0);                          //!< [T] B_r, 0 < B_r < B_s
  T saturation = T(0);                         //!< [T] B_s > 0
  bool has_initial_flux_density = false;       //!< use initial_flux_density; else the limb at init
  T initial_flux_density = T(0);               //!< [T] B(0), |B(0)| < B_s (when given)

  /// Shape factor p = tan(π B_r/(2 B_s))/H_c [m/A] (valid parameters).
  T shape() const noexcept { return std::tan(Constants<T>::pi * remanence / (T(2) * saturation)) / coercivity; }

  /// B [T] on the ascending (Ḣ > 0) or descending limb at H [A/m] (valid parameters).
  T limb(T H, bool ascending) const noexcept {
    const T shifted = ascending ? H - coercivity : H + coercivity;
    return T(2) * saturation / Constants<T>::pi * std::atan(shape() * shifted);
  }

  /// First problem with these parameters (Status::ok when there is none).
  Status validate() const noexcept {
    if (!all_finite(axis_B) || !is_finite(volume) || !is_finite(coercivity) || !is_finite(remanence) ||
        !is_finite(saturation) || !is_finite(initial_flux_density))
      return Status::non_finite_parameter;
    const T n = axis_B.norm();
    if (!(n > T(0)) || !is_finite(n)) return Status::zero_rod_axis;
    if (!(volume > T(0))) return Status::non_positive_rod_volume;
    if (!(coercivity > T(0))) return Status::non_positive_rod_coercivity;
    if (!(saturation > T(0))) return Status::non_positive_rod_saturation;
    if (!(remanence > T(0)) || !(remanence < saturation)) return Status::invalid_rod_remanence;
    if (has_initial_flux_density && !(std::fabs(initial_flux_density) < saturation))
      return Status::rod_flux_density_out_of_range;
    // p and the coefficients of the state equation must be finite numbers in this scalar.
    const T p = shape();
    const T gain = T(2) * p * saturation / Constants<T>::pi / (T(4) * coercivity * coercivity);
    if (!is_finite(p) || !(p > T(0)) || !is_finite(T(1) / p) || !is_finite(gain) ||
        !is_finite(volume / Constants<T>::vacuum_permeability))
      return Status::non_finite_parameter;
    return Status::ok;
  }
};

/// What one rod's state equation and torque use at every stage, derived once from its parameters.
template <typename T> struct HysteresisRodCoefficients {
  Vec3<T> h_B = Vec3<T>::Zero();  //!< [A/(m T)] ê/μ0: H = h_B · B_B
  T volume = T(0);                //!< [m^3] V of the rods evaluated here (HysteresisRods::group_of): m = B V h_B
  T coercivity = T(0);            //!< [A/m] H_c
  T inv_shape = T(0);             //!< [A/m] 1/p
  T gain = T(0);                  //!< [T m^3/A^3] (2 p B_s/π)/(4 H_c²)
  T angle_scale = T(0);           //!< [1/T] π/(2 B_s): u = angle_scale B
  T saturation = T(0);            //!< [T] B_s
  T hold = T(0);                  //!< [T] (1 − 4ε) B_s, the largest |B| kept after a step

  static HysteresisRodCoefficients from(const HysteresisRod<T>& r) noexcept {
    HysteresisRodCoefficients k;
    const T p = r.shape();
    k.h_B = r.axis_B / (r.axis_B.norm() * Constants<T>::vacuum_permeability);
    k.volume = r.volume;
    k.coercivity = r.coercivity;
    k.inv_shape = T(1) / p;
    k.gain = T(2) * p * r.saturation / Constants<T>::pi / (T(4) * r.coercivity * r.coercivity);
    k.angle_scale = Constants<T>::pi / (T(2) * r.saturation);
    k.saturation = r.saturation;
    k.hold = (T(1) - T(4) * Eigen::NumTraits<T>::epsilon()) * r.saturation;
    return k;
  }

  /// B held in [−B_s, B_s] [T]: what a stage of a step too coarse for the rod, which can overshoot B_s,
  /// evaluates (the rate and the moment then stay bounded, and the step's result finite for constrain()).
  ATTSIM_ALWAYS_INLINE T stage_flux_density(T B) const noexcept {
    if (!(std::fabs(B) > saturation)) return B;  // also a NaN, which the step then rejects
    return B > T(0) ? saturation : -saturation;
  }

  /// dB/dt [T/s] at flux density B [T] (|B| <= B_s), field H [A/m] and its rate Ḣ [A/(m s)] (the state
  /// equation).
  ATTSIM_ALWAYS_INLINE T flux_rate(T B, T H, T H_dot) const noexcept {
    T sin_u, cos_u;
    sin_cos_quarter_wave(angle_scale * B, sin_u, cos_u);
    const T H_rev = H_dot >= T(0) ? H + coercivity : H - coercivity;
    const T q = H_rev * cos_u - sin_u * inv_shape;
    return gain * (q * q) * H_dot;
  }
};

/// [-] the rod capacity of a set that names none: the C API's (ATTSIM_ROD_CAPACITY in attsim/attsim.h,
/// held equal to this by firmware/src/c_api_passive.cpp).
inline constexpr int default_rod_capacity = 8;

/// Up to Capacity rods; their flux densities B_i [T] are the model's state (one variable per rod of the
/// capacity, so the state's size is known at compile time; rods past `count` stay at zero).
template <typename T, int Capacity = default_rod_capacity> struct HysteresisRods {
  static_assert(Capacity > 0 && Capacity <= 32, "1 to 32 rods");
  bool enabled = false;              //!< include the rods
  int count = 0;                     //!< [-] rods in use, 0..Capacity
  HysteresisRod<T> rods[static_cast<std::size_t>(Capacity)];  //!< their parameters, rods[0..count)

  static constexpr int capacity = Capacity;        //!< most rods a set can hold
  static constexpr int state_size = Capacity;      //!< B_i [T], one per rod of the capacity
  static constexpr bool magnetic = true;           //!< reads the field and its rate
  static constexpr bool needs_rates = true;        //!< Ḣ = h_B · dB_B/dt
  static constexpr bool conservative = false;      //!< dissipates ∮ H dB per cycle

  /// Derived per-rod coefficients (prepare() fills them from rods; Simulator::init calls it).
  HysteresisRodCoefficients<T> coefficients[static_cast<std::size_t>(Capacity)] = {};

  /// Rods with the same unit axis, the same loop and the same initial flux density follow the same B(t)
  /// (their state equations and initial values are the same), whatever their volumes. Such a group is
  /// evaluated once, at its first rod, whose coefficients carry the group's total volume; the group's
  /// other rods carry none and take that rod's rate, so their states stay equal to its state.
  std::uint8_t group_of[static_cast<std::size_t>(Capacity)] = {};  //!< [-] first rod of each rod's group

  /// Fills the coefficients and the groups from valid rods (validate() first).
  void prepare() noexcept {
    for (int i = 0; i < Capacity; ++i) {
      coefficients[i] = i < count ? HysteresisRodCoefficients<T>::from(rods[i]) : HysteresisRodCoefficients<T>{};
      group_of[i] = static_cast<std::uint8_t>(i);
    }
    for (int i = 1; i < count; ++i) {
      int first = 0;
      while (first < i && !(group_of[first] == first && same_flux_density(first, i))) ++first;
      if (first == i) continue;
      group_of[i] = static_cast<std::uint8_t>(first);
      coefficients[first].volume += coefficients[i].volume;
      coefficients[i].volume = T(0);
    }
  }

  /// True when rods i and j (prepared) follow the same B(t): the same h_B, loop and initial flux density.
  bool same_flux_density(int i, int j) const noexcept {
    const HysteresisRod<T>& a = rods[i];
    const HysteresisRod<T>& b = rods[j];
    const bool same_start = a.has_initial_flux_density == b.has_initial_flux_density &&
                            (!a.has_initial_flux_density || a.initial_flux_density == b.initial_flux_density);
    return same_start && coefficients[i].h_B == coefficients[j].h_B && a.coercivity == b.coercivity &&
           a.remanence == b.remanence && a.saturation == b.saturation;
  }

  /// (Σ m_i) × B_B [N m] with m_i = (B_i V_i/μ0) ê_i, and dB_i/dt into dB [T/s] (zero past count).
  /// Always inlined into the right-hand side, so that the context stays in registers.
  ATTSIM_ALWAYS_INLINE Vec3<T> torque(const RateContext<T>& c, const T* B, T* dB) const noexcept {
    // Read once: the stores into dB could otherwise alias them.
    const T b0 = c.B_B(0), b1 = c.B_B(1), b2 = c.B_B(2);
    const T d0 = c.dB_B_dt(0), d1 = c.dB_B_dt(1), d2 = c.dB_B_dt(2);
    const int n = count;
    // A fixed-size clear (unrolled stores, no library call); the rods in use overwrite theirs.
    Eigen::Map<Eigen::Matrix<T, Capacity, 1, Eigen::DontAlign>>(dB).setZero();
    T m0 = T(0), m1 = T(0), m2 = T(0);  // [A m^2] total moment of the rods
    for (int i = 0; i < n; ++i) {
      const HysteresisRodCoefficients<T>& k = coefficients[i];
      if (k.volume == T(0)) {  // not the first of its group (a rod's own volume is positive)
        dB[i] = dB[group_of[i]];
        continue;
      }
      const T hx = k.h_B(0), hy = k.h_B(1), hz = k.h_B(2);
      const T Bi = k.stage_flux_density(B[i]);
      const T H = hx * b0 + hy * b1 + hz * b2;
      const T H_dot = hx * d0 + hy * d1 + hz * d2;
      const T s = Bi * k.volume;  // the group's moment is s h_B
      m0 += s * hx;
      m1 += s * hy;
      m2 += s * hz;
      dB[i] = k.flux_rate(Bi, H, H_dot);
    }
    return Vec3<T>(m1 * b2 - m2 * b1, m2 * b0 - m0 * b2, m0 * b1 - m1 * b0);
  }

  /// B_i(0): the given initial flux density, else the limb of the initial sign of Ḣ at the initial H
  /// (ascending when Ḣ >= 0).
  void initial_state(const RateContext<T>& c, T* B) const noexcept {
    for (int i = 0; i < Capacity; ++i) B[i] = T(0);
    for (int i = 0; i < count; ++i) {
      const HysteresisRod<T>& r = rods[i];
      if (r.has_initial_flux_density) {
        B[i] = r.initial_flux_density;
      } else {
        const T H = coefficients[i].h_B.dot(c.B_B);
        const T H_dot = coefficients[i].h_B.dot(c.dB_B_dt);
        B[i] = r.limb(H, H_dot >= T(0));
      }
      if (B[i] > coefficients[i].hold) B[i] = coefficients[i].hold;
      if (B[i] < -coefficients[i].hold) B[i] = -coefficients[i].hold;
    }
  }

  /// Holds every |B_i| at or below (1 − 4ε) B_s; bit i set when rod i was held.
  std::uint32_t constrain(T* B) const noexcept {
    std::uint32_t held = 0;
    for (int i = 0; i < count; ++i) {
      const T hold = coefficients[i].hold;
      if (std::fabs(B[i]) > hold) {
        B[i] = B[i] > T(0) ? hold : -hold;
        held |= 1u << i;
      }
    }
    return held;
  }

  /// Largest |ΔH|/H_c a step dt [s] makes at context c (rates filled): keep it well below 1.
  T max_step_ratio(const RateContext<T>& c, T dt) const noexcept {
    T worst = T(0);
    for (int i = 0; i < count; ++i) {
      const T r = std::fabs(coefficients[i].h_B.dot(c.dB_B_dt)) * dt / coefficients[i].coercivity;
      worst = r > worst ? r : worst;
    }
    return worst;
  }

  /// too_many_rods, the first rod's problem (HysteresisRod::validate), non_finite_parameter when the rods'
  /// total volume overflows the moment coefficient, or ok.
  Status validate() const noexcept {
    detail::link_passive_status_names();  // this program reports the rods' statuses by name
    if (count < 0 || count > Capacity) return Status::too_many_rods;
    T total_volume = T(0);  // [m^3] what a group of all the rods would carry into its moment
    for (int i = 0; i < count; ++i) {
      const Status s = rods[i].validate();
      if (s != Status::ok) return s;
      total_volume += rods[i].volume;
    }
    if (!is_finite(total_volume / Constants<T>::vacuum_permeability)) return Status::non_finite_parameter;
    return Status::ok;
  }
};

}  // namespace attsim
