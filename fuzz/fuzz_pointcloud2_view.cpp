// PointCloud2View over arbitrary metadata and bytes: the field table,
// steps, sizes and byte order come from the input, the rest is the data
// buffer. A bad layout must throw travkit::Error; a good one must allow
// every point and every field to be read (ASan checks the reads stay in
// the buffer), and feeds the PFF like a sensor message would.
//
// Input: u8 field count (mod 9), then per field u8 name length (mod 9) and
// name, u32 offset, u8 datatype, u32 count; then u32 point_step, u32
// row_step, u32 width, u32 height, u8 flags (bit 0 big-endian, bit 1 run
// the PFF); the remaining bytes are the data.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "fuzz_input.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/pff/filter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  travkit::PointCloud2Layout layout;
  const std::size_t fields = in.take<std::uint8_t>() % 9;
  for (std::size_t k = 0; k < fields; ++k) {
    travkit::PointField f;
    f.name = in.take_string(8);
    f.offset = in.take<std::uint32_t>();
    f.datatype = in.take<std::uint8_t>();
    f.count = in.take<std::uint32_t>();
    layout.fields.push_back(f);
  }
  layout.point_step = in.take<std::uint32_t>();
  layout.row_step = in.take<std::uint32_t>();
  layout.width = in.take<std::uint32_t>();
  layout.height = in.take<std::uint32_t>();
  const std::uint8_t flags = in.take<std::uint8_t>();
  layout.is_bigendian = (flags & 1u) != 0;
  // An exact-size copy, so ASan catches a read one byte past the buffer.
  const std::vector<std::uint8_t> bytes(in.here(), in.here() + in.remaining());
  const std::uint8_t* buffer = bytes.empty() ? nullptr : bytes.data();

  try {
    const travkit::PointCloud2View view(layout, buffer, bytes.size());
    travkit_fuzz::check(view.size() == std::size_t(layout.width) * layout.height);
    std::vector<travkit::FieldAccessor> accessors;
    for (const travkit::PointField& f : layout.fields) accessors.push_back(view.field(f.name));
    double sum = 0.0;
    std::size_t visited = 0;
    view.for_each([&](std::size_t i, float x, float y, float z) {
      travkit_fuzz::check(i == visited);
      ++visited;
      const Eigen::Vector3f p = view.position(i);
      // Same bits, whichever path read them (NaN compares by its bits here).
      travkit_fuzz::check(std::memcmp(&p.x(), &x, sizeof x) == 0 && std::memcmp(&p.y(), &y, sizeof y) == 0 &&
                          std::memcmp(&p.z(), &z, sizeof z) == 0);
      const std::uint8_t* point = view.point_bytes(i / view.width(), i % view.width());
      for (const travkit::FieldAccessor& a : accessors) sum += a.read(point);
    });
    travkit_fuzz::check(visited == view.size());
    if (!view.empty()) (void)view.at(view.size() - 1);
    try {
      (void)view.at(view.size());
      travkit_fuzz::invariant_failed();
    } catch (const std::out_of_range&) {
    }
    if ((flags & 2u) != 0 && view.size() <= 4096) {
      travkit::pff::PffParams params;
      if (!layout.fields.empty()) params.intensity_field = layout.fields.back().name;
      travkit::pff::Filter filter(params);
      const travkit::LaserScan& scan = filter.process(view, 1.0);
      travkit_fuzz::check(scan.intensities.empty() || scan.intensities.size() == scan.ranges.size());
    }
    (void)sum;
  } catch (const travkit::Error&) {
    // A malformed layout: documented.
  }
  return 0;
}
