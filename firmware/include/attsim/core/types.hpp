// attsim/core/types.hpp — the fixed-size linear-algebra types every firmware header uses.
//
// Conventions: column vectors; matrices act on the left (v_O = C_OB * v_B); SI units.
// All types are fixed-size and unaligned (Eigen::DontAlign) so that a simulator can live in any
// caller-provided storage (a C struct, a static buffer) without alignment requirements, and so that
// no Eigen operation ever needs the heap.
#pragma once

#include "attsim/core/assert.hpp"
#include "attsim/core/fp_model.hpp"  // refuses -ffast-math and -ffinite-math-only

// Eigen's checks go to the assertion hook (core/assert.hpp) when one is defined and Eigen checks at all.
#if defined(ATTSIM_ASSERT_HOOK) && !defined(eigen_assert) && !defined(NDEBUG) && !defined(EIGEN_NO_DEBUG)
#define eigen_assert(x) ATTSIM_ASSERT(x)
#endif
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace attsim {

template <typename T> using Vec3 = Eigen::Matrix<T, 3, 1, Eigen::DontAlign>;     //!< 3-vector
template <typename T> using Vec4 = Eigen::Matrix<T, 4, 1, Eigen::DontAlign>;     //!< 4-vector (quaternion storage)
template <typename T> using Mat3 = Eigen::Matrix<T, 3, 3, Eigen::DontAlign>;     //!< 3x3 matrix, column-major

/// Integrated state vector: q_OB (w, x, y, z) in entries 0..3, omega_BN_B [rad/s] in entries 4..6.
template <typename T> using StateVector = Eigen::Matrix<T, 7, 1, Eigen::DontAlign>;

}  // namespace attsim
