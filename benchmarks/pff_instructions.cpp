// Runs one Table II row through PFF, the naive loop or the streaming read a
// few times inside measured(), so that callgrind counts only that work:
//
//     valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*measured*'
//         build/release/benchmarks/pff_instructions Camera60_Stairs pff 5
//
// benchmarks/count_instructions.sh does this for every row and prints the
// instructions per point. Instruction counts do not depend on the machine's
// load, unlike times.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "pff_baselines.hpp"
#include "pff_frames.hpp"
#include "travkit/pff/pff.hpp"

namespace {

struct Named {
  const char* name;
  bench::Row row;
};
constexpr Named kRows[] = {
    {"Camera60_NoStairs", {bench::Sensor::kCamera, 60.0f, false}}, {"Camera60_Stairs", {bench::Sensor::kCamera, 60.0f, true}},
    {"Vlp360_NoStairs", {bench::Sensor::kVlp16, 360.0f, false}},   {"Vlp360_Stairs", {bench::Sensor::kVlp16, 360.0f, true}},
    {"Vlp180_NoStairs", {bench::Sensor::kVlp16, 180.0f, false}},   {"Vlp180_Stairs", {bench::Sensor::kVlp16, 180.0f, true}},
};

// Out of line and called once, so callgrind's --toggle-collect brackets it.
template <class Cloud>
__attribute__((noinline)) double measured(const std::string& what, const bench::Frame& f, const Cloud& cloud, int frames) {
  double sink = 0.0;
  if (what == "pff") {
    travkit::pff::Filter filter(f.params);
    for (int i = 0; i < frames; ++i) sink += double(filter.process(cloud).ranges[0]);
  } else if (what == "depth") {
    travkit::pff::DepthImageFilter filter(f.params, bench::camera_intrinsics());
    for (int i = 0; i < frames; ++i) sink += double(filter.process(f.depth_mm.data(), 640, 480).ranges[0]);
  } else if (what == "naive") {
    bench::NaiveScan naive(f.params);
    for (int i = 0; i < frames; ++i) sink += naive.process(cloud)[0];
  } else {
    for (int i = 0; i < frames; ++i) sink += double(bench::stream_read(cloud));
  }
  return sink;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: pff_instructions <row> pff|naive|stream|depth [frames] (depth: camera rows)\n");
    return 2;
  }
  const std::string what = argv[2];
  const int frames = argc > 3 ? std::atoi(argv[3]) : 5;
  for (const Named& r : kRows) {
    if (std::strcmp(r.name, argv[1]) != 0) continue;
    const bench::Frame f = bench::make_frame(r.row);
    const bool camera = r.row.sensor == bench::Sensor::kCamera;
    if (what == "depth" && !camera) {
      std::fprintf(stderr, "pff_instructions: depth needs a camera row\n");
      return 2;
    }
    // One frame first, outside the count: buffers are sized on it (warm-up).
    const double warm = camera ? measured(what, f, f.camera, 1) : measured(what, f, f.lidar, 1);
    const double sink = camera ? measured(what, f, f.camera, frames) : measured(what, f, f.lidar, frames);
    std::printf("points %zu frames %d (%g)\n", camera ? f.camera.size() : f.lidar.size(), frames, warm + sink);
    return 0;
  }
  std::fprintf(stderr, "pff_instructions: unknown row '%s'\n", argv[1]);
  return 2;
}
