// igrf_test.cpp — the IGRF-14 model against the definition, the field's identities and the data file.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "attsim/field/igrf.hpp"
#include "field/igrf_reference.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

#ifndef ATTSIM_IGRF_DATA_FILE
#error "define ATTSIM_IGRF_DATA_FILE (the path of firmware/data/igrf14coeffs.txt)"
#endif

using attsim::Igrf;
using attsim::Status;
using attsim::Vec3;
using attsim::test::IgrfFile;
using attsim::test::IgrfReference;

namespace {

/// The data file, read in each test (CppUTest checks every test for memory it leaves allocated).
IgrfFile data_file() {
  IgrfFile file;
  CHECK_TEXT(file.load(ATTSIM_IGRF_DATA_FILE), "cannot read " ATTSIM_IGRF_DATA_FILE);
  return file;
}

/// A random point: uniform on spheres of radius 6350 to 8400 km (surface to 2000 km and beyond).
Vec3<double> random_point(attsim::test::Random& rng) {
  const double r = rng.uniform(6350e3, 8400e3);
  const double z = rng.uniform(-1.0, 1.0), lon = rng.uniform(-M_PI, M_PI);
  const double rho = std::sqrt(1.0 - z * z);
  return r * Vec3<double>(rho * std::cos(lon), rho * std::sin(lon), z);
}

Vec3<double> reference_field_nT(const IgrfReference& ref, const Vec3<double>& p) {
  const long double q[3] = {static_cast<long double>(p(0)), static_cast<long double>(p(1)), static_cast<long double>(p(2))};
  long double b[3];
  ref.field(q, b);
  return Vec3<double>(double(b[0]), double(b[1]), double(b[2]));
}

/// Hundredths of the decimal text v ("-29554.63" → -2955463), by string arithmetic only.
long long centi(const std::string& v) {
  const bool negative = !v.empty() && v[0] == '-';
  std::string digits = v.substr(negative ? 1 : 0);
  const std::size_t dot = digits.find('.');
  std::string frac = dot == std::string::npos ? "" : digits.substr(dot + 1);
  if (dot != std::string::npos) digits.erase(dot);
  while (frac.size() < 2) frac.push_back('0');
  const long long c = std::stoll(digits) * 100 + std::stoll(frac.substr(0, 2));
  return negative ? -c : c;
}

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), bit by bit.
std::uint32_t crc32(const std::vector<unsigned char>& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

/// Every value of degree n in the generated table equals the file's text.
template <int n> int check_degree_table(const IgrfFile& file) {
  int checked = 0;
  for (const IgrfFile::Row& r : file.rows) {
    if (r.n != n) continue;
    const int row = r.m == 0 ? 0 : (r.kind == 'g' ? 2 * r.m - 1 : 2 * r.m);
    LONGS_EQUAL(attsim::igrf14::model_count + 1, static_cast<long>(r.text.size()));
    for (std::size_t k = 0; k < r.text.size(); ++k) {
      CHECK_EQUAL(centi(r.text[k]), static_cast<long long>(attsim::igrf14::Degree<n>::centi_nT[row][k]));
      ++checked;
    }
  }
  return checked;
}

template <int... n> int check_tables(const IgrfFile& file, std::integer_sequence<int, n...>) {
  return (check_degree_table<n + 1>(file) + ...);
}

}  // namespace

TEST_GROUP(Igrf){};

// Check (1): the firmware against the definition at 1,000 random points and dates.
TEST(Igrf, DoubleAndFloatMatchTheIndependentEvaluationAtAThousandRandomPointsAndDates) {
  const IgrfFile file = data_file();
  attsim::test::Random rng(2024);
  double worst_double = 0.0, worst_float_nT = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3<double> p = i < 2 ? Vec3<double>(0, 0, i == 0 ? 6.9e6 : -7.1e6) : random_point(rng);  // poles too
    const double year = rng.uniform(1900.0, 2030.0);
    const IgrfReference ref(file, 13, year);
    const Vec3<double> b_ref = reference_field_nT(ref, p);

    Igrf<double, 13> d;
    CHECK(d.init(year) == Status::ok);
    const Vec3<double> b_d = 1e9 * d.earth_fixed(p);
    worst_double = std::fmax(worst_double, (b_d - b_ref).norm() / b_ref.norm());
    // The spherical components are the same field on the local axes.
    const attsim::SphericalAxes<double> e = Igrf<double, 13>::axes(p);
    const attsim::SphericalField<double> s = d.spherical(p);
    DOUBLES_EQUAL(b_ref.dot(e.r_hat()), 1e9 * s.r, 1e-9 * b_ref.norm());
    DOUBLES_EQUAL(b_ref.dot(e.theta_hat()), 1e9 * s.theta, 1e-9 * b_ref.norm());
    DOUBLES_EQUAL(b_ref.dot(e.phi_hat()), 1e9 * s.phi, 1e-9 * b_ref.norm());

    Igrf<float, 13> f;
    CHECK(f.init(static_cast<float>(year)) == Status::ok);
    const Vec3<float> b_f = 1e9f * f.earth_fixed(p.cast<float>());
    worst_float_nT = std::fmax(worst_float_nT, (b_f.cast<double>() - b_ref).norm());
  }
  CHECK_TEXT(worst_double <= 1e-9, ("double: worst relative error " + std::to_string(worst_double)).c_str());
  CHECK_TEXT(worst_float_nT <= 0.5, ("float: worst error [nT] " + std::to_string(worst_float_nT)).c_str());
}

TEST(Igrf, LowerDegreesMatchTheirOwnTruncationOfTheDefinition) {
  const IgrfFile file = data_file();
  attsim::test::Random rng(7);
  for (int i = 0; i < 50; ++i) {
    const Vec3<double> p = random_point(rng);
    const double year = rng.uniform(1900.0, 2030.0);
    Igrf<double, 4> d4;
    Igrf<double, 8> d8;
    CHECK(d4.init(year) == Status::ok);
    CHECK(d8.init(year) == Status::ok);
    const Vec3<double> r4 = reference_field_nT(IgrfReference(file, 4, year), p);
    const Vec3<double> r8 = reference_field_nT(IgrfReference(file, 8, year), p);
    CHECK((1e9 * d4.earth_fixed(p) - r4).norm() <= 1e-9 * r4.norm());
    CHECK((1e9 * d8.earth_fixed(p) - r8).norm() <= 1e-9 * r8.norm());
  }
}

// Check (2): B = −∇V outside the sources is curl-free and divergence-free (V is harmonic).
TEST(Igrf, TheFieldIsCurlFreeAndDivergenceFreeToRounding) {
  Igrf<double, 13> d;
  CHECK(d.init(2026.25) == Status::ok);
  attsim::test::Random rng(99);
  const double h = 1000.0;  // [m] fourth-order central differences
  for (int i = 0; i < 50; ++i) {
    const Vec3<double> p = random_point(rng);
    double J[3][3];  // J[i][j] = ∂B_i/∂x_j
    for (int j = 0; j < 3; ++j) {
      Vec3<double> e = Vec3<double>::Zero();
      e(j) = h;
      const Vec3<double> db = (8.0 * (d.earth_fixed(p + e) - d.earth_fixed(p - e)) -
                               (d.earth_fixed(p + 2 * e) - d.earth_fixed(p - 2 * e))) / (12.0 * h);
      for (int k = 0; k < 3; ++k) J[k][j] = db(k);
    }
    const double scale = d.earth_fixed(p).norm() / p.norm();  // [T/m] size of the gradient
    const double div = J[0][0] + J[1][1] + J[2][2];
    const Vec3<double> curl(J[2][1] - J[1][2], J[0][2] - J[2][0], J[1][0] - J[0][1]);
    CHECK(std::fabs(div) <= 1e-9 * scale);
    CHECK(curl.norm() <= 1e-9 * scale);
    double largest = 0.0;  // the gradient itself is of the expected size (the check is not vacuous)
    for (auto& row : J)
      for (double x : row) largest = std::fmax(largest, std::fabs(x));
    CHECK(largest > 0.5 * scale);
  }
}

// Check (3): degree 1 is the tilted dipole of g10, g11, h11: B = a³ (3 (G·r̂) r̂ − G) / r³, G = (g11, h11, g10).
TEST(Igrf, DegreeOneIsTheTiltedDipoleOfG10G11H11) {
  const IgrfFile file = data_file();
  for (double year : {2025.0, 1967.3, 2029.9}) {
    const IgrfReference ref(file, 1, year);
    const Vec3<double> G(double(ref.g(1, 1)), double(ref.h(1, 1)), double(ref.g(1, 0)));
    Igrf<double, 1> d;
    CHECK(d.init(year) == Status::ok);
    attsim::test::Random rng(3);
    for (int i = 0; i < 100; ++i) {
      const Vec3<double> p = random_point(rng);
      const double r = p.norm(), a = 6371200.0;
      const Vec3<double> rh = p / r;
      const Vec3<double> dipole = std::pow(a / r, 3) * (3.0 * G.dot(rh) * rh - G);
      CHECK((1e9 * d.earth_fixed(p) - dipole).norm() <= 1e-14 * dipole.norm());
    }
  }
}

// Check (4): the generated table is the data file, value for value, and the file is the one the build
// checked (its CRC-32 recomputed here); the 2025 dipole term is the file's −29350.0 nT.
TEST(Igrf, TheCoefficientTableIsTheDataFile) {
  const IgrfFile file = data_file();
  CHECK_EQUAL(attsim::igrf14::source_crc32, crc32(file.bytes));
  LONGS_EQUAL(195, static_cast<long>(file.rows.size()));
  const int checked = check_tables(file, std::make_integer_sequence<int, attsim::igrf14::max_degree>{});
  LONGS_EQUAL(195 * 27, checked);
  STRCMP_EQUAL("-29350.0", file.rows[0].text[25].c_str());
  LONGS_EQUAL(-2935000, attsim::igrf14::Degree<1>::centi_nT[0][25]);
}

// At the north pole on the reference sphere, degree 1 at 2025.0 (the file's g10 = −29350.0, g11 = −1410.3,
// h11 = 4545.5 nT): B_r = 2 g10, and on the axes of the meridian φ = 0 (the convention on the polar axis)
// B_θ = −g11 ∂P11/∂θ = −g11, B_φ = −h11 ∂P11/∂φ / sin θ = −h11.
TEST(Igrf, AtThePoleOnTheReferenceSphereDegreeOneIsG10G11H11) {
  Igrf<double, 1> d;
  CHECK(d.init(2025.0) == Status::ok);
  const attsim::SphericalField<double> b = d.spherical(Vec3<double>(0, 0, 6371200.0));
  DOUBLES_EQUAL(2.0 * -29350.0, 1e9 * b.r, 1e-9);
  DOUBLES_EQUAL(1410.3, 1e9 * b.theta, 1e-9);
  DOUBLES_EQUAL(-4545.5, 1e9 * b.phi, 1e-9);
}

TEST(Igrf, EpochsOutside1900To2030AreRefusedAndChangeNothing) {
  Igrf<float, 13> f;
  CHECK(f.init(2026.0f) == Status::ok);
  const Vec3<float> p(7.0e6f, 1.0e5f, 2.0e6f);
  const Vec3<float> before = f.earth_fixed(p);
  for (float bad : {1899.99f, 2030.01f, NAN, INFINITY, -INFINITY}) {
    CHECK(f.init(bad) == Status::epoch_out_of_range);
    CHECK(f.earth_fixed(p) == before);
    DOUBLES_EQUAL(2026.0, f.epoch(), 0.0);
  }
  STRCMP_EQUAL("epoch_out_of_range", attsim::status_name(Status::epoch_out_of_range));
  Igrf<double, 13> d;
  CHECK(d.init(1900.0) == Status::ok);
  CHECK(d.init(2030.0) == Status::ok);
}

TEST(Igrf, ACoefficientOutsideTheModelOrNotFiniteIsRefusedAndChangesNothing) {
  Igrf<double, 2> f;
  CHECK(f.init(2026.0) == Status::ok);
  const Vec3<double> p(7.0e6, 1.0e5, 2.0e6);
  const Vec3<double> before = f.earth_fixed(p);
  const double g10 = f.g_nT(1, 0), g11 = f.g_nT(1, 1);
  const int bad_index[][2] = {{0, 0}, {3, 0}, {1, 2}, {2, -1}, {-1, 0}};
  for (const auto& nm : bad_index) CHECK(!f.set_coefficient(nm[0], nm[1], 1.0, 1.0));
  CHECK(!f.set_coefficient(1, 0, std::numeric_limits<double>::quiet_NaN(), 0.0));
  CHECK(!f.set_coefficient(1, 1, 0.0, std::numeric_limits<double>::infinity()));
  CHECK(f.earth_fixed(p) == before);
  DOUBLES_EQUAL(g10, f.g_nT(1, 0), 0.0);
  DOUBLES_EQUAL(g11, f.g_nT(1, 1), 0.0);
  CHECK(f.set_coefficient(1, 0, 0.0, 0.0));
  DOUBLES_EQUAL(0.0, f.g_nT(1, 0), 0.0);
}

TEST(Igrf, TheSecularVariationCarriesThe2025ModelForward) {
  // At 2030.0 the dipole term is g10(2025) + 5 yr × 12.6 nT/yr = −29287.0 nT (the file's values).
  Igrf<double, 1> d;
  CHECK(d.init(2030.0) == Status::ok);
  DOUBLES_EQUAL(-2.0 * -29287.0, -1e9 * d.spherical(Vec3<double>(0, 0, 6371200.0)).r, 1e-9);
}
