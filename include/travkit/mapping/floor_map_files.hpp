#pragma once
// A FloorMapSet on disk: one map_server map (YAML + PGM) per floor, which
// any ROS tool opens, and a small YAML-like index naming them with their
// heights and the links between floors (format in docs/mapping.md).
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/io/detail/parse.hpp"
#include "travkit/mapping/floor_map_set.hpp"
#include "travkit/mapping/map_file.hpp"

namespace travkit::mapping {

namespace floor_files_internal {

/// One "- key: value" item of the index and the "key: value" lines under it.
struct Record {
  int line = 0;  ///< where the item starts, for messages
  std::map<std::string, std::string, std::less<>> values;
};

struct Index {
  std::map<std::string, std::string, std::less<>> top;
  std::vector<Record> floors, links;
};

inline void put_pair(std::map<std::string, std::string, std::less<>>& into, std::string_view text, int line) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    travkit::detail::throw_error("line ", line, ": expected 'key: value', found '", detail::trim(text), "'");
  }
  const std::string key(detail::trim(text.substr(0, colon)));
  if (!into.emplace(key, std::string(detail::trim(text.substr(colon + 1)))).second) {
    travkit::detail::throw_error("line ", line, ": duplicate key '", key, "'");
  }
}

/// Top-level "key: value" lines, and the lists under "floors:" and "links:".
inline Index parse_index(const std::string& text) {
  Index index;
  std::vector<Record>* list = nullptr;
  std::istringstream in(text);
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    std::string_view view(raw);
    view = view.substr(0, view.find('#'));
    const std::string_view body = detail::trim(view);
    if (body.empty()) continue;
    const bool indented = view.front() == ' ' || view.front() == '\t';
    if (!indented) {
      list = nullptr;
      if (body == "floors:" || body == "floors: []") list = &index.floors;
      else if (body == "links:" || body == "links: []") list = &index.links;
      else put_pair(index.top, body, line);
      continue;
    }
    if (!list) travkit::detail::throw_error("line ", line, ": indented line outside floors: or links:");
    if (body.front() == '-') {
      list->push_back({line, {}});
      put_pair(list->back().values, body.substr(1), line);
    } else {
      if (list->empty()) travkit::detail::throw_error("line ", line, ": a list item must start with '- '");
      put_pair(list->back().values, body, line);
    }
  }
  return index;
}

inline const std::string& field(const Record& r, const char* key) {
  const auto it = r.values.find(key);
  if (it == r.values.end()) travkit::detail::throw_error("line ", r.line, ": item has no '", key, "'");
  return it->second;
}

template <class T>
T number(const Record& r, const char* key) {
  const std::string& word = field(r, key);
  const auto value = io::detail::parse_number<T>(word);
  if (!value) travkit::detail::throw_error("line ", r.line, ": ", key, ": '", word, "' is not a valid number");
  return *value;
}

/// "[x, y, yaw]" as map_server writes an origin.
inline Pose2 pose(const Record& r, const char* key) {
  try {
    return detail::yaml_origin(field(r, key));
  } catch (const travkit::Error&) {
    travkit::detail::throw_error("line ", r.line, ": ", key, " must be [x, y, yaw] with finite numbers, found '",
                                 field(r, key), "'");
  }
}

}  // namespace floor_files_internal

/// Writes `set` as map files: the index at index_path and, beside it, for
/// each floor `floor_<id>.yaml` and `floor_<id>.pgm` by write_map in
/// `mode` (kTrinary: as map_saver, so log-odds between the thresholds read
/// back as unknown; kRaw: each cell's probability to half a percent, so a
/// set read back maps on where it stopped), for a set of any grid type
/// (write_map reads it through the Grid concept).
/// \throw travkit::Error when a file cannot be written, or for kScale.
template <class Grid>
void write_floor_maps(const BasicFloorMapSet<Grid>& set, const std::string& index_path,
                      MapMode mode = MapMode::kTrinary) {
  const std::filesystem::path index(index_path);
  const std::filesystem::path dir = index.parent_path();
  std::ostringstream text;
  text.precision(std::numeric_limits<double>::max_digits10);
  text << "# travkit floor maps: one map_server map per floor and the links between floors\n"
       << "format: travkit_floor_maps\nversion: 1\n";
  text << (set.floors().empty() ? "floors: []\n" : "floors:\n");
  for (const auto& [id, floor] : set.floors()) {
    const std::string yaml = "floor_" + std::to_string(id) + ".yaml";
    write_map(floor.grid, (dir / yaml).string(), mode);
    text << "  - id: " << id << "\n    height_m: " << floor.height_m << "\n    map: " << yaml << "\n";
  }
  text << (set.links().empty() ? "links: []\n" : "links:\n");
  for (const FloorLink& l : set.links()) {
    text << "  - from_floor: " << l.floor_a << "\n    to_floor: " << l.floor_b
         << "\n    kind: " << (l.kind == TransitionKind::kElevator ? "elevator" : "stairs") << "\n    from_pose: ["
         << l.pose_a.x << ", " << l.pose_a.y << ", " << l.pose_a.yaw << "]\n    to_pose: [" << l.pose_b.x << ", "
         << l.pose_b.y << ", " << l.pose_b.yaw << "]\n    traversals: " << l.traversals
         << "\n    height_change_m: " << l.height_change_m << "\n    first_t_start_s: " << l.first_t_start_s
         << "\n    last_t_end_s: " << l.last_t_end_s << "\n";
  }
  std::ofstream out(index_path);
  if (!out) travkit::detail::throw_error("write_floor_maps: cannot create '", index_path, "'");
  out << text.str();
  if (!out) travkit::detail::throw_error("write_floor_maps: writing '", index_path, "' failed");
}

/// Reads what write_floor_maps wrote (map paths relative to the index's
/// folder unless absolute). The grid geometry comes from the first floor's
/// map and replaces params' (resolution, size, origin); every other floor
/// must have the same. The set is on no floor until update() tells it.
/// \throw travkit::Error naming the index, and the map file where one is
///        at fault: unreadable files, a missing key, a bad number or kind,
///        two floors with one id, floors that disagree in geometry, links
///        naming unknown floors or joining a floor to itself.
[[nodiscard]] inline FloorMapSet read_floor_maps(const std::string& index_path, FloorMapSetParams params = {}) {
  namespace in = floor_files_internal;
  using travkit::detail::throw_error;
  std::ifstream file(index_path, std::ios::binary);
  if (!file) throw_error("floor index '", index_path, "': cannot open");
  std::ostringstream text;
  text << file.rdbuf();
  const std::filesystem::path dir = std::filesystem::path(index_path).parent_path();
  try {
    const in::Index index = in::parse_index(text.str());
    const auto format = index.top.find("format");
    const auto version = index.top.find("version");
    if (format == index.top.end() || format->second != "travkit_floor_maps") {
      throw_error("not a floor index (no 'format: travkit_floor_maps')");
    }
    if (version == index.top.end() || version->second != "1") throw_error("unsupported version (need 'version: 1')");
    std::vector<std::pair<in::Record, MapFile>> maps;
    for (const in::Record& r : index.floors) {
      std::filesystem::path yaml(in::field(r, "map"));
      if (yaml.is_relative()) yaml = dir / yaml;
      MapFile map = read_map(yaml.string(), params.log_odds);
      if (!maps.empty()) {
        const OccupancyGrid& g0 = maps.front().second.grid;
        const OccupancyGrid& g = map.grid;
        if (g.resolution() != g0.resolution()) {
          throw_error("floor ", in::field(r, "id"), " map '", yaml.string(), "' has resolution ", g.resolution(),
                      " m, floor ", in::field(maps.front().first, "id"), "'s ", g0.resolution(),
                      " m: the floors of one set share one geometry");
        }
        const Pose2 &o = g.origin(), &o0 = g0.origin();
        if (g.width() != g0.width() || g.height() != g0.height() || o.x != o0.x || o.y != o0.y || o.yaw != o0.yaw) {
          throw_error("floor ", in::field(r, "id"), " map '", yaml.string(), "' has size ", g.width(), " x ",
                      g.height(), " or an origin unlike floor ", in::field(maps.front().first, "id"),
                      "'s: the floors of one set share one geometry");
        }
      }
      maps.emplace_back(r, std::move(map));
    }
    if (!maps.empty()) {
      const OccupancyGrid& g0 = maps.front().second.grid;
      params.width_cells = g0.width();
      params.height_cells = g0.height();
      params.resolution_m = g0.resolution();
      params.origin = g0.origin();
    }
    FloorMapSet set(params);
    for (auto& [r, map] : maps) {
      set.add_floor(in::number<int>(r, "id"), in::number<double>(r, "height_m"), std::move(map.grid));
    }
    for (const in::Record& r : index.links) {
      FloorLink link;
      link.floor_a = in::number<int>(r, "from_floor");
      link.floor_b = in::number<int>(r, "to_floor");
      const std::string& kind = in::field(r, "kind");
      if (kind != "stairs" && kind != "elevator") throw_error("line ", r.line, ": kind must be stairs or elevator");
      link.kind = kind == "elevator" ? TransitionKind::kElevator : TransitionKind::kStairs;
      link.pose_a = in::pose(r, "from_pose");
      link.pose_b = in::pose(r, "to_pose");
      link.traversals = in::number<std::size_t>(r, "traversals");
      link.height_change_m = in::number<double>(r, "height_change_m");
      link.first_t_start_s = in::number<double>(r, "first_t_start_s");
      link.last_t_end_s = in::number<double>(r, "last_t_end_s");
      set.add_link(link);
    }
    return set;
  } catch (const travkit::Error& e) {
    throw_error("floor index '", index_path, "': ", e.what());
  }
}

}  // namespace travkit::mapping
