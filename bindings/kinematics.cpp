#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The kinematics layer registers its Python names here.
void bind_kinematics(nb::module_& /*m*/) {}

}  // namespace tread::bindings
