#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <locale>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/sensors/spherical.hpp"

namespace travkit::sensors {

/// Runtime settings of a Velodyne VLP-16. The hardware ties resolution to speed (0.02 deg
/// per Hz); the two are validated separately so a simulator may decouple them.
struct Vlp16Params {
  float azimuth_resolution_deg = 0.2f;  ///< [deg] between firings of one laser, in [0.1, 0.4]
  float range_min_m = 0.1f;             ///< [m] closer returns are invalid, in [0, range_max_m)
  float range_max_m = 100.f;            ///< [m] in (range_min_m, 131.07]: 65535 x 2 mm, the packet's limit
  float rotation_hz = 10.f;             ///< [Hz] spin rate, in [5, 20]

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(azimuth_resolution_deg >= 0.1f && azimuth_resolution_deg <= 0.4f))
      throw_error("Vlp16Params: azimuth_resolution_deg = ", azimuth_resolution_deg, " must be in [0.1, 0.4]");
    if (!(range_min_m >= 0.f && range_min_m < range_max_m))
      throw_error("Vlp16Params: range_min_m = ", range_min_m, " must be in [0, range_max_m = ", range_max_m, ")");
    if (!(range_max_m <= 131.07f))
      throw_error("Vlp16Params: range_max_m = ", range_max_m, " must be in (range_min_m, 131.07]");
    if (!(rotation_hz >= 5.f && rotation_hz <= 20.f))
      throw_error("Vlp16Params: rotation_hz = ", rotation_hz, " must be in [5, 20]");
  }
};

inline constexpr std::size_t kVlp16Lasers = 16;
/// Firings of one laser per revolution (1800 at 0.2 deg). Precondition: params valid.
[[nodiscard]] inline std::size_t azimuth_columns(const Vlp16Params& params) noexcept {
  return static_cast<std::size_t>(std::lround(360.0 / double(params.azimuth_resolution_deg)));
}

/// Points in one revolution, returns or not (28,800 at 0.2 deg).
[[nodiscard]] inline std::size_t points_per_revolution(const Vlp16Params& params) noexcept {
  return kVlp16Lasers * azimuth_columns(params);
}

/// One laser's entry of a velodyne_pointcloud / nebula calibration file.
struct Vlp16LaserCorrection {
  double vert_correction_rad = 0.0;        ///< [rad] elevation above the x-y plane
  double rot_correction_rad = 0.0;         ///< [rad] azimuth offset, clockwise as the hardware counts
  double vert_offset_correction_m = 0.0;   ///< [m] height of the beam's origin
  double horiz_offset_correction_m = 0.0;  ///< [m] sideways offset of the beam's origin
  double dist_correction_m = 0.0;          ///< [m] added to every measured range
};

namespace detail {
struct YamlEntry { std::string key, value; int line; };
struct YamlBlock { int line; std::vector<YamlEntry> entries; };

// The calibration files are flat: top-level `key: value` lines and one list
// of `{ key: value, ... }` blocks, in block or one-line flow style. Splitting
// lines on , { } reads both without a YAML library.
inline void split_flat_yaml(const std::string& text, std::vector<YamlEntry>& top, std::vector<YamlBlock>& blocks) {
  using travkit::detail::throw_error;
  const auto trim = [](const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  std::istringstream lines(text);
  std::string raw;
  bool in_block = false;
  for (int line = 1; std::getline(lines, raw); ++line) {
    raw = raw.substr(0, raw.find('#'));
    for (std::size_t start = 0, i = 0; i <= raw.size(); ++i) {
      const char ch = i < raw.size() ? raw[i] : ',';
      if (ch != ',' && ch != '{' && ch != '}') continue;
      std::string entry = trim(raw.substr(start, i - start));
      start = i + 1;
      if (!entry.empty() && entry[0] == '-') entry = trim(entry.substr(1));  // a list item's dash
      const auto colon = entry.find(':');
      if (!entry.empty() && colon == std::string::npos)
        throw_error("Vlp16Geometry: line ", line, ": expected 'key: value', got '", entry, "'");
      auto& entries = in_block ? blocks.back().entries : top;
      if (!entry.empty()) entries.push_back({trim(entry.substr(0, colon)), trim(entry.substr(colon + 1)), line});
      if (ch != ',' && in_block == (ch == '{')) throw_error("Vlp16Geometry: line ", line, ": unbalanced '", ch, "'");
      if (ch == '{') blocks.push_back({line, {}});
      if (ch != ',') in_block = ch == '{';
    }
  }
  if (in_block) throw_error("Vlp16Geometry: block opened on line ", blocks.back().line, " has no closing '}'");
}

inline double parse_yaml_number(const YamlEntry& entry) {
  std::istringstream in(entry.value);
  in.imbue(std::locale::classic());  // a global locale with ',' decimals must not change the result
  double value = 0.0;  // the whole value must be one number: only blanks may follow it
  if (!(in >> value) || !(in >> std::ws).eof() || !std::isfinite(value))
    travkit::detail::throw_error("Vlp16Geometry: line ", entry.line, ": ", entry.key, " = '", entry.value,
                                 "' is not a finite number");
  return value;
}
}  // namespace detail

/// The 16 beams of a VLP-16 in the sensor frame (REP-103: x forward, y left,
/// z up). Lasers are indexed by laser id, the firing order of the packets and
/// of the calibration file (id 0 = -15 deg, id 1 = +1 deg, id 2 = -13 deg,
/// ...); rings are the same lasers sorted by elevation, ring 0 the lowest.
/// Precondition of every accessor: laser_id, ring < 16.
class Vlp16Geometry {
 public:
  using Corrections = std::array<Vlp16LaserCorrection, kVlp16Lasers>;

  explicit Vlp16Geometry(const Corrections& lasers, double distance_resolution_m = 0.002)
      : lasers_(lasers), distance_resolution_m_(distance_resolution_m) {
    std::iota(laser_of_ring_.begin(), laser_of_ring_.end(), std::uint8_t{0});
    // Stable, so lasers at one elevation keep their id order.
    std::stable_sort(laser_of_ring_.begin(), laser_of_ring_.end(), [this](std::uint8_t a, std::uint8_t b) {
      return lasers_[a].vert_correction_rad < lasers_[b].vert_correction_rad;
    });
    for (std::size_t ring = 0; ring < kVlp16Lasers; ++ring) ring_of_laser_[laser_of_ring_[ring]] = std::uint8_t(ring);
  }

  /// The nominal angles: even ids at (-15 + id) deg, odd ids at +id deg, no offsets.
  [[nodiscard]] static Vlp16Geometry default_geometry() {
    Corrections lasers{};
    for (std::size_t id = 0; id < kVlp16Lasers; ++id)
      lasers[id].vert_correction_rad = deg_to_rad(id % 2 == 0 ? double(id) - 15.0 : double(id));
    return Vlp16Geometry(lasers);
  }

  /// Reads a velodyne_pointcloud / nebula VLP16.yaml; other keys are ignored, missing
  /// corrections are 0. \throw travkit::Error with the line for a missing `lasers:` list,
  /// a count other than 16, a missing, out-of-range or duplicate laser_id, or a bad number.
  [[nodiscard]] static Vlp16Geometry from_calibration_yaml(const std::string& text) {
    using travkit::detail::throw_error;
    std::vector<detail::YamlEntry> top;
    std::vector<detail::YamlBlock> blocks;
    detail::split_flat_yaml(text, top, blocks);
    if (blocks.empty() || std::none_of(top.begin(), top.end(), [](const auto& e) { return e.key == "lasers"; }))
      throw_error("Vlp16Geometry: no 'lasers:' list of { ... } blocks");
    double resolution_m = 0.002;
    for (const detail::YamlEntry& e : top) {
      if (e.key == "num_lasers" && detail::parse_yaml_number(e) != double(blocks.size()))
        throw_error("Vlp16Geometry: line ", e.line, ": num_lasers = ", e.value, " but the list has ", blocks.size());
      if (e.key == "distance_resolution") resolution_m = detail::parse_yaml_number(e);
    }
    if (blocks.size() != kVlp16Lasers)
      throw_error("Vlp16Geometry: the lasers list has ", blocks.size(), " entries, a VLP-16 needs 16");
    Corrections lasers{};
    std::array<bool, kVlp16Lasers> seen{};
    for (const detail::YamlBlock& block : blocks) {
      Vlp16LaserCorrection c;
      double id = -1.0;
      for (const detail::YamlEntry& e : block.entries) {
        if (e.key == "laser_id") id = detail::parse_yaml_number(e);
        if (e.key == "vert_correction") c.vert_correction_rad = detail::parse_yaml_number(e);
        if (e.key == "rot_correction") c.rot_correction_rad = detail::parse_yaml_number(e);
        if (e.key == "vert_offset_correction") c.vert_offset_correction_m = detail::parse_yaml_number(e);
        if (e.key == "horiz_offset_correction") c.horiz_offset_correction_m = detail::parse_yaml_number(e);
        if (e.key == "dist_correction") c.dist_correction_m = detail::parse_yaml_number(e);
      }
      if (!(id >= 0.0 && id <= 15.0 && id == std::floor(id)))
        throw_error("Vlp16Geometry: block on line ", block.line, ": laser_id missing or not an integer in [0, 15]");
      const auto index = static_cast<std::size_t>(id);
      if (std::exchange(seen[index], true))
        throw_error("Vlp16Geometry: block on line ", block.line, ": duplicate laser_id ", index);
      lasers[index] = c;
    }
    return Vlp16Geometry(lasers, resolution_m);
  }

  [[nodiscard]] const Vlp16LaserCorrection& laser(std::size_t laser_id) const noexcept { return lasers_[laser_id]; }
  [[nodiscard]] float elevation_rad(std::size_t id) const noexcept { return float(lasers_[id].vert_correction_rad); }
  [[nodiscard]] std::size_t ring_of_laser(std::size_t laser_id) const noexcept { return ring_of_laser_[laser_id]; }
  [[nodiscard]] std::size_t laser_of_ring(std::size_t ring) const noexcept { return laser_of_ring_[ring]; }
  [[nodiscard]] float ring_elevation_rad(std::size_t ring) const noexcept { return elevation_rad(laser_of_ring(ring)); }
  [[nodiscard]] double distance_resolution_m() const noexcept { return distance_resolution_m_; }

  /// Unit direction of a laser fired at `azimuth_rad`, counter-clockwise
  /// from +x. The clockwise rot_correction of the hardware adds to it.
  [[nodiscard]] Eigen::Vector3f direction(std::size_t laser_id, float azimuth_rad) const noexcept {
    const Vlp16LaserCorrection& c = lasers_[laser_id];
    return to_cartesian_elevation(1.0, c.vert_correction_rad, double(azimuth_rad) + c.rot_correction_rad).cast<float>();
  }

 private:
  Corrections lasers_;
  double distance_resolution_m_;
  std::array<std::uint8_t, kVlp16Lasers> ring_of_laser_{};
  std::array<std::uint8_t, kVlp16Lasers> laser_of_ring_{};
};

}  // namespace travkit::sensors
