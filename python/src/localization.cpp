#include "common.hpp"
namespace travkit_python {
void bind_localization(py::module_&) {}
}
