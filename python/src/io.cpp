// SPDX-License-Identifier: BSD-3-Clause
// travkit.io: PCD files to and from numpy structured arrays (the file's
// decoded bytes become the array's memory, no copy), PGM images.
#include <fstream>
#include <string>
#include <vector>

#include "common.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/io/pcd_write.hpp"
#include "travkit/io/pnm.hpp"

namespace travkit_python {

namespace {

namespace tio = travkit::io;

/// numpy's name of one PointField datatype, little-endian as PCD data is.
const char* numpy_format(std::uint8_t datatype) {
  switch (static_cast<travkit::PointFieldType>(datatype)) {
    case travkit::PointFieldType::kInt8: return "i1";
    case travkit::PointFieldType::kUInt8: return "u1";
    case travkit::PointFieldType::kInt16: return "<i2";
    case travkit::PointFieldType::kUInt16: return "<u2";
    case travkit::PointFieldType::kInt32: return "<i4";
    case travkit::PointFieldType::kUInt32: return "<u4";
    case travkit::PointFieldType::kFloat32: return "<f4";
    case travkit::PointFieldType::kFloat64: return "<f8";
  }
  return "V1";
}

py::array structured_from_pcd(tio::PcdCloud&& cloud) {
  const travkit::PointCloud2Layout& layout = cloud.layout;
  py::list names, formats, offsets;
  for (const travkit::PointField& f : layout.fields) {
    names.append(f.name);
    if (f.count == 1) {
      formats.append(numpy_format(f.datatype));
    } else {
      formats.append(py::make_tuple(numpy_format(f.datatype), py::make_tuple(f.count)));
    }
    offsets.append(f.offset);
  }
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  spec["offsets"] = offsets;
  spec["itemsize"] = layout.point_step;
  const py::dtype dtype = py::dtype::from_args(spec);
  std::vector<py::ssize_t> shape;
  if (layout.height > 1) shape.push_back(py::ssize_t(layout.height));
  shape.push_back(py::ssize_t(layout.width));
  // The decoded bytes move into a capsule the array keeps: no copy.
  auto* bytes = new std::vector<std::uint8_t>(std::move(cloud.data));
  py::capsule owner(bytes, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
  return py::array(dtype, shape, {}, bytes->data(), owner);
}

void bind_pcd(py::module_& m) {
  m.def("read_pcd",
        [](const std::string& path) {
          tio::PcdCloud cloud;
          {
            py::gil_scoped_release release;
            cloud = tio::read_pcd_file(path);
          }
          return structured_from_pcd(std::move(cloud));
        },
        py::arg("path"),
        "Reads a PCD file (ascii, binary or binary_compressed) into a structured numpy array with the file's "
        "fields (x, y, z [m], intensity, ...), shape (width,) or (height, width) when organised; NaN points kept. "
        "Raises travkit.Error naming the first inconsistency of a malformed file.");
  m.def("write_pcd",
        [](const std::string& path, const py::array& points) {
          std::ofstream out(path, std::ios::binary);
          if (!out) travkit::detail::throw_error("write_pcd: cannot create '", path, "'");
          if (!points.dtype().attr("fields").is_none()) {
            const py::array flat = points.ndim() == 1 ? points : py::array(points.attr("reshape")(-1));
            const travkit::PointCloud2Layout layout = layout_of_structured(flat, "write_pcd");
            tio::write_pcd_binary(out, layout, static_cast<const std::uint8_t*>(flat.data()),
                                  std::size_t(flat.nbytes()));
          } else {
            const CloudArg cloud = cloud_from_numpy(points, "write_pcd");
            cloud.visit([&](const auto& view) { tio::write_pcd_binary_xyz(out, view); });
          }
        },
        py::arg("path"), py::arg("points"),
        "Writes a binary PCD: every numeric field of a structured array, or x, y, z (float32) of an (N, >= 3) array.");
}

void bind_pgm(py::module_& m) {
  py::class_<tio::GrayImage>(m, "GrayImage", "A greyscale netpbm image with up to 16-bit samples.")
      .def_readonly("width", &tio::GrayImage::width, "[px]")
      .def_readonly("height", &tio::GrayImage::height, "[px]")
      .def_readonly("maxval", &tio::GrayImage::maxval, "largest sample value, 1 to 65535")
      .def_property_readonly(
          "pixels",
          [](const py::object& self) {
            const auto& image = self.cast<const tio::GrayImage&>();
            return view_of(image.pixels.data(), {py::ssize_t(image.height), py::ssize_t(image.width)}, self);
          },
          "uint16 (height, width) read-only view, top row first");
  m.def(
      "read_pgm",
      [](const std::string& path, bool little_endian) {
        return tio::read_pnm_file(path, little_endian ? tio::ByteOrder::kLittleEndian : tio::ByteOrder::kBigEndian);
      },
      py::arg("path"), py::arg("little_endian") = false,
      "Reads an 8- or 16-bit PGM (binary or ascii). little_endian: 16-bit samples written low byte first (not the "
      "standard order, which is big-endian). Raises travkit.Error for a malformed file.");
  m.def("write_pgm",
        [](const std::string& path, const py::array& pixels, std::uint32_t maxval, bool ascii) {
          if (pixels.ndim() != 2 || (pixels.dtype().kind() != 'u' && pixels.dtype().kind() != 'i')) {
            throw py::type_error("write_pgm: pixels must be a 2D integer array (height, width)");
          }
          const auto image_pixels = py::array_t<std::uint16_t, py::array::c_style | py::array::forcecast>::ensure(pixels);
          tio::GrayImage image;
          image.height = std::uint32_t(pixels.shape(0));
          image.width = std::uint32_t(pixels.shape(1));
          image.maxval = maxval;
          image.pixels.assign(image_pixels.data(), image_pixels.data() + image_pixels.size());
          tio::write_pgm_file(path, image, ascii ? tio::PgmEncoding::kAscii : tio::PgmEncoding::kBinary);
        },
        py::arg("path"), py::arg("pixels"), py::arg("maxval") = 255, py::arg("ascii") = false,
        "Writes a PGM; raises travkit.Error when a sample exceeds maxval or the file cannot be written.");
}

}  // namespace

void bind_io(py::module_& m) {
  bind_pcd(m);
  bind_pgm(m);
}

}  // namespace travkit_python
