#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The trajectory layer registers its Python names here.
void bind_trajectory(nb::module_& /*m*/) {}

}  // namespace tread::bindings
