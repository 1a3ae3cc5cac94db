#pragma once
// The byte order of multi-byte samples in a file, for the formats whose
// files come in both orders (16-bit PGM, raw point records).
#include <cstdint>

namespace travkit::io {

/// Byte order of the multi-byte samples of a file.
enum class ByteOrder : std::uint8_t {
  kBigEndian,    ///< most significant byte first (netpbm's rule, PNG, "network order")
  kLittleEndian  ///< least significant byte first (x86 and ARM memory dumps, KITTI .bin)
};

}  // namespace travkit::io
