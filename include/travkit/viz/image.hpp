#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace travkit::viz {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb& lhs, const Rgb& rhs) noexcept {
    return lhs.r == rhs.r && lhs.g == rhs.g && lhs.b == rhs.b;
  }
};

namespace colors {
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kUnknownGrey{160, 160, 160};
inline constexpr Rgb kRed{220, 30, 30};
inline constexpr Rgb kGreen{30, 170, 60};
inline constexpr Rgb kBlue{40, 90, 220};
inline constexpr Rgb kOrange{245, 140, 20};
}  // namespace colors

/// An RGB picture for people to look at (maps, scans, top views), row-major
/// with row 0 at the top as image files store it. Drawing outside the image
/// is clipped silently: callers draw world geometry that may leave the frame.
class RgbImage {
 public:
  RgbImage() = default;
  RgbImage(int width, int height, Rgb fill = colors::kWhite)
      : width_(std::max(width, 0)), height_(std::max(height, 0)),
        pixels_(std::size_t(width_) * std::size_t(height_) * 3) {
    this->fill(fill);
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  /// Interleaved R, G, B bytes, width * height * 3 of them.
  const std::vector<std::uint8_t>& bytes() const noexcept { return pixels_; }

  bool contains(int col, int row) const noexcept { return col >= 0 && row >= 0 && col < width_ && row < height_; }

  void fill(Rgb color) noexcept {
    for (std::size_t i = 0; i + 2 < pixels_.size(); i += 3) {
      pixels_[i] = color.r;
      pixels_[i + 1] = color.g;
      pixels_[i + 2] = color.b;
    }
  }

  void set(int col, int row, Rgb color) noexcept {
    if (!contains(col, row)) return;
    const std::size_t i = (std::size_t(row) * std::size_t(width_) + std::size_t(col)) * 3;
    pixels_[i] = color.r;
    pixels_[i + 1] = color.g;
    pixels_[i + 2] = color.b;
  }

  /// Colour at (col, row); black outside the image.
  Rgb at(int col, int row) const noexcept {
    if (!contains(col, row)) return colors::kBlack;
    const std::size_t i = (std::size_t(row) * std::size_t(width_) + std::size_t(col)) * 3;
    return {pixels_[i], pixels_[i + 1], pixels_[i + 2]};
  }

  /// A filled square of side 2 * radius + 1 centred on (col, row).
  void dot(int col, int row, int radius, Rgb color) noexcept {
    for (int dr = -radius; dr <= radius; ++dr)
      for (int dc = -radius; dc <= radius; ++dc) set(col + dc, row + dr, color);
  }

  /// A one-pixel line from (c0, r0) to (c1, r1), end points included (Bresenham).
  void line(int c0, int r0, int c1, int r1, Rgb color) noexcept {
    const int dc = std::abs(c1 - c0), dr = -std::abs(r1 - r0);
    const int step_c = c0 < c1 ? 1 : -1, step_r = r0 < r1 ? 1 : -1;
    int error = dc + dr;
    // Lines far outside the picture are clipped by set(); bound the walk so a
    // wild coordinate cannot spin for billions of steps.
    const long long max_steps = 4LL * (width_ + height_) + dc - dr + 1;
    for (long long step = 0; step <= max_steps; ++step) {
      set(c0, r0, color);
      if (c0 == c1 && r0 == r1) break;
      const int twice = 2 * error;
      if (twice >= dr) { error += dr; c0 += step_c; }
      if (twice <= dc) { error += dc; r0 += step_r; }
    }
  }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace travkit::viz
