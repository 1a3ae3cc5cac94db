#pragma once
// Whole-stream reads and fixed byte-order loads and stores shared by the
// readers and writers, so no reader depends on the host's byte order.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "travkit/core/error.hpp"

namespace travkit::io::detail {

/// Everything left in `in`. Readers parse from memory so that one byte-level
/// parser serves streams, files and fuzzers alike.
/// \throw travkit::Error when the stream cannot be read.
[[nodiscard]] inline std::vector<std::uint8_t> read_stream(std::istream& in, const char* format) {
  if (!in.good()) travkit::detail::throw_error(format, ": input stream is not readable");
  std::vector<std::uint8_t> bytes;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0) {
    const auto got = static_cast<std::size_t>(in.gcount());
    const std::size_t old_size = bytes.size();
    bytes.resize(old_size + got);
    std::memcpy(bytes.data() + old_size, chunk, got);
  }
  if (in.bad()) travkit::detail::throw_error(format, ": reading the input stream failed");
  return bytes;
}

/// \throw travkit::Error naming the path when the file cannot be opened or read.
[[nodiscard]] inline std::vector<std::uint8_t> read_file(const std::string& path, const char* format) {
  std::ifstream file(path, std::ios::binary);
  if (!file) travkit::detail::throw_error(format, ": cannot open '", path, "'");
  return read_stream(file, format);
}

/// \throw travkit::Error when an earlier write to `out` failed.
inline void check_written(const std::ostream& out, const char* format) {
  if (!out) travkit::detail::throw_error(format, ": writing to the output stream failed");
}

template <std::size_t kBytes>
struct UnsignedOfSize;
template <>
struct UnsignedOfSize<1> {
  using type = std::uint8_t;
};
template <>
struct UnsignedOfSize<2> {
  using type = std::uint16_t;
};
template <>
struct UnsignedOfSize<4> {
  using type = std::uint32_t;
};
template <>
struct UnsignedOfSize<8> {
  using type = std::uint64_t;
};

/// Writes an arithmetic value as little-endian bytes (PCD's byte order).
template <class T>
void store_le(T value, std::uint8_t* dst) noexcept {
  static_assert(std::is_arithmetic_v<T>, "store_le takes numbers only");
  using Bits = typename UnsignedOfSize<sizeof(T)>::type;
  Bits bits;
  std::memcpy(&bits, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) dst[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}

/// Reads an unsigned integer stored little-endian.
template <class U>
[[nodiscard]] U load_le(const std::uint8_t* src) noexcept {
  static_assert(std::is_unsigned_v<U>, "load_le reads unsigned integers");
  U value = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) value = static_cast<U>(value | U(src[i]) << (8 * i));
  return value;
}

}  // namespace travkit::io::detail
