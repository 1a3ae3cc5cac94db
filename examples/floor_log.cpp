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
#include "png_writer.hpp"
#include "travkit/floors/floors.hpp"
#include "travkit/sim/floors_paper_traces.hpp"
#include "travkit/viz/image.hpp"

namespace {

using travkit::sim::TimedValue;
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
  --noise-pa X           simulated barometer noise, RMS [Pa] (default 3)
  --drift-pa-per-hour X  simulated weather drift [Pa/h] (default 0)
outputs
  --write-csv FILE       write the pressure trace used as time_s,pressure_pa
  --write-acc-csv FILE   write the acceleration trace used as time_s,acc_z_mps2
  --png FILE             pressure, filtered pressure, state and floor ids against time (paper Fig. 5)
  -h, --help             this text

stdout: the header line t_start,t_end,event,from_floor,to_floor,height_m, one line per
event (event stairs or elevator; floor ids are unique per floor, in order of discovery,
-1 when unknown; height in metres, up positive), then summary lines starting with '#'.
Exit status: 0 on success, 1 when an output file cannot be written, 2 for bad
arguments or an unreadable or malformed input file.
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
        if (flag == "--noise-pa") {
          o.noise_pa = double(travkit_examples::parse_float(flag, v));
          if (o.noise_pa < 0.0) throw UsageError("--noise-pa: '" + v + "' must be >= 0");
        }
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

/// Reads time,value rows. \throw UsageError when the file cannot be read or a row is malformed.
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
  if (rows.empty()) throw UsageError("'" + path + "' holds no samples");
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
};

/// Per-sample record for the picture.
struct Trace {
  std::vector<TimedValue> raw;
  std::vector<double> filtered;
  std::vector<travkit::floors::FloorState> state;
  std::vector<int> floor;
};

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
  if (!o.write_csv.empty()) write_csv(o.write_csv, "time_s,pressure_pa", pressure);
  if (!o.write_acc_csv.empty()) write_csv(o.write_acc_csv, "time_s,acc_z_mps2", acc);

  travkit::floors::BarometricFloorEstimator estimator;
  std::vector<Event> events;
  Trace tr;
  tr.raw = pressure;
  for (const TimedValue& s : pressure) {
    const auto e = estimator.update(s.t_s, s.value);
    tr.filtered.push_back(e.filtered_pa);
    tr.state.push_back(e.state);
    tr.floor.push_back(e.floor.value_or(-1));
    if (e.transition)
      events.push_back({e.transition->t_start_s, e.transition->t_end_s, false, e.transition->from_floor,
                        e.transition->to_floor, e.transition->height_change_m});
  }
  // The detector sees the pressure too, interleaved by time, so rides the
  // barometer contradicts are dropped (ElevatorDetector's cross-check).
  travkit::floors::ElevatorDetector detector;
  std::size_t rides = 0, unmatched_rides = 0, next_pressure = 0;
  for (const TimedValue& s : acc) {
    for (; next_pressure < pressure.size() && !(pressure[next_pressure].t_s > s.t_s); ++next_pressure)
      (void)detector.update_pressure(pressure[next_pressure].t_s, pressure[next_pressure].value);
    const auto e = detector.update(s.t_s, s.value);
    if (!e.ride) continue;
    ++rides;
    // A barometric transition overlapping the ride is that ride: it keeps its
    // floor ids and takes the accelerometer's height (paper 001, Sec. V-D).
    // The 30 s slack: the estimator ends a transition only once its 10 s
    // window has been quiet for floor_hold_s, and on a short ride it may
    // even start after the car has stopped.
    auto match = std::find_if(events.begin(), events.end(), [&](const Event& b) {
      return !b.elevator && b.t_end >= e.ride->t_start_s && b.t_start <= e.ride->t_end_s + 30.0;
    });
    if (match != events.end()) {
      match->elevator = true;
      match->height_m = e.ride->height_m;
    } else {
      ++unmatched_rides;
      events.push_back({e.ride->t_start_s, e.ride->t_end_s, true, -1, -1, e.ride->height_m});
    }
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t_start < b.t_start; });

  std::printf("t_start,t_end,event,from_floor,to_floor,height_m\n");
  std::size_t stairs = 0;
  for (const Event& e : events) {
    stairs += e.elevator ? 0 : 1;
    std::printf("%.1f,%.1f,%s,%d,%d,%.2f\n", e.t_start, e.t_end, e.elevator ? "elevator" : "stairs", e.from, e.to, e.height_m);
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
