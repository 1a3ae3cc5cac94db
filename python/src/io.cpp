#include "common.hpp"
namespace travkit_python {
void bind_io(py::module_&) {}
}
