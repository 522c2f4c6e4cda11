#pragma once
// Fork–join over an index range: the one way the planner runs work on threads.
//
// fork_join(count, jobs, body) calls body(i) for every i in [0, count), on up to `jobs` threads
// of which the caller is one, and returns when all calls have returned. Each index runs
// exactly once, so results written to slot i of a pre-sized vector do not depend on `jobs`.
// An exception from any call stops the hand-out of further indices and is rethrown to the
// caller once every thread has finished (never std::terminate).

#include <cstddef>
#include <functional>

namespace mmc::planner {

/// Returns the CPU seconds spent on the helper threads (not the caller's).
double fork_join(std::size_t count, int jobs, const std::function<void(std::size_t)>& body);

}  // namespace mmc::planner
