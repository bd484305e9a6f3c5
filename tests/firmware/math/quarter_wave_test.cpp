// quarter_wave_test.cpp — the polynomials against the C library's sin and cos on [0, π/2] (odd and even,
// so this covers [−π/2, π/2]): within 4 ε of the scalar, absolute and relative to sin w.
#include <cmath>

#include "attsim/math/quarter_wave.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(QuarterWave){};

TEST(QuarterWave, DoublePolynomialsAgreeWithTheLibraryToAFewUlps) {
  for (int i = 0; i <= 1000; ++i) {
    const double w = M_PI / 2 * i / 1000.0;
    double s = 0, c = 0;
    attsim::sin_cos_quarter_wave(w, s, c);
    DOUBLES_EQUAL(std::sin(w), s, 8.9e-16);
    DOUBLES_EQUAL(std::cos(w), c, 8.9e-16);
    if (w > 0) DOUBLES_EQUAL(1.0, s / std::sin(w), 8.9e-16);  // relative near 0, where tan = cos/sin is large
  }
}

TEST(QuarterWave, FloatPolynomialsAgreeWithTheLibraryToAFewUlps) {
  for (int i = 0; i <= 1000; ++i) {
    const float w = static_cast<float>(M_PI / 2 * i / 1000.0);
    float s = 0, c = 0;
    attsim::sin_cos_quarter_wave(w, s, c);
    const double wd = static_cast<double>(w);
    DOUBLES_EQUAL(std::sin(wd), static_cast<double>(s), 4.8e-7);
    DOUBLES_EQUAL(std::cos(wd), static_cast<double>(c), 4.8e-7);
    if (i > 0) DOUBLES_EQUAL(1.0, static_cast<double>(s) / std::sin(wd), 4.8e-7);
  }
}
