#pragma once
// A private network namespace for a process and everything it starts, so that LCM's multicast
// traffic never leaves the machine's loopback (docs/architecture.md, "Tests and benchmarks"): the multi-process tests and
// `mmcd --private-network` enter one before they open LCM or start a node.

#include <optional>
#include <string>

namespace mmc::process {

/// Moves the calling process into a new network namespace with the loopback interface up,
/// multicast on and 224.0.0.0/4 routed to it; children started afterwards inherit it. Without
/// the privilege for a network namespace it tries a user namespace that maps the caller to
/// root. Returns the reason when neither is permitted. It changes the namespace of the whole
/// process: call it before any thread starts.
std::optional<std::string> enter_private_network();

}  // namespace mmc::process
