#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The pursuit layer registers its Python names here.
void bind_pursuit(nb::module_& /*m*/) {}

}  // namespace tread::bindings
