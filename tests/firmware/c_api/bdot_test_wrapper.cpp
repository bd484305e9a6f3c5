// bdot_test_wrapper.cpp — registers the C99 B-dot suite (bdot_test.c) with CppUTest.
#include "CppUTest/TestHarness.h"
#include "CppUTest/TestHarness_c.h"

TEST_GROUP_C_WRAPPER(BdotDetumbling){};

TEST_C_WRAPPER(BdotDetumbling, TheRateFallsFromTwelveToBelowHalfADegreePerSecondWithinThreeOrbits)
TEST_C_WRAPPER(BdotDetumbling, WithZeroGainTheKineticEnergyIsKeptToTheIntegratorsAccuracy)
TEST_C_WRAPPER(BdotDetumbling, TheCommandInputsRefuseNonFiniteAndNullArguments)
TEST_C_WRAPPER(BdotDetumbling, TheFloatPlantDetumblesToo)
