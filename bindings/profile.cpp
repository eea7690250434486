#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The profile layer registers its Python names here.
void bind_profile(nb::module_& /*m*/) {}

}  // namespace tread::bindings
