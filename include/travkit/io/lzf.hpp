#pragma once
// LZF decompression, the codec of PCD's binary_compressed data. Written from
// the stream format: a control byte below 32 starts a literal run of
// ctrl + 1 bytes; any other control byte is a back-reference whose length is
// (ctrl >> 5) + 2 (a 3-bit length of 7 is extended by the next byte) and
// whose distance is ((ctrl & 31) << 8) + next byte + 1 back from the output.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "travkit/core/error.hpp"

namespace travkit::io {

/// The most output bytes one input byte can produce: a long back-reference
/// takes 3 input bytes and yields at most 7 + 255 + 2 = 264 bytes. Readers
/// use it to reject a declared size before allocating for it.
inline constexpr std::size_t kLzfMaxExpansion = 88;

/// Decompresses `in_size` bytes of LZF into `out`, which holds
/// `out_capacity` bytes, and returns how many bytes were written. Every read
/// and write is checked, so a hostile stream cannot leave either buffer.
/// \throw travkit::Error for a truncated literal run or back-reference, a
///        back-reference to before the start of the output, or output that
///        would exceed `out_capacity`.
inline std::size_t lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out,
                                  std::size_t out_capacity) {
  using travkit::detail::throw_error;
  std::size_t ip = 0;
  std::size_t op = 0;
  while (ip < in_size) {
    const std::size_t ctrl_at = ip;
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t run = std::size_t(ctrl) + 1;
      if (run > in_size - ip) {
        throw_error("LZF: literal run of ", run, " bytes at input byte ", ctrl_at, " is truncated: only ",
                    in_size - ip, " input bytes remain");
      }
      if (run > out_capacity - op) {
        throw_error("LZF: output overflow: literal run at input byte ", ctrl_at, " needs ", run,
                    " bytes but only ", out_capacity - op, " of ", out_capacity, " remain");
      }
      std::memcpy(out + op, in + ip, run);
      ip += run;
      op += run;
      continue;
    }
    std::size_t length = ctrl >> 5;
    const std::size_t extra_bytes = length == 7 ? 2 : 1;
    if (extra_bytes > in_size - ip) {
      throw_error("LZF: back-reference at input byte ", ctrl_at, " is truncated: needs ", extra_bytes,
                  " more input bytes, ", in_size - ip, " remain");
    }
    if (length == 7) length += in[ip++];
    length += 2;
    const std::size_t distance = (std::size_t(ctrl & 31u) << 8) + in[ip++] + 1;
    if (distance > op) {
      throw_error("LZF: back-reference at input byte ", ctrl_at, " points ", distance,
                  " bytes back but only ", op, " bytes have been written (offset before start)");
    }
    if (length > out_capacity - op) {
      throw_error("LZF: output overflow: back-reference at input byte ", ctrl_at, " copies ", length,
                  " bytes but only ", out_capacity - op, " of ", out_capacity, " remain");
    }
    if (distance >= length) {
      std::memcpy(out + op, out + op - distance, length);
      op += length;
    } else {
      // Source and destination overlap (distance < length): that is how
      // LZF encodes runs, and only a forward byte copy reproduces them.
      // GCC 12 at -O3, given a constant input, proves "overflows" on paths
      // the bounds check above has already ruled out; silence it here only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif
      std::uint8_t* dst = out + op;
      const std::uint8_t* src = dst - distance;
      for (std::size_t k = 0; k < length; ++k) dst[k] = src[k];
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
      op += length;
    }
  }
  return op;
}

/// Decompresses into a new buffer that must come out exactly `expected_size`
/// bytes long. \throw travkit::Error as above, or when the size differs.
[[nodiscard]] inline std::vector<std::uint8_t> lzf_decompress(const std::uint8_t* in, std::size_t in_size,
                                                              std::size_t expected_size) {
  std::vector<std::uint8_t> out(expected_size);
  const std::size_t written = lzf_decompress(in, in_size, out.data(), out.size());
  if (written != expected_size) {
    travkit::detail::throw_error("LZF: decompressed size mismatch: stream expands to ", written,
                                 " bytes, expected ", expected_size);
  }
  return out;
}

}  // namespace travkit::io
