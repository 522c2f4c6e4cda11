#pragma once
// Checks inside a namespaced child process, where gtest assertions would be lost: each failure
// is printed and counted, and the count becomes the child's exit code.

#include <cstdio>
#include <string>

namespace mmc::testing {

struct ChildChecks {
  int failures = 0;
  void expect(bool ok, const std::string& what) {
    if (ok) return;
    ++failures;
    std::fprintf(stderr, "check failed: %s\n", what.c_str());
  }
};

}  // namespace mmc::testing
