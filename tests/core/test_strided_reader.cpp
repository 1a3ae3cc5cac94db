#include <array>
#include <cstddef>
#include <cstring>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/core/strided_reader.hpp"

namespace {

// A driver's record: coordinates between other fields, and padding.
struct RingPoint {
  std::uint16_t ring;
  float x, y, z;
  float intensity;
};
struct DoublePoint {
  double x, y, z;
};

}  // namespace

TEST_CASE("array_reader reads float x, y, z in place at their offsets", "[core][strided_reader]") {
  const std::vector<RingPoint> points{{3, 1.0f, 2.0f, 3.0f, 0.5f}, {4, -1.0f, -2.0f, -3.0f, 0.25f}};
  const travkit::StridedFloatReader r = travkit::array_reader(points.data());
  REQUIRE(r.first != nullptr);
  CHECK(r.step == sizeof(RingPoint));
  CHECK(r.x_offset == offsetof(RingPoint, x));
  CHECK(r.z_offset == offsetof(RingPoint, z));
  CHECK(r.x(1) == -1.0f);
  CHECK(r.y(0) == 2.0f);
  CHECK(r.z(1) == -3.0f);

  const std::vector<Eigen::Vector3f> eigen{{1, 2, 3}, {4, 5, 6}};
  const travkit::StridedFloatReader e = travkit::array_reader(eigen.data());
  REQUIRE(e.first != nullptr);
  CHECK(e.step == 12);
  CHECK(e.y(1) == 5.0f);
  const std::vector<std::array<float, 3>> arrays{{7.0f, 8.0f, 9.0f}};
  CHECK(travkit::array_reader(arrays.data()).z(0) == 9.0f);
}

TEST_CASE("array_reader refuses coordinates that need a conversion", "[core][strided_reader]") {
  const std::vector<DoublePoint> doubles{{1.0, 2.0, 3.0}};
  CHECK(travkit::array_reader(doubles.data()).first == nullptr);
  const std::vector<Eigen::Vector3d> eigen_doubles{{1.0, 2.0, 3.0}};
  CHECK(travkit::array_reader(eigen_doubles.data()).first == nullptr);
  CHECK(travkit::array_reader(static_cast<const RingPoint*>(nullptr)).first == nullptr);
}

TEST_CASE("PointCloud2View::float_reader reads native FLOAT32 buffers in place, and only those",
          "[core][strided_reader]") {
  travkit::PointCloud2Layout layout;
  layout.width = 2;
  layout.height = 1;
  layout.point_step = 16;
  layout.row_step = 32;
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  std::vector<std::uint8_t> data(32, 0);
  const float second_y = 4.5f;
  std::memcpy(data.data() + 16 + 4, &second_y, 4);
  const travkit::PointCloud2View view(layout, data.data(), data.size());
  const travkit::StridedFloatReader r = view.float_reader();
  REQUIRE(r.first == data.data());
  CHECK(r.y(1) == 4.5f);

  layout.is_bigendian = true;  // on a little-endian host: swapped on the copy instead
  const travkit::PointCloud2View swapped(layout, data.data(), data.size());
  CHECK(swapped.float_reader().first == nullptr);
}
