#include <nanobind/nanobind.h>

#include "bindings.hpp"
#include "tread/error.hpp"
#include "tread/version.hpp"

namespace nb = nanobind;

NB_MODULE(_core, m) {
  m.doc() = "tread's C++ core: planning, control, estimation and simulation for differential drives.";
  m.attr("__version__") = tread::kVersion;
  // tread::InvalidArgument derives from std::invalid_argument, which nanobind maps to ValueError.
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const tread::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const nb::cast_error&) {
      // A conversion the shared helpers (convert_support.hpp) do not cover is still a wrong
      // type, not an internal error: TypeError rather than nanobind's RuntimeError.
      PyErr_SetString(PyExc_TypeError, "a value has the wrong type for this tread call (see its signature)");
    }
  });
  using namespace tread::bindings;
  bind_geometry(m);
  bind_path(m);
  bind_profile(m);
  bind_trajectory(m);
  bind_control(m);
  bind_kinematics(m);
  bind_odometry(m);
  bind_pursuit(m);
  bind_follow(m);
  bind_sim(m);
  bind_sim_model(m);
}
