#pragma once
// Errors a user can cause: bad files, bad flags, missing devices. The message is complete and
// meant for the user as it stands (it names the file, field or device); tools print it and
// exit non-zero. Broken internal invariants are not UserErrors.

#include <stdexcept>

namespace mmc {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mmc
