// igrf_c_api_test.cpp — the IGRF-14 C API: refusals that change nothing, and the model it wraps.
#include <cstring>

#include "attsim/attsim_igrf.h"
#include "attsim/field/igrf.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(IgrfCApi){};

TEST(IgrfCApi, RefusalsNameTheProblemAndLeaveTheStorageAsItWas) {
  attsim_igrf_f model;
  std::memset(&model, 0, sizeof model);
  const float r[3] = {6.9e6f, 1.0e5f, -2.0e5f}, zero[3] = {0.0f, 0.0f, 0.0f}, nan[3] = {NAN, 0.0f, 7e6f};
  float b[3] = {1.0f, 2.0f, 3.0f};
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_igrf_field_f(&model, r, b));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_init_f(nullptr, 2026.0f));
  LONGS_EQUAL(ATTSIM_EPOCH_OUT_OF_RANGE, attsim_igrf_init_f(&model, 1899.0f));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_igrf_field_f(&model, r, b));  // the refused init wrote nothing
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_init_f(&model, 2026.0f));
  attsim_igrf_f before;
  std::memcpy(&before, &model, sizeof model);
  LONGS_EQUAL(ATTSIM_EPOCH_OUT_OF_RANGE, attsim_igrf_init_f(&model, 2030.5f));
  CHECK(std::memcmp(&before, &model, sizeof model) == 0);
  LONGS_EQUAL(ATTSIM_NON_FINITE_PARAMETER, attsim_igrf_field_f(&model, zero, b));
  LONGS_EQUAL(ATTSIM_NON_FINITE_PARAMETER, attsim_igrf_field_f(&model, nan, b));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_field_f(&model, nullptr, b));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_field_f(&model, r, nullptr));
  DOUBLES_EQUAL(1.0, b[0], 0.0);  // nothing written by a refused call
  DOUBLES_EQUAL(3.0, b[2], 0.0);
}

TEST(IgrfCApi, TheFieldIsTheDegreeThirteenModelsInBothScalars) {
  attsim::Igrf<double, 13> cpp;
  CHECK(cpp.init(2027.25) == attsim::Status::ok);
  attsim_igrf_d model_d;
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_init_d(&model_d, 2027.25));
  const double r[3] = {-3.1e6, 4.4e6, 4.1e6};
  double b[3];
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_field_d(&model_d, r, b));
  const attsim::Vec3<double> expected = cpp.earth_fixed(attsim::Vec3<double>(r[0], r[1], r[2]));
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(expected(i), b[i], 0.0);

  attsim_igrf_f model_f;
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_init_f(&model_f, 2027.25f));
  const float rf[3] = {-3.1e6f, 4.4e6f, 4.1e6f};
  float bf[3];
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_field_f(&model_f, rf, bf));
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(expected(i), bf[i], 0.5e-9);  // float to 0.5 nT
}
