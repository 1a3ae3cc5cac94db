#pragma once
// sensor_msgs/PointCloud2 (ROS 1 or ROS 2) -> travkit::PointCloud2View, in
// place: the message's bytes are read where they are, never copied.
#include <cstddef>
#include <cstdint>
#include <string>

#include "travkit/core/error.hpp"
#include "travkit/core/pointcloud2_view.hpp"

namespace travkit::ros {

/// The layout of a PointCloud2 message: its field list, byte order, strides,
/// size and is_dense flag. Works for any type with PointCloud2's members
/// (height, width, fields[].name/offset/datatype/count, is_bigendian,
/// point_step, row_step, is_dense).
/// \throw travkit::Error when a field's name is empty or its count is 0
///        (PointCloud2View checks the rest against the data).
template <class CloudMessage>
[[nodiscard]] PointCloud2Layout pointcloud2_layout(const CloudMessage& message) {
  PointCloud2Layout layout;
  layout.height = message.height;
  layout.width = message.width;
  layout.is_bigendian = message.is_bigendian != 0;
  layout.point_step = message.point_step;
  layout.row_step = message.row_step;
  layout.is_dense = message.is_dense != 0;
  layout.fields.reserve(message.fields.size());
  for (const auto& field : message.fields) {
    if (field.name.empty()) travkit::detail::throw_error("pointcloud2_layout: a field has an empty name");
    layout.fields.push_back(PointField{std::string(field.name.begin(), field.name.end()), field.offset,
                                       field.datatype, field.count});
  }
  return layout;
}

/// A PointCloud2 message seen as a travkit cloud: holds the layout the view
/// points into, so it can be neither copied nor moved; build it where it is
/// used and pass view() to any block (pff::Filter::process, FloorTracker...).
/// The message must outlive it.
///
///     travkit::ros::PointCloud2MessageView cloud(*msg);
///     const travkit::LaserScan& scan = filter.process(cloud.view(), stamp);
class PointCloud2MessageView {
 public:
  /// \throw travkit::Error naming the first inconsistency: an unknown
  ///        datatype, a field past point_step, point_step * width > row_step,
  ///        row_step * height larger than data, missing or non-float x/y/z.
  template <class CloudMessage>
  explicit PointCloud2MessageView(const CloudMessage& message)
      : layout_(pointcloud2_layout(message)),
        view_(layout_, message.data.empty() ? nullptr : message.data.data(), message.data.size()) {}

  PointCloud2MessageView(const PointCloud2MessageView&) = delete;
  PointCloud2MessageView& operator=(const PointCloud2MessageView&) = delete;

  [[nodiscard]] const PointCloud2View& view() const noexcept { return view_; }
  [[nodiscard]] const PointCloud2Layout& layout() const noexcept { return layout_; }
  /// The producer's claim that no point is NaN; travkit still checks each one.
  [[nodiscard]] bool is_dense() const noexcept { return layout_.is_dense; }

 private:
  PointCloud2Layout layout_;
  PointCloud2View view_;
};

}  // namespace travkit::ros
