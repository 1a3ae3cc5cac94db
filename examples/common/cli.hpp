#pragma once
// The command-line handling every example shares: --flag value and
// --flag=value, switches, numbers checked to the last character and to
// their range, one error type for a bad command line and one for an input
// of which nothing was usable, and run_main, which turns what main's body
// throws into a one-line message and an exit code.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "travkit/core/error.hpp"

namespace travkit_examples {

/// A bad command line; run_main prints it as one line and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An input that was read but of which nothing was usable (every sample
/// rejected, no points, no scans); the message names the likely cause.
/// run_main prints it as one line and exits with 1.
struct UnusableInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A finite number, the whole of `text`. \throw UsageError naming `flag`.
inline float parse_float(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const float value = std::strtof(text.c_str(), &end);
  // strtof accepts "inf" and "nan"; no option here means either.
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    throw UsageError(flag + ": '" + text + "' is not a finite number");
  }
  return value;
}

/// `value` in at most six significant digits, for messages.
inline std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// A finite number > 0, the whole of `text`: heights, sizes, resolutions.
/// \throw UsageError naming `flag`.
inline float parse_positive(const std::string& flag, const std::string& text) {
  const float value = parse_float(flag, text);
  if (!(value > 0.0f)) throw UsageError(flag + ": '" + text + "' must be > 0");
  return value;
}

/// A finite number >= 0, the whole of `text`: margins, clearances, noise.
/// \throw UsageError naming `flag`.
inline float parse_non_negative(const std::string& flag, const std::string& text) {
  const float value = parse_float(flag, text);
  if (!(value >= 0.0f)) throw UsageError(flag + ": '" + text + "' must be >= 0");
  return value;
}

/// A finite number in [lo, hi], or in (lo, hi] when `open_below`.
/// \throw UsageError naming `flag` and the interval.
inline float parse_in_range(const std::string& flag, const std::string& text, float lo, float hi,
                            bool open_below = false) {
  const float value = parse_float(flag, text);
  if (!((open_below ? value > lo : value >= lo) && value <= hi)) {
    throw UsageError(flag + ": '" + text + "' must be in " + (open_below ? "(" : "[") + number_text(double(lo)) +
                     ", " + number_text(double(hi)) + "]");
  }
  return value;
}

/// A whole number in [lo, hi], the whole of `text` (counts: particles, runs).
/// \throw UsageError naming `flag` and the interval.
inline std::size_t parse_count(const std::string& flag, const std::string& text, std::size_t lo, std::size_t hi) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || value < 0 ||
      static_cast<unsigned long long>(value) < lo || static_cast<unsigned long long>(value) > hi) {
    throw UsageError(flag + ": '" + text + "' must be a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  }
  return static_cast<std::size_t>(value);
}

/// Exactly `count` comma-separated finite numbers. \throw UsageError naming `flag`.
inline std::vector<float> parse_list(const std::string& flag, const std::string& text, std::size_t count) {
  std::vector<float> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    values.push_back(parse_float(flag, text.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != count) {
    throw UsageError(flag + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  }
  return values;
}

/// A whole number >= 0, the whole of `text` (seeds: parsed as integers, since
/// through a float seeds above 2^24 would silently change).
/// \throw UsageError naming `flag`.
inline std::uint64_t parse_seed(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || end != text.c_str() + text.size() ||
      errno == ERANGE) {
    throw UsageError(flag + ": '" + text + "' must be a whole number >= 0");
  }
  return static_cast<std::uint64_t>(value);
}

inline bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Walks argv: `on_switch(flag)` returns true for a flag that takes no
/// value; otherwise `takes_value(flag)` must hold and `on_value(flag,
/// value)` gets the value, from `--flag=value` or the next argument.
/// \throw UsageError for a positional argument, an unknown flag, a value
/// given to a switch, or a missing value.
template <class OnSwitch, class TakesValue, class OnValue>
void parse_flags(int argc, char** argv, OnSwitch&& on_switch, TakesValue&& takes_value, OnValue&& on_value) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("-", 0) != 0) throw UsageError("unexpected argument '" + arg + "' (see --help)");
    const std::size_t equals = arg.find('=');
    const std::string flag = arg.substr(0, equals);
    if (on_switch(flag)) {
      if (equals != std::string::npos) throw UsageError(flag + " takes no value");
      continue;
    }
    if (!takes_value(flag)) throw UsageError("unknown option '" + flag + "' (see --help)");
    std::string value;
    if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
    } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
      value = argv[++i];
    } else {
      throw UsageError("missing value for " + flag);
    }
    on_value(flag, value);
  }
}

/// `message` as it was thrown.
inline std::string as_thrown(std::string message) { return message; }

/// `message` on one line: each line break becomes a space.
inline std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message;
}

/// `message` as one printable line: a message that quotes a malformed file
/// may carry line breaks and other control bytes, shown as '?'.
inline std::string printable_line(std::string message) {
  for (char& c : message) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  }
  return message;
}

/// How run_main reports an exception: the exit code of a travkit::Error and
/// what becomes of the message before it is printed.
struct ErrorReport {
  int travkit_error_exit;              ///< exit code for a travkit::Error
  std::string (*format)(std::string);  ///< the message as printed
};

/// Programs that read input files: a travkit::Error means a malformed input
/// or invalid parameters, exit 2, and messages are kept on one line.
inline constexpr ErrorReport kInputErrors{2, one_line};

/// Programs that make their own input: any failure other than a bad command
/// line exits 1, and messages are printed as thrown.
inline constexpr ErrorReport kPlainErrors{1, as_thrown};

/// Prints `help` on stdout and returns main's exit code for it, 0.
inline int print_help(const char* help) {
  std::fputs(help, stdout);
  return 0;
}

/// The whole of an example's main: returns `body()`, or, when it throws, prints
/// "program: message" on stderr (the message through `report.format`) and
/// returns 2 for a UsageError, 1 for an UnusableInput,
/// `report.travkit_error_exit` for a travkit::Error and 1 for any other
/// std::exception (an output file that could not be written).
template <class Body>
int run_main(const char* program, const ErrorReport& report, Body&& body) {
  const auto fail = [&](const std::exception& e, int exit_code) {
    std::fprintf(stderr, "%s: %s\n", program, report.format(e.what()).c_str());
    return exit_code;
  };
  try {
    return body();
  } catch (const UsageError& e) {
    return fail(e, 2);
  } catch (const UnusableInput& e) {
    return fail(e, 1);
  } catch (const travkit::Error& e) {
    return fail(e, report.travkit_error_exit);
  } catch (const std::exception& e) {
    return fail(e, 1);
  }
}

}  // namespace travkit_examples
