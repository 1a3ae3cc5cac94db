#pragma once
// sensor_msgs/Image (depth) + sensor_msgs/CameraInfo (ROS 1 or ROS 2) ->
// the inputs of pff::DepthImageFilter: PinholeIntrinsics and a contiguous
// host-order depth buffer.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "travkit/core/error.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/sensors/depth_camera.hpp"

namespace travkit::ros {

namespace detail {
template <class T, class = void>
struct has_lower_k : std::false_type {};
template <class T>
struct has_lower_k<T, std::void_t<decltype(std::declval<const T&>().k)>> : std::true_type {};

// ROS 2 names the camera matrix `k`, ROS 1 `K`; both row-major 3 x 3.
template <class CameraInfoMessage>
const auto& camera_matrix(const CameraInfoMessage& info) noexcept {
  if constexpr (has_lower_k<CameraInfoMessage>::value) {
    return info.k;
  } else {
    return info.K;
  }
}

inline bool host_is_big_endian() noexcept {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}
}  // namespace detail

/// The intrinsics of a CameraInfo message: fx = K[0], cx = K[2],
/// fy = K[4], cy = K[5], its width and height, depth_scale 0.001 (REP 118:
/// 16UC1 depth is in millimetres; 32FC1 images are read in metres whatever
/// depth_scale says), and the valid depth range, which CameraInfo does not
/// carry. Distortion is ignored: depth images are published rectified.
/// \throw travkit::Error for binning above 1 or a region of interest smaller
///        than the image (not supported), or intrinsics that fail
///        PinholeIntrinsics::validate() (fx or fy 0 in an uncalibrated camera's
///        all-zero K, a principal point outside the image).
template <class CameraInfoMessage>
[[nodiscard]] sensors::PinholeIntrinsics intrinsics_from_camera_info(const CameraInfoMessage& info,
                                                                     float depth_min_m, float depth_max_m) {
  using travkit::detail::throw_error;
  if (info.binning_x > 1 || info.binning_y > 1) {
    throw_error("intrinsics_from_camera_info: binning ", info.binning_x, " x ", info.binning_y,
                " is not supported (publish the full-resolution K, or an image of binning 0 or 1)");
  }
  const bool full_roi = info.roi.width == 0 || (info.roi.width == info.width && info.roi.height == info.height);
  if (!full_roi) {
    throw_error("intrinsics_from_camera_info: a region of interest of ", info.roi.width, " x ", info.roi.height,
                " in a ", info.width, " x ", info.height, " image is not supported");
  }
  const auto& K = detail::camera_matrix(info);
  sensors::PinholeIntrinsics k;
  k.fx = static_cast<float>(K[0]);
  k.cx = static_cast<float>(K[2]);
  k.fy = static_cast<float>(K[4]);
  k.cy = static_cast<float>(K[5]);
  k.width = info.width;
  k.height = info.height;
  k.depth_scale = 0.001f;
  k.range_min_m = depth_min_m;
  k.range_max_m = depth_max_m;
  k.validate();
  return k;
}

/// How the pixels of a depth Image are stored.
enum class DepthEncoding {
  kMillimetres16,  ///< "16UC1" or "mono16": unsigned 16-bit millimetres, 0 = no return
  kMetres32,       ///< "32FC1": float metres, 0 or NaN = no return
};

/// The encoding of a depth image, by the message's `encoding` string.
/// \throw travkit::Error for any other encoding (named in the message).
[[nodiscard]] inline DepthEncoding depth_encoding(const std::string& encoding) {
  if (encoding == "16UC1" || encoding == "mono16") return DepthEncoding::kMillimetres16;
  if (encoding == "32FC1") return DepthEncoding::kMetres32;
  travkit::detail::throw_error("depth_encoding: encoding '", encoding,
                               "' is not a depth encoding; expected 16UC1 or mono16 (mm) or 32FC1 (m)");
}

/// A depth Image message's pixels, unpacked into a contiguous host-order
/// buffer (row padding dropped, big-endian bytes swapped), ready for
/// pff::DepthImageFilter::process. The pixels are always copied, because a
/// message's bytes need not be aligned for uint16_t or float; the buffers
/// are kept, so one DepthImageBuffer reused for every frame allocates
/// nothing after the first.
class DepthImageBuffer {
 public:
  /// Unpacks `image`. \throw travkit::Error for an unsupported encoding, a
  /// step smaller than width * pixel size, or data shorter than step * height.
  template <class ImageMessage>
  void assign(const ImageMessage& image) {
    using travkit::detail::throw_error;
    encoding_ = depth_encoding(std::string(image.encoding.begin(), image.encoding.end()));
    width_ = image.width;
    height_ = image.height;
    const std::size_t pixel_bytes = encoding_ == DepthEncoding::kMillimetres16 ? 2 : 4;
    const std::uint64_t row_bytes = std::uint64_t(width_) * pixel_bytes;
    if (std::uint64_t(image.step) < row_bytes) {
      throw_error("DepthImageBuffer: step ", image.step, " is smaller than width * ", pixel_bytes, " = ", row_bytes);
    }
    const std::uint64_t needed = std::uint64_t(image.step) * height_;
    if (needed > image.data.size()) {
      throw_error("DepthImageBuffer: step * height = ", needed, " bytes but the image holds ", image.data.size());
    }
    const bool swap = (image.is_bigendian != 0) != detail::host_is_big_endian();
    if (encoding_ == DepthEncoding::kMillimetres16) {
      unpack(image.data.data(), image.step, swap, millimetres_);
    } else {
      unpack(image.data.data(), image.step, swap, metres_);
    }
  }

  [[nodiscard]] DepthEncoding encoding() const noexcept { return encoding_; }
  [[nodiscard]] std::uint32_t width() const noexcept { return width_; }
  [[nodiscard]] std::uint32_t height() const noexcept { return height_; }
  /// Row-major millimetres (only after a 16-bit image).
  [[nodiscard]] const std::vector<std::uint16_t>& millimetres() const noexcept { return millimetres_; }
  /// Row-major metres (only after a 32FC1 image).
  [[nodiscard]] const std::vector<float>& metres() const noexcept { return metres_; }

  /// Runs `filter` over the last image assigned. The filter's intrinsics
  /// must have depth_scale 0.001 for 16-bit images (intrinsics_from_camera_info).
  /// \throw travkit::Error when the image size differs from the intrinsics'.
  const LaserScan& process(pff::DepthImageFilter& filter, double stamp) const {
    if (encoding_ == DepthEncoding::kMillimetres16) return filter.process(millimetres_.data(), width_, height_, stamp);
    return filter.process(metres_.data(), width_, height_, stamp);
  }

 private:
  template <class Pixel>
  void unpack(const std::uint8_t* data, std::size_t step, bool swap, std::vector<Pixel>& out) const {
    out.resize(std::size_t(width_) * height_);
    if (out.empty()) return;  // no row to copy (and data may be null)
    for (std::size_t row = 0; row < height_; ++row) {
      const std::uint8_t* source = data + row * step;
      Pixel* target = out.data() + row * width_;
      if (!swap) {
        std::memcpy(target, source, std::size_t(width_) * sizeof(Pixel));
        continue;
      }
      for (std::size_t col = 0; col < width_; ++col) {
        unsigned char bytes[sizeof(Pixel)];
        std::memcpy(bytes, source + col * sizeof(Pixel), sizeof(Pixel));
        for (std::size_t b = 0; b < sizeof(Pixel) / 2; ++b) std::swap(bytes[b], bytes[sizeof(Pixel) - 1 - b]);
        std::memcpy(target + col, bytes, sizeof(Pixel));
      }
    }
  }

  DepthEncoding encoding_ = DepthEncoding::kMillimetres16;
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::vector<std::uint16_t> millimetres_;
  std::vector<float> metres_;
};

}  // namespace travkit::ros
