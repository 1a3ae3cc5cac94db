#pragma once
// What every soak program shares: the resident memory read from
// /proc/self/status, a command line of counts (`--quick` for the short run
// ctest makes), and the checks that decide the exit code. Output is one
// "soak: ..." line per figure, so scripts/soak can collect them.
#include <fcntl.h>
#include <unistd.h>

#include <ctime>

#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

// AddressSanitizer keeps freed blocks in a quarantine and maps shadow
// memory as pages are first touched, so resident memory says nothing about
// the program's own use there; the plain builds judge it.
#if defined(__SANITIZE_ADDRESS__)
#define TRAVKIT_SOAK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TRAVKIT_SOAK_ASAN 1
#endif
#endif

namespace soak {

#if defined(TRAVKIT_SOAK_ASAN)
inline constexpr bool kResidentMemoryJudged = false;
#else
inline constexpr bool kResidentMemoryJudged = true;
#endif

/// [kiB] a field of /proc/self/status ("VmRSS", "VmHWM"); -1 where the
/// file or the field is missing (not Linux). Read with open/read into a
/// stack buffer, so sampling memory inside a measured loop allocates nothing.
inline long status_kib(const char* field) {
  char text[8192];
  const int fd = ::open("/proc/self/status", O_RDONLY);
  if (fd < 0) return -1;
  std::size_t size = 0;
  while (size + 1 < sizeof text) {
    const ssize_t got = ::read(fd, text + size, sizeof text - 1 - size);
    if (got <= 0) break;
    size += static_cast<std::size_t>(got);
  }
  ::close(fd);
  text[size] = '\0';
  const std::size_t key_length = std::strlen(field);
  for (const char* line = text; *line != '\0';) {
    if (std::strncmp(line, field, key_length) == 0 && line[key_length] == ':')
      return std::strtol(line + key_length + 1, nullptr, 10);
    const char* next = std::strchr(line, '\n');
    if (next == nullptr) break;
    line = next + 1;
  }
  return -1;
}

inline long resident_kib() { return status_kib("VmRSS"); }
inline long peak_resident_kib() { return status_kib("VmHWM"); }

/// CPU time of the process since construction: on a shared machine a soak's
/// per-frame figure should not count the time other programs took.
class CpuTimer {
 public:
  CpuTimer() noexcept : start_ns_(now_ns()) {}
  [[nodiscard]] double elapsed_ns() const noexcept { return now_ns() - start_ns_; }

 private:
  static double now_ns() noexcept {
    timespec t{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
  }
  double start_ns_;
};

/// Resident memory sampled through a run: the level after warm-up and the
/// highest level seen after it.
class ResidentTracker {
 public:
  void mark_warm() { warm_kib_ = max_kib_ = resident_kib(); }
  void sample() {
    const long now = resident_kib();
    if (now > max_kib_) max_kib_ = now;
  }
  [[nodiscard]] long warm_kib() const noexcept { return warm_kib_; }
  [[nodiscard]] long max_kib() const noexcept { return max_kib_; }
  [[nodiscard]] long growth_kib() const noexcept { return max_kib_ - warm_kib_; }

 private:
  long warm_kib_ = -1, max_kib_ = -1;
};

/// The command line: `--quick`, or `--name value` for any count the program
/// declared with count(). Unknown flags and bad numbers end the program
/// with exit code 2.
class Options {
 public:
  Options(int argc, char** argv, std::string program) : program_(std::move(program)) {
    for (int i = 1; i < argc; ++i) args_.emplace_back(argv[i]);
    quick_ = take_switch("--quick");
  }
  [[nodiscard]] bool quick() const noexcept { return quick_; }

  /// `--name N` if given, else `full` (or `quick` under --quick).
  long long count(const std::string& name, long long full, long long quick) {
    long long value = quick_ ? quick : full;
    for (std::size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] != "--" + name) continue;
      char* end = nullptr;
      const char* text = i + 1 < args_.size() ? args_[i + 1].c_str() : "";
      value = std::strtoll(text, &end, 10);
      if (*text == '\0' || *end != '\0' || value <= 0) fail_usage("--" + name + " needs a whole number > 0");
      args_.erase(args_.begin() + long(i), args_.begin() + long(i) + 2);
      break;
    }
    return value;
  }
  /// Call after the last count(): anything left is a mistake.
  void finish() const {
    if (!args_.empty()) fail_usage("unknown argument '" + args_.front() + "'");
  }

 private:
  bool take_switch(const std::string& flag) {
    for (std::size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] != flag) continue;
      args_.erase(args_.begin() + long(i));
      return true;
    }
    return false;
  }
  [[noreturn]] void fail_usage(const std::string& why) const {
    std::cerr << program_ << ": " << why << "\n";
    std::exit(2);
  }
  std::string program_;
  std::vector<std::string> args_;
  bool quick_ = false;
};

/// Collects pass/fail checks; the program returns exit_code().
class Verdict {
 public:
  explicit Verdict(std::string program) : program_(std::move(program)) {}
  void figure(const std::string& name, const std::string& value) const {
    std::cout << "soak: " << program_ << ": " << name << " = " << value << "\n";
  }
  template <class T>
  void figure(const std::string& name, T value) const {
    std::ostringstream text;
    text << value;
    figure(name, text.str());
  }
  /// A check on resident memory: reported, but not judged under
  /// AddressSanitizer (see kResidentMemoryJudged) or when the environment
  /// sets TRAVKIT_SOAK_SKIP_RSS (scripts/test --arm does: under qemu-user,
  /// /proc/self/status is the emulator's, whose code cache grows).
  void check_resident(bool ok, const std::string& what) {
    if (!kResidentMemoryJudged) {
      std::cout << "soak: " << program_ << ": SKIP " << what << " (not judged under AddressSanitizer)\n";
    } else if (std::getenv("TRAVKIT_SOAK_SKIP_RSS") != nullptr) {
      std::cout << "soak: " << program_ << ": SKIP " << what << " (TRAVKIT_SOAK_SKIP_RSS is set)\n";
    } else {
      check(ok, what);
    }
  }
  void check(bool ok, const std::string& what) {
    std::cout << "soak: " << program_ << ": " << (ok ? "PASS " : "FAIL ") << what << "\n";
    failures_ += ok ? 0 : 1;
  }
  [[nodiscard]] int exit_code() const {
    std::cout << "soak: " << program_ << ": " << (failures_ == 0 ? "all checks passed" : "FAILED") << "\n";
    return failures_ == 0 ? 0 : 1;
  }

 private:
  std::string program_;
  int failures_ = 0;
};

}  // namespace soak
