#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The path layer registers its Python names here.
void bind_path(nb::module_& /*m*/) {}

}  // namespace tread::bindings
