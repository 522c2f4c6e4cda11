#pragma once
// The message of the mmc::UserError a piece of code throws, to check what a user would read.

#include <string>

#include "core/error.hpp"

namespace mmc::testing {

/// The message `f()` throws as a UserError, or "(no error)" when it returns.
template <class F>
std::string user_error_of(F f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace mmc::testing
