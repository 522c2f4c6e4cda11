#include "core/motion.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/overloaded.hpp"

namespace mmc {

double cost(const Motion& motion) {
  return std::visit(Overloaded{
                        [](const Rotate& r) { return std::abs(r.angle); },
                        [](const PivotWalk& w) { return 2.0 * std::abs(w.alpha) * w.cycles; },
                        [](const Wait&) { return 0.0; },
                        [](const SetElevation&) { return 0.0; },
                    },
                    motion);
}

double total_cost(const std::vector<Motion>& motions) {
  double sum = 0.0;
  for (const Motion& m : motions) sum += cost(m);
  return sum;
}

StepCount count_steps(const std::vector<Motion>& motions) {
  StepCount steps;
  for (const Motion& m : motions) {
    if (std::holds_alternative<Rotate>(m)) ++steps.rotations;
    if (const auto* w = std::get_if<PivotWalk>(&m)) steps.cycles += w->cycles;
  }
  return steps;
}

std::string describe(const Motion& motion) {
  return std::visit(
      Overloaded{
          [](const Rotate& r) { return fmt::format("rotate {:.1f} deg", degrees(r.angle)); },
          [](const PivotWalk& w) {
            return fmt::format("walk {} x {:.1f} deg", w.cycles, degrees(w.alpha));
          },
          [](const Wait& w) { return fmt::format("wait {:.2f} s", w.seconds); },
          [](const SetElevation& e) { return std::string(to_string(e.elevation)); },
      },
      motion);
}

}  // namespace mmc
