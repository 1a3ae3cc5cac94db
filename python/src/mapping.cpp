#include "common.hpp"
namespace travkit_python {
void bind_mapping(py::module_&) {}
}
