#pragma once
// A cursor over a fuzzer's input bytes, shared by the fuzz targets. Values
// are read little-endian from the front, so seed files are easy to write by
// hand (fuzz/make_corpus.py); past the end every read returns zero, so any
// input, however short, is a valid one.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>

namespace travkit_fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  [[nodiscard]] std::size_t remaining() const noexcept { return size_ - pos_; }
  [[nodiscard]] const std::uint8_t* here() const noexcept { return data_ + pos_; }

  /// A number of type T from its raw little-endian bytes (floats keep NaN and inf patterns).
  template <class T>
  T take() noexcept {
    static_assert(std::is_arithmetic_v<T>, "Input::take reads numbers");
    unsigned char raw[sizeof(T)] = {};
    const std::size_t n = sizeof(T) < remaining() ? sizeof(T) : remaining();
    if (n > 0) std::memcpy(raw, data_ + pos_, n);
    pos_ += n;
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  bool take_bool() noexcept { return (take<std::uint8_t>() & 1u) != 0; }

  /// Up to `max_length` bytes as a string, length from one byte.
  std::string take_string(std::size_t max_length) {
    const std::size_t wanted = take<std::uint8_t>() % (max_length + 1);
    const std::size_t n = wanted < remaining() ? wanted : remaining();
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }

  /// Skips `n` bytes (fewer at the end).
  void skip(std::size_t n) noexcept { pos_ += n < remaining() ? n : remaining(); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

/// Stops the run with a crash that libFuzzer records, for a violated
/// invariant, naming the line of the check that failed.
[[noreturn]] inline void invariant_failed(const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
  std::fprintf(stderr, "travkit_fuzz: invariant failed at %s:%d\n", file, line);
  __builtin_trap();
}

inline void check(bool condition, const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
  if (!condition) invariant_failed(file, line);
}

}  // namespace travkit_fuzz
