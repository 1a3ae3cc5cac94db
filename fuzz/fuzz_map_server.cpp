// The map_server reader: a YAML text and the PGM image it names. The input
// is split into the YAML (length from the first two bytes) and the PGM
// bytes, which are parsed from memory (io::parse_pnm) and, since
// read_map_yaml loads its image from a file, written to a private
// directory as "map.pgm" for every run. Only travkit::Error may escape.
// YAML texts with a '/' are skipped, so the image named is always a file
// of that directory (or missing), never one elsewhere on the machine.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_input.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/mapping/map_file.hpp"

namespace {

const std::string& work_dir() {
  static const std::string dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "travkit_fuzz_map_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    return pattern;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  const std::size_t yaml_size = std::min<std::size_t>(in.take<std::uint16_t>(), in.remaining());
  const std::string yaml(reinterpret_cast<const char*>(in.here()), yaml_size);
  in.skip(yaml_size);
  const std::vector<std::uint8_t> pgm(in.here(), in.here() + in.remaining());

  try {
    const travkit::io::GrayImage image = travkit::io::parse_pnm(pgm.data(), pgm.size());
    travkit_fuzz::check(image.pixels.size() == std::size_t(image.width) * image.height);
    for (const std::uint16_t v : image.pixels) travkit_fuzz::check(v <= image.maxval);
  } catch (const travkit::Error&) {
  }

  if (yaml.find('/') != std::string::npos) return 0;
  const std::string& dir = work_dir();
  {
    std::ofstream file(dir + "/map.pgm", std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(pgm.data()), std::streamsize(pgm.size()));
    if (!file) std::abort();
  }
  try {
    const travkit::mapping::MapFile map = travkit::mapping::read_map_yaml(yaml, dir);
    travkit_fuzz::check(map.grid.width() >= 1 && map.grid.height() >= 1);
    travkit_fuzz::check(map.metadata.free_thresh < map.metadata.occupied_thresh);
    std::size_t known = 0;
    for (int j = 0; j < map.grid.height(); ++j) {
      for (int i = 0; i < map.grid.width(); ++i) known += map.grid.state(i, j) != travkit::mapping::CellState::kUnknown;
    }
    (void)known;
  } catch (const travkit::Error&) {
  }
  return 0;
}
