// status_message_test.cpp — every status the firmware names has its own English sentence on the host.
#include <cstring>

#include "attsim/core/status.hpp"
#include "status_message.hpp"

#include "CppUTest/TestHarness.h"

namespace {
constexpr const char* kUnknown = "unknown status code";
}

TEST_GROUP(StatusMessage){};

TEST(StatusMessage, EveryStatusHasADistinctSentence) {
  for (int i = 0; i < attsim::status_count; ++i) {
    const char* a = attsim::host::status_message(static_cast<attsim::Status>(i));
    CHECK(std::strlen(a) > 0);
    CHECK(std::strcmp(kUnknown, a) != 0);
    for (int j = 0; j < i; ++j) CHECK(std::strcmp(attsim::host::status_message(static_cast<attsim::Status>(j)), a) != 0);
  }
}

TEST(StatusMessage, ValuesOutsideTheEnumAreUnknown) {
  STRCMP_EQUAL(kUnknown, attsim::host::status_message(static_cast<attsim::Status>(attsim::status_count)));
  STRCMP_EQUAL(kUnknown, attsim::host::status_message(static_cast<attsim::Status>(-1)));
}

TEST(StatusMessage, SentencesMatchTheirStatus) {
  STRCMP_EQUAL("the drag force is negative", attsim::host::status_message(attsim::Status::negative_drag_force));
  STRCMP_EQUAL("the initial quaternion is zero",
               attsim::host::status_message(attsim::Status::invalid_initial_quaternion));
}
