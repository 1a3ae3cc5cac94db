#pragma once
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace travkit {

/// Thrown for invalid configuration or malformed input buffers and files.
/// The message names the offending field and the range it must lie in.
/// Per-point problems (NaN, inf, zero range) are never thrown: blocks skip
/// and count them.
class Error : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {

// The pieces of an error message, appended by plain functions. Every
// validate() in travkit builds its messages from these, so the variadic
// throw_error below must stay a thin fold over them: a fold over ostream
// operators would be instantiated afresh for every call's sequence of
// argument types (one per string-literal length), in every translation
// unit that includes the headers, though none of it runs unless a check fails.
inline void append_part(std::string& out, const char* text) { out += text; }
inline void append_part(std::string& out, std::string_view text) { out += text; }
inline void append_part(std::string& out, const std::string& text) { out += text; }
inline void append_part(std::string& out, char c) { out += c; }
inline void append_part(std::string& out, bool value) { out += value ? '1' : '0'; }
inline void append_part(std::string& out, long long value) { out += std::to_string(value); }
inline void append_part(std::string& out, unsigned long long value) { out += std::to_string(value); }
/// Floating point as ostream prints it by default (6 significant digits):
/// "0.4", "1e+12", "inf", "nan".
inline void append_part(std::string& out, double value) {
  std::ostringstream text;
  text << value;
  out += text.str();
}
inline void append_part(std::string& out, long double value) {
  std::ostringstream text;
  text << value;
  out += text.str();
}

/// Maps an argument onto one of the overloads above: integers widen, float
/// becomes double (same digits at ostream's default precision), text and
/// characters stay what they are; anything else is streamed.
template <class T>
void append_any(std::string& out, const T& value) {
  using U = std::remove_cv_t<T>;
  if constexpr (std::is_same_v<U, bool>) {
    append_part(out, value);
  } else if constexpr (std::is_same_v<U, char> || std::is_same_v<U, signed char> || std::is_same_v<U, unsigned char>) {
    append_part(out, static_cast<char>(value));  // ostream prints every char type as a character
  } else if constexpr (std::is_integral_v<U> && std::is_signed_v<U>) {
    append_part(out, static_cast<long long>(value));
  } else if constexpr (std::is_integral_v<U>) {
    append_part(out, static_cast<unsigned long long>(value));
  } else if constexpr (std::is_same_v<U, float> || std::is_same_v<U, double>) {
    append_part(out, static_cast<double>(value));
  } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
    append_part(out, std::string_view(value));
  } else {
    std::ostringstream text;
    text << value;
    out += text.str();
  }
}

/// Builds an Error message from streamable parts, so call sites read as one
/// sentence: `throw_error("fov_deg = ", v, " must be in (0, 360]")`. Parts
/// are taken by value so string literals decay to const char*, whatever
/// their length.
template <class... Parts>
[[noreturn]] void throw_error(Parts... parts) {
  std::string message;
  (append_any(message, parts), ...);
  throw Error(message);
}

}  // namespace detail
}  // namespace travkit
