// Per-sample cost of the floor detectors (paper 001, Sec. V-C and V-D) on
// simulated traces of growing length: constant per sample (Complexity
// should come out O(N) for the whole trace, i.e. O(1) per sample). The
// baseline in the same binary is the 0.1 Hz low-pass alone.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "travkit/floors/floors.hpp"
#include "travkit/sim/floors_paper_traces.hpp"

namespace {

using travkit::sim::TimedValue;

/// A trace of `period_s` [s] repeated to `samples` samples, times kept increasing.
std::vector<TimedValue> repeat(const std::vector<TimedValue>& once, double period_s, std::size_t samples) {
  std::vector<TimedValue> out;
  out.reserve(samples);
  for (std::size_t k = 0; out.size() < samples; ++k) {
    for (const TimedValue& s : once) {
      if (out.size() == samples) break;
      out.push_back({s.t_s + double(k) * (period_s + 1.0), s.value});
    }
  }
  return out;
}

const travkit::sim::FloorsTrace& paper31() {
  static const travkit::sim::FloorsTrace trace = travkit::sim::simulate_floors_trace(travkit::sim::paper31_trace_spec(1));
  return trace;
}

const travkit::sim::FloorsTrace& elevator10() {
  static const travkit::sim::FloorsTrace trace = travkit::sim::simulate_floors_trace(travkit::sim::elevator10_trace_spec(1));
  return trace;
}

/// Times `run(samples)`, `samples` being `once` repeated to state.range(0)
/// samples, and reports it per sample; `run` returns what DoNotOptimize keeps.
template <class Run>
void time_per_sample(benchmark::State& state, const std::vector<TimedValue>& once, double period_s, Run run) {
  const auto samples = repeat(once, period_s, std::size_t(state.range(0)));
  for (auto _ : state) {
    auto result = run(samples);
    benchmark::DoNotOptimize(result);
  }
  const std::size_t n = samples.size();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.SetComplexityN(static_cast<std::int64_t>(n));
  state.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_LowPass_Baseline(benchmark::State& state) {
  time_per_sample(state, paper31().pressure, paper31().duration_s, [](const std::vector<TimedValue>& samples) {
    travkit::floors::LowPassFilter filter(0.1);
    double previous = samples.front().t_s, sum = 0.0;
    for (const TimedValue& s : samples) {
      sum += filter.update(s.value, s.t_s - previous);
      previous = s.t_s;
    }
    return sum;
  });
}

void BM_FloorEstimator_Paper31(benchmark::State& state) {
  time_per_sample(state, paper31().pressure, paper31().duration_s, [](const std::vector<TimedValue>& samples) {
    travkit::floors::BarometricFloorEstimator estimator;
    std::size_t events = 0;
    for (const TimedValue& s : samples) events += estimator.update(s.t_s, s.value).transition ? 1 : 0;
    return events;
  });
}

void BM_ElevatorDetector_Elevator10(benchmark::State& state) {
  time_per_sample(state, elevator10().acc_z, elevator10().duration_s, [](const std::vector<TimedValue>& samples) {
    travkit::floors::ElevatorDetector detector;
    std::size_t rides = 0;
    for (const TimedValue& s : samples) rides += detector.update(s.t_s, s.value).ride ? 1 : 0;
    return rides;
  });
}

}  // namespace

BENCHMARK(BM_LowPass_Baseline)->RangeMultiplier(4)->Range(1 << 12, 1 << 20)->Complexity();
BENCHMARK(BM_FloorEstimator_Paper31)->RangeMultiplier(4)->Range(1 << 12, 1 << 20)->Complexity();
BENCHMARK(BM_ElevatorDetector_Elevator10)->RangeMultiplier(4)->Range(1 << 12, 1 << 20)->Complexity();
