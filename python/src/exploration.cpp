#include "common.hpp"
namespace travkit_python {
void bind_exploration(py::module_&) {}
}
