#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::sensors {

/// A pinhole depth camera in its optical frame (REP-103 `_optical`: z forward,
/// x right, y down). Pixel centres sit at integer (u, v), as in OpenCV and ROS
/// CameraInfo, so the image spans [-0.5, width - 0.5] and a centred principal
/// point is cx = (width - 1) / 2. Depth is z along the optical axis, not the
/// distance along the ray, and the range limits apply to it.
struct PinholeIntrinsics {
  float fx = 525.f;                ///< [px] focal length along u, > 0
  float fy = 525.f;                ///< [px] focal length along v, > 0
  float cx = 319.5f;               ///< [px] principal point, in [-0.5, width - 0.5]
  float cy = 239.5f;               ///< [px] principal point, in [-0.5, height - 0.5]
  std::uint32_t width = 640;       ///< [px] >= 1
  std::uint32_t height = 480;      ///< [px] >= 1
  float depth_scale = 0.001f;      ///< [m per unit] of integer depth images (0.001 for mm), > 0
  float range_min_m = 0.5f;        ///< [m] nearer depths are invalid, in [0, range_max_m)
  float range_max_m = 5.f;         ///< [m] farther depths are invalid, finite

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    if (!(fx > 0.f && std::isfinite(fx))) throw_error("PinholeIntrinsics: fx = ", fx, " must be finite and > 0");
    if (!(fy > 0.f && std::isfinite(fy))) throw_error("PinholeIntrinsics: fy = ", fy, " must be finite and > 0");
    if (width == 0) throw_error("PinholeIntrinsics: width = 0 must be >= 1");
    if (height == 0) throw_error("PinholeIntrinsics: height = 0 must be >= 1");
    if (!(cx >= -0.5f && cx <= float(width) - 0.5f))
      throw_error("PinholeIntrinsics: cx = ", cx, " must be in [-0.5, width - 0.5 = ", float(width) - 0.5f, "]");
    if (!(cy >= -0.5f && cy <= float(height) - 0.5f))
      throw_error("PinholeIntrinsics: cy = ", cy, " must be in [-0.5, height - 0.5 = ", float(height) - 0.5f, "]");
    if (!(depth_scale > 0.f && std::isfinite(depth_scale)))
      throw_error("PinholeIntrinsics: depth_scale = ", depth_scale, " must be finite and > 0");
    if (!(range_min_m >= 0.f && range_min_m < range_max_m && std::isfinite(range_max_m)))
      throw_error("PinholeIntrinsics: range_min_m = ", range_min_m, " must be in [0, range_max_m = ", range_max_m,
                  ") and range_max_m finite");
  }
};

/// Edge-to-edge fields of view [rad]; an off-centre principal point is allowed.
[[nodiscard]] inline float horizontal_fov_rad(const PinholeIntrinsics& k) noexcept {
  return std::atan((k.cx + 0.5f) / k.fx) + std::atan((float(k.width) - 0.5f - k.cx) / k.fx);
}
[[nodiscard]] inline float vertical_fov_rad(const PinholeIntrinsics& k) noexcept {
  return std::atan((k.cy + 0.5f) / k.fy) + std::atan((float(k.height) - 0.5f - k.cy) / k.fy);
}

/// Orbbec Astra depth stream: 640 x 480, 60 x 49.5 deg, centred principal
/// point, so fx = 320 / tan(30 deg) = 554.26, fy = 240 / tan(24.75 deg) = 520.60;
/// millimetre depth, 0.6-8 m.
[[nodiscard]] inline PinholeIntrinsics astra_preset() noexcept {
  PinholeIntrinsics k;
  k.fx = 320.f / std::tan(deg_to_rad(30.f));
  k.fy = 240.f / std::tan(deg_to_rad(24.75f));
  k.range_min_m = 0.6f;
  k.range_max_m = 8.f;
  return k;
}

/// Kinect v1 through OpenNI, the values of PCL's grabber files: fx = fy = 525,
/// (cx, cy) = (320, 240), millimetre depth, 0.5-5 m (nearer reads 0, farther
/// is quantised coarser than about 7 cm).
[[nodiscard]] inline PinholeIntrinsics kinect_preset() noexcept {
  PinholeIntrinsics k;
  k.cx = 320.f;
  k.cy = 240.f;
  return k;
}

namespace detail {
inline float openni_xml_value(const std::string& block, const std::string& tag) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const auto begin = block.find(open);
  const auto end = begin == std::string::npos ? begin : block.find(close, begin);
  if (end == std::string::npos) travkit::detail::throw_error("from_openni_xml: <depth> has no <", tag, "> element");
  const std::string text = block.substr(begin + open.size(), end - begin - open.size());
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double value = 0.0;
  if (!(in >> value) || !(in >> std::ws).eof() || !std::isfinite(value))
    travkit::detail::throw_error("from_openni_xml: <", tag, "> = '", text, "' is not a finite number");
  return static_cast<float>(value);
}
}  // namespace detail

/// Reads the `<depth>` block of an OpenNI / PCL grabber XML (focal_length_x/y,
/// principal_point_x/y, z_multiplication_factor); ranges as kinect_preset().
/// \throw travkit::Error for a missing block or element, a bad number, or
/// intrinsics that fail validate().
[[nodiscard]] inline PinholeIntrinsics from_openni_xml(const std::string& text, std::uint32_t width = 640,
                                                       std::uint32_t height = 480) {
  const auto begin = text.find("<depth>");
  const auto end = begin == std::string::npos ? begin : text.find("</depth>", begin);
  if (end == std::string::npos) travkit::detail::throw_error("from_openni_xml: no <depth> ... </depth> block");
  const std::string block = text.substr(begin, end - begin);
  PinholeIntrinsics k = kinect_preset();
  k.fx = detail::openni_xml_value(block, "focal_length_x");
  k.fy = detail::openni_xml_value(block, "focal_length_y");
  k.cx = detail::openni_xml_value(block, "principal_point_x");
  k.cy = detail::openni_xml_value(block, "principal_point_y");
  k.depth_scale = detail::openni_xml_value(block, "z_multiplication_factor");
  k.width = width;
  k.height = height;
  k.validate();
  return k;
}

/// Rotation from the optical frame (z forward, x right, y down) to the camera
/// body frame (x forward, y left, z up): its columns are the optical axes.
[[nodiscard]] inline Eigen::Matrix3f R_body_optical() noexcept {
  Eigen::Matrix3f R;
  R << 0.f, 0.f, 1.f, -1.f, 0.f, 0.f, 0.f, -1.f, 0.f;
  return R;
}
[[nodiscard]] inline Pose3d T_body_optical() noexcept {
  Pose3d T = Pose3d::Identity();
  T.linear() = R_body_optical().cast<double>();
  return T;
}

/// (u - cx) / fx and (v - cy) / fy of every pixel, row-major, computed once
/// so back-projection is a multiply per coordinate: p = depth * (x, y, 1).
class DepthRays {
 public:
  /// \throw travkit::Error when the intrinsics fail validate().
  explicit DepthRays(const PinholeIntrinsics& camera) : intrinsics_(camera) {
    camera.validate();
    ray_x_.resize(size());
    ray_y_.resize(size());
    for (std::size_t v = 0, i = 0; v < height(); ++v) {
      for (std::size_t u = 0; u < width(); ++u, ++i) {
        ray_x_[i] = static_cast<float>((double(u) - double(camera.cx)) / double(camera.fx));
        ray_y_[i] = static_cast<float>((double(v) - double(camera.cy)) / double(camera.fy));
      }
    }
  }

  [[nodiscard]] const PinholeIntrinsics& intrinsics() const noexcept { return intrinsics_; }
  [[nodiscard]] std::size_t width() const noexcept { return intrinsics_.width; }
  [[nodiscard]] std::size_t height() const noexcept { return intrinsics_.height; }
  [[nodiscard]] std::size_t size() const noexcept { return width() * height(); }
  [[nodiscard]] const float* ray_x() const noexcept { return ray_x_.data(); }
  [[nodiscard]] const float* ray_y() const noexcept { return ray_y_.data(); }

 private:
  PinholeIntrinsics intrinsics_;
  std::vector<float> ray_x_;
  std::vector<float> ray_y_;
};

/// Back-projects a row-major depth image into an organized cloud in the
/// optical frame [m], one point per pixel. `Depth` is std::uint16_t (scaled
/// by depth_scale) or float (already metres). Zero, NaN and out-of-range
/// depths become NaN points so rows and columns survive. `out` is resized
/// only when its size differs, so a reused vector never reallocates.
/// \throw travkit::Error when width x height differ from the rays' or depth is null.
template <class Depth>
void back_project(const DepthRays& rays, const Depth* depth, std::size_t width, std::size_t height,
                  std::vector<Eigen::Vector3f>& out) {
  static_assert(std::is_same_v<Depth, std::uint16_t> || std::is_same_v<Depth, float>,
                "travkit::sensors::back_project: depth pixels must be std::uint16_t or float [m]");
  if (width != rays.width() || height != rays.height())
    travkit::detail::throw_error("back_project: depth image is ", width, " x ", height, " but the rays are ",
                                 rays.width(), " x ", rays.height());
  if (depth == nullptr) travkit::detail::throw_error("back_project: depth is null");
  const PinholeIntrinsics& k = rays.intrinsics();
  const float scale = std::is_same_v<Depth, float> ? 1.f : k.depth_scale;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float* rx = rays.ray_x();
  const float* ry = rays.ray_y();
  if (out.size() != rays.size()) out.resize(rays.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float z = static_cast<float>(depth[i]) * scale;
    // NaN fails every comparison, so it takes the invalid branch with zero.
    const bool valid = z > 0.f && z >= k.range_min_m && z <= k.range_max_m;
    out[i] = valid ? Eigen::Vector3f(z * rx[i], z * ry[i], z) : Eigen::Vector3f(nan, nan, nan);
  }
}

}  // namespace travkit::sensors
