#pragma once
// ROS map_server maps: a small YAML file naming a PGM image, read into an
// OccupancyGrid with map_server's pixel rules and written as map_saver does.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/io/detail/parse.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit::mapping {

/// How map_server turns a pixel's occupancy p into a cell.
enum class MapMode { kTrinary, kScale, kRaw };

/// The YAML fields of a map_server map.
struct MapMetadata {
  std::string image;              ///< image path as written in the YAML
  double resolution = 0.05;       ///< [m] cell side
  Pose2 origin;                   ///< [m, m, rad] pose of the lower-left pixel's lower-left corner
  bool negate = false;            ///< white is occupied instead of free
  double occupied_thresh = 0.65;  ///< p above this is occupied, in [0, 1]
  double free_thresh = 0.196;     ///< p below this is free, in [0, 1]
  MapMode mode = MapMode::kTrinary;
};

struct MapFile {
  MapMetadata metadata;
  OccupancyGrid grid;
};

namespace detail {

inline std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) s = s.substr(1, s.size() - 2);
  return s;
}

inline double yaml_number(std::string_view word, const char* key) {
  const auto value = io::detail::parse_number<double>(trim(word));
  if (!value) travkit::detail::throw_error("map YAML: ", key, ": '", word, "' is not a number");
  return *value;
}

/// Key -> value of "key: value" lines; # starts a comment.
inline std::map<std::string, std::string, std::less<>> yaml_pairs(const std::string& text) {
  std::map<std::string, std::string, std::less<>> pairs;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::string_view view = line;
    view = view.substr(0, view.find('#'));
    if (trim(view).empty()) continue;
    const std::size_t colon = view.find(':');
    if (colon == std::string_view::npos) {
      travkit::detail::throw_error("map YAML line ", number, ": expected 'key: value', found '", trim(view), "'");
    }
    const std::string key(trim(view.substr(0, colon)));
    if (!pairs.emplace(key, std::string(trim(view.substr(colon + 1)))).second) {
      travkit::detail::throw_error("map YAML line ", number, ": duplicate key '", key, "'");
    }
  }
  return pairs;
}

inline Pose2 yaml_origin(std::string_view value) {
  using travkit::detail::throw_error;
  if (value.size() < 2 || value.front() != '[' || value.back() != ']') {
    throw_error("map YAML: origin must be a list [x, y, yaw], found '", value, "'");
  }
  value = value.substr(1, value.size() - 2);
  double xyz[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = value.find(',');
    if ((k < 2) != (comma != std::string_view::npos)) throw_error("map YAML: origin must have exactly 3 numbers");
    xyz[k] = yaml_number(value.substr(0, comma), "origin");
    if (!std::isfinite(xyz[k])) throw_error("map YAML: origin values must be finite");
    value = comma == std::string_view::npos ? std::string_view() : value.substr(comma + 1);
  }
  return {xyz[0], xyz[1], xyz[2]};
}

}  // namespace detail

/// Parses a map YAML (image, resolution, origin, negate, occupied_thresh,
/// free_thresh required; mode optional, trinary by default) and loads its
/// image relative to base_dir unless absolute. Pixel occupancy is
/// p = (maxval - v) / maxval, or v / maxval with negate; p > occupied_thresh
/// is occupied (clamp_max), p < free_thresh free (clamp_min), else unknown.
/// Scale mode stores in-between p as 99 (p - free) / (occ - free) percent;
/// raw mode takes v as a percent (0..100, others unknown). Image row 0 is
/// the top of the map: grid row j = height - 1 - image row.
/// \throw travkit::Error for a missing key, a bad value, or an image that
///        cannot be read (the message names its path).
[[nodiscard]] inline MapFile read_map_yaml(const std::string& yaml_text, const std::string& base_dir,
                                           const LogOddsParams& params = {}) {
  using travkit::detail::throw_error;
  const auto pairs = detail::yaml_pairs(yaml_text);
  const auto get = [&](const char* key) -> const std::string& {
    const auto it = pairs.find(key);
    if (it == pairs.end()) throw_error("map YAML: missing key '", key, "'");
    return it->second;
  };
  MapMetadata meta;
  meta.image = get("image");
  if (meta.image.empty()) throw_error("map YAML: image is empty");
  meta.resolution = detail::yaml_number(get("resolution"), "resolution");
  if (!(std::isfinite(meta.resolution) && meta.resolution > 0.0)) {
    throw_error("map YAML: resolution ", meta.resolution, " must be finite and > 0");
  }
  meta.origin = detail::yaml_origin(get("origin"));
  const std::string& negate = get("negate");
  if (negate != "0" && negate != "1" && negate != "true" && negate != "false") {
    throw_error("map YAML: negate must be 0 or 1, found '", negate, "'");
  }
  meta.negate = negate == "1" || negate == "true";
  meta.occupied_thresh = detail::yaml_number(get("occupied_thresh"), "occupied_thresh");
  meta.free_thresh = detail::yaml_number(get("free_thresh"), "free_thresh");
  for (const double t : {meta.occupied_thresh, meta.free_thresh}) {
    if (!(t >= 0.0 && t <= 1.0)) throw_error("map YAML: thresholds must be in [0, 1], found ", t);
  }
  if (!(meta.free_thresh < meta.occupied_thresh)) {
    throw_error("map YAML: free_thresh ", meta.free_thresh, " must be < occupied_thresh ", meta.occupied_thresh);
  }
  if (const auto it = pairs.find("mode"); it != pairs.end()) {
    if (it->second == "trinary") meta.mode = MapMode::kTrinary;
    else if (it->second == "scale") meta.mode = MapMode::kScale;
    else if (it->second == "raw") meta.mode = MapMode::kRaw;
    else throw_error("map YAML: unknown mode '", it->second, "' (trinary, scale or raw)");
  }
  std::filesystem::path image_path(meta.image);
  if (image_path.is_relative()) image_path = std::filesystem::path(base_dir) / image_path;
  io::GrayImage image;
  try {
    image = io::read_pnm_file(image_path.string());
  } catch (const travkit::Error& e) {
    throw_error("map image '", image_path.string(), "': ", e.what());
  }
  if (std::int64_t(image.width) * image.height > kMaxGridCells) {
    throw_error("map image '", image_path.string(), "': ", image.width, " x ", image.height,
                " pixels exceed the grid limit of ", kMaxGridCells);
  }
  const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
  MapFile map{meta, OccupancyGrid(w, h, meta.resolution, meta.origin, params)};
  const double maxval = image.maxval;
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const std::uint16_t v = image.at(std::uint32_t(row), std::uint32_t(col));
      const int j = h - 1 - row;
      if (meta.mode == MapMode::kRaw) {
        if (v <= 100) map.grid.set_probability(col, j, float(v) / 100.0f);
        continue;
      }
      const double p = meta.negate ? v / maxval : (maxval - v) / maxval;
      if (p > meta.occupied_thresh) {
        map.grid.set_probability(col, j, 1.0f);
      } else if (p < meta.free_thresh) {
        map.grid.set_probability(col, j, 0.0f);
      } else if (meta.mode == MapMode::kScale) {
        const double percent = 99.0 * (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
        map.grid.set_probability(col, j, static_cast<float>(percent / 100.0));
      }
    }
  }
  return map;
}

/// \throw travkit::Error as read_map_yaml, or when the YAML cannot be read.
[[nodiscard]] inline MapFile read_map(const std::string& yaml_path, const LogOddsParams& params = {}) {
  std::ifstream file(yaml_path, std::ios::binary);
  if (!file) travkit::detail::throw_error("map YAML: cannot open '", yaml_path, "'");
  std::ostringstream text;
  text << file.rdbuf();
  const std::string dir = std::filesystem::path(yaml_path).parent_path().string();
  return read_map_yaml(text.str(), dir.empty() ? "." : dir, params);
}

/// Writes yaml_path and, beside it, the same name with .pgm, in one of
/// map_server's modes:
/// - kTrinary (default), as map_saver does: 254 free, 0 occupied, 205
///   unknown, thresholds 0.65 / 0.196 (205 gives p = 0.19608, just above
///   free_thresh, so it reads back unknown). Cells read by the grid's own
///   thresholds (travkit::grid_thresholds); what lies between them is lost.
/// - kRaw: each known cell's P(occupied) as a percent, round(100 p), and
///   255 for unknown (map_server's raw mode puts the value into the
///   nav_msgs/OccupancyGrid as is, where 255 is -1); `mode: raw` in the
///   YAML. The probabilities survive a round trip to half a percent, so a
///   map read back goes on accumulating evidence where it stopped.
/// Any grid meeting the Grid concept of core/grid.hpp.
/// \throw travkit::Error when a file cannot be written, the grid fails
///        check_grid, or for kScale (read, not written: use kRaw to keep
///        probabilities).
template <class Grid>
void write_map(const Grid& grid, const std::string& yaml_path, MapMode mode = MapMode::kTrinary) {
  check_grid(grid, "write_map");
  if (mode == MapMode::kScale) {
    travkit::detail::throw_error("write_map: scale mode is read but not written; kRaw keeps the probabilities");
  }
  const GridThresholds thresholds = grid_thresholds(grid);
  std::filesystem::path pgm_path(yaml_path);
  pgm_path.replace_extension(".pgm");
  io::GrayImage image;
  image.width = std::uint32_t(grid.width());
  image.height = std::uint32_t(grid.height());
  image.maxval = 255;
  image.pixels.resize(std::size_t(image.width) * image.height);
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      std::uint16_t v = 205;
      if (mode == MapMode::kRaw) {
        const float p = float(grid.occupancy(i, j));
        v = p >= 0.0f && p <= 1.0f ? static_cast<std::uint16_t>(std::lround(100.0f * p)) : 255;
      } else {
        const CellState s = cell_state(grid, i, j, thresholds);
        v = s == CellState::kFree ? 254 : s == CellState::kOccupied ? 0 : 205;
      }
      image.pixels[std::size_t(grid.height() - 1 - j) * image.width + std::size_t(i)] = v;
    }
  }
  io::write_pgm_file(pgm_path.string(), image);
  std::ofstream yaml(yaml_path);
  if (!yaml) travkit::detail::throw_error("write_map: cannot create '", yaml_path, "'");
  yaml.precision(std::numeric_limits<double>::max_digits10);
  const Pose2 o(grid.origin());
  yaml << "image: " << pgm_path.filename().string() << "\nresolution: " << grid.resolution() << "\norigin: ["
       << o.x << ", " << o.y << ", " << o.yaw << "]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (mode == MapMode::kRaw) yaml << "mode: raw\n";
  if (!yaml) travkit::detail::throw_error("write_map: writing '", yaml_path, "' failed");
}

}  // namespace travkit::mapping
