// demo_main.cpp — propagates the default satellite for 10 orbits and prints its attitude once per orbit.
#include <cmath>
#include <cstdio>

#include "attsim/sim/simulator.hpp"
#include "default_satellite.hpp"

int main() {
  const attsim::SimulatorParams<double> p = attsim::host::default_satellite<double>();
  attsim::Simulator<double> sim;
  const attsim::Status s = sim.init(p);
  if (s != attsim::Status::ok) {
    std::fprintf(stderr, "attsim-demo: init failed: %s\n", attsim::status_name(s));
    return 1;
  }
  const double period = 2.0 * attsim::Constants<double>::pi / p.orbit.rate();
  const auto steps_per_orbit = static_cast<std::uint32_t>(std::lround(period / p.dt));
  double e0 = 0.0;
  sim.energy(e0);
  std::printf("attsim demo: default 3U CubeSat, 500 km equatorial, magnet + shell + gravity gradient + drag\n");
  std::printf("orbit period %.1f s, dt %.2f s, %u steps per orbit\n\n", period, p.dt, steps_per_orbit);
  std::printf("%5s %10s %10s %10s %10s %13s\n", "orbit", "t [s]", "pitch[deg]", "yaw [deg]", "roll [deg]", "E [J]");
  const double r2d = 180.0 / attsim::Constants<double>::pi;
  for (int orbit = 0; orbit <= 10; ++orbit) {
    if (orbit > 0) {
      const attsim::Status st = sim.step(steps_per_orbit);
      if (st != attsim::Status::ok) {
        std::fprintf(stderr, "attsim-demo: step failed: %s\n", attsim::status_name(st));
        return 1;
      }
    }
    const attsim::Vec3<double> a = sim.angles();
    double e = 0.0;
    sim.energy(e);
    std::printf("%5d %10.1f %10.4f %10.4f %10.4f %13.6e\n", orbit, sim.time(), a(0) * r2d, a(1) * r2d,
                a(2) * r2d, e);
  }
  double e1 = 0.0;
  sim.energy(e1);
  std::printf("\nJacobi integral relative drift over 10 orbits: %.3e\n", (e1 - e0) / std::fabs(e0));
  return 0;
}
