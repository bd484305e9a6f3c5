// firmware_run.cpp — run_firmware over the scenario's simulator in float or double.
#include "cli/firmware_run.hpp"

#include "attsim/sim/simulator.hpp"
#include "cli/interrupt.hpp"
#include "scenario/scenario_simulator.hpp"
#include "scenario/step_span.hpp"

namespace attsim::cli {
namespace {

template <typename Sim>
FirmwareRunStatus run_with(const host::Scenario& s, const ReportSink& sink, const ProgressSink& progress) {
  Sim sim;
  FirmwareRunStatus r;
  r.status = host::init_from(sim, s);
  if (r.status != Status::ok) return r;
  const std::uint64_t per = host::steps_per_output(s);
  const std::uint64_t total = host::total_steps(s);
  const std::uint64_t reports = total / per;
  if (!sink(0, host::report_of(sim))) return r;
  for (std::uint64_t k = 1; k <= reports; ++k) {
    const host::SpanResult span = host::step_span(sim, per, [] { return interrupt_signal() != 0; });
    if (span.stopped || span.status != Status::ok) {
      r.report = k;
      r.interrupted = span.stopped;
      r.status = span.status;
      return r;
    }
    const bool more = sink(k, host::report_of(sim));
    if (progress) progress(k * per, total);
    r.report = k;
    if (!more) return r;
  }
  return r;
}

template <typename T>
FirmwareRunStatus run_as(const host::Scenario& s, const ReportSink& sink, const ProgressSink& progress) {
  return host::with_scenario_simulator<T>(
      s, [&](auto tag) { return run_with<typename decltype(tag)::type>(s, sink, progress); });
}

}  // namespace

FirmwareRunStatus run_firmware(const host::Scenario& s, host::Scalar scalar, const ReportSink& sink,
                               const ProgressSink& progress) {
  return scalar == host::Scalar::float32 ? run_as<float>(s, sink, progress) : run_as<double>(s, sink, progress);
}

}  // namespace attsim::cli
