#pragma once
// Running multi-process LCM tests in a private network namespace, so that their multicast
// traffic never leaves this machine's loopback (docs/architecture.md, "Tests and benchmarks"). The namespace itself is made
// by tools/lab/process/private_network.hpp, the same code `mmcd --private-network` uses.

#include <functional>
#include <optional>
#include <string>

namespace mmc::testing {

struct NamespacedRun {
  std::optional<std::string> skipped;  // set when the namespace could not be made
  int exit_code = -1;                  // of `body`, when it ran
};

/// Forks; the child enters a private network and exits with body()'s result.
NamespacedRun run_in_private_network(const std::function<int()>& body);

/// The LCM URL of multi-process tests (only valid inside a private network).
inline constexpr const char* kTestLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

}  // namespace mmc::testing
