// dispersion_test.cpp — drawn values reach the scenario the simulator is built from, at their keys.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "campaign/campaign_spec.hpp"
#include "campaign/dispersion.hpp"

#include "CppUTest/TestHarness.h"  // after the headers that use placement new (CppUTest redefines new)

using namespace attsim::campaign;

namespace {

DispersionPlan plan_of(const std::string& dispersions, const std::string& base = "base.toml") {
  const std::string dir = ATTSIM_CAMPAIGN_TEST_DIR;
  const CampaignLoad load = parse_campaign(
      "[campaign]\nscenario = \"" + base + "\"\nruns = 10\nseed = 3\n" + dispersions, dir + "/t.toml");
  if (!load.ok()) FAIL(load.error.c_str());
  std::ifstream in(dir + "/" + base);
  std::ostringstream b;
  b << in.rdbuf();
  std::string error;
  std::optional<DispersionPlan> plan = DispersionPlan::make(*load.spec, b.str(), error);
  if (!plan) FAIL(error.c_str());
  return *plan;
}

}  // namespace

TEST_GROUP(CampaignDispersion){};

TEST(CampaignDispersion, AVectorComponentIsSetAndTheOthersKept) {
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"satellite.inertia[2]\"\ndistribution = \"uniform\"\nlow = 0.004\nhigh = 0.008\n");
  const std::vector<double> d = p.draw(4);
  const attsim::host::LoadResult r = p.scenario(d, "run 4");
  CHECK_TRUE(r.ok());
  CHECK_EQUAL(d[0], r.scenario->params.inertia(2));
  CHECK_EQUAL(0.03, r.scenario->params.inertia(0));
  CHECK_EQUAL(0.03, r.scenario->params.inertia(1));
}

TEST(CampaignDispersion, ARotationReplacesTheAnglesByTheDrawnQuaternion) {
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"initial.attitude\"\ndistribution = \"uniform_rotation\"\ncone_deg = 20.0\n");
  const std::vector<double> d = p.draw(2);
  const attsim::host::LoadResult r = p.scenario(d, "run 2");
  CHECK_TRUE(r.ok());
  for (int i = 0; i < 4; ++i) CHECK_EQUAL(d[std::size_t(i)], r.scenario->params.q_OB(i));
  CHECK_TRUE(r.scenario->form.attitude == attsim::host::AttitudeForm::quaternion);
}

TEST(CampaignDispersion, ADirectionSetsTheWholeVector) {
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"torques.magnet.dipole\"\ndistribution = \"uniform_direction\"\n");
  const std::vector<double> d = p.draw(5);
  const attsim::host::LoadResult r = p.scenario(d, "run 5");
  CHECK_TRUE(r.ok());
  for (int i = 0; i < 3; ++i) CHECK_EQUAL(d[std::size_t(i)], r.scenario->params.magnet.m_B(i));
}

TEST(CampaignDispersion, ARefusedDrawIsTheLoadersErrorNamingTheKey) {
  const DispersionPlan p = plan_of("[[dispersion]]\nkey = \"satellite.inertia[2]\"\ndistribution = \"uniform\"\nlow = 0.07\nhigh = 0.08\n");
  const attsim::host::LoadResult r = p.scenario(p.draw(0), "run 0");
  CHECK_FALSE(r.ok());
  STRCMP_EQUAL("satellite.inertia", r.key.c_str());
}

TEST(CampaignDispersion, ARodsVolumeIsSetInThatRodOnly) {
  const DispersionPlan p = plan_of(
      "[[dispersion]]\nkey = \"torques.hysteresis_rod[1].volume\"\ndistribution = \"uniform\"\nlow = 1e-7\nhigh = 2e-7\n",
      "rods_base.toml");
  const std::vector<double> d = p.draw(6);
  const attsim::host::LoadResult r = p.scenario(d, "run 6");
  CHECK_TRUE(r.ok());
  CHECK_EQUAL(2, r.scenario->passive.rods.count);
  CHECK_EQUAL(d[0], r.scenario->passive.rods.rods[1].volume);
  CHECK_EQUAL(2.9845e-7, r.scenario->passive.rods.rods[0].volume);
}

TEST(CampaignDispersion, KeyPathsParse) {
  const auto k = parse_key_path("torques.shell.susceptibility[1][2]");
  CHECK_TRUE(k.has_value());
  CHECK_EQUAL(5u, k->steps.size());
  STRCMP_EQUAL("susceptibility", k->steps[2].key.c_str());
  CHECK_TRUE(k->steps[4].key.empty());
  CHECK_EQUAL(2u, k->steps[4].index);
  const auto rod = parse_key_path("torques.hysteresis_rod[1].volume");
  CHECK_TRUE(rod.has_value());
  CHECK_EQUAL(4u, rod->steps.size());
  CHECK_EQUAL(1u, rod->steps[2].index);
  STRCMP_EQUAL("volume", rod->steps[3].key.c_str());
  CHECK_FALSE(parse_key_path("a..b").has_value());
  CHECK_FALSE(parse_key_path("[1].b").has_value());
  CHECK_FALSE(parse_key_path("a[x]").has_value());
  CHECK_FALSE(parse_key_path("a.").has_value());
}
