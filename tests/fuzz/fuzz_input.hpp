// fuzz_input.hpp — a cursor over a fuzzer's input bytes that hands out integers and scalars.
//
// Reading past the end yields zeros, so every byte string decodes to something: the fuzzer never
// wastes an input on a "too short" rejection. Scalars come either as raw IEEE bit patterns (every NaN
// payload, infinity, denormal and huge value is reachable) or from a short table of the values that
// most often break numeric code, or as a plausible value scaled by a power of two.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace attsim::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  bool empty() const noexcept { return pos_ >= size_; }  //!< every byte consumed

  /// The next byte, or 0 past the end.
  std::uint8_t byte() noexcept { return pos_ < size_ ? data_[pos_++] : std::uint8_t{0}; }

  /// The next sizeof(U) bytes as an unsigned integer (little-endian), zero-padded past the end.
  template <typename U> U bits() noexcept {
    U v = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) v = static_cast<U>(v | (static_cast<U>(byte()) << (8u * i)));
    return v;
  }

  /// A scalar of type T derived from `plausible` by the mode in the next byte (see the file comment).
  template <typename T> T scalar(T plausible) noexcept {
    const std::uint8_t mode = byte();
    switch (mode % 4u) {
      case 0:
        return special<T>(byte());
      case 1: {
        using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
        const Bits b = bits<Bits>();
        T v;
        std::memcpy(&v, &b, sizeof v);
        return v;
      }
      case 2: {  // plausible × ±2^k, k in [-128, 127]
        const int k = static_cast<int>(static_cast<std::int8_t>(byte()));
        T v = plausible;
        if (k > 0)
          for (int i = 0; i < k; ++i) v *= T(2);
        else
          for (int i = 0; i < -k; ++i) v /= T(2);
        return (mode & 0x80u) != 0 ? -v : v;
      }
      default:  // a small multiple of 1/16
        return static_cast<T>(static_cast<std::int8_t>(byte())) / T(16);
    }
  }

  /// One of the values that most often break numeric code, chosen by `i`.
  template <typename T> static T special(std::uint8_t i) noexcept {
    using L = std::numeric_limits<T>;
    const T table[] = {L::quiet_NaN(), -L::quiet_NaN(), L::signaling_NaN(), L::infinity(), -L::infinity(),
                       T(0),           -T(0),           L::denorm_min(),    -L::denorm_min(), L::min(),
                       -L::min(),      L::max(),        -L::max(),          L::epsilon(),    T(1),
                       T(-1),          T(1e-30),        T(1e30),            L::max() / T(4), L::min() * T(3)};
    return table[i % (sizeof(table) / sizeof(table[0]))];
  }

 private:
  const std::uint8_t* data_;  //!< the input
  std::size_t size_;          //!< its length [bytes]
  std::size_t pos_ = 0;       //!< bytes consumed
};

}  // namespace attsim::fuzz
