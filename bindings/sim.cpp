#include "bindings.hpp"

namespace nb = nanobind;

namespace tread::bindings {

// The sim layer registers its Python names here.
void bind_sim(nb::module_& /*m*/) {}

}  // namespace tread::bindings
