#pragma once
// The one place the version lives: CMakeLists.txt parses these three lines.
#define TRAVKIT_VERSION_MAJOR 0
#define TRAVKIT_VERSION_MINOR 1
#define TRAVKIT_VERSION_PATCH 0

namespace travkit {
inline constexpr int kVersionMajor = TRAVKIT_VERSION_MAJOR;
inline constexpr int kVersionMinor = TRAVKIT_VERSION_MINOR;
inline constexpr int kVersionPatch = TRAVKIT_VERSION_PATCH;
}  // namespace travkit
