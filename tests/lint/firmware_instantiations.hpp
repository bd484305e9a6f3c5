// firmware_instantiations.hpp — every firmware template instantiated in float and double, for lint.
//
// run-lint compiles (for clang-tidy and cppcheck) one generated translation unit that includes every
// header under firmware/include and then this file, so that each template body is analysed as the
// firmware's users compile it, not only the parts c_api.cpp happens to use.
#pragma once

#include "attsim/attsim.hpp"
#include "attsim/dynamics/jacobi_integral.hpp"
#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/simulator.hpp"

namespace attsim {

#define ATTSIM_LINT_INSTANTIATE(T)                                                                         \
  template class Simulator<T>;                                                                            \
  template class Simulator<T, PassiveMagneticModels<T>>;                                                  \
  template struct AttitudeDynamics<T, StandardModels<T>>;                                                 \
  template struct AttitudeDynamics<T, PassiveMagneticModels<T>>;                                          \
  template struct ModelSet<T, GravityGradient<T>, PermanentDipole<T>, InducedMagnetization<T>, AerodynamicDrag<T>>; \
  template struct HysteresisRod<T>;                                                                       \
  template struct HysteresisRodCoefficients<T>;                                                           \
  template struct HysteresisRods<T>;                                                                      \
  template struct EddyCurrentDamping<T>;                                                                  \
  template void sin_cos_quarter_wave<T>(T, T&, T&) noexcept;                                              \
  template Vec3<T> mat3_times<T>(const Mat3<T>&, const Vec3<T>&) noexcept;                                \
  template class Rk4<StateVector<T>>;                                                                     \
  template T unit_norm_deviation<T>(const T*, const T*) noexcept;                                         \
  template void compensated_unit_norm<T>(const T*, T*) noexcept;                                          \
  template class DipoleField<T>;                                                                          \
  template class IgrfField<T, 13>;                                                                        \
  template struct IgrfFieldParams<T>;                                                                     \
  template struct AttitudeDynamics<T, StandardModels<T>, IgrfField<T, 13>>;                               \
  template struct AttitudeDynamics<T, PassiveMagneticModels<T>, IgrfField<T, 13>>;                        \
  template T earth_rotation_angle<T>(long, T) noexcept;                                                   \
  template struct CircularOrbit<T>;                                                                       \
  template struct DipoleFieldParams<T>;                                                                   \
  template struct GravityGradient<T>;                                                                     \
  template struct PermanentDipole<T>;                                                                     \
  template struct InducedMagnetization<T>;                                                                \
  template struct AerodynamicDrag<T>;                                                                     \
  template struct TickClock<T>;                                                                           \
  template Vec4<T> quaternion_multiply<T>(const Vec4<T>&, const Vec4<T>&) noexcept;                       \
  template Vec4<T> quaternion_conjugate<T>(const Vec4<T>&) noexcept;                                      \
  template Mat3<T> dcm_from_quaternion<T>(const Vec4<T>&) noexcept;                                       \
  template Vec4<T> quaternion_from_dcm<T>(const Mat3<T>&) noexcept;                                       \
  template Mat3<T> dcm_from_angles<T>(const Vec3<T>&) noexcept;                                           \
  template Vec3<T> angles_from_dcm<T>(const Mat3<T>&) noexcept;                                           \
  template Status validate<T>(const SimulatorParams<T>&) noexcept;                                        \
  template Status make_shell<T>(T, const Vec3<T>&, InducedMagnetization<T>&) noexcept;                    \
  template bool jacobi_integral_defined<T, StandardModels<T>>(const AttitudeDynamics<T, StandardModels<T>>&) noexcept; \
  template T jacobi_integral<T, StandardModels<T>>(const AttitudeDynamics<T, StandardModels<T>>&,       \
                                                   const StateVector<T>&, T) noexcept;

ATTSIM_LINT_INSTANTIATE(float)
ATTSIM_LINT_INSTANTIATE(double)

#undef ATTSIM_LINT_INSTANTIATE

}  // namespace attsim
