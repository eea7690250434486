#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include "bindings.hpp"
#include "tread/sim/model_feedforward.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace tread::bindings {

void bind_sim_model(nb::module_& m) {
  m.def(
      "model_feedforward",
      [](const DrivetrainParams& params) {
        const DifferentialFeedforwardConfig c = model_feedforward(params);
        nb::dict gains;
        gains["ks"] = c.ks;
        gains["kv_linear"] = c.kv_linear;
        gains["ka_linear"] = c.ka_linear;
        gains["kv_angular"] = c.kv_angular;
        gains["ka_angular"] = c.ka_angular;
        gains["track_width"] = c.track_width;
        return gains;
      },
      "params"_a,
      "The exact feedforward gains of the simulated drivetrain (what a perfect characterization\n"
      "would find), as a dict of keyword arguments for tread.DifferentialFeedforward:\n"
      "ks (V), kv_linear (V per m/s), ka_linear (V per m/s^2), kv_angular (V per rad/s),\n"
      "ka_angular (V per rad/s^2), track_width (m).");
  m.def("model_max_wheel_speed", &model_max_wheel_speed, "params"_a,
        "The highest steady wheel speed the battery holds against friction, m/s.");
}

}  // namespace tread::bindings
