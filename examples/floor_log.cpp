// Runs travkit's floor detectors over a recorded barometer log (and, if
// given, a vertical accelerometer log) or over a simulated trace, and prints
// one line per change of floor, then a summary.
//
//   floor_log --pressure FILE [--hpa|--mbar] [--acc FILE] [--png out.png]
//   floor_log --simulate paper31|elevator10|flat [--seed N] [--noise-pa X]
//             [--drift-pa-per-hour X] [--write-csv FILE] [--write-acc-csv FILE] [--png out.png]
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "input_checks.hpp"
#include "png_writer.hpp"
#include "travkit/floors/floors.hpp"
#include "travkit/sim/floors_paper_traces.hpp"
#include "travkit/viz/image.hpp"

namespace {

using travkit::floors::SampleStatus;
using travkit::sim::TimedValue;
using travkit_examples::number_text;
using travkit_examples::UnusableInput;
using travkit_examples::UsageError;

constexpr const char* kHelp = R"(usage: floor_log --pressure FILE [options]
       floor_log --simulate paper31|elevator10|flat [options]

Detects changes of floor (paper 001, Sec. V-C to V-E): the barometric
Gaussian-mixture estimator on the pressure, and elevator rides from the
vertical acceleration when --acc is given (or the trace is simulated).

input
  --pressure FILE        CSV of time_s,pressure_pa (a header line is optional; '#' lines are skipped)
  --hpa, --mbar          the pressure column is in hPa (= mbar), not Pa
  --acc FILE             CSV of time_s,acc_z_mps2 (vertical, up positive, gravity in or out)
  --simulate NAME        a simulated trace instead: paper31 (3 floors, 18 staircase traversals,
                         31 min), elevator10 (10 floors by elevator, 35 min), flat (1 h, one floor)
  --seed N               simulation seed (default 1)
  --noise-pa X           simulated barometer noise, RMS, in [0, 1000] [Pa] (default 3)
  --drift-pa-per-hour X  simulated weather drift [Pa/h] (default 0)
outputs
  --write-csv FILE       write the pressure trace used as time_s,pressure_pa
  --write-acc-csv FILE   write the acceleration trace used as time_s,acc_z_mps2
  --png FILE             pressure, filtered pressure, state and floor ids against time (paper Fig. 5)
  -h, --help             this text

stdout: the header line t_start,t_end,event,from_floor,to_floor,height_m,tentative,evidence,
peak_speed_mps, one line per event (event stairs or elevator; floor ids are unique per floor,
in order of discovery, -1 when unknown; height in metres, up positive; tentative 1 when the
log ended or broke off before the new level held; evidence: what labelled the event, the
barometer's vertical speed (speed), the accelerometer, or both; the fastest vertical speed
over 3 s), then summary lines starting with '#', among them the state at the end of the log.
Exit status: 0 on success; 1 when no floor could be found because no sample
was usable (stderr names the likely cause: hPa without --hpa, timestamps in
milliseconds, an empty file, ...), when no acceleration sample was usable,
or when an output file cannot be written; 2 for bad arguments or an
unreadable or malformed input file.
)";

struct Options {
  std::string pressure_path, acc_path, simulate, write_csv, write_acc_csv, png_path;
  bool hpa = false, help = false;
  std::uint64_t seed = 1;
  double noise_pa = 3.0, drift_pa_per_hour = 0.0;
};

Options parse_args(int argc, char** argv) {
  Options o;
  travkit_examples::parse_flags(
      argc, argv,
      [&](const std::string& flag) {
        if (flag == "--hpa" || flag == "--mbar") return o.hpa = true;
        if (flag == "-h" || flag == "--help") return o.help = true;
        return false;
      },
      [](const std::string& flag) {
        for (const char* f : {"--pressure", "--acc", "--simulate", "--seed", "--noise-pa", "--drift-pa-per-hour",
                              "--write-csv", "--write-acc-csv", "--png"})
          if (flag == f) return true;
        return false;
      },
      [&](const std::string& flag, const std::string& v) {
        if (flag == "--pressure") o.pressure_path = v;
        if (flag == "--acc") o.acc_path = v;
        if (flag == "--write-csv") o.write_csv = v;
        if (flag == "--write-acc-csv") o.write_acc_csv = v;
        if (flag == "--png") o.png_path = v;
        if (flag == "--simulate") {
          if (v != "paper31" && v != "elevator10" && v != "flat")
            throw UsageError("--simulate: '" + v + "' must be paper31, elevator10 or flat");
          o.simulate = v;
        }
        if (flag == "--seed") o.seed = travkit_examples::parse_seed(flag, v);
        if (flag == "--noise-pa") o.noise_pa = double(travkit_examples::parse_in_range(flag, v, 0.0f, 1000.0f));
        if (flag == "--drift-pa-per-hour") o.drift_pa_per_hour = double(travkit_examples::parse_float(flag, v));
      });
  if (o.help) return o;
  if (o.pressure_path.empty() == o.simulate.empty())
    throw UsageError("give exactly one of --pressure FILE and --simulate NAME (see --help)");
  if (!o.simulate.empty() && (o.hpa || !o.acc_path.empty()))
    throw UsageError("--hpa, --mbar and --acc apply to --pressure logs, not to --simulate");
  return o;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

/// A whole field as a number; "nan" and "inf" are numbers here (the detectors reject them).
bool parse_number(const std::string& text, double& value) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

/// Reads time,value rows. \throw UsageError when the file cannot be read or a
/// row is malformed, UnusableInput when it holds no row.
std::vector<TimedValue> read_csv(const std::string& path, double scale) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot open '" + path + "'");
  std::vector<TimedValue> rows;
  std::string line;
  std::size_t number = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto comma = t.find(',');
    TimedValue row;
    const bool ok = comma != std::string::npos && parse_number(t.substr(0, comma), row.t_s) &&
                    parse_number(t.substr(comma + 1, t.find(',', comma + 1) - comma - 1), row.value);
    if (!ok) {
      if (first_content) {  // a header line
        first_content = false;
        continue;
      }
      throw UsageError("'" + path + "' line " + std::to_string(number) + ": expected two numbers, got '" + t + "'");
    }
    first_content = false;
    row.value *= scale;
    rows.push_back(row);
  }
  if (in.bad()) throw UsageError("cannot read '" + path + "'");
  if (rows.empty()) {
    throw UnusableInput("'" + path + "' holds no samples (the file is empty, or a header and comments only)");
  }
  return rows;
}

void write_csv(const std::string& path, const char* header, const std::vector<TimedValue>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write '" + path + "'");
  std::fprintf(f, "%s\n", header);
  for (const TimedValue& r : rows) std::fprintf(f, "%.3f,%.2f\n", r.t_s, r.value);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write '" + path + "'");
}

struct Event {
  double t_start, t_end;
  bool elevator;
  int from, to;
  double height_m;
  bool tentative = false;
  bool by_speed = false;          ///< the barometer's vertical speed says elevator
  bool by_accelerometer = false;  ///< a ride of the accelerometer detector overlaps it
  double peak_speed_mps = 0.0;
};

/// Which evidence labelled the event: "speed" (the barometer's vertical
/// speed), "accelerometer", both, or "speed" for stairs (too slow for a ride).
const char* evidence_of(const Event& e) {
  if (e.by_speed && e.by_accelerometer) return "speed+accelerometer";
  if (e.by_accelerometer) return "accelerometer";
  return "speed";
}

/// Per-sample record for the picture.
struct Trace {
  std::vector<TimedValue> raw;
  std::vector<double> filtered;
  std::vector<travkit::floors::FloorState> state;
  std::vector<int> floor;
};

// ---------------------------------------------------------------- nothing usable

/// What the elevator detector did with the samples, from the status of each
/// (its ElevatorStats counts the rejected ones together).
struct StatusCounts {
  std::size_t accepted = 0, after_gap = 0, not_finite = 0, out_of_range = 0;
  void add(SampleStatus s) {
    accepted += travkit::floors::is_accepted(s) ? 1 : 0;
    after_gap += s == SampleStatus::kAcceptedAfterGap ? 1 : 0;
    not_finite += s == SampleStatus::kRejectedNotFinite ? 1 : 0;
    out_of_range += s == SampleStatus::kRejectedOutOfRange ? 1 : 0;
  }
};

std::vector<double> values_of(const std::vector<TimedValue>& rows) {
  std::vector<double> v;
  for (const TimedValue& r : rows) v.push_back(r.value);
  return v;
}
std::vector<double> times_of(const std::vector<TimedValue>& rows) {
  std::vector<double> t;
  for (const TimedValue& r : rows) t.push_back(r.t_s);
  return t;
}

/// What a median pressure `median_pa` outside [lo, hi] Pa suggests of the
/// file's unit, given the scale it was read with.
std::string pressure_unit_hint(double median_pa, double lo, double hi, bool hpa) {
  const auto plausible = [&](double pa) { return pa >= lo && pa <= hi; };
  if (!hpa && plausible(median_pa * 100.0)) return ": is the file in hPa? use --hpa";
  if (hpa && plausible(median_pa / 100.0)) return ": the file is in Pa already, drop --hpa";
  if (plausible(median_pa * (hpa ? 10.0 : 1000.0))) return ": is the file in kPa? floor_log reads Pa (hPa with --hpa)";
  return ": not a barometer's pressure in Pa" + std::string(hpa ? " or hPa" : "") + "?";
}

/// Why the barometric estimator found no floor in `pressure`, "" when it
/// found one. The counts are the estimator's; the likely cause comes from
/// the values and times themselves.
std::string why_no_floor(const Options& o, const std::vector<TimedValue>& pressure,
                             const travkit::floors::BarometricFloorEstimator& estimator, double usable_span_s) {
  if (!estimator.mixture().floors().empty()) return "";
  const travkit::floors::FloorEstimatorStats& st = estimator.stats();
  const travkit::floors::FloorEstimatorParams& p = estimator.params();
  const std::string source = o.simulate.empty() ? "'" + o.pressure_path + "': " : "the simulated trace: ";
  const std::string n = std::to_string(pressure.size());
  const bool from_file = o.simulate.empty();
  if (st.accepted == 0 && st.rejected_out_of_range >= st.rejected_not_finite) {
    const double median_pa = travkit_examples::median(values_of(pressure));
    const std::size_t out = st.rejected_out_of_range;
    return source + (out == pressure.size() ? "all " + n : std::to_string(out) + " of " + n) +
           " pressures out of range [" + number_text(p.min_pressure_pa) + ", " + number_text(p.max_pressure_pa) +
           "] Pa (median " + number_text(median_pa) + " Pa)" +
           (from_file ? pressure_unit_hint(median_pa, p.min_pressure_pa, p.max_pressure_pa, o.hpa) : "") +
           (st.rejected_not_finite > 0 ? "; " + std::to_string(st.rejected_not_finite) + " not finite" : "");
  }
  if (st.accepted == 0) return source + "all " + n + " samples have a NaN or infinite time or pressure";
  if (st.accepted >= 2 && st.gaps + 1 >= st.accepted) {
    return source + "every one of the " + std::to_string(st.accepted) + " usable samples restarted the estimator: " +
           travkit_examples::explain_long_steps(travkit_examples::median_step(times_of(pressure)), p.max_gap_s,
                                               "the estimator");
  }
  if (st.rejected_time > st.accepted) {
    return source + std::to_string(st.rejected_time) + " of " + n +
           " timestamps do not increase (repeated or backwards): is the first column the time in seconds, "
           "sorted?";
  }
  if (st.stuck > st.accepted) {
    return source + "the pressure did not change over " + std::to_string(st.stuck) + " of " + n +
           " samples (more than " + number_text(p.stuck_after_s) + " s): a stuck barometer?";
  }
  if (usable_span_s < p.window_s) {
    return source + "the " + std::to_string(st.accepted) + " usable samples span " + number_text(usable_span_s) +
           " s, less than the estimator's " + number_text(p.window_s) + " s window: no floor can be found";
  }
  return source + "no floor found in " + std::to_string(st.accepted) + " usable samples over " +
         number_text(usable_span_s) + " s: the pressure never held still for " + number_text(p.window_s) + " s";
}

/// Why no acceleration sample of `acc` could be used, "" when some could.
std::string why_no_acceleration(const Options& o, const std::vector<TimedValue>& acc, const StatusCounts& c,
                                const travkit::floors::ElevatorDetector& detector) {
  const travkit::floors::ElevatorParams& p = detector.params();
  const std::string source = o.simulate.empty() ? "'" + o.acc_path + "': " : "the simulated trace: ";
  const std::string n = std::to_string(acc.size());
  if (c.accepted == 0 && c.out_of_range >= c.not_finite) {
    return source + (c.out_of_range == acc.size() ? "all " + n : std::to_string(c.out_of_range) + " of " + n) +
           " accelerations beyond +-" + number_text(p.max_abs_acceleration_mps2) + " m/s^2 (median " +
           number_text(travkit_examples::median(values_of(acc))) +
           "): is the file in mg or cm/s^2? floor_log reads m/s^2";
  }
  if (c.accepted == 0) return source + "all " + n + " samples have a NaN or infinite time or acceleration";
  if (c.accepted >= 2 && c.after_gap + 1 >= c.accepted) {
    return source + "every one of the " + std::to_string(c.accepted) +
           " usable samples restarted the elevator detector: " +
           travkit_examples::explain_long_steps(travkit_examples::median_step(times_of(acc)), p.max_gap_s,
                                               "the detector");
  }
  return "";
}

// ---------------------------------------------------------------- picture

void draw_png(const std::string& path, const Trace& tr, const std::vector<Event>& events, int floors) {
  constexpr int kWidth = 1400, kPlotH = 360, kStateH = 40, kFloorH = 160, kPad = 20;
  const int height = kPad + kPlotH + kPad + kStateH + kPad + kFloorH + kPad;
  travkit::viz::RgbImage image(kWidth, height, travkit::viz::colors::kWhite);
  // The time axis spans the finite timestamps, whatever their order: a log
  // may hold NaN or backward times, which the estimator rejects.
  double t0 = 1e300, t1 = -1e300;
  for (const TimedValue& s : tr.raw) {
    if (!std::isfinite(s.t_s)) continue;
    t0 = std::min(t0, s.t_s);
    t1 = std::max(t1, s.t_s);
  }
  if (!(t1 >= t0)) t0 = t1 = 0.0;
  t1 = std::max(t1, t0 + 1.0);
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < tr.raw.size(); ++k) {
    if (!std::isfinite(tr.filtered[k])) continue;
    lo = std::min(lo, tr.filtered[k]);
    hi = std::max(hi, tr.filtered[k]);
  }
  if (!(hi > lo)) { lo -= 10.0; hi += 10.0; }
  const double margin = 0.15 * (hi - lo) + 5.0;
  lo -= margin;
  hi += margin;
  const auto col = [&](double t) { return kPad + int(std::lround((t - t0) / (t1 - t0) * (kWidth - 2 * kPad))); };
  const auto row = [&](double p) { return kPad + int(std::lround((hi - p) / (hi - lo) * kPlotH)); };
  const travkit::viz::Rgb frame{120, 120, 120}, raw{120, 160, 235}, filtered{10, 40, 140}, stairs{245, 140, 20},
      floor_green{30, 170, 60}, unknown{190, 190, 190}, ride{200, 40, 160}, tick{215, 215, 215};
  // Minute ticks on every panel.
  for (double t = std::ceil(t0 / 60.0) * 60.0; t <= t1; t += 60.0)
    image.line(col(t), kPad, col(t), height - kPad, tick);
  // Pressure: raw dots, filtered line (the paper's blue and green). Raw
  // readings beyond the plot (outliers, rejected junk) would land on the
  // other panels, and a huge one would overflow the pixel conversion.
  const auto drawable = [&](double t, double p) { return std::isfinite(t) && p >= lo && p <= hi; };
  for (const TimedValue& s : tr.raw)
    if (drawable(s.t_s, s.value)) image.set(col(s.t_s), row(s.value), raw);
  for (std::size_t k = 1; k < tr.raw.size(); ++k)
    if (drawable(tr.raw[k - 1].t_s, tr.filtered[k - 1]) && drawable(tr.raw[k].t_s, tr.filtered[k]))
      image.line(col(tr.raw[k - 1].t_s), row(tr.filtered[k - 1]), col(tr.raw[k].t_s), row(tr.filtered[k]), filtered);
  // State band: green on a floor, orange on stairs, grey unknown; elevator rides in magenta below.
  const int state_top = kPad + kPlotH + kPad;
  for (std::size_t k = 0; k < tr.raw.size(); ++k) {
    if (!std::isfinite(tr.raw[k].t_s)) continue;
    const auto s = tr.state[k];
    const auto c = s == travkit::floors::FloorState::kOnFloor ? floor_green
                   : s == travkit::floors::FloorState::kOnStairs ? stairs : unknown;
    const int x = col(tr.raw[k].t_s);
    image.line(x, state_top, x, state_top + kStateH * 2 / 3, c);
  }
  for (const Event& e : events)
    if (e.elevator)
      for (int x = col(e.t_start); x <= col(e.t_end); ++x) image.line(x, state_top + kStateH * 3 / 4, x, state_top + kStateH, ride);
  // Floor ids as a step plot, one row per id (id 0 at the bottom).
  const int floor_top = state_top + kStateH + kPad;
  const int rows = std::max(floors, 1);
  const auto floor_row = [&](int id) { return floor_top + kFloorH - int(std::lround((id + 0.5) * kFloorH / rows)); };
  for (int id = 0; id < rows; ++id) image.line(kPad, floor_row(id), kWidth - kPad, floor_row(id), tick);
  for (std::size_t k = 0; k < tr.raw.size(); ++k)
    if (tr.floor[k] >= 0 && std::isfinite(tr.raw[k].t_s)) image.dot(col(tr.raw[k].t_s), floor_row(tr.floor[k]), 1, floor_green);
  for (const Event& e : events)
    if (e.from >= 0 && e.to >= 0) image.line(col(e.t_end), floor_row(e.from), col(e.t_end), floor_row(e.to), e.elevator ? ride : stairs);
  for (int y0 : {kPad, state_top, floor_top}) {
    const int y1 = y0 == kPad ? kPad + kPlotH : y0 == state_top ? state_top + kStateH : floor_top + kFloorH;
    image.line(kPad, y0, kWidth - kPad, y0, frame);
    image.line(kPad, y1, kWidth - kPad, y1, frame);
    image.line(kPad, y0, kPad, y1, frame);
    image.line(kWidth - kPad, y0, kWidth - kPad, y1, frame);
  }
  travkit_examples::write_png(path, image);
}

// ---------------------------------------------------------------- run

Event event_of(const travkit::floors::FloorTransition& t) {
  Event e{t.t_start_s, t.t_end_s, t.kind == travkit::floors::TransitionKind::kElevator, t.from_floor, t.to_floor,
          t.height_change_m};
  e.tentative = t.tentative;
  e.by_speed = e.elevator;
  e.peak_speed_mps = t.peak_speed_mps;
  return e;
}

int run(const Options& o) {
  std::vector<TimedValue> pressure, acc;
  if (!o.simulate.empty()) {
    auto spec = o.simulate == "paper31"      ? travkit::sim::paper31_trace_spec(o.seed, o.noise_pa, o.drift_pa_per_hour)
                : o.simulate == "elevator10" ? travkit::sim::elevator10_trace_spec(o.seed, o.noise_pa, o.drift_pa_per_hour)
                                             : travkit::sim::flat_walk_trace_spec(o.seed, o.noise_pa, o.drift_pa_per_hour);
    auto trace = travkit::sim::simulate_floors_trace(spec);
    pressure = std::move(trace.pressure);
    acc = std::move(trace.acc_z);
  } else {
    pressure = read_csv(o.pressure_path, o.hpa ? 100.0 : 1.0);
    if (!o.acc_path.empty()) acc = read_csv(o.acc_path, 1.0);
  }
  if (o.simulate.empty()) {
    // A clock in milliseconds (or finer) since 1970 reads as a date after
    // the year 5000 in seconds; at 10 Hz it would pass for a logger that
    // samples every 100 s, which the estimator bridges.
    const double t = travkit_examples::median(times_of(pressure));
    if (t > 1e11) {
      const char* unit = t < 1e14 ? "milliseconds" : t < 1e17 ? "microseconds" : "nanoseconds";
      throw UnusableInput("'" + o.pressure_path + "': timestamps look like " + unit + " since 1970 (median " +
                          number_text(t) + ", after the year 5000 in seconds): give the time column in seconds");
    }
  }
  if (!o.write_csv.empty()) write_csv(o.write_csv, "time_s,pressure_pa", pressure);
  if (!o.write_acc_csv.empty()) write_csv(o.write_acc_csv, "time_s,acc_z_mps2", acc);

  travkit::floors::BarometricFloorEstimator estimator;
  std::vector<Event> events;
  Trace tr;
  tr.raw = pressure;
  double first_used_s = 0.0, last_used_s = 0.0;
  for (const TimedValue& s : pressure) {
    const auto e = estimator.update(s.t_s, s.value);
    if (travkit::floors::is_accepted(e.status)) {
      if (estimator.stats().accepted == 1) first_used_s = s.t_s;
      last_used_s = s.t_s;
    }
    tr.filtered.push_back(e.filtered_pa);
    tr.state.push_back(e.state);
    tr.floor.push_back(e.floor.value_or(-1));
    if (e.transition) events.push_back(event_of(*e.transition));
  }
  // The end of the log: a change of floor still being confirmed is
  // reported (tentative) rather than lost.
  const travkit::floors::FloorState state_at_end = estimator.state();
  const std::optional<int> from_at_end = estimator.from_floor();
  const auto last = estimator.finish();
  if (last) events.push_back(event_of(*last));
  // The detector sees the pressure too, interleaved by time, so rides the
  // barometer contradicts are dropped (ElevatorDetector's cross-check).
  travkit::floors::ElevatorDetector detector;
  StatusCounts acc_statuses;
  std::size_t rides = 0, unmatched_rides = 0, next_pressure = 0;
  for (const TimedValue& s : acc) {
    for (; next_pressure < pressure.size() && !(pressure[next_pressure].t_s > s.t_s); ++next_pressure)
      (void)detector.update_pressure(pressure[next_pressure].t_s, pressure[next_pressure].value);
    const auto e = detector.update(s.t_s, s.value);
    acc_statuses.add(e.status);
    if (!e.ride) continue;
    ++rides;
    // A barometric transition overlapping the ride is that ride: it keeps its
    // floor ids and takes the accelerometer's height (paper 001, Sec. V-D).
    // The 30 s slack: the estimator ends a transition only once its 10 s
    // window has been quiet for floor_hold_s, and on a short ride it may
    // even start after the car has stopped.
    auto match = std::find_if(events.begin(), events.end(), [&](const Event& b) {
      return !b.by_accelerometer && b.from >= 0 && b.t_end >= e.ride->t_start_s - 5.0 &&
             b.t_start <= e.ride->t_end_s + 30.0;
    });
    if (match != events.end()) {
      match->elevator = match->by_accelerometer = true;
      // The barometer's speed rule measured the same ride; without it the
      // accelerometer's height is the better one (paper 001, Sec. V-D).
      if (!match->by_speed) match->height_m = e.ride->height_m;
    } else {
      ++unmatched_rides;
      Event ride{e.ride->t_start_s, e.ride->t_end_s, true, -1, -1, e.ride->height_m};
      ride.by_accelerometer = true;
      events.push_back(ride);
    }
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t_start < b.t_start; });
  // Nothing usable: say why instead of printing a table of nothing.
  if (const std::string why = why_no_floor(o, pressure, estimator, last_used_s - first_used_s); !why.empty()) {
    throw UnusableInput(why);
  }
  if (!acc.empty()) {
    if (const std::string why = why_no_acceleration(o, acc, acc_statuses, detector); !why.empty()) {
      throw UnusableInput(why);
    }
  }

  std::printf("t_start,t_end,event,from_floor,to_floor,height_m,tentative,evidence,peak_speed_mps\n");
  std::size_t stairs = 0, tentative = 0;
  for (const Event& e : events) {
    stairs += e.elevator ? 0 : 1;
    tentative += e.tentative ? 1 : 0;
    std::printf("%.1f,%.1f,%s,%d,%d,%.2f,%d,%s,%.2f\n", e.t_start, e.t_end, e.elevator ? "elevator" : "stairs", e.from,
                e.to, e.height_m, e.tentative ? 1 : 0, evidence_of(e), e.peak_speed_mps);
  }
  const auto& st = estimator.stats();
  const auto& floors = estimator.mixture().floors();
  std::printf("# samples: %zu pressure (%zu used; rejected: %zu not finite, %zu out of range, %zu bad time, %zu stuck; %zu gaps)",
              pressure.size(), st.accepted, st.rejected_not_finite, st.rejected_out_of_range, st.rejected_time, st.stuck, st.gaps);
  std::printf(", %zu acceleration\n", acc.size());
  double first_s = 1e300, last_s = -1e300;  // over finite times: a log may hold NaN ones
  for (const TimedValue& s : pressure) {
    if (!std::isfinite(s.t_s)) continue;
    first_s = std::min(first_s, s.t_s);
    last_s = std::max(last_s, s.t_s);
  }
  std::printf("# duration: %.1f s; barometer noise %.2f Pa RMS; weather drift followed: %.1f Pa\n",
              last_s >= first_s ? last_s - first_s : 0.0, estimator.noise_sigma_pa(), estimator.drift_pa());
  std::printf("# events: %zu (%zu stairs, %zu elevator); %zu rides from the accelerometer (%zu without a barometric match,"
              " %zu more refused by the barometer cross-check)\n",
              events.size(), stairs, events.size() - stairs, rides, unmatched_rides, detector.stats().dropped_barometer);
  if (state_at_end == travkit::floors::FloorState::kOnStairs && last) {
    std::printf("# end of log: between floors (from floor %d); reported as a tentative change to floor %d\n",
                from_at_end.value_or(-1), last->to_floor);
  } else if (state_at_end == travkit::floors::FloorState::kOnStairs) {
    std::printf("# end of log: off floor %d's level, but back near it: no change of floor\n", from_at_end.value_or(-1));
  } else if (state_at_end == travkit::floors::FloorState::kUnknown) {
    std::printf("# end of log: no level held yet since the start or the last gap\n");
  } else {
    std::printf("# end of log: on floor %d\n", estimator.floor().value_or(-1));
  }
  if (tentative > 0) std::printf("# tentative events: %zu (the data ended or broke off before the new level held)\n", tentative);
  std::printf("# floors: %zu;", floors.size());
  for (const auto& f : floors) std::printf(" %d at %+.2f m", f.id, estimator.height_above_first_m(f.id));
  std::printf(" (relative to floor 0)\n");
  if (!o.png_path.empty()) draw_png(o.png_path, tr, events, int(floors.size()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return travkit_examples::run_main("floor_log", travkit_examples::kInputErrors, [&] {
    const Options options = parse_args(argc, argv);
    return options.help ? travkit_examples::print_help(kHelp) : run(options);
  });
}
