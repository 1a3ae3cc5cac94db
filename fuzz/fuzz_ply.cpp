// The PLY reader from memory (io::parse_ply, the core every PLY reader
// calls): any bytes must either parse or throw travkit::Error, and a cloud
// that parses must hold exactly the bytes its layout describes, so that its
// view can read every property of every vertex.
#include <cstdint>
#include <vector>

#include "fuzz_input.hpp"
#include "travkit/io/ply.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An exact-size copy, so ASan catches a read one byte past the file.
  const std::vector<std::uint8_t> bytes(data, data + size);
  try {
    const travkit::io::PlyCloud cloud = travkit::io::parse_ply(bytes.data(), bytes.size());
    const travkit::PointCloud2Layout& layout = cloud.layout;
    travkit_fuzz::check(layout.height == 1);
    travkit_fuzz::check(cloud.data.size() == layout.row_step);
    travkit_fuzz::check(layout.row_step == std::uint64_t(layout.width) * layout.point_step);
    try {
      const travkit::PointCloud2View view = cloud.view();
      double sum = 0.0;
      view.for_each([&](std::size_t, float x, float y, float z) { sum += double(x) + y + z; });
      for (const travkit::PointField& f : layout.fields) {
        const travkit::FieldAccessor a = view.field(f.name);
        for (std::size_t i = 0; i < view.size(); ++i) sum += a.read(view.point_bytes(0, i));
      }
      (void)sum;
    } catch (const travkit::Error&) {
      // No x, y, z of float / double: documented for view().
    }
  } catch (const travkit::Error&) {
    // A malformed file: documented.
  }
  return 0;
}
