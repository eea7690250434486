#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The follow layer registers its Python names here.
void bind_follow(nb::module_& /*m*/) {}

}  // namespace tread::bindings
