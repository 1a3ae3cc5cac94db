#include "common.hpp"
namespace travkit_python {
void bind_floors(py::module_&) {}
}
