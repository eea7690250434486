#include <nanobind/nanobind.h>

#include "bindings.hpp"
#include "tread/error.hpp"
#include "tread/tick.hpp"
#include "tread/version.hpp"

namespace nb = nanobind;
using namespace nb::literals;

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
  // tread/tick.hpp: the range every per-tick call accepts (docs/api.md, "Tick inputs").
  m.attr("MIN_DT") = tread::kMinDt;
  m.attr("MAX_DT") = tread::kMaxDt;
  m.attr("MAX_READING") = tread::kMaxReading;
  m.def("valid_dt", &tread::valid_dt, "dt"_a,
        "True when dt (s) is a usable tick: MIN_DT <= dt <= MAX_DT (False for NaN).");
  m.def("plausible_reading", &tread::plausible_reading, "value"_a,
        "True when |value| <= MAX_READING (False for NaN and infinities).");
  using namespace tread::bindings;
  bind_geometry(m);
  bind_path(m);
  bind_profile(m);
  bind_trajectory(m);
  bind_control(m);
  bind_kinematics(m);
  bind_odometry(m);
  bind_pose_estimator(m);
  bind_pursuit(m);
  bind_follow(m);
  bind_sim(m);
  bind_sim_model(m);
  bind_tracking(m);
  bind_symmetry(m);
  bind_chassis(m);
  bind_motion(m);
  bind_planning(m);
  bind_event_markers(m);
  bind_routine(m);
}
