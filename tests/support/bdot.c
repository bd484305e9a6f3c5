/* bdot.c — see bdot.h. */
#include "support/bdot.h"

void bdot_command(const double B_prev[3], const double B_now[3], double period, double gain, double m_max,
                  double m_out[3]) {
  int i;
  for (i = 0; i < 3; ++i) {
    double m = -gain * (B_now[i] - B_prev[i]) / period;
    if (m > m_max) m = m_max;
    if (m < -m_max) m = -m_max;
    m_out[i] = m;
  }
}
