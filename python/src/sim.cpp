#include "common.hpp"
namespace travkit_python {
void bind_sim(py::module_&) {}
}
