#pragma once
// Helpers shared by the profile layer's tests.
#include <string>

#include "tread/error.hpp"

namespace tread::profile_testing {

/** The message of the InvalidArgument that call throws, or "no exception". */
inline std::string message_of(auto&& call) {
  try {
    call();
  } catch (const tread::InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace tread::profile_testing
