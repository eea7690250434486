#pragma once
// Helpers shared by the profile layer's tests.
#include <string>

#include "tread/error.hpp"
#include "error_message.hpp"

namespace tread::profile_testing {

using tread::testing::message_of;

}  // namespace tread::profile_testing
