#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The odometry layer registers its Python names here.
void bind_odometry(nb::module_& /*m*/) {}

}  // namespace tread::bindings
