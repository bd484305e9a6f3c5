// rod_loop.cpp — see rod_loop.hpp.
#include "reference/rod_loop.hpp"

#include <array>

#include <boost/numeric/odeint.hpp>

namespace attsim::host::reference {

Real steady_loop_area(const ReferenceRod<Real>& rod, Real H0, int cycles, Real tolerance) {
  namespace odeint = boost::numeric::odeint;
  using S = std::array<Real, 2>;  // (B / B_s, ∫ B dH)
  using LoopStepper = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<S, Real, S, Real>>;
  const Real two_pi = Real(6.28318530717958647692528676655900577L);
  const auto sys = [&](const S& x, S& dx, Real t) {
    const Real H = H0 * std::sin(two_pi * t), H_dot = two_pi * H0 * std::cos(two_pi * t);
    const Real B = x[0] * rod.Bs;
    dx[0] = rod.flux_rate(B, H, H_dot) / rod.Bs;
    dx[1] = B * H_dot;
  };
  LoopStepper stepper{LoopStepper::error_checker_type(tolerance, tolerance)};
  S x{rod.limb(0, true) / rod.Bs, 0};
  Real area_start = 0;
  for (int q = 0; q < 4 * cycles; ++q) {
    if (q == 4 * (cycles - 1)) area_start = x[1];
    odeint::integrate_adaptive(stepper, sys, x, Real(q) / 4, Real(q + 1) / 4, Real(1e-4L));
  }
  return area_start - x[1];  // ∮ H dB = −∮ B dH: positive, the loop run anticlockwise
}

}  // namespace attsim::host::reference
