// sampler_test.cpp — the campaign's draws against their distributions' closed-form CDFs.
//
// Each test draws N = 20000 runs' values through a DispersionPlan (the campaign's own path: Philox
// keyed by (seed, run)) and computes the Kolmogorov–Smirnov statistic D against the exact CDF. At a
// 0.1 % significance level the critical value is sqrt(−ln(0.0005)/2)/sqrt(N) ≈ 0.0138. Each test
// also checks that D against a slightly wrong CDF (10 % wrong sigma, 5 % wrong bound, a wrong cone)
// exceeds the critical value: the test would catch such a mistake in the sampler.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "campaign/campaign_spec.hpp"
#include "campaign/dispersion.hpp"

#include "CppUTest/TestHarness.h"  // after the headers that use placement new (CppUTest redefines new)

using namespace attsim::campaign;

namespace {

constexpr std::size_t kN = 20000;
const double kPi = std::acos(-1.0);
const double kCritical = std::sqrt(-std::log(0.0005) / 2.0) / std::sqrt(double(kN));

std::string base_path() { return std::string(ATTSIM_CAMPAIGN_TEST_DIR) + "/base.toml"; }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

/// The plan of a campaign over base.toml with the given [[dispersion]] tables.
DispersionPlan plan_of(const std::string& dispersions, std::uint64_t seed = 12345) {
  const std::string text = "[campaign]\nscenario = \"base.toml\"\nruns = 20000\nseed = " + std::to_string(seed) +
                           "\n" + dispersions;
  const CampaignLoad load = parse_campaign(text, std::string(ATTSIM_CAMPAIGN_TEST_DIR) + "/sampler.toml");
  if (!load.ok()) FAIL(load.error.c_str());
  std::string error;
  std::optional<DispersionPlan> plan = DispersionPlan::make(*load.spec, read(base_path()), error);
  if (!plan) FAIL(error.c_str());
  return *plan;
}

/// Column `col` of runs 0 … kN − 1.
std::vector<double> column(const DispersionPlan& p, std::size_t col) {
  std::vector<double> x(kN);
  for (std::size_t k = 0; k < kN; ++k) x[k] = p.draw(k)[col];
  return x;
}

/// The Kolmogorov–Smirnov statistic of the sample against the CDF F.
double ks(std::vector<double> x, const std::function<double(double)>& F) {
  std::sort(x.begin(), x.end());
  double d = 0.0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = F(x[i]);
    d = std::max({d, double(i + 1) / n - f, f - double(i) / n});
  }
  return d;
}

double normal_cdf(double x, double mu, double sigma) { return 0.5 * std::erfc(-(x - mu) / (sigma * std::sqrt(2.0))); }

double uniform_cdf(double x, double lo, double hi) { return std::clamp((x - lo) / (hi - lo), 0.0, 1.0); }

/// CDF of the rotation angle of a Haar-uniform rotation restricted to angles ≤ c: (θ − sin θ)/(c − sin c).
double rotation_angle_cdf(double t, double c) { return std::clamp((t - std::sin(t)) / (c - std::sin(c)), 0.0, 1.0); }

/// CDF of the angle from the axis of a direction uniform on the cap of half-angle c.
double cap_angle_cdf(double t, double c) { return std::clamp((1.0 - std::cos(t)) / (1.0 - std::cos(c)), 0.0, 1.0); }

}  // namespace

TEST_GROUP(CampaignSampler){};

TEST(CampaignSampler, UniformDrawsFollowTheirBoundsAndAShiftedBoundIsRejected) {
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"satellite.inertia[0]\"\ndistribution = \"uniform\"\nlow = 0.02\nhigh = 0.04\n");
  const std::vector<double> x = column(p, 0);
  CHECK(ks(x, [](double v) { return uniform_cdf(v, 0.02, 0.04); }) < kCritical);
  CHECK(ks(x, [](double v) { return uniform_cdf(v, 0.02, 0.041); }) > kCritical);  // high 5 % of the width off
  CHECK(*std::min_element(x.begin(), x.end()) > 0.02);
  CHECK(*std::max_element(x.begin(), x.end()) <= 0.04);
}

TEST(CampaignSampler, NormalDrawsCentreOnTheBaseValueWithTheirSigmaAndAWrongSigmaIsRejected) {
  // No mean given: the base scenario's inertia[0] = 0.03.
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"satellite.inertia[0]\"\ndistribution = \"normal\"\nsigma = 0.001\n");
  const std::vector<double> x = column(p, 0);
  CHECK(ks(x, [](double v) { return normal_cdf(v, 0.03, 0.001); }) < kCritical);
  CHECK(ks(x, [](double v) { return normal_cdf(v, 0.03, 0.0011); }) > kCritical);
  CHECK(ks(x, [](double v) { return normal_cdf(v, 0.0301, 0.001); }) > kCritical);
}

TEST(CampaignSampler, NormalDrawsUseTheGivenMean) {
  const DispersionPlan p =
      plan_of("[[dispersion]]\nkey = \"initial.rate_rel[1]\"\ndistribution = \"normal\"\nmean = 0.5\nsigma = 2.0\n");
  CHECK(ks(column(p, 0), [](double v) { return normal_cdf(v, 0.5, 2.0); }) < kCritical);
}

TEST(CampaignSampler, DirectionsAreUniformOnTheirCapAndKeepTheBaseLength) {
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"torques.magnet.dipole\"\ndistribution = \"uniform_direction\"\ncone_deg = 30.0\n");
  const double c = 30.0 * kPi / 180.0;
  std::vector<double> theta(kN), phi(kN);
  for (std::size_t k = 0; k < kN; ++k) {
    const std::vector<double> d = p.draw(k);
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    DOUBLES_EQUAL(0.001, len, 1e-17);  // base dipole [0, 0, 0.001]
    theta[k] = std::atan2(std::hypot(d[0], d[1]), d[2]);
    phi[k] = std::atan2(d[1], d[0]);
    DOUBLES_EQUAL(theta[k] * 180.0 / kPi, d[3], 1e-9);  // the offset column is that angle
  }
  CHECK(ks(theta, [c](double t) { return cap_angle_cdf(t, c); }) < kCritical);
  CHECK(ks(theta, [c](double t) { return cap_angle_cdf(t, 1.05 * c); }) > kCritical);
  CHECK(ks(phi, [](double v) { return uniform_cdf(v, -kPi, kPi); }) < kCritical);
}

TEST(CampaignSampler, RotationsAreHaarUniformOnSO3) {
  // Base attitude angles_deg = [4, 2, -3]: the angle between base and drawn attitude is the offset.
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"initial.attitude\"\ndistribution = \"uniform_rotation\"\n");
  const attsim::Vec4<double> qb = p.base().params.q_OB.normalized();
  std::vector<double> angle(kN);
  for (std::size_t k = 0; k < kN; ++k) {
    const std::vector<double> d = p.draw(k);
    const double dot = std::fabs(qb(0) * d[0] + qb(1) * d[1] + qb(2) * d[2] + qb(3) * d[3]);
    DOUBLES_EQUAL(1.0, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + d[3] * d[3]), 1e-15);
    angle[k] = 2.0 * std::acos(std::min(1.0, dot));
    DOUBLES_EQUAL(angle[k] * 180.0 / kPi, d[4], 1e-5);
  }
  CHECK(ks(angle, [](double t) { return rotation_angle_cdf(t, kPi); }) < kCritical);
  // A uniform angle (a common mistake: uniform axis-angle is not uniform on SO(3)) is rejected.
  CHECK(ks(angle, [](double t) { return uniform_cdf(t, 0.0, kPi); }) > kCritical);
}

TEST(CampaignSampler, RotationsWithinAConeFollowTheRestrictedHaarMeasure) {
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"initial.attitude\"\ndistribution = \"uniform_rotation\"\ncone_deg = 40.0\n");
  const double c = 40.0 * kPi / 180.0;
  const std::vector<double> offset = column(p, 4);
  std::vector<double> t(kN);
  for (std::size_t k = 0; k < kN; ++k) t[k] = offset[k] * kPi / 180.0;
  CHECK(*std::max_element(t.begin(), t.end()) <= c);
  CHECK(ks(t, [c](double v) { return rotation_angle_cdf(v, c); }) < kCritical);
  CHECK(ks(t, [c](double v) { return rotation_angle_cdf(v, 1.05 * c); }) > kCritical);
}

TEST(CampaignSampler, DispersionsDrawIndependentStreams) {
  const DispersionPlan p = plan_of(
      "[[dispersion]]\nkey = \"satellite.inertia[0]\"\ndistribution = \"uniform\"\nlow = 0.0\nhigh = 1.0\n"
      "[[dispersion]]\nkey = \"satellite.inertia[1]\"\ndistribution = \"uniform\"\nlow = 0.0\nhigh = 1.0\n");
  const std::vector<double> a = column(p, 0), b = column(p, 1);
  double sab = 0.0;
  for (std::size_t k = 0; k < kN; ++k) sab += (a[k] - 0.5) * (b[k] - 0.5);
  const double r = sab / double(kN) * 12.0;  // correlation: var of U(0,1) is 1/12
  CHECK(std::fabs(r) < 4.0 / std::sqrt(double(kN)));
}

TEST(CampaignSampler, ARunsDrawsDependOnlyOnSeedAndIndex) {
  const std::string d = "[[dispersion]]\nkey = \"satellite.inertia[0]\"\ndistribution = \"normal\"\nsigma = 0.001\n";
  const DispersionPlan p = plan_of(d, 1), q = plan_of(d, 1), other = plan_of(d, 2);
  CHECK(p.draw(17) == q.draw(17));
  CHECK(p.draw(17) != p.draw(18));
  CHECK(p.draw(17) != other.draw(17));
}
