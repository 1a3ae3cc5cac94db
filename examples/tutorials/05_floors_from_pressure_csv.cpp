// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 5: floors from a barometer. Air pressure falls by about 12 Pa
// per metre of height, so a robot (or phone) that stays on one floor sees a
// steady pressure and one that changes floor sees a step; the estimator
// gives every steady level a floor id and reports each change of floor.
//
// The bundled log is a phone's, at 1 Hz, taken in a New York building while
// its owner rode an elevator from floor 1 to floor 11. Its columns include
// created_at (ISO time, UTC) and baro_pressure [kPa].
//
//   tutorial_05_floors_from_pressure_csv tests/data/baro/falcon911_phone_elevator_ssw_a_1_11.csv
#include <algorithm>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "travkit/floors/barometric_floor_estimator.hpp"

namespace {

std::vector<std::string> split_csv_line(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();  // the file has Windows line ends
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error("no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s pressure.csv\n", argv[0]);
    return 2;
  }
  try {
    std::ifstream csv(argv[1]);
    std::string line;
    if (!std::getline(csv, line)) throw std::runtime_error(std::string("cannot read ") + argv[1]);
    const std::vector<std::string> header = split_csv_line(line);
    const std::size_t time_column = column(header, "created_at"), pressure_column = column(header, "baro_pressure");

    // The defaults suit phones and boards from 1 s to 1 min per sample.
    travkit::floors::BarometricFloorEstimator estimator;

    std::vector<travkit::floors::FloorTransition> changes;
    double first_t_s = -1.0;
    while (std::getline(csv, line)) {
      const std::vector<std::string> cells = split_csv_line(line);
      // "2017-06-10T17:29:35.825Z": seconds since midnight are enough for one short log.
      const std::string& t = cells.at(time_column);
      const double t_s =
          std::stod(t.substr(11, 2)) * 3600.0 + std::stod(t.substr(14, 2)) * 60.0 + std::stod(t.substr(17));
      if (first_t_s < 0.0) first_t_s = t_s;
      // kPa to Pa. The estimator rejects implausible samples itself, such as
      // the first row's placeholder -1.
      const double pressure_pa = 1000.0 * std::stod(cells.at(pressure_column));
      const travkit::floors::FloorEstimate estimate = estimator.update(t_s, pressure_pa);
      if (estimate.transition) changes.push_back(*estimate.transition);
    }
    // A log may end while its last change of floor is still being confirmed:
    // finish() reports it (flagged tentative) instead of losing it.
    if (const auto last = estimator.finish()) changes.push_back(*last);
    // Floor ids count the floors in the order they were found, from 0.
    for (const travkit::floors::FloorTransition& c : changes) {
      const bool ride = c.kind == travkit::floors::TransitionKind::kElevator;
      std::printf("%.0f s to %.0f s: floor %d -> floor %d, %+.1f m by %s at up to %.1f m/s%s\n", c.t_start_s - first_t_s,
                  c.t_end_s - first_t_s, c.from_floor, c.to_floor, c.height_change_m, ride ? "elevator" : "stairs",
                  c.peak_speed_mps, c.tentative ? " (tentative: the log ended first)" : "");
    }
    const travkit::floors::FloorEstimatorStats& stats = estimator.stats();
    std::printf("%zu samples accepted, %zu rejected; %zu floors found\n", stats.accepted,
                stats.rejected_out_of_range + stats.rejected_not_finite + stats.rejected_time,
                estimator.mixture().floors().size());

    // Floors 1 to 11 are ten storeys of 3 to 5.5 m: one ride, 30 to 55 m up.
    if (changes.size() != 1 || !(changes[0].height_change_m > 30.0 && changes[0].height_change_m < 55.0) ||
        changes[0].kind != travkit::floors::TransitionKind::kElevator) {
      std::fprintf(stderr, "expected one elevator ride, 30 to 55 m up\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
