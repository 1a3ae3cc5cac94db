#pragma once
#include <sstream>
#include <stdexcept>
#include <string>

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

/// Builds an Error message from streamable parts, so call sites read as one
/// sentence: `throw_error("fov_deg = ", v, " must be in (0, 360]")`.
template <class... Parts>
[[noreturn]] void throw_error(const Parts&... parts) {
  std::ostringstream message;
  (message << ... << parts);
  throw Error(message.str());
}

}  // namespace detail
}  // namespace travkit
