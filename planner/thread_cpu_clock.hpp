#pragma once
// CPU time of the calling thread. Planning times are wall-clock, which a loaded machine
// stretches; the CPU seconds a plan took are what another machine would need.

namespace mmc::planner {

/// Seconds of CPU the calling thread has used since it started.
double thread_cpu_seconds();

}  // namespace mmc::planner
