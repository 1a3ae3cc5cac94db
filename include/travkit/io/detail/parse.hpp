#pragma once
// Locale-independent text scanning for the header and ascii readers, and
// size arithmetic that reports overflow instead of wrapping, because every
// size the readers multiply comes from an untrusted file.
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

namespace travkit::io::detail {

[[nodiscard]] constexpr bool is_space(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// The words of one line, split on blanks; views into `line`.
[[nodiscard]] inline std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

/// Cursor over whitespace-separated words of a byte range (ascii bodies).
class WordScanner {
 public:
  WordScanner(const std::uint8_t* bytes, std::size_t size) noexcept
      : text_(reinterpret_cast<const char*>(bytes), size) {}

  /// The next word, or an empty view at the end of the text.
  [[nodiscard]] std::string_view next() noexcept {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

/// Parses the whole word as T (integer or floating point) with
/// std::from_chars, so no locale can change the decimal point. Accepts a
/// leading '+', and for floating point "nan" and "inf"; rejects values out
/// of T's range and trailing characters.
template <class T>
[[nodiscard]] std::optional<T> parse_number(std::string_view word) noexcept {
  const bool had_plus = !word.empty() && word.front() == '+';
  if (had_plus) word.remove_prefix(1);
  // One sign only: "+-5" and "++5" are malformed.
  if (word.empty() || word.front() == '+' || (had_plus && word.front() == '-')) return std::nullopt;
  T value{};
  const char* const end = word.data() + word.size();
  std::from_chars_result result{};
  if constexpr (std::is_floating_point_v<T>) {
    result = std::from_chars(word.data(), end, value, std::chars_format::general);
  } else {
    result = std::from_chars(word.data(), end, value);
  }
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

/// a * b, or nullopt when the product would exceed `limit`.
[[nodiscard]] constexpr std::optional<std::uint64_t> checked_mul(
    std::uint64_t a, std::uint64_t b,
    std::uint64_t limit = std::numeric_limits<std::uint64_t>::max()) noexcept {
  if (a != 0 && b > limit / a) return std::nullopt;
  return a * b;
}

}  // namespace travkit::io::detail
