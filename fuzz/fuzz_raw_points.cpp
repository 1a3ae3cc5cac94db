// The raw point reader (io::parse_raw_layout, io::raw_points_layout and a
// PointCloud2View over the bytes in place): any spec and any bytes must
// either give a view that reads every field of every point, or throw
// travkit::Error.
//
// Input: u8 spec length (up to 64), the spec text, u16 record_size (0: the
// fields' sum), u8 flags (bit 0: big-endian), then the records.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "travkit/io/raw_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input input(data, size);
  const std::string spec = input.take_string(64);
  const auto record_size = input.take<std::uint16_t>();
  const auto order = (input.take<std::uint8_t>() & 1u) != 0 ? travkit::io::ByteOrder::kBigEndian
                                                            : travkit::io::ByteOrder::kLittleEndian;
  // An exact-size copy of the records, so ASan catches a read one byte past them.
  const std::vector<std::uint8_t> records(input.here(), input.here() + input.remaining());
  try {
    const travkit::io::RawLayout layout = travkit::io::parse_raw_layout(spec, record_size, order);
    travkit_fuzz::check(record_size == 0 || layout.record_size == record_size);
    const travkit::PointCloud2Layout cloud = travkit::io::raw_points_layout(layout, records.size());
    travkit_fuzz::check(std::uint64_t(cloud.width) * layout.record_size == records.size());
    const travkit::PointCloud2View view(cloud, records.data(), records.size());
    double sum = 0.0;
    view.for_each([&](std::size_t, float x, float y, float z) { sum += double(x) + y + z; });
    for (const travkit::io::RawField& f : layout.fields) {
      const travkit::FieldAccessor accessor = view.field(f.name);
      for (std::size_t i = 0; i < view.size(); ++i) sum += accessor.read(view.point_bytes(0, i));
    }
    (void)sum;
  } catch (const travkit::Error&) {
    // A bad spec or a size that is not a multiple of the record: documented.
  }
  return 0;
}
