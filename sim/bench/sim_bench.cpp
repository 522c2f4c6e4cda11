// Simulator benchmark: wall time per pivot-walking cycle and per 90° rotation, simulated
// seconds per wall second and step rate, for 2, 10 and 20 cubes spread out and in a clump;
// then what the number of magnet pairs per cube pair (k = 1, 4, 16) costs and changes.
// One thread. Usage: mmc_sim_bench [--quick]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <time.h>

#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace mmc;
constexpr double kR = 0.0005;

// n cubes of alternating type on a grid with `spacing` r_C between centres.
Configuration grid_of(int n, double spacing, double workspace_rc) {
  Configuration c;
  c.workspace = {workspace_rc * kR, workspace_rc * kR};
  c.cube_radius = kR;
  c.field = {0.0, Elevation::kNeutral};
  const int columns = static_cast<int>(std::ceil(std::sqrt(n)));
  const double origin = 0.5 * workspace_rc - 0.5 * spacing * (columns - 1);
  for (int i = 0; i < n; ++i) {
    const double x = origin + spacing * (i % columns);
    const double y = origin + spacing * (i / columns);
    c.cubes.push_back({i % 2 ? CubeType::kBlue : CubeType::kRed, {{x * kR, y * kR}, 0.0}, std::nullopt});
  }
  return c;
}

// CPU time of this thread: what the work costs on a free core, even when the machine is busy.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double wall_s = 0.0;
  double cpu_s = 0.0;
  double sim_s = 0.0;
  long steps = 0;
};

Timing timed(sim::Simulator& s, const std::function<void()>& work) {
  const double t0 = s.time();
  const long k0 = static_cast<long>(s.step_count());
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_s();
  work();
  const double c1 = thread_cpu_s();
  const auto w1 = std::chrono::steady_clock::now();
  return {std::chrono::duration<double>(w1 - w0).count(), c1 - c0, s.time() - t0,
          static_cast<long>(s.step_count()) - k0};
}

void scaling(bool quick) {
  std::printf("== time per motion (alpha = 40 deg, rotation 90 deg with settling), one thread; CPU ms\n"
              "   (wall ms in brackets: larger when the machine is shared)\n");
  std::printf("%-6s %-7s %20s %20s %14s %14s %12s\n", "cubes", "layout", "ms/walk cycle", "ms/90deg turn",
              "sim s/CPU s", "steps/CPU s", "structures");
  const int cycles = quick ? 2 : 10;
  const int turns = quick ? 1 : 4;
  for (int n : {2, 10, 20}) {
    for (const bool clump : {false, true}) {
      const Configuration start = grid_of(n, clump ? 4.0 : 12.0, 70.0);
      sim::Simulator s(start);
      const Timing walk = timed(s, [&] { sim::execute(s, {PivotWalk{radians(40.0), cycles}}); });
      const Timing turn = timed(s, [&] {
        for (int k = 0; k < turns; ++k) sim::execute(s, {Rotate{kPi / 2}});
      });
      const double cpu = walk.cpu_s + turn.cpu_s;
      std::printf("%-6d %-7s %9.3f (%8.3f) %9.3f (%8.3f) %14.0f %14.0f %12zu\n", n, clump ? "clump" : "spread",
                  1e3 * walk.cpu_s / cycles, 1e3 * walk.wall_s / cycles, 1e3 * turn.cpu_s / turns,
                  1e3 * turn.wall_s / turns, (walk.sim_s + turn.sim_s) / cpu,
                  static_cast<double>(walk.steps + turn.steps) / cpu, s.structures().size());
    }
  }
}

void magnet_pairs(bool quick) {
  std::printf("\n== magnet pairs per cube pair (k): cost in a 10-cube clump, and behaviour\n");
  std::printf("%-4s %16s %22s %22s %18s\n", "k", "CPU ms/cycle", "N-S 3 r_C: connect s", "R-B E-W 3 r_C: connect s",
              "clump structures");
  for (int k : {1, 4, 16}) {
    sim::SimParams p;
    p.magnet.nearest_pairs = k;
    const int cycles = quick ? 2 : 10;
    sim::Simulator clump(grid_of(10, 4.0, 70.0), p);
    const Timing walk = timed(clump, [&] { sim::execute(clump, {PivotWalk{radians(40.0), cycles}}); });
    const auto connect_time = [&](CubeType b, Vec2 offset) {
      Configuration c = grid_of(1, 1.0, 40.0);
      c.cubes.push_back({b, {c.cubes[0].pose.position + offset * kR, 0.0}, std::nullopt});
      sim::Simulator s(c, p);
      while (s.connections().empty() && s.time() < 20.0) s.step();
      return s.connections().empty() ? -1.0 : s.time();
    };
    std::printf("%-4d %16.3f %22.2f %22.2f %18zu\n", k, 1e3 * walk.cpu_s / cycles,
                connect_time(CubeType::kRed, {0.0, 3.0}), connect_time(CubeType::kBlue, {3.0, 0.0}),
                clump.structures().size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  scaling(quick);
  magnet_pairs(quick);
  return 0;
}
