// Scores the barometric floor estimator on many seeded simulated traces
// drawn across the conditions real recordings show: 1-50 Hz, 0.5-8 Pa of
// noise, weather drift of up to 100 Pa/h, slow walkers (0.05-0.15 m/s of
// height) and brisk ones, elevators of 1-6 m/s with stops of 3-20 s
// between rides, a hand-held phone's jitter, runs of missing samples, logs
// that stop mid-transition, and hours on one floor. Prints the table of
// docs/floors.md and exits 1 when a target is missed.
//
//   floor_trace_eval [--traces N] [--seed S] [--verbose] [--explain]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "cli.hpp"
#include "travkit/floors/floors.hpp"
#include "travkit/sim/floors_trace_scoring.hpp"
#include "travkit/sim/floors_trace_sim.hpp"
#include "travkit/sim/noise.hpp"

namespace {

using travkit::sim::FloorsTraceSpec;
using travkit::sim::MoveKind;

constexpr const char* kHelp = R"(usage: floor_trace_eval [--traces N] [--seed S] [--verbose] [--explain]

Runs the barometric floor estimator (with finish() at the end of each log)
over N seeded simulated traces (default 1000) and scores it against their
ground truth: transitions found (an event ending between the true start
and 60 s after the true end; a log cut mid-transition must give a
tentative event), heights within 10% or 0.5 m, elevator rides labelled
elevator and stairs labelled stairs, floor ids consistent, and spurious
events per 24 h of data. Exit status 0 when every target is met (found
>= 99%, elevator rides labelled >= 95%, <= 1 spurious per 24 h), 1 when
one is missed, 2 for bad arguments.

  --traces N   traces to run, in [1, 100000] (default 1000)
  --seed S     first seed (default 1)
  --verbose    one line per trace
  --explain    truth and events of every trace with a miss, a spurious event,
               a wrong label or inconsistent ids
)";

struct Options {
  int traces = 1000;
  std::uint64_t seed = 1;
  bool verbose = false, explain = false;
  bool help = false;
};

/// A uniform draw in [lo, hi) and a log-uniform one, from the trace's own stream.
struct Draw {
  travkit::sim::NoiseSource noise;
  double uniform(double lo, double hi) { return lo + (hi - lo) * noise.uniform(); }
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, noise.uniform()); }
  bool chance(double p) { return noise.uniform() < p; }
  int integer(int lo, int hi) { return lo + static_cast<int>(std::floor(noise.uniform() * (hi - lo + 1))); }
};

/// What kind of trace a seed gives: mostly multi-floor days, some hours on one floor.
FloorsTraceSpec draw_spec(std::uint64_t seed, bool& single_floor) {
  Draw d{travkit::sim::NoiseSource(travkit::sim::RangeNoise::none(), seed * 7919 + 17)};
  FloorsTraceSpec spec;
  spec.seed = seed;
  spec.pressure_rate_hz = d.log_uniform(1.0, 50.0);
  spec.pressure_noise_pa = d.log_uniform(0.5, 8.0);
  spec.quantisation_pa = d.chance(0.5) ? 1.0 : 0.1;
  spec.drift_pa_per_hour = d.uniform(-100.0, 100.0);
  spec.timestamp_jitter = d.uniform(0.0, 0.3);
  spec.imu_rate_hz = 0.0;  // the barometer alone
  if (d.chance(0.3)) {
    spec.hand_jitter_m = d.uniform(0.02, 0.15);
    spec.hand_jitter_time_s = d.uniform(1.0, 3.0);
  }
  single_floor = d.chance(0.1);
  const int levels = d.integer(3, 12);
  spec.level_heights_m = {0.0};
  for (int k = 1; k < levels; ++k) spec.level_heights_m.push_back(spec.level_heights_m.back() + d.uniform(2.8, 4.5));
  spec.start_level = d.integer(0, levels - 1);
  // Slow walkers: 0.05-0.15 m/s of height on average, landings included,
  // so their flights go a little faster.
  const bool slow = d.chance(0.3);
  spec.landing_s = d.uniform(1.5, 4.0);
  spec.climb_rate_mps = slow ? d.uniform(0.06, 0.16) : d.uniform(0.15, 0.35);
  spec.descent_rate_mps = slow ? d.uniform(0.06, 0.16) : d.uniform(0.15, 0.4);
  spec.elevator_speed_mps = d.uniform(1.0, 6.0);
  spec.elevator_accel_mps2 = d.uniform(0.6, 1.3);
  spec.door_wait_s = d.uniform(1.5, 10.0);  // a stop between two rides is two waits: 3-20 s
  if (single_floor) {
    spec.moves.push_back({MoveKind::kWalk, d.uniform(3600.0, 7200.0), 0});
    return spec;
  }
  int level = spec.start_level;
  const int changes = d.integer(3, 10);
  spec.moves.push_back({MoveKind::kWalk, d.uniform(30.0, 120.0), 0});
  for (int k = 0; k < changes; ++k) {
    int to = d.integer(0, levels - 2);
    if (to >= level) ++to;
    const bool ride = d.chance(0.4);
    spec.moves.push_back({ride ? MoveKind::kElevator : MoveKind::kStairs, 0.0, to});
    level = to;
    // Back-to-back rides: the car stops (door waits on either side) and goes on.
    if (!(ride && d.chance(0.3))) spec.moves.push_back({d.chance(0.5) ? MoveKind::kWalk : MoveKind::kStand, d.uniform(20.0, 240.0), 0});
  }
  // Missing samples, shorter than the estimator's bridge.
  if (d.chance(0.3))
    for (int k = d.integer(1, 3); k > 0; --k) spec.nan_runs.push_back({d.uniform(0.0, 1500.0), d.uniform(1.0, 20.0)});
  return spec;
}

struct Tally {
  int traces = 0, truth = 0, found = 0, ride_truth = 0, ride_labelled = 0, stairs_truth = 0, stairs_labelled = 0;
  int height_ok = 0, cut_truth = 0, cut_found = 0, spurious = 0, inconsistent = 0;
  double hours = 0.0;
};

int run(const Options& o) {
  Tally tally;
  for (int k = 0; k < o.traces; ++k) {
    const std::uint64_t seed = o.seed + std::uint64_t(k);
    bool single_floor = false;
    FloorsTraceSpec spec = draw_spec(seed, single_floor);
    {
      // One trace in five stops during its last transition or within 3 s of its end.
      Draw d{travkit::sim::NoiseSource(travkit::sim::RangeNoise::none(), seed * 104729 + 5)};
      if (!single_floor && d.chance(0.2)) {
        const auto full = travkit::sim::simulate_floors_trace(spec);
        if (!full.transitions.empty()) {
          const auto& last = full.transitions.back();
          spec.end_s = d.chance(0.5) ? d.uniform(last.t_start_s + 0.3 * (last.t_end_s - last.t_start_s), last.t_end_s)
                                     : last.t_end_s + d.uniform(0.5, 3.0);
        }
      }
    }
    const auto trace = travkit::sim::simulate_floors_trace(spec);
    travkit::floors::BarometricFloorEstimator estimator;
    std::vector<travkit::floors::FloorTransition> events;
    for (const auto& s : trace.pressure)
      if (const auto e = estimator.update(s.t_s, s.value); e.transition) events.push_back(*e.transition);
    if (const auto last = estimator.finish()) events.push_back(*last);

    const auto score = travkit::sim::score_floor_transitions(trace, events, travkit::sim::FloorTruth::kStairsAndElevator, 60.0);
    ++tally.traces;
    tally.hours += trace.duration_s / 3600.0;
    tally.truth += score.truth;
    tally.found += score.found;
    tally.spurious += score.spurious;
    tally.inconsistent += score.ids_consistent ? 0 : 1;
    for (std::size_t t = 0; t < trace.transitions.size(); ++t) {
      const auto& truth = trace.transitions[t];
      const int e = score.event_of_truth[t];
      const bool ride = truth.kind == MoveKind::kElevator;
      // A ride cut before it reached speed, or with little height left, is not judged on its label.
      const bool judged = !truth.cut;
      if (judged) ++(ride ? tally.ride_truth : tally.stairs_truth);
      if (truth.cut) ++tally.cut_truth;
      if (e < 0) continue;
      const auto& ev = events[std::size_t(e)];
      if (truth.cut && ev.tentative) ++tally.cut_found;
      if (judged && ride && ev.kind == travkit::floors::TransitionKind::kElevator) ++tally.ride_labelled;
      if (judged && !ride && ev.kind == travkit::floors::TransitionKind::kStairs) ++tally.stairs_labelled;
      const double error = std::abs(ev.height_change_m - truth.height_m);
      if (error <= std::max(0.5, 0.1 * std::abs(truth.height_m))) ++tally.height_ok;
    }
    int mislabelled = 0;
    for (std::size_t t = 0; t < trace.transitions.size(); ++t) {
      const int e = score.event_of_truth[t];
      if (e >= 0 && !trace.transitions[t].cut &&
          (trace.transitions[t].kind == MoveKind::kElevator) != (events[std::size_t(e)].kind == travkit::floors::TransitionKind::kElevator))
        ++mislabelled;
    }
    if (o.verbose || score.missed > 0 || score.spurious > 0 || (o.explain && (mislabelled > 0 || !score.ids_consistent))) {
      std::printf("# seed %llu: %.1f Hz, %.1f Pa, drift %+.0f Pa/h, jitter %.2f m, climb %.2f m/s, ride %.1f m/s, "
                  "%zu NaN runs%s%s: %d of %d found, %d spurious\n",
                  static_cast<unsigned long long>(seed), spec.pressure_rate_hz, spec.pressure_noise_pa,
                  spec.drift_pa_per_hour, spec.hand_jitter_m, spec.climb_rate_mps, spec.elevator_speed_mps,
                  spec.nan_runs.size(), single_floor ? ", one floor" : "", spec.end_s > 0.0 ? ", cut" : "", score.found,
                  score.truth, score.spurious);
      if (o.explain) {
        for (std::size_t t = 0; t < trace.transitions.size(); ++t) {
          const auto& tr = trace.transitions[t];
          std::printf("#   truth %7.1f-%7.1f %s %d->%d %+6.2f m%s -> event %d\n", tr.t_start_s, tr.t_end_s,
                      tr.kind == MoveKind::kElevator ? "ride  " : "stairs", tr.from_level, tr.to_level, tr.height_m,
                      tr.cut ? " (cut)" : "", score.event_of_truth[t]);
        }
        for (std::size_t e = 0; e < events.size(); ++e) {
          const auto& ev = events[e];
          std::printf("#   event %zu %7.1f-%7.1f %s %d->%d %+6.2f m peak %.2f avg %.2f%s\n", e, ev.t_start_s, ev.t_end_s,
                      ev.kind == travkit::floors::TransitionKind::kElevator ? "ride  " : "stairs", ev.from_floor,
                      ev.to_floor, ev.height_change_m, ev.peak_speed_mps, ev.average_speed_mps,
                      ev.tentative ? " tentative" : "");
        }
      }
    }
  }
  const auto share = [](int a, int b) { return b > 0 ? 100.0 * double(a) / double(b) : 100.0; };
  const double found = share(tally.found, tally.truth), rides = share(tally.ride_labelled, tally.ride_truth);
  const double per_day = tally.hours > 0.0 ? double(tally.spurious) / tally.hours * 24.0 : 0.0;
  std::printf("measure,value,target\n");
  std::printf("traces,%d (%.1f h of data),\n", tally.traces, tally.hours);
  std::printf("transitions found,%.2f%% (%d of %d),>= 99%%\n", found, tally.found, tally.truth);
  std::printf("heights within 10%% or 0.5 m,%.2f%% of found,\n", share(tally.height_ok, tally.found));
  std::printf("elevator rides labelled elevator,%.2f%% (%d of %d),>= 95%%\n", rides, tally.ride_labelled, tally.ride_truth);
  std::printf("stairs labelled stairs,%.2f%% (%d of %d),\n", share(tally.stairs_labelled, tally.stairs_truth),
              tally.stairs_labelled, tally.stairs_truth);
  std::printf("logs cut mid-transition reported as tentative,%.2f%% (%d of %d),\n", share(tally.cut_found, tally.cut_truth),
              tally.cut_found, tally.cut_truth);
  std::printf("spurious events,%.2f per 24 h (%d),<= 1 per 24 h\n", per_day, tally.spurious);
  std::printf("traces with inconsistent floor ids,%d,\n", tally.inconsistent);
  const bool met = found >= 99.0 && rides >= 95.0 && per_day <= 1.0;
  std::printf("# %s\n", met ? "all targets met" : "a target was missed");
  return met ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("floor_trace_eval", travkit_examples::kInputErrors, [&] {
    Options o;
    travkit_examples::parse_flags(
        argc, argv,
        [&](const std::string& flag) {
          if (flag == "--verbose") return o.verbose = true;
          if (flag == "--explain") return o.explain = true;
          if (flag == "-h" || flag == "--help") return o.help = true;
          return false;
        },
        [](const std::string& flag) { return flag == "--traces" || flag == "--seed"; },
        [&](const std::string& flag, const std::string& v) {
          if (flag == "--traces") o.traces = int(travkit_examples::parse_in_range(flag, v, 1.0f, 100000.0f));
          if (flag == "--seed") o.seed = travkit_examples::parse_seed(flag, v);
        });
    return o.help ? travkit_examples::print_help(kHelp) : run(o);
  });
}
