/* bdot.h — a B-dot detumbling law as a flight team writes it (C99), for the closed-loop tests.
 *
 *   m_i = sat(−k (B_now,i − B_prev,i) / Δt, ±m_max)       [A m^2], body axes
 * from two magnetometer reads B_prev, B_now [T] one control period Δt [s] apart, gain k [A m^2 s/T],
 * saturated per axis at the magnetorquers' largest dipole m_max [A m^2]. */
#ifndef ATTSIM_TESTS_BDOT_H
#define ATTSIM_TESTS_BDOT_H

#ifdef __cplusplus
extern "C" {
#endif

/* The dipole command m_out[3] [A m^2] of the law above. */
void bdot_command(const double B_prev[3], const double B_now[3], double period, double gain, double m_max,
                  double m_out[3]);

#ifdef __cplusplus
}
#endif

#endif /* ATTSIM_TESTS_BDOT_H */
