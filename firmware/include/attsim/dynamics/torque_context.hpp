// attsim/dynamics/torque_context.hpp — what a torque model may read at one evaluation (one RK stage).
//
// Built once per evaluation from the stage state and time, then shared by every torque, so the DCM,
// the orbital unit vectors and the field are computed once however many torques are on.
#pragma once

#include "attsim/core/types.hpp"

namespace attsim {

template <typename T> struct TorqueContext {
  Mat3<T> C_OB;       //!< [-] direction cosines, v_O = C_OB v_B (rows are X̂_B, Ŷ_B, Ẑ_B)
  Vec3<T> X_B;        //!< [-] orbital X (along velocity) in body axes: (a11, a12, a13)
  Vec3<T> Y_B;        //!< [-] orbital Y (orbit normal) in body axes: (a21, a22, a23)
  Vec3<T> Z_B;        //!< [-] orbital Z (radial, outward) in body axes: (a31, a32, a33)
  Vec3<T> B_B;        //!< [T] geomagnetic field in body axes
  Vec3<T> inertia;    //!< [kg m^2] principal moments (A, B, C)
  T omega0;           //!< [rad/s] orbital rate
  T t;                //!< [s] time of this evaluation
};

}  // namespace attsim
