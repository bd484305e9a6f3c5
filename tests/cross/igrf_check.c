/* igrf_check.c — the IGRF-14 C API (attsim/attsim_igrf.h) as a target program, compiled once per scalar
 * (golden_scalar.h): the image whose firmware part is the IGRF configuration's budget row.
 *
 * The model's values are checked by the CppUTest suite (tests/firmware/field/igrf_test.cpp, on the host
 * and on the Linux targets); this program checks what holds on any target without a reference: the
 * refusals (no storage, no initialisation, an epoch after 2030, a zero position), that two evaluations
 * agree bit for bit, and that the field 500 km up lies within the range of the Earth's field there
 * (15,000 to 60,000 nT). Exit status 0 when all hold. */
#include "attsim/attsim_igrf.h"
#include "console.h"
#include "golden_scalar.h"

#define R(x) ((golden_real)(x))

int main(void) {
  static GOLDEN_S(attsim_igrf) model;  /* static storage, as on board; zero: not initialised */
  static const golden_real points[4][3] = {{R(6.2e6), R(2.1e6), R(1.3e6)}, {R(-3.1e6), R(4.4e6), R(4.1e6)},
                                           {R(1.0e5), R(-2.0e5), R(6.87e6)}, {R(2.4e6), R(-5.0e6), R(-4.0e6)}};
  const golden_real zero[3] = {R(0), R(0), R(0)};
  golden_real b[3], again[3];
  int ok = 1;
  ok &= GOLDEN_S(attsim_igrf_field)(&model, points[0], b) == ATTSIM_NOT_INITIALISED;
  ok &= GOLDEN_S(attsim_igrf_init)(0, R(2026.0)) == ATTSIM_NULL_ARGUMENT;
  ok &= GOLDEN_S(attsim_igrf_init)(&model, R(2031.0)) == ATTSIM_EPOCH_OUT_OF_RANGE;
  ok &= GOLDEN_S(attsim_igrf_init)(&model, R(2026.0)) == ATTSIM_OK;
  ok &= GOLDEN_S(attsim_igrf_field)(&model, zero, b) == ATTSIM_NON_FINITE_PARAMETER;
  for (int i = 0; i < 4; ++i) {
    ok &= GOLDEN_S(attsim_igrf_field)(&model, points[i], b) == ATTSIM_OK;
    ok &= GOLDEN_S(attsim_igrf_field)(&model, points[i], again) == ATTSIM_OK;
    const golden_real b2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    ok &= b2 >= R(15000e-9) * R(15000e-9) && b2 <= R(60000e-9) * R(60000e-9);
    for (int k = 0; k < 3; ++k) ok &= b[k] == again[k];
  }
  console_write(ok ? "attsim igrf check (" GOLDEN_SCALAR_NAME "): ok\n"
                   : "attsim igrf check (" GOLDEN_SCALAR_NAME "): FAILED\n");
  return ok ? 0 : 1;
}
