// The filter reads arrays of points and PointCloud2 buffers in place where
// their coordinates are native floats, and converts everything else: every
// layout must give the same scan, statistics and winners.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/pff/filter.hpp"

namespace {

using travkit::PointCloud2Layout;
using travkit::PointCloud2View;

std::vector<Eigen::Vector3f> sample_cloud(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> xy(-6.0f, 6.0f), z(-0.9f, 0.3f);
  std::vector<Eigen::Vector3f> cloud(n);
  for (auto& p : cloud) p = {xy(rng), xy(rng), z(rng)};
  cloud[5].x() = std::numeric_limits<float>::quiet_NaN();
  return cloud;
}

// A `width` x `height` buffer: x, y, z as `Scalar` at offsets 4, 4 + s, 4 +
// 2 s (after a 4-byte field), rows padded by `row_padding` bytes, in the
// given byte order.
template <class Scalar>
std::vector<std::uint8_t> buffer(const std::vector<Eigen::Vector3f>& cloud, std::uint32_t width, std::uint32_t row_padding,
                                 bool big_endian, PointCloud2Layout& layout) {
  const std::uint8_t type = sizeof(Scalar) == 4 ? 7 : 8;
  const auto s = static_cast<std::uint32_t>(sizeof(Scalar));
  layout.width = width;
  layout.height = static_cast<std::uint32_t>(cloud.size() / width);
  layout.point_step = 4 + 3 * s + 4;
  layout.row_step = layout.point_step * width + row_padding;
  layout.is_bigendian = big_endian;
  layout.fields = {{"ring", 0, 6, 1}, {"x", 4, type, 1}, {"y", 4 + s, type, 1}, {"z", 4 + 2 * s, type, 1}};
  std::vector<std::uint8_t> data(std::size_t(layout.row_step) * layout.height, 0xAB);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::uint8_t* p = data.data() + (i / width) * layout.row_step + (i % width) * layout.point_step + 4;
    for (int axis = 0; axis < 3; ++axis) {
      const auto v = static_cast<Scalar>(cloud[i][axis]);
      std::uint8_t bytes[sizeof(Scalar)];
      std::memcpy(bytes, &v, sizeof v);
      if (big_endian) std::reverse(bytes, bytes + sizeof v);
      std::memcpy(p + std::uint32_t(axis) * s, bytes, sizeof v);
    }
  }
  return data;
}

}  // namespace

TEST_CASE("Filter gives the same scan for every layout of the same cloud", "[pff][layouts]") {
  const auto cloud = sample_cloud(40 * 53);  // 53 rows of 40: blocks of 256 span rows
  travkit::pff::PffParams params = travkit::pff::PffParams::with_sensor_height(0.4f);
  travkit::pff::Filter reference(params), filter(params);
  const travkit::LaserScan expected = reference.process(cloud);
  const travkit::pff::FrameStats expected_stats = reference.stats();
  REQUIRE(expected_stats.obstacle_points > 0);
  REQUIRE(expected_stats.hole_points > 0);

  const auto same = [&](const travkit::LaserScan& scan, const char* what) {
    INFO(what);
    REQUIRE(scan.ranges.size() == expected.ranges.size());
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      if (std::isnan(expected.ranges[b])) {
        CHECK(std::isnan(scan.ranges[b]));
      } else {
        CHECK(scan.ranges[b] == expected.ranges[b]);
      }
    }
    CHECK(filter.winners() == reference.winners());
    CHECK(filter.stats().dropped_invalid == expected_stats.dropped_invalid);
    CHECK(filter.stats().dropped_height == expected_stats.dropped_height);
    CHECK(filter.stats().floor_points == expected_stats.floor_points);
    CHECK(filter.stats().hole_points == expected_stats.hole_points);
    CHECK(filter.stats().wall_bins == expected_stats.wall_bins);
  };

  struct Layout {
    const char* name;
    std::uint32_t width, padding;
    bool is_double, big_endian;
  };
  const Layout layouts[] = {{"dense float, one run", 40, 0, false, false},
                            {"float, padded rows", 40, 12, false, false},
                            {"unorganized float", 40 * 53, 0, false, false},
                            {"double", 40, 0, true, false},
                            {"big-endian float", 40, 4, false, true}};
  for (const Layout& l : layouts) {
    PointCloud2Layout layout;
    const std::vector<std::uint8_t> data = l.is_double ? buffer<double>(cloud, l.width, l.padding, l.big_endian, layout)
                                                       : buffer<float>(cloud, l.width, l.padding, l.big_endian, layout);
    const PointCloud2View view(layout, data.data(), data.size());
    same(filter.process(view), l.name);
  }
  // Arrays of other point types: in place (float members), converted (double).
  struct Record {
    std::uint16_t ring;
    float x, y, z;
  };
  struct DoubleRecord {
    double x, y, z;
  };
  std::vector<Record> records;
  std::vector<DoubleRecord> doubles;
  for (const auto& p : cloud) {
    records.push_back({1, p.x(), p.y(), p.z()});
    doubles.push_back({double(p.x()), double(p.y()), double(p.z())});
  }
  same(filter.process(records), "records with float members");
  same(filter.process(doubles), "records with double members");
  same(filter.process(travkit::PointSpan<Eigen::Vector3f>(cloud.data(), cloud.size())), "PointSpan");
}
