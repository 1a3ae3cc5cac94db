#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/strided_reader.hpp"
#include "travkit/core/error.hpp"

namespace travkit {

/// Datatype codes of sensor_msgs/PointField (ROS 1 and ROS 2 use the same).
enum class PointFieldType : std::uint8_t {
  kInt8 = 1, kUInt8 = 2, kInt16 = 3, kUInt16 = 4,
  kInt32 = 5, kUInt32 = 6, kFloat32 = 7, kFloat64 = 8,
};

/// Size in bytes of one element of a datatype code, 0 for an unknown code.
constexpr std::size_t point_field_type_size(std::uint8_t code) noexcept {
  switch (code) {
    case 1: case 2: return 1;
    case 3: case 4: return 2;
    case 5: case 6: case 7: return 4;
    case 8: return 8;
    default: return 0;
  }
}

/// One entry of sensor_msgs/PointField.
struct PointField {
  std::string name;
  std::uint32_t offset = 0;    ///< [bytes] from the start of a point
  std::uint8_t datatype = 0;   ///< a PointFieldType code
  std::uint32_t count = 1;     ///< elements in the field
};

/// The metadata of sensor_msgs/PointCloud2, without the data bytes.
struct PointCloud2Layout {
  std::uint32_t height = 1;         ///< rows; 1 for an unorganized cloud
  std::uint32_t width = 0;          ///< points per row
  std::vector<PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;     ///< [bytes] between consecutive points of a row
  std::uint32_t row_step = 0;       ///< [bytes] between consecutive rows
  bool is_dense = false;            ///< the producer's claim; travkit still checks every point
};

/// Reads one numeric field of every point, whatever its datatype, as float.
/// Obtained from PointCloud2View::field(); valid as long as the view's data.
class FieldAccessor {
 public:
  FieldAccessor() = default;
  FieldAccessor(std::uint32_t offset, std::uint8_t datatype, bool swap) noexcept
      : offset_(offset), datatype_(datatype), swap_(swap) {}

  /// `point` is the first byte of a point, already bounds-checked by the view.
  float read(const std::uint8_t* point) const noexcept {
    const std::uint8_t* source = point + offset_;
    switch (static_cast<PointFieldType>(datatype_)) {
      case PointFieldType::kInt8: return static_cast<float>(load<std::int8_t>(source));
      case PointFieldType::kUInt8: return static_cast<float>(load<std::uint8_t>(source));
      case PointFieldType::kInt16: return static_cast<float>(load<std::int16_t>(source));
      case PointFieldType::kUInt16: return static_cast<float>(load<std::uint16_t>(source));
      case PointFieldType::kInt32: return static_cast<float>(load<std::int32_t>(source));
      case PointFieldType::kUInt32: return static_cast<float>(load<std::uint32_t>(source));
      case PointFieldType::kFloat32: return load<float>(source);
      case PointFieldType::kFloat64: return static_cast<float>(load<double>(source));
    }
    return std::numeric_limits<float>::quiet_NaN();
  }

 private:
  // The byte count is the type's own, fixed at compile time, so no copy can
  // run past the local buffer (a run-time size made aarch64 GCC warn).
  template <class T>
  T load(const std::uint8_t* source) const noexcept {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, source, sizeof(T));
    if (swap_) std::reverse(bytes, bytes + sizeof(T));
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
  std::uint32_t offset_ = 0;
  std::uint8_t datatype_ = static_cast<std::uint8_t>(PointFieldType::kFloat32);
  bool swap_ = false;
};

/// A read-only view of x, y, z in a byte buffer laid out as ROS
/// sensor_msgs/PointCloud2, with no ROS dependency. The constructor checks
/// the whole layout against the buffer size before anything is read, so no
/// later access can leave the buffer; a bad layout throws travkit::Error.
/// x, y and z must be FLOAT32 or FLOAT64 (the same for all three); big-endian
/// buffers are byte-swapped. Organized clouds (height > 1) keep row and column.
/// The view owns nothing: `data` and `layout` must outlive it.
class PointCloud2View {
 public:
  /// \throw travkit::Error naming the first inconsistency found.
  PointCloud2View(const PointCloud2Layout& layout, const std::uint8_t* data, std::size_t size_bytes)
      : data_(data), fields_(&layout.fields), width_(layout.width), height_(layout.height),
        point_step_(layout.point_step), row_step_(layout.row_step) {
    swap_ = layout.is_bigendian != host_is_big_endian();
    validate(layout, data, size_bytes);
  }

  /// A view keeps a pointer to the layout's fields: a temporary layout would dangle.
  PointCloud2View(PointCloud2Layout&&, const std::uint8_t*, std::size_t) = delete;

  std::size_t size() const noexcept { return std::size_t(width_) * height_; }
  bool empty() const noexcept { return size() == 0; }
  std::uint32_t width() const noexcept { return width_; }
  std::uint32_t height() const noexcept { return height_; }
  bool is_organized() const noexcept { return height_ > 1; }
  bool is_double() const noexcept { return xyz_is_double_; }

  /// Position of point i (row-major: i = row * width + col). Precondition i < size().
  Eigen::Vector3f position(std::size_t i) const noexcept {
    return position(i / width_, i % width_);
  }
  Eigen::Vector3f position(std::size_t row, std::size_t col) const noexcept {
    const std::uint8_t* p = point_bytes(row, col);
    if (xyz_is_double_) return {read<double>(p + x_off_), read<double>(p + y_off_), read<double>(p + z_off_)};
    return {read<float>(p + x_off_), read<float>(p + y_off_), read<float>(p + z_off_)};
  }
  /// Bounds-checked position(). \throw std::out_of_range when i >= size().
  Eigen::Vector3f at(std::size_t i) const {
    if (i >= size()) throw std::out_of_range("PointCloud2View::at: index out of range");
    return position(i);
  }

  std::uint32_t point_step() const noexcept { return point_step_; }
  std::uint32_t row_step() const noexcept { return row_step_; }

  /// x, y, z read in place: a reader of the first row, with row_step()
  /// between rows, when they are FLOAT32 in the host's byte order; a reader
  /// whose `first` is null otherwise (convert through for_each()).
  StridedFloatReader float_reader() const noexcept {
    if (xyz_is_double_ || swap_ || empty()) return {nullptr, point_step_, x_off_, y_off_, z_off_};
    return {data_, point_step_, x_off_, y_off_, z_off_};
  }

  /// First byte of the point at (row, col). Precondition: inside the cloud.
  const std::uint8_t* point_bytes(std::size_t row, std::size_t col) const noexcept {
    return data_ + row * row_step_ + col * point_step_;
  }

  bool has_field(const std::string& name) const noexcept { return find(name) != nullptr; }

  /// An accessor for any numeric field (intensity, ring, time...).
  /// \throw travkit::Error when the field is missing.
  FieldAccessor field(const std::string& name) const {
    const PointField* f = find(name);
    if (f == nullptr) detail::throw_error("PointCloud2View: no field named '", name, "'");
    return FieldAccessor(f->offset, f->datatype, swap_);
  }

  /// Calls visit(index, x, y, z) for every point. The datatype and byte order
  /// are resolved once here, so the per-point loop has no branch on them.
  template <class Visitor>
  void for_each(Visitor&& visit) const {
    // Width 0 with any height is a valid empty layout: do not walk its rows.
    if (empty()) return;
    if (xyz_is_double_) {
      swap_ ? loop<double, true>(visit) : loop<double, false>(visit);
    } else {
      swap_ ? loop<float, true>(visit) : loop<float, false>(visit);
    }
  }

 private:
  static bool host_is_big_endian() noexcept {
    const std::uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 0;
  }

  template <class T, bool kSwap = false>
  static float read_as(const std::uint8_t* bytes) noexcept {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes, sizeof(T));
    if constexpr (kSwap) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return static_cast<float>(value);
  }

  template <class T>
  float read(const std::uint8_t* bytes) const noexcept {
    return swap_ ? read_as<T, true>(bytes) : read_as<T, false>(bytes);
  }

  template <class T, bool kSwap, class Visitor>
  void loop(Visitor& visit) const {
    std::size_t index = 0;
    for (std::size_t row = 0; row < height_; ++row) {
      const std::uint8_t* p = data_ + row * row_step_;
      for (std::size_t col = 0; col < width_; ++col, ++index, p += point_step_) {
        visit(index, read_as<T, kSwap>(p + x_off_), read_as<T, kSwap>(p + y_off_),
              read_as<T, kSwap>(p + z_off_));
      }
    }
  }

  const PointField* find(const std::string& name) const noexcept {
    for (const PointField& f : *fields_) {
      if (f.name == name) return &f;
    }
    return nullptr;
  }

  void validate(const PointCloud2Layout& layout, const std::uint8_t* data, std::size_t size_bytes) {
    using detail::throw_error;
    for (std::size_t i = 0; i < layout.fields.size(); ++i) {
      const PointField& f = layout.fields[i];
      const std::size_t element = point_field_type_size(f.datatype);
      if (element == 0) {
        throw_error("PointCloud2View: field '", f.name, "' has datatype ", int(f.datatype),
                    ", allowed 1 (INT8) to 8 (FLOAT64)");
      }
      if (f.count == 0) throw_error("PointCloud2View: field '", f.name, "' has count 0, must be >= 1");
      const std::uint64_t end = std::uint64_t(f.offset) + std::uint64_t(element) * f.count;
      if (end > layout.point_step) {
        throw_error("PointCloud2View: field '", f.name, "' ends at byte ", end,
                    " but point_step is ", layout.point_step, " (offset + size * count must be <= point_step)");
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (layout.fields[j].name == f.name) throw_error("PointCloud2View: field '", f.name, "' appears twice");
      }
    }
    const PointField* fx = find("x");
    const PointField* fy = find("y");
    const PointField* fz = find("z");
    if (fx == nullptr || fy == nullptr || fz == nullptr) {
      throw_error("PointCloud2View: fields x, y and z are required; missing ",
                  fx == nullptr ? "x" : (fy == nullptr ? "y" : "z"));
    }
    if (fx->datatype != fy->datatype || fx->datatype != fz->datatype) {
      throw_error("PointCloud2View: x, y and z must share one datatype (FLOAT32 or FLOAT64)");
    }
    if (fx->datatype != std::uint8_t(PointFieldType::kFloat32) &&
        fx->datatype != std::uint8_t(PointFieldType::kFloat64)) {
      throw_error("PointCloud2View: x, y, z have datatype ", int(fx->datatype),
                  ", allowed 7 (FLOAT32) or 8 (FLOAT64)");
    }
    xyz_is_double_ = fx->datatype == std::uint8_t(PointFieldType::kFloat64);
    x_off_ = fx->offset;
    y_off_ = fy->offset;
    z_off_ = fz->offset;
    if (std::uint64_t(layout.point_step) * layout.width > layout.row_step) {
      throw_error("PointCloud2View: point_step * width = ", std::uint64_t(layout.point_step) * layout.width,
                  " exceeds row_step = ", layout.row_step);
    }
    const std::uint64_t needed = std::uint64_t(layout.row_step) * layout.height;
    if (needed > size_bytes) {
      throw_error("PointCloud2View: row_step * height = ", needed, " bytes but the buffer holds ", size_bytes);
    }
    if (data == nullptr && size() > 0) throw_error("PointCloud2View: data is null for a non-empty cloud");
  }

  const std::uint8_t* data_;
  const std::vector<PointField>* fields_;
  std::uint32_t width_;
  std::uint32_t height_;
  std::uint32_t point_step_;
  std::uint32_t row_step_;
  std::uint32_t x_off_ = 0, y_off_ = 0, z_off_ = 0;
  bool xyz_is_double_ = false;
  bool swap_ = false;
};

template <>
struct cloud_traits<PointCloud2View> {
  static std::size_t size(const PointCloud2View& c) noexcept { return c.size(); }
  static Eigen::Vector3f position(const PointCloud2View& c, std::size_t i) noexcept { return c.position(i); }
  template <class Visitor>
  static void for_each(const PointCloud2View& c, Visitor&& visit) {
    c.for_each(visit);
  }
};

}  // namespace travkit
