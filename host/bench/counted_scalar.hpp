// counted_scalar.hpp — a double that counts the floating-point operations done with it.
//
// Instantiating the firmware with Counted instead of float/double counts exactly the arithmetic its
// templates do: every +, −, ×, ÷ (compound forms and negation included), sqrt, sin, cos, as executed,
// into the global tally `counted_ops`; a fused multiply-add counts as one multiplication and one
// addition. Comparisons, copies, fabs, floor and conversions from literals are free.
// For the flop count of docs/performance.md (attsim_bench_flops); host only.
//
// The firmware calls std::sqrt, std::sin, ... by their qualified names, so the overloads for Counted
// are also declared in namespace std. The standard reserves that namespace; this measuring tool relies
// on GCC and Clang accepting it, and nothing else in the project does this.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

namespace attsim::host::bench {

/// Operation counts since the last reset.
struct OpTally {
  std::uint64_t add = 0;   //!< additions and subtractions
  std::uint64_t mul = 0;   //!< multiplications
  std::uint64_t div = 0;   //!< divisions
  std::uint64_t neg = 0;   //!< negations (sign flips; free on most FPUs, listed apart)
  std::uint64_t sqrt = 0;  //!< square roots
  std::uint64_t trig = 0;  //!< sin and cos calls
  /// add + mul + div + sqrt (the usual flop count; trig and negations listed apart).
  std::uint64_t flops() const { return add + mul + div + sqrt; }
};

inline OpTally counted_ops;  //!< the global tally (single-threaded use)

/// A double whose arithmetic is counted.
struct Counted {
  double v = 0;  //!< the value
  constexpr Counted() = default;
  constexpr Counted(double x) : v(x) {}  // NOLINT: implicit, like a literal of the scalar type
  /// From an integer (tick counts), as static_cast<double> would.
  template <typename I, typename = std::enable_if_t<std::is_integral_v<I>>>
  constexpr Counted(I i) : v(static_cast<double>(i)) {}  // NOLINT: implicit, as for double
  explicit constexpr operator double() const { return v; }

  Counted& operator+=(Counted o) { ++counted_ops.add; v += o.v; return *this; }
  Counted& operator-=(Counted o) { ++counted_ops.add; v -= o.v; return *this; }
  Counted& operator*=(Counted o) { ++counted_ops.mul; v *= o.v; return *this; }
  Counted& operator/=(Counted o) { ++counted_ops.div; v /= o.v; return *this; }
};

inline Counted operator+(Counted a, Counted b) { return a += b; }
inline Counted operator-(Counted a, Counted b) { return a -= b; }
inline Counted operator*(Counted a, Counted b) { return a *= b; }
inline Counted operator/(Counted a, Counted b) { return a /= b; }
inline Counted operator-(Counted a) { ++counted_ops.neg; return Counted(-a.v); }
inline Counted operator+(Counted a) { return a; }
inline bool operator<(Counted a, Counted b) { return a.v < b.v; }
inline bool operator>(Counted a, Counted b) { return a.v > b.v; }
inline bool operator<=(Counted a, Counted b) { return a.v <= b.v; }
inline bool operator>=(Counted a, Counted b) { return a.v >= b.v; }
inline bool operator==(Counted a, Counted b) { return a.v == b.v; }
inline bool operator!=(Counted a, Counted b) { return a.v != b.v; }

inline Counted sqrt(Counted a) { ++counted_ops.sqrt; return Counted(std::sqrt(a.v)); }
inline Counted fma(Counted a, Counted b, Counted c) {
  ++counted_ops.mul;
  ++counted_ops.add;
  return Counted(std::fma(a.v, b.v, c.v));
}
inline Counted sin(Counted a) { ++counted_ops.trig; return Counted(std::sin(a.v)); }
inline Counted cos(Counted a) { ++counted_ops.trig; return Counted(std::cos(a.v)); }
inline Counted atan2(Counted a, Counted b) { ++counted_ops.trig; return Counted(std::atan2(a.v, b.v)); }
inline Counted fabs(Counted a) { return Counted(std::fabs(a.v)); }
inline Counted floor(Counted a) { return Counted(std::floor(a.v)); }  // rounding, not a flop
inline Counted abs(Counted a) { return Counted(std::fabs(a.v)); }
inline bool isfinite(Counted a) { return std::isfinite(a.v); }
inline bool isnan(Counted a) { return std::isnan(a.v); }
inline bool isinf(Counted a) { return std::isinf(a.v); }

}  // namespace attsim::host::bench

namespace std {
// The qualified calls of the firmware (see the file comment).
using attsim::host::bench::sqrt;
using attsim::host::bench::fma;
using attsim::host::bench::sin;
using attsim::host::bench::cos;
using attsim::host::bench::atan2;
using attsim::host::bench::fabs;
using attsim::host::bench::floor;
using attsim::host::bench::abs;
using attsim::host::bench::isfinite;
using attsim::host::bench::isnan;
using attsim::host::bench::isinf;

/// Limits of Counted are those of double (a specialisation the standard permits).
template <> struct numeric_limits<attsim::host::bench::Counted> : numeric_limits<double> {
  static constexpr attsim::host::bench::Counted min() noexcept { return numeric_limits<double>::min(); }
  static constexpr attsim::host::bench::Counted max() noexcept { return numeric_limits<double>::max(); }
  static constexpr attsim::host::bench::Counted lowest() noexcept { return numeric_limits<double>::lowest(); }
  static constexpr attsim::host::bench::Counted epsilon() noexcept { return numeric_limits<double>::epsilon(); }
  static constexpr attsim::host::bench::Counted infinity() noexcept { return numeric_limits<double>::infinity(); }
  static constexpr attsim::host::bench::Counted quiet_NaN() noexcept { return numeric_limits<double>::quiet_NaN(); }
};
}  // namespace std

namespace Eigen {
/// Eigen's traits of Counted: those of double.
template <> struct NumTraits<attsim::host::bench::Counted> : NumTraits<double> {
  using Real = attsim::host::bench::Counted;
  using NonInteger = attsim::host::bench::Counted;
  using Nested = attsim::host::bench::Counted;
  using Literal = attsim::host::bench::Counted;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 1, MulCost = 1 };
  static inline Real epsilon() { return NumTraits<double>::epsilon(); }
  static inline Real dummy_precision() { return NumTraits<double>::dummy_precision(); }
  static inline Real highest() { return NumTraits<double>::highest(); }
  static inline Real lowest() { return NumTraits<double>::lowest(); }
  static inline int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen
