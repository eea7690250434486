#pragma once
// The message of a construction-time error, for tests that check every error against its text:
//   EXPECT_EQ(tread::testing::message_of([] { tread::Pid({.kp = -1}); }), "kp must be ...");
#include <string>

#include "tread/error.hpp"

namespace tread::testing {

/** What call() throws as tread::InvalidArgument, or "no exception" when it throws nothing. */
inline std::string message_of(auto&& call) {
  try {
    call();
  } catch (const tread::InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace tread::testing
