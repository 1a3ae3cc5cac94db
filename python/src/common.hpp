// SPDX-License-Identifier: BSD-3-Clause
// What every block's binding shares: numpy arrays read as travkit clouds in
// place, parameter classes with keyword arguments, poses in and out.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cloud_views.hpp"
#include "travkit/core/cloud_traits.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pointcloud2_view.hpp"
#include "travkit/core/pose.hpp"

namespace travkit_python {

namespace py = pybind11;

/// str() of any Python object, as std::string (for messages).
inline std::string text_of(const py::handle& object) {
  const auto text = py::reinterpret_steal<py::object>(PyObject_Str(object.ptr()));
  if (!text) throw py::error_already_set();
  return text.cast<std::string>();
}

/// A numpy cloud checked and seen in place: keep `array` alive while a
/// visitor runs over the view.
struct CloudArg {
  py::array array;
  enum class Kind { kPackedFloat, kPackedDouble, kStridedFloat, kStridedDouble } kind = Kind::kPackedFloat;
  StridedXyz<float> strided_float;
  StridedXyz<double> strided_double;

  [[nodiscard]] std::size_t size() const noexcept {
    return kind == Kind::kStridedDouble ? strided_double.count : strided_float.count;
  }

  /// Calls visit(cloud) with the travkit cloud type matching the layout.
  template <class Visit>
  decltype(auto) visit(Visit&& visit) const {
    switch (kind) {
      case Kind::kPackedFloat:
        return visit(PackedXyz<float>{reinterpret_cast<const float*>(strided_float.base), strided_float.count});
      case Kind::kPackedDouble:
        return visit(PackedXyz<double>{reinterpret_cast<const double*>(strided_double.base), strided_double.count});
      case Kind::kStridedFloat:
        return visit(strided_float);
      case Kind::kStridedDouble:
        break;
    }
    return visit(strided_double);
  }
};

/// Reads `points` as a cloud without copying: a float32 or float64 array of
/// shape (N, >= 3) (columns 0, 1, 2 are x, y, z [m]; any strides), or a
/// structured array of shape (N,) or (H, W) with x, y, z fields of one
/// float type in native byte order.
/// \throw TypeError for anything else, naming what was given.
CloudArg cloud_from_numpy(const py::handle& points, const char* who);

// --------------------------------------------------------------- arrays

/// A numpy array viewing `data`, kept alive by `owner` (the Python object
/// that owns the memory); read-only unless `writable`.
template <class T>
py::array view_of(const T* data, std::vector<py::ssize_t> shape, py::handle owner, bool writable = false) {
  py::array result(py::dtype::of<T>(), std::move(shape), {}, data, owner);
  if (!writable) result.attr("setflags")(py::arg("write") = false);
  return result;
}

/// A new numpy array owning a moved-in vector: no copy of the elements.
template <class T>
py::array_t<T> array_from_vector(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(std::move(shape), owned->data(), free_when_done);
}

/// The same for a one-dimensional result.
template <class T>
py::array_t<T> array_from_vector(std::vector<T>&& values) {
  const auto n = py::ssize_t(values.size());
  return array_from_vector(std::move(values), {n});
}

/// Raises TypeError unless `array` has dtype T exactly (no silent casts:
/// a float64 depth image given as millimetres would be read wrong).
template <class T>
void require_dtype(const py::array& array, const char* who, const char* what) {
  if (!array.dtype().is(py::dtype::of<T>())) {
    throw py::type_error(std::string(who) + ": " + what + " must have dtype " +
                         text_of(py::dtype::of<T>()) + ", got " + text_of(array.dtype()));
  }
}

/// A float64 array of shape (n, 2) or (n, 3) as rows; TypeError otherwise.
Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_of(const py::handle& values, long columns,
                                                                              const char* who, const char* what);

/// The PointCloud2 layout of a one-dimensional structured array whose
/// records are contiguous (stride = itemsize), so a PointCloud2View can read
/// every field in place (intensities, rings). TypeError otherwise.
travkit::PointCloud2Layout layout_of_structured(const py::array& points, const char* who);

// ---------------------------------------------------------------- grids

/// A numpy occupancy image seen as travkit's Grid concept, in place:
/// float32 (height, width), row j along +y from cell (0, 0), P(occupied) in
/// [0, 1], NaN (or any value outside [0, 1]) unknown. Keeps its array alive.
struct ArrayGrid {
  py::array_t<float> cells;
  double resolution_m = 0.05;
  travkit::Pose2 origin_pose;

  [[nodiscard]] int width() const noexcept { return int(cells.shape(1)); }
  [[nodiscard]] int height() const noexcept { return int(cells.shape(0)); }
  [[nodiscard]] double resolution() const noexcept { return resolution_m; }
  [[nodiscard]] travkit::Pose2 origin() const noexcept { return origin_pose; }
  [[nodiscard]] float occupancy(int i, int j) const noexcept {
    return cells.data()[std::size_t(j) * std::size_t(width()) + std::size_t(i)];
  }
};

/// Checks and wraps an occupancy array: float32, 2D, C-contiguous (a
/// strided or float64 array is copied once into that layout).
ArrayGrid array_grid(const py::handle& occupancy, double resolution_m, const travkit::Pose2& origin, const char* who);

// ---------------------------------------------------------------- poses

/// A 4 x 4 homogeneous matrix (numpy) into an isometry; travkit::Error
/// unless the last row is (0, 0, 0, 1). The rotation block is checked by
/// the block that uses the pose, with its own message.
travkit::Pose3d pose3_from_matrix(const Eigen::Matrix4d& matrix, const char* who);
inline Eigen::Matrix4d matrix_from_pose3(const travkit::Pose3d& pose) { return pose.matrix(); }

// ---------------------------------------------------------- parameters

namespace detail {
template <class T, class = void>
struct has_validate : std::false_type {};
template <class T>
struct has_validate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};
}  // namespace detail

/// A field's value as it would be typed: float32 fields with their
/// shortest digits (0.4, not 0.4000000059604645), poses as nested lists,
/// enum values by name.
std::string repr_value(const py::object& value);

/// A parameter struct as a Python class whose fields are attributes with
/// their unit in the docstring, built with keyword arguments
/// (`PffParams(robot_height_m=0.3)`, validated with the library's own
/// message), shown by repr with every value, compared with ==.
template <class T>
class ParamsClass {
 public:
  ParamsClass(py::handle scope, const char* name, const char* doc)
      : cls_(scope, name, doc), fields_(std::make_shared<std::vector<std::string>>()) {}

  template <class Field>
  ParamsClass& field(const char* name, Field T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    fields_->push_back(name);
    return *this;
  }

  template <class Getter, class Setter>
  ParamsClass& property(const char* name, Getter&& get, Setter&& set, const char* doc) {
    cls_.def_property(name, std::forward<Getter>(get), std::forward<Setter>(set), doc);
    fields_->push_back(name);
    return *this;
  }

  /// Adds __init__(**fields), __repr__, ==, as_dict() and, when the struct
  /// has one, validate().
  py::class_<T>& finish() {
    const auto fields = fields_;
    const std::string class_name = py::str(cls_.attr("__name__"));
    cls_.def(py::init([fields, class_name](const py::kwargs& kwargs) {
               py::object value = py::cast(T{});
               for (const auto& item : kwargs) {
                 const std::string key = py::str(item.first);
                 if (std::find(fields->begin(), fields->end(), key) == fields->end()) {
                   throw py::type_error(class_name + "() got an unexpected keyword argument '" + key + "'");
                 }
                 value.attr(item.first) = item.second;
               }
               T result = value.cast<T>();
               if constexpr (detail::has_validate<T>::value) result.validate();
               return result;
             }),
             "Builds the parameters from their defaults and the given fields, then checks them.\n\n"
             "Raises travkit.Error naming the first field out of its range, TypeError for an unknown name.");
    cls_.def("__repr__", [fields, class_name](const py::object& self) {
      std::string text = class_name + "(";
      for (std::size_t k = 0; k < fields->size(); ++k) {
        if (k > 0) text += ", ";
        text += (*fields)[k] + "=" + repr_value(self.attr((*fields)[k].c_str()));
      }
      return text + ")";
    });
    cls_.def("as_dict", [fields](const py::object& self) {
      py::dict d;
      for (const std::string& f : *fields) d[f.c_str()] = self.attr(f.c_str());
      return d;
    }, "Every field by name.");
    cls_.def("__eq__", [fields](const py::object& self, const py::object& other) {
      if (!py::isinstance(other, self.get_type())) return false;
      // array_equal: pose fields are numpy matrices, whose == is element-wise.
      const py::object equal = py::module_::import("numpy").attr("array_equal");
      for (const std::string& f : *fields) {
        if (!equal(self.attr(f.c_str()), other.attr(f.c_str())).template cast<bool>()) return false;
      }
      return true;
    });
    cls_.attr("__hash__") = py::none();
    if constexpr (detail::has_validate<T>::value) {
      cls_.def("validate", &T::validate, "Raises travkit.Error naming the first field out of its range.");
    }
    return cls_;
  }

 private:
  py::class_<T> cls_;
  std::shared_ptr<std::vector<std::string>> fields_;
};

// ------------------------------------------------------------ submodules

void bind_core(py::module_& m);
void bind_pff(py::module_& m);
void bind_sensors(py::module_& m);
void bind_mapping(py::module_& m);
void bind_floors(py::module_& m);
void bind_exploration(py::module_& m);
void bind_localization(py::module_& m);
void bind_io(py::module_& m);
void bind_sim(py::module_& m);

}  // namespace travkit_python
