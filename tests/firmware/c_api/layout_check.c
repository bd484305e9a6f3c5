/* layout_check.c — the C parameter struct keeps its published layout (it is ABI: a flight program built
 * against an earlier attsim.h passes the same bytes). The struct below is that layout written out by
 * hand; every field of attsim_params_f / _d must sit at the same offset with the same size. */
#include <stddef.h>
#include <stdio.h>

#include "attsim/attsim.h"

#define PUBLISHED_PARAMS(T)                                                                        \
  struct {                                                                                         \
    T inertia[3];                                                                                  \
    T orbit_radius, inclination, arg_latitude0, mu, field_equatorial, field_reference_radius;     \
    int gravity_gradient_enabled, magnet_enabled;                                                  \
    T magnet_dipole[3];                                                                            \
    int shell_enabled;                                                                             \
    T shell_k, shell_axis[3];                                                                      \
    int aero_enabled;                                                                              \
    T drag_force, center_of_pressure[3], q_OB[4], omega_BN_B[3], dt, t0;                           \
  }

typedef PUBLISHED_PARAMS(float) published_f;
typedef PUBLISHED_PARAMS(double) published_d;

static int failures = 0;

#define SAME(S, P, field)                                                                                  \
  do {                                                                                                     \
    if (offsetof(attsim_params_##S, field) != offsetof(P, field) ||                                        \
        sizeof(((attsim_params_##S*)0)->field) != sizeof(((P*)0)->field)) {                                \
      fprintf(stderr, "attsim_params_" #S "." #field ": offset %u size %u, published offset %u size %u\n", \
              (unsigned)offsetof(attsim_params_##S, field), (unsigned)sizeof(((attsim_params_##S*)0)->field), \
              (unsigned)offsetof(P, field), (unsigned)sizeof(((P*)0)->field));                             \
      ++failures;                                                                                          \
    }                                                                                                      \
  } while (0)

#define ALL_FIELDS(S, P)                                                                              \
  SAME(S, P, inertia); SAME(S, P, orbit_radius); SAME(S, P, inclination); SAME(S, P, arg_latitude0);  \
  SAME(S, P, mu); SAME(S, P, field_equatorial); SAME(S, P, field_reference_radius);                  \
  SAME(S, P, gravity_gradient_enabled); SAME(S, P, magnet_enabled); SAME(S, P, magnet_dipole);        \
  SAME(S, P, shell_enabled); SAME(S, P, shell_k); SAME(S, P, shell_axis); SAME(S, P, aero_enabled);   \
  SAME(S, P, drag_force); SAME(S, P, center_of_pressure); SAME(S, P, q_OB); SAME(S, P, omega_BN_B);   \
  SAME(S, P, dt); SAME(S, P, t0);                                                                     \
  if (sizeof(attsim_params_##S) != sizeof(P)) {                                                       \
    fprintf(stderr, "sizeof(attsim_params_" #S ") = %u, published %u\n", (unsigned)sizeof(attsim_params_##S), \
            (unsigned)sizeof(P));                                                                     \
    ++failures;                                                                                       \
  }

int main(void) {
  ALL_FIELDS(f, published_f)
  ALL_FIELDS(d, published_d)
  if (sizeof(attsim_sim_f) != 384u || sizeof(attsim_sim_d) != 640u) {
    fprintf(stderr, "simulator storage: %u and %u bytes, published 384 and 640\n", (unsigned)sizeof(attsim_sim_f),
            (unsigned)sizeof(attsim_sim_d));
    ++failures;
  }
  if (failures == 0) printf("attsim_params_f (%u B) and attsim_params_d (%u B) have the published layout\n",
                            (unsigned)sizeof(attsim_params_f), (unsigned)sizeof(attsim_params_d));
  return failures == 0 ? 0 : 1;
}
