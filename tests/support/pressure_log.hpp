#pragma once
// The bundled barometer logs (tests/data/baro/pa/*.csv: a header line, then
// "time [s],pressure [Pa]" rows), read for the tests that replay them.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace test_data {

struct PressureSample {
  double t_s, pressure_pa;
};

/// The rows of tests/data/baro/pa/`name`; fails the test when the file is
/// missing or holds no row.
inline std::vector<PressureSample> read_pressure_log(const std::string& name) {
  const std::string path = std::string(TRAVKIT_TEST_DATA_DIR) + "/baro/pa/" + name;
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<PressureSample> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    PressureSample s{};
    if (std::sscanf(line.c_str(), "%lf,%lf", &s.t_s, &s.pressure_pa) == 2) rows.push_back(s);
  }
  REQUIRE_FALSE(rows.empty());
  return rows;
}

}  // namespace test_data
