#pragma once
// The whole text of a file that may be gzip-compressed, told apart by
// content (zlib's gzread passes other files through unchanged). Link
// ZLIB::ZLIB to use it.
#include <zlib.h>

#include <memory>
#include <string>

#include "travkit/core/error.hpp"

namespace travkit_examples {

/// \throw travkit::Error when the file cannot be opened or is a damaged gzip stream.
inline std::string read_text_maybe_gzip(const std::string& path) {
  const std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), gzclose);
  if (!file) travkit::detail::throw_error("cannot open '", path, "'");
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file.get(), buffer, sizeof buffer);
    if (n < 0) {
      int code = 0;
      const char* message = gzerror(file.get(), &code);
      travkit::detail::throw_error("'", path, "': ", message != nullptr ? message : "read error");
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace travkit_examples
