#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The control layer registers its Python names here.
void bind_control(nb::module_& /*m*/) {}

}  // namespace tread::bindings
