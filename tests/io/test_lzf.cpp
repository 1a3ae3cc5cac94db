#include <algorithm>
#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "travkit/io/lzf.hpp"

using Bytes = std::vector<std::uint8_t>;
using travkit::io::lzf_decompress;

namespace {

Bytes bytes_of(const std::string& s) { return Bytes(s.begin(), s.end()); }

Bytes decompress(const Bytes& in, std::size_t capacity) {
  Bytes out(capacity);
  out.resize(lzf_decompress(in.data(), in.size(), out.data(), out.size()));
  return out;
}

// A brute-force greedy encoder, independent of the decoder under test: it
// searches the whole 8 KiB window for the longest match at every position.
Bytes lzf_encode(const Bytes& raw) {
  Bytes out;
  std::size_t literal_start = 0;
  const auto flush_literals = [&](std::size_t end) {
    for (std::size_t i = literal_start; i < end; i += 32) {
      const std::size_t run = std::min<std::size_t>(32, end - i);
      out.push_back(static_cast<std::uint8_t>(run - 1));
      out.insert(out.end(), raw.begin() + std::ptrdiff_t(i), raw.begin() + std::ptrdiff_t(i + run));
    }
  };
  std::size_t pos = 0;
  while (pos < raw.size()) {
    std::size_t best_len = 0, best_dist = 0;
    for (std::size_t dist = 1; dist <= std::min<std::size_t>(pos, 8192); ++dist) {
      std::size_t len = 0;
      while (pos + len < raw.size() && len < 264 && raw[pos + len] == raw[pos - dist + len]) ++len;
      if (len > best_len) {
        best_len = len;
        best_dist = dist;
      }
    }
    if (best_len < 3) {
      ++pos;
      continue;
    }
    flush_literals(pos);
    const std::size_t code = best_len - 2, off = best_dist - 1;
    const auto high = static_cast<std::uint8_t>(off >> 8);
    if (code < 7) {
      out.push_back(static_cast<std::uint8_t>((code << 5) | high));
    } else {
      out.push_back(static_cast<std::uint8_t>((7u << 5) | high));
      out.push_back(static_cast<std::uint8_t>(code - 7));
    }
    out.push_back(static_cast<std::uint8_t>(off & 0xffu));
    pos += best_len;
    literal_start = pos;
  }
  flush_literals(raw.size());
  return out;
}

}  // namespace

TEST_CASE("LZF literal runs are copied", "[io][lzf]") {
  REQUIRE(decompress({2, 'a', 'b', 'c'}, 3) == bytes_of("abc"));
  REQUIRE(decompress({0, 'x', 1, 'y', 'z'}, 8) == bytes_of("xyz"));
  Bytes longest{31};
  for (int i = 0; i < 32; ++i) longest.push_back(static_cast<std::uint8_t>('A' + i % 26));
  REQUIRE(decompress(longest, 32) == Bytes(longest.begin() + 1, longest.end()));
  REQUIRE(decompress({}, 0).empty());
}

TEST_CASE("LZF back-references repeat earlier output", "[io][lzf]") {
  // length (4 << 5 -> 4 + 2 = 6), distance 2 + 1 = 3
  REQUIRE(decompress({2, 'a', 'b', 'c', 4 << 5, 2}, 9) == bytes_of("abcabcabc"));
  // distance 1 overlaps the bytes being written: a run
  REQUIRE(decompress({0, 'a', 1 << 5, 0}, 4) == bytes_of("aaaa"));
  SECTION("long back-reference: a 3-bit length of 7 is extended by the next byte") {
    REQUIRE(decompress({0, 'q', 7 << 5, 0, 0}, 16) == Bytes(10, 'q'));
    REQUIRE(decompress({0, 'q', 7 << 5, 255, 0}, 300) == Bytes(265, 'q'));  // 1 + 7 + 255 + 2
  }
  SECTION("the farthest distance, 8192, uses all 13 offset bits") {
    Bytes stream, expected;
    for (int run = 0; run < 256; ++run) {
      stream.push_back(31);
      for (int i = 0; i < 32; ++i) {
        const auto b = static_cast<std::uint8_t>(run * 7 + i);
        stream.push_back(b);
        expected.push_back(b);
      }
    }
    stream.insert(stream.end(), {(1 << 5) | 31, 255});  // length 3, distance 8192
    expected.insert(expected.end(), expected.begin(), expected.begin() + 3);
    REQUIRE(decompress(stream, expected.size()) == expected);
  }
}

TEST_CASE("LZF round trip through an independent encoder", "[io][lzf]") {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> symbol(0, 3);
  Bytes raw;
  for (int i = 0; i < 20000; ++i) {
    raw.push_back(static_cast<std::uint8_t>(i % 1000 < 500 ? symbol(rng) : i % 7));
  }
  const Bytes stream = lzf_encode(raw);
  REQUIRE(stream.size() < raw.size());
  REQUIRE(lzf_decompress(stream.data(), stream.size(), raw.size()) == raw);
}

TEST_CASE("LZF rejects malformed streams", "[io][lzf]") {
  using Catch::Contains;
  SECTION("truncated literal run") {
    REQUIRE_THROWS_WITH(decompress({5, 'a', 'b'}, 16),
                        Contains("literal run of 6 bytes") && Contains("truncated"));
  }
  SECTION("truncated back-reference") {
    REQUIRE_THROWS_WITH(decompress({0, 'a', 1 << 5}, 16),
                        Contains("back-reference") && Contains("truncated"));
    REQUIRE_THROWS_WITH(decompress({0, 'a', 7 << 5, 3}, 16), Contains("needs 2 more input bytes"));
  }
  SECTION("offset before the start of the output") {
    REQUIRE_THROWS_WITH(decompress({1 << 5, 0}, 16), Contains("offset before start"));
    REQUIRE_THROWS_WITH(decompress({0, 'a', 1 << 5, 1}, 16), Contains("points 2 bytes back but only 1"));
  }
  SECTION("output overflow") {
    REQUIRE_THROWS_WITH(decompress({2, 'a', 'b', 'c'}, 2), Contains("output overflow"));
    REQUIRE_THROWS_WITH(decompress({0, 'a', 7 << 5, 255, 0}, 100), Contains("output overflow"));
    REQUIRE_THROWS_AS(decompress({0, 'a'}, 0), travkit::Error);
  }
  SECTION("size differing from the expected one") {
    const Bytes stream{2, 'a', 'b', 'c'};
    REQUIRE_THROWS_WITH(lzf_decompress(stream.data(), stream.size(), 4), Contains("size mismatch"));
  }
}
