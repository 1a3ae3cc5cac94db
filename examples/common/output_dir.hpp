#pragma once
// Creating the folders examples write their pictures into.
#include <string>

#include <sys/stat.h>

namespace travkit_examples {

/// mkdir -p: creates every missing folder of `path`; existing ones are fine.
inline void make_dirs(const std::string& path) {
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    ::mkdir(path.substr(0, slash).c_str(), 0755);
    if (slash == std::string::npos) break;
  }
}

}  // namespace travkit_examples
