// attsim/dynamics/torque_context.hpp — what a model may read at one evaluation (one RK stage).
//
// Built once per evaluation from the stage state and time, then shared by every model of the set, so the
// DCM, the orbital unit vectors, the field and the rates are computed once however many models are on.
// A set with a model that declares `needs_rates` (dynamics/model.hpp) passes a RateContext instead, which
// adds the stage's rates and the field's rate; they are formed when such a model is on and zero otherwise.
// A set without one passes the plain TorqueContext (no fields, no cost).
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

/// The context with the rates, for models that declare needs_rates (it converts to TorqueContext).
template <typename T> struct RateContext : TorqueContext<T> {
  Vec3<T> omega_BN_B;  //!< [rad/s] absolute rate of the stage, body axes
  Vec3<T> omega_BO_B;  //!< [rad/s] rate relative to the orbital frame, body axes
  Vec3<T> dB_B_dt;     //!< [T/s] rate of the body components of the field: C_OBᵀ (dB_O/dt) − omega_BO_B × B_B
};

}  // namespace attsim
