#pragma once
// Python names of the control enums, shared by every binding that accepts them as strings.
#include <array>
#include <utility>

#include "tread/control/pid.hpp"

namespace tread::bindings {

inline constexpr std::array<std::pair<const char*, AntiWindup>, 4> kAntiWindupNames = {{
    {"none", AntiWindup::none},
    {"clamping", AntiWindup::clamping},
    {"back_calculation", AntiWindup::back_calculation},
    {"unwind", AntiWindup::unwind},
}};

inline constexpr std::array<std::pair<const char*, DerivativeOn>, 2> kDerivativeOnNames = {{
    {"measurement", DerivativeOn::measurement},
    {"error", DerivativeOn::error},
}};

}  // namespace tread::bindings
