// 24 hours (--hours N; --quick: 1) of simulated barometer and vertical
// accelerometer through a five-level building, fed to one
// BarometricFloorEstimator and one ElevatorDetector as a logger would feed
// them, and scored against the simulator's truth.
//
// The day is built in chunks of 30 minutes, so only one chunk of samples is
// ever in memory: each has its own random script (stays, stairs, elevator
// rides to random other levels), barometer rate, noise and weather drift,
// and starts where the last one ended: same level, same base pressure, its
// timestamps shifted so both streams run on, continuous and increasing. The
// first chunk is the warm-up; allocations and resident memory are judged
// after it, so even the one-hour --quick run has a chunk to judge.
//
// The floor estimator sees every change of height, so an elevator ride is a
// change of floor to it as much as a staircase (floor_log labels such a
// transition "elevator" when a ride overlaps it). It is scored against both
// kinds; stairs alone would count every ride it saw as spurious.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "soak_report.hpp"
#include "travkit/floors/floors.hpp"
#include "travkit/sim/floors_trace_scoring.hpp"
#include "travkit/sim/floors_trace_sim.hpp"
#include "travkit/sim/noise.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

using travkit::floors::ElevatorRide;
using travkit::floors::FloorTransition;
using travkit::sim::FloorsTrace;
using travkit::sim::FloorsTraceSpec;
using travkit::sim::MoveKind;
using travkit::sim::TimedValue;
using travkit::sim::TruthTransition;
using Clock = std::chrono::steady_clock;

constexpr double kHourS = 3600.0;
constexpr double kChunkS = 1800.0;
/// [m] the building: a taller ground floor, then 3.5 m storeys.
constexpr std::array<double, 5> kLevelHeightsM = {0.0, 4.2, 7.7, 11.2, 14.7};
/// [s] shortest stay on a floor: the estimator needs its 10 s window plus
/// 3 s of quiet to end a transition and 30 s to learn a new floor.
constexpr double kMinStayS = 60.0;
constexpr double kMaxStayS = 300.0;  ///< [s] longest: about twenty changes of floor an hour
/// Room reserved for reports per chunk, far above what either block can
/// produce (~10 a chunk here), so storing them never allocates inside the
/// counted loops.
constexpr std::size_t kEventsPerChunk = 500;

/// One stay on a floor: walking with a pause of random length in between.
void add_stay(FloorsTraceSpec& spec, travkit::sim::NoiseSource& draw, double length_s) {
  const double walk_s = length_s * (0.2 + 0.3 * draw.uniform());
  const double stand_s = length_s * (0.1 + 0.2 * draw.uniform());
  spec.moves.push_back({MoveKind::kWalk, walk_s, 0});
  spec.moves.push_back({MoveKind::kStand, stand_s, 0});
  spec.moves.push_back({MoveKind::kWalk, length_s - walk_s - stand_s, 0});
}

/// [s] how long the script of `spec` lasts, laid out without sampling it.
double script_s(const FloorsTraceSpec& spec) {
  FloorsTrace layout;
  travkit::sim::build_motion(spec, layout);
  return layout.duration_s;
}

/// The chunk that starts on `start_level` at base pressure `base_pa` [Pa]:
/// stays and changes of floor (stairs or elevator, half and half, to any
/// other level) until the next one would not leave a last stay of
/// kMinStayS, then a last stay that makes the chunk exactly kChunkS.
FloorsTraceSpec chunk_spec(travkit::sim::NoiseSource& draw, int start_level, double base_pa, std::uint64_t seed) {
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * draw.uniform(); };
  FloorsTraceSpec spec;
  spec.level_heights_m.assign(kLevelHeightsM.begin(), kLevelHeightsM.end());
  spec.start_level = start_level;
  spec.base_pressure_pa = base_pa;
  spec.seed = seed;
  spec.pressure_rate_hz = between(10.0, 50.0);
  spec.pressure_noise_pa = between(1.0, 5.0);
  spec.drift_pa_per_hour = between(-100.0, 100.0);
  spec.climb_rate_mps = between(0.15, 0.35);
  spec.descent_rate_mps = between(0.20, 0.35);
  spec.elevator_speed_mps = between(1.0, 2.0);
  spec.elevator_accel_mps2 = between(0.7, 1.2);
  spec.step_amplitude_mps2 = between(1.0, 3.0);
  spec.step_frequency_hz = between(1.5, 2.2);
  spec.imu_rate_hz = 100.0;
  const int levels = static_cast<int>(spec.level_heights_m.size());
  int level = start_level;
  for (;;) {
    add_stay(spec, draw, between(kMinStayS, kMaxStayS));
    const MoveKind kind = draw.uniform() < 0.5 ? MoveKind::kStairs : MoveKind::kElevator;
    const int to = (level + 1 + static_cast<int>(draw.uniform() * (levels - 1))) % levels;
    spec.moves.push_back({kind, 0.0, to});
    if (script_s(spec) > kChunkS - kMinStayS) {
      spec.moves.resize(spec.moves.size() - 4);  // that stay and that change
      break;
    }
    level = to;
  }
  add_stay(spec, draw, kChunkS - script_s(spec));
  return spec;
}

/// Hands the allocator's cached free memory back to the system, so the
/// resident size shows what is alive: each chunk's trace buffers (~4 MB)
/// are freed, but glibc keeps such blocks mapped after the first chunk, and
/// how much it keeps depends on that chunk's sample rate, not on any leak.
void release_free_memory() {
#if defined(__GLIBC__)
  (void)malloc_trim(0);
#endif
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::vector<TruthTransition> of_kind(const std::vector<TruthTransition>& truth, MoveKind kind) {
  std::vector<TruthTransition> out;
  for (const TruthTransition& t : truth)
    if (t.kind == kind) out.push_back(t);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  soak::Options options(argc, argv, "soak_floors");
  const long long hours = options.count("hours", 24, 1);
  const auto chunks = static_cast<long long>(std::llround(double(hours) * kHourS / kChunkS));
  const auto seed = static_cast<std::uint64_t>(options.count("seed", 1, 1));
  options.finish();
  soak::Verdict verdict("soak_floors");

  travkit::floors::BarometricFloorEstimator estimator;
  travkit::floors::ElevatorDetector detector;
  std::vector<TruthTransition> truth;
  std::vector<FloorTransition> floor_events;
  std::vector<ElevatorRide> rides;
  floor_events.reserve(kEventsPerChunk * std::size_t(chunks));
  rides.reserve(kEventsPerChunk * std::size_t(chunks));

  travkit::sim::NoiseSource draw(travkit::sim::RangeNoise::none(), seed);
  soak::ResidentTracker resident;
  double t0_s = 0.0, base_pa = 101325.0, min_rate_hz = 1e9, max_rate_hz = 0.0, max_drift = 0.0;
  int level = 0;
  long long pressure_samples = 0, acc_samples = 0, warm_up_allocations = 0, later_allocations = 0;
  long long ride_pressure_rejected = 0;
  double estimator_ns = 0.0, detector_ns = 0.0;  // CPU time of the update loops
  const auto wall_start = Clock::now();

  for (long long chunk = 0; chunk < chunks; ++chunk) {
    {
      const FloorsTraceSpec spec = chunk_spec(draw, level, base_pa, seed * 1000003u + std::uint64_t(chunk));
      const FloorsTrace trace = travkit::sim::simulate_floors_trace(spec);
      for (TruthTransition t : trace.transitions) {
        t.t_start_s += t0_s;
        t.t_end_s += t0_s;
        truth.push_back(t);
      }
      min_rate_hz = std::min(min_rate_hz, spec.pressure_rate_hz);
      max_rate_hz = std::max(max_rate_hz, spec.pressure_rate_hz);
      max_drift = std::max(max_drift, std::abs(spec.drift_pa_per_hour));

      // Only the update loops are counted and timed, not the simulation.
      const travkit_testing::AllocationWindow estimator_window;
      const soak::CpuTimer estimator_timer;
      for (const TimedValue& p : trace.pressure) {
        const auto estimate = estimator.update(t0_s + p.t_s, p.value);
        if (estimate.transition) floor_events.push_back(*estimate.transition);
      }
      estimator_ns += estimator_timer.elapsed_ns();
      const long long estimator_allocations = estimator_window.count();

      // Both streams into the detector in time order, as a logger interleaves them.
      const travkit_testing::AllocationWindow detector_window;
      const soak::CpuTimer detector_timer;
      std::size_t next = 0;
      const auto feed_pressure_until = [&](double t_s) {
        for (; next < trace.pressure.size() && !(trace.pressure[next].t_s > t_s); ++next) {
          const TimedValue& p = trace.pressure[next];
          if (!travkit::floors::is_accepted(detector.update_pressure(t0_s + p.t_s, p.value))) ++ride_pressure_rejected;
        }
      };
      for (const TimedValue& a : trace.acc_z) {
        feed_pressure_until(a.t_s);
        const auto estimate = detector.update(t0_s + a.t_s, a.value);
        if (estimate.ride) rides.push_back(*estimate.ride);
      }
      feed_pressure_until(trace.duration_s);  // the rest of the chunk, before the next chunk's acceleration
      detector_ns += detector_timer.elapsed_ns();
      const long long detector_allocations = detector_window.count();

      (chunk == 0 ? warm_up_allocations : later_allocations) += estimator_allocations + detector_allocations;
      pressure_samples += static_cast<long long>(trace.pressure.size());
      acc_samples += static_cast<long long>(trace.acc_z.size());
      if (!trace.transitions.empty()) level = trace.transitions.back().to_level;
      base_pa += spec.drift_pa_per_hour * trace.duration_s / kHourS;
      t0_s += trace.duration_s;
    }
    release_free_memory();
    if (chunk == 0) {
      resident.mark_warm();
    } else {
      resident.sample();
    }
  }
  const double wall_s = seconds(Clock::now() - wall_start);

  using travkit::sim::FloorTruth;
  const std::vector<TruthTransition> stairs = of_kind(truth, MoveKind::kStairs);
  const std::vector<TruthTransition> elevator = of_kind(truth, MoveKind::kElevator);
  const auto floors = travkit::sim::score_floor_transitions(truth, floor_events, FloorTruth::kStairsAndElevator);
  const auto floors_stairs = travkit::sim::score_floor_transitions(stairs, floor_events, FloorTruth::kStairsOnly);
  const auto floors_elevator = travkit::sim::score_floor_transitions(elevator, floor_events, FloorTruth::kStairsAndElevator);
  const auto ride_score = travkit::sim::score_elevator_rides(truth, rides);
  const auto& es = estimator.stats();
  const auto& ds = detector.stats();
  const std::size_t floors_kept = estimator.mixture().floors().size();
  std::vector<bool> visited(kLevelHeightsM.size(), false);
  visited[0] = true;  // the day starts on level 0
  for (const TruthTransition& t : truth) visited[std::size_t(t.to_level)] = true;
  const auto levels_visited = static_cast<std::size_t>(std::count(visited.begin(), visited.end(), true));
  // The truth and the reports kept for scoring grow with the run (~130 bytes
  // per change of floor); they are the soak's, not the blocks', memory.
  const long records_kib = static_cast<long>(truth.capacity() * sizeof(TruthTransition) +
                                             floor_events.size() * sizeof(FloorTransition) +
                                             rides.size() * sizeof(ElevatorRide)) / 1024;
  const auto per_update_ns = [](double ns, long long n) { return n > 0 ? ns / double(n) : 0.0; };

  verdict.figure("hours", t0_s / kHourS);
  verdict.figure("seed", seed);
  verdict.figure("chunks", chunks);
  verdict.figure("pressure samples", pressure_samples);
  verdict.figure("acceleration samples", acc_samples);
  verdict.figure("pressure rate [Hz]", std::to_string(min_rate_hz) + " to " + std::to_string(max_rate_hz));
  verdict.figure("largest |drift| [Pa/h]", max_drift);
  verdict.figure("true transitions (stairs, elevator)",
                 std::to_string(stairs.size()) + ", " + std::to_string(elevator.size()));
  verdict.figure("estimator found/missed/spurious (all changes)",
                 std::to_string(floors.found) + "/" + std::to_string(floors.missed) + "/" + std::to_string(floors.spurious));
  verdict.figure("estimator stairs found/missed", std::to_string(floors_stairs.found) + "/" + std::to_string(floors_stairs.missed));
  verdict.figure("estimator elevator found/missed",
                 std::to_string(floors_elevator.found) + "/" + std::to_string(floors_elevator.missed));
  verdict.figure("estimator max height error [m]", floors.max_height_error_m);
  verdict.figure("estimator ids consistent", floors.ids_consistent ? "yes" : "no");
  verdict.figure("estimator floors (levels visited)", std::to_string(floors_kept) + " (" + std::to_string(levels_visited) + ")");
  verdict.figure("estimator returns to same floor", es.returns_to_same_floor);
  verdict.figure("estimator gaps, rejected",
                 std::to_string(es.gaps) + ", " +
                     std::to_string(es.rejected_not_finite + es.rejected_out_of_range + es.rejected_time + es.stuck));
  verdict.figure("detector rides found/missed/spurious", std::to_string(ride_score.found) + "/" +
                                                             std::to_string(ride_score.missed) + "/" +
                                                             std::to_string(ride_score.spurious));
  verdict.figure("detector max height error [m]", ride_score.max_height_error_m);
  verdict.figure("detector max height error [share of height]", ride_score.max_height_error_ratio);
  verdict.figure("detector max start/end error [s]", ride_score.max_time_error_s);
  verdict.figure("detector dropped (moving, shape, low, barometer)",
                 std::to_string(ds.dropped_moving) + ", " + std::to_string(ds.dropped_shape) + ", " +
                     std::to_string(ds.dropped_low) + ", " + std::to_string(ds.dropped_barometer));
  verdict.figure("detector gaps, rejected (acceleration, pressure)",
                 std::to_string(ds.gaps) + ", " + std::to_string(ds.rejected) + ", " + std::to_string(ride_pressure_rejected));
  verdict.figure("RSS after the warm-up chunk [kiB]", resident.warm_kib());
  verdict.figure("RSS max growth after it [kiB]", resident.growth_kib());
  verdict.figure("of which the soak's own records may take [kiB]", records_kib);
  verdict.figure("peak RSS, traces included [kiB]", soak::peak_resident_kib());
  verdict.figure("allocations in the update loops, warm-up chunk", warm_up_allocations);
  verdict.figure("allocations in the update loops, after it", later_allocations);
  verdict.figure("estimator CPU ns per update", per_update_ns(estimator_ns, pressure_samples));
  verdict.figure("detector CPU ns per update (pressure and acceleration)",
                 per_update_ns(detector_ns, pressure_samples + acc_samples));
  verdict.figure("wall time [s]", wall_s);

  verdict.check(es.accepted == std::size_t(pressure_samples) && ds.accepted == std::size_t(acc_samples) &&
                    ride_pressure_rejected == 0 && es.gaps == 0 && ds.gaps == 0,
                "every sample accepted, no gap: the chunks join into continuous, increasing streams");
  verdict.check(!stairs.empty() && !elevator.empty(), "the day holds stairs and elevator rides");
  verdict.check(floors_stairs.missed == 0, "estimator: every true stairs transition found");
  verdict.check(floors_elevator.missed == 0, "estimator: every elevator change of floor found");
  verdict.check(floors.spurious == 0, "estimator: no spurious transition");
  verdict.check(floors.ids_consistent, "estimator: each level kept one floor id, each id one level");
  verdict.check(floors_kept == levels_visited, "estimator: one floor per level visited");
  // The bounds the tests hold on the paper's traces (docs/floors.md, "Measured").
  verdict.check(floors.max_height_error_m < 1.0, "estimator: heights within 1 m");
  verdict.check(ride_score.missed == 0, "detector: every elevator ride found");
  verdict.check(ride_score.max_height_error_ratio <= 0.10, "detector: heights within 10 percent");
  verdict.check(ride_score.spurious == 0, "detector: no spurious ride");
  verdict.check(chunks > 1 && later_allocations == 0, "no allocation in the update loops after the warm-up chunk");
  verdict.check_resident(chunks > 1 && resident.warm_kib() > 0 && resident.growth_kib() < 1024 + records_kib,
                         "RSS grew by less than 1 MiB after the warm-up chunk, beyond the soak's own records");
  return verdict.exit_code();
}
