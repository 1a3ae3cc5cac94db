// Uses the core the way a driver author would: wraps a PointCloud2-style
// buffer and walks it. Exits non-zero when anything disagrees.
#include <cstdio>
#include <cstring>
#include <vector>

#include <travkit/travkit.hpp>

// travkit::travkit is the blocks only: the simulator is not on its include path.
#if __has_include(<travkit/sim/scene.hpp>)
#error "travkit::travkit must not put the simulator on the include path"
#endif

int main() {
  std::vector<float> xyz = {1.0f, 2.0f, 0.5f, -1.0f, 4.0f, 0.25f};
  travkit::PointCloud2Layout layout;
  layout.width = 2;
  layout.point_step = 12;
  layout.row_step = 24;
  layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  std::vector<std::uint8_t> bytes(24);
  std::memcpy(bytes.data(), xyz.data(), bytes.size());

  const travkit::PointCloud2View view(layout, bytes.data(), bytes.size());
  float sum_z = 0.0f;
  travkit::for_each_point(view, [&](std::size_t, float, float, float z) { sum_z += z; });
  const double yaw = travkit::wrap_to_pi(3.0 * travkit::kPi<double>);
  if (view.size() != 2 || sum_z != 0.75f || yaw > -3.14) {
    std::fprintf(stderr, "consumer: unexpected result\n");
    return 1;
  }
  std::printf("consumer: travkit %d.%d.%d works (2 points, sum z = %.2f)\n", travkit::kVersionMajor,
              travkit::kVersionMinor, travkit::kVersionPatch, static_cast<double>(sum_z));
  return 0;
}
