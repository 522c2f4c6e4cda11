// Local planner benchmark: a fixed, seeded suite of random local problems — two structures of
// 1–4 cubes at random poses in a 50 × 50 r_C workspace and a random admissible face pair —
// with the success rate, the failure reasons, median and 90th-percentile wall time, the median
// cost (and the part of it spent rotating) and steps and their ratio to the lower bound; and the
// reference job, two single cubes 10 r_C apart joined east–west.
// Usage: mmc_local_planner_bench [PROBLEMS] [SEED] [--failures] [--objective steps]   (defaults
// 200, 1; --failures also prints every failed plan: the two shapes, the faces asked, the way in,
// the shape wanted and what formed; --objective steps: the search minimises steps, against
// Align–Walk–Realign minimising cost)
//        mmc_local_planner_bench --optimality [PROBLEMS] [SEED]   (defaults 30, 1: the plans
// of small problems against exhaustive search, planner/exhaustive_search.hpp)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <map>
#include <random>
#include <string>

#include "core/structures.hpp"
#include "planner/exhaustive_search.hpp"
#include "planner/local_bound.hpp"
#include "planner/local_planner.hpp"
#include "planner/thread_cpu_clock.hpp"
#include "sim/simulator.hpp"
#include "sim/motion_executor.hpp"

namespace {

using namespace mmc;
constexpr double kR = 0.0005;
constexpr double kWorkspace = 50.0;  // r_C

// Deterministic draws on every standard library: the distributions of <random> are not.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  int below(int n) { return static_cast<int>(uniform() * n); }

 private:
  std::mt19937_64 rng_;
};

// A random valid polyomino of `n` cubes grown cell by cell, with random colours.
Polyomino random_shape(Draw& draw, int n) {
  while (true) {
    std::vector<Cell> cells = {{{0, 0}, draw.below(2) ? CubeType::kRed : CubeType::kBlue}};
    while (static_cast<int>(cells.size()) < n) {
      const Cell& from = cells[static_cast<std::size_t>(draw.below(static_cast<int>(cells.size())))];
      const GridPos next = from.pos.neighbour(kAllFaces[static_cast<std::size_t>(draw.below(4))]);
      if (std::none_of(cells.begin(), cells.end(), [&](const Cell& c) { return c.pos == next; })) {
        cells.push_back({next, draw.below(2) ? CubeType::kRed : CubeType::kBlue});
      }
    }
    const Polyomino p(cells);
    if (p.is_valid()) return p;
  }
}

struct Problem {
  Configuration start;
  planner::LocalRequest request;
};

// Where the problems of a suite are drawn: the main suite's, or the small one's that
// exhaustive search can solve.
struct ProblemSpace {
  double workspace = kWorkspace;  // r_C, square
  int max_cubes = 4;              // per structure
  double min_gap = 6.0;           // r_C, between any cube of A and any of B
  double max_centres = 1e9;       // r_C, between the two centres of mass
};

// Two shapes at random non-overlapping places, aligned with a random field, and a random
// face pair that passes the grid checks.
Problem random_problem(Draw& draw, const ProblemSpace& space = {}) {
  const double w = space.workspace;
  while (true) {
    const Polyomino a = random_shape(draw, 1 + draw.below(space.max_cubes));
    const Polyomino b = random_shape(draw, 1 + draw.below(space.max_cubes));
    const double azimuth = (draw.uniform() * 2.0 - 1.0) * kPi;
    Configuration c;
    c.workspace = {w * kR, w * kR};
    c.cube_radius = kR;
    c.field = {azimuth, Elevation::kNeutral};
    std::vector<Vec2> centres;
    const auto place = [&](const Polyomino& p) {
      const Vec2 at{(5.0 + draw.uniform() * (w - 10.0)) * kR, (5.0 + draw.uniform() * (w - 10.0)) * kR};
      centres.push_back(at);
      for (const Cell& cell : p.cells()) {
        const Vec2 local = Polyomino::cell_center(cell.pos, kR) - p.center_of_mass(kR);
        c.cubes.push_back({cell.type, {at + rotate(local, azimuth), azimuth}, std::nullopt});
      }
    };
    place(a);
    place(b);
    bool clear = (centres[1] - centres[0]).norm() <= space.max_centres * kR;
    for (std::size_t i = 0; i < c.cubes.size(); ++i) {
      const Vec2& p = c.cubes[i].pose.position;
      if (p.x() < 1.5 * kR || p.y() < 1.5 * kR || p.x() > (w - 1.5) * kR || p.y() > (w - 1.5) * kR) clear = false;
      for (std::size_t j = i + 1; j < c.cubes.size(); ++j) {
        if (i < a.size() && j >= a.size() && (p - c.cubes[j].pose.position).norm() < space.min_gap * kR) clear = false;
      }
    }
    if (!clear) continue;
    const auto structures = find_structures(c);
    if (structures.size() != 2) continue;
    const auto faces_a = structures[0].shape.free_faces();
    const CellFace fa = faces_a[static_cast<std::size_t>(draw.below(static_cast<int>(faces_a.size())))];
    std::vector<CellFace> matches;
    for (const CellFace& fb : structures[1].shape.free_faces()) {
      if (fb.face == opposite(fa.face) &&
          planner::check_join(structures[0].shape, fa, structures[1].shape, fb).failure == planner::JoinFailure::kNone) {
        matches.push_back(fb);
      }
    }
    if (matches.empty()) continue;
    const CellFace fb = matches[static_cast<std::size_t>(draw.below(static_cast<int>(matches.size())))];
    return {c, {structures[0].cube_at(fa.cell), fa.face, structures[1].cube_at(fb.cell), fb.face}};
  }
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)))];
}

// A planner compared: which, and what it minimises first.
struct Contender {
  planner::LocalPlannerKind kind = planner::LocalPlannerKind::kAwr;
  planner::LocalObjective objective = planner::LocalObjective::kCost;

  planner::LocalPlannerOptions options(bool parallel) const {
    planner::LocalPlannerOptions o;
    o.planner = kind;
    o.objective = objective;
    o.parallel = parallel;
    return o;
  }
  std::string label() const {
    const std::string name(to_string(kind));
    return objective == planner::LocalObjective::kCost ? name : name + "/steps";
  }
};

// Align–Walk–Realign at the default objective, and the search minimising `objective`.
std::array<Contender, 2> contenders(planner::LocalObjective objective) {
  return {Contender{}, Contender{planner::LocalPlannerKind::kSearch, objective}};
}

// Two single cubes 10 r_C apart east–west in the middle of the workspace: equal pivot axes, so
// the gap closes only once a wall holds one of them, 19 r_C away.
Configuration reference_start() {
  Configuration c;
  c.workspace = {kWorkspace * kR, kWorkspace * kR};
  c.cube_radius = kR;
  c.field = {0.0, Elevation::kNeutral};
  c.cubes = {{CubeType::kRed, {{20 * kR, 25 * kR}, 0.0}, std::nullopt},
             {CubeType::kBlue, {{30 * kR, 25 * kR}, 0.0}, std::nullopt}};
  return c;
}
const planner::LocalRequest kReferenceRequest{0, Face::kEast, 1, Face::kWest};

void reference_job(const std::array<Contender, 2>& compared) {
  const Configuration c = reference_start();
  const planner::LocalRequest& request = kReferenceRequest;
  std::printf("reference: two single cubes 10 r_C apart, east-west\n");
  for (const Contender& contender : compared) {
    const planner::LocalBound bound = planner::local_lower_bound(c, request, contender.options(false).max_alpha());
    std::printf("  %-12s lower bound %.2f rad, %d steps\n", contender.label().c_str(), bound.cost, bound.steps);
    for (const bool parallel : {false, true}) {
      const planner::LocalPlannerOptions options = contender.options(parallel);
      std::vector<double> times, cpus;
      planner::LocalPlan plan;
      for (int k = 0; k < 20; ++k) {
        const double cpu = planner::thread_cpu_seconds();
        plan = planner::plan_local(c, request, options);
        times.push_back(plan.stats.wall_time_s);
        cpus.push_back(planner::thread_cpu_seconds() - cpu + plan.stats.helper_cpu_s);
      }
      const StepCount steps = count_steps(plan.motions);
      std::printf("  %-12s %-19s %s, cost %.2f rad, %d steps (%d rotations, %d cycles), wall median %.1f ms (min %.1f), "
                  "CPU median %.1f ms over 20 runs, %lld sim steps (%lld in all)\n",
                  contender.label().c_str(), parallel ? "on threads:" : "one thread:",
                  plan.success() ? "success" : plan.failure_reason().c_str(), plan.cost, steps.total(), steps.rotations,
                  steps.cycles, 1e3 * percentile(times, 0.5), 1e3 * percentile(times, 0.0), 1e3 * percentile(cpus, 0.5),
                  static_cast<long long>(plan.stats.sim_steps), static_cast<long long>(plan.stats.sim_steps_total));
    }
  }
}

const char* face_name(Face f) { return f == Face::kNorth ? "N" : f == Face::kSouth ? "S" : f == Face::kEast ? "E" : "W"; }

// Rows of a shape's ASCII drawing joined by '/'.
std::string one_line(const Polyomino& shape) {
  std::string text = shape.to_ascii();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::replace(text.begin(), text.end(), '\n', '/');
  return text;
}

// One line per failed plan: what was asked, how it went in, and what the workspace ended as.
void print_failure(int index, const Problem& problem, const Contender& contender, const planner::LocalPlan& plan) {
  const auto start = find_structures(problem.start);
  const double r = problem.start.cube_radius;
  const Vec2 gap = problem.start.cubes[static_cast<std::size_t>(problem.request.cube_b)].pose.position -
                   problem.start.cubes[static_cast<std::size_t>(problem.request.cube_a)].pose.position;
  std::string formed;
  for (const Structure& s : find_structures(plan.final_state)) {
    if (s.cubes.size() > 1) formed += " [" + one_line(s.shape) + "]";
  }
  double wall = 1e9;  // nearest cube centre to a wall at the end, r_C
  for (const CubeState& c : plan.final_state.cubes) {
    const Vec2 p = c.pose.position / r;
    wall = std::min({wall, p.x(), p.y(), plan.final_state.workspace.width / r - p.x(), plan.final_state.workspace.height / r - p.y()});
  }
  const int a = structure_of(start, problem.request.cube_a);
  const int b = structure_of(start, problem.request.cube_b);
  const planner::JoinCheck wanted = planner::check_join(
      start[a].shape, {start[a].cell_of(problem.request.cube_a), problem.request.face_a}, start[b].shape,
      {start[b].cell_of(problem.request.cube_b), problem.request.face_b});
  std::printf("  #%d %s: %s; A [%s] face %s of cube %d, B [%s] face %s of cube %d, %.1f r_C apart; way in %s, %s; "
              "wanted [%s], formed%s; nearest wall %.1f r_C\n",
              index, contender.label().c_str(), plan.failure_reason().c_str(), one_line(start[a].shape).c_str(),
              face_name(problem.request.face_a), problem.request.cube_a, one_line(start[b].shape).c_str(),
              face_name(problem.request.face_b), problem.request.cube_b, gap.norm() / r,
              std::string(planner::to_string(plan.slide_in)).c_str(), plan.toward ? "toward" : "away",
              one_line(wanted.joined).c_str(), formed.c_str(), wall);
}

// One planner's figures over the suite.
struct Tally {
  std::map<std::string, int> outcomes;
  std::vector<double> times, cpus;
};

// The exhaustive search the planners' plans are measured against: cycles at ± each of `alphas`
// and turns by ±90°, states merged at 0.1 r_C and 2°, guided by the lower bound, looking up to
// 1.25 times the cheaper planner's cost.
planner::ExhaustiveSearchDef exhaustive_def(const std::vector<double>& alphas, double cheaper_plan,
                                            std::size_t max_expanded) {
  planner::ExhaustiveSearchDef def;
  def.macros = planner::walk_and_turn_macros(alphas, {radians(90)});
  def.merge_distance = 0.1;
  def.merge_heading = radians(2.0);
  def.guided = true;
  def.cap = 1.25 * cheaper_plan;
  def.max_expanded = max_expanded;
  return def;
}

// "optimum X" when found, else why not and what it proved.
void print_exhaustive(const planner::ExhaustiveResult& best, double cpu_s) {
  if (best.optimum) {
    std::printf("%.2f (%zu states, %.1f s CPU)\n", *best.optimum, best.expanded, cpu_s);
  } else {
    std::printf("%s, none below %.2f (%zu states, %.1f s CPU)\n", best.gave_up ? "gave up" : "none below the cap",
                best.proven_below, best.expanded, cpu_s);
  }
}

// The reference join against the exhaustive search, with the planners' two walking angles.
void reference_optimality() {
  const Configuration c = reference_start();
  planner::LocalPlan plans[2];
  const std::array<Contender, 2> compared = contenders(planner::LocalObjective::kCost);
  for (int p = 0; p < 2; ++p) plans[p] = planner::plan_local(c, kReferenceRequest, compared[p].options(false));
  const planner::ExhaustiveSearchDef def = exhaustive_def({radians(15), radians(40)}, std::min(plans[0].cost, plans[1].cost), 400000);
  const double cpu_start = planner::thread_cpu_seconds();
  const planner::ExhaustiveResult best = planner::exhaustive_search(c, kReferenceRequest, def);
  std::printf("reference: bound %.2f, awr %.2f, search %.2f, exhaustive ",
              planner::local_lower_bound(c, kReferenceRequest, radians(40)).cost, plans[0].cost, plans[1].cost);
  print_exhaustive(best, planner::thread_cpu_seconds() - cpu_start);
}

// How far the planners' plans are from the exhaustive search's, on small problems: structures
// of 1–2 cubes whose centres are at most 9 r_C apart in a 30 × 30 r_C workspace. The search
// expands at most 20000 states per problem.
void optimality(int problems, std::uint64_t seed) {
  Draw draw(seed);
  const ProblemSpace small{30.0, 2, 4.0, 9.0};
  const std::array<Contender, 2> compared = contenders(planner::LocalObjective::kCost);
  std::vector<double> awr_ratio, search_ratio, bound_ratio, cpu;
  int beyond = 0, gave_up = 0;
  std::printf("optimality: %d small problems (seed %llu), structures of 1-2 cubes, centres at most 9 r_C apart, "
              "30 x 30 r_C, one thread\n",
              problems, static_cast<unsigned long long>(seed));
  for (int k = 0; k < problems; ++k) {
    const Problem problem = random_problem(draw, small);
    planner::LocalPlan plans[2];
    for (int p = 0; p < 2; ++p) plans[p] = planner::plan_local(problem.start, problem.request, compared[p].options(false));
    const planner::LocalBound bound = planner::local_lower_bound(problem.start, problem.request, radians(40));
    if (!plans[0].success() || !plans[1].success()) {
      std::printf("  #%d: a planner failed (awr %s, search %s); skipped\n", k, plans[0].failure_reason().c_str(),
                  plans[1].failure_reason().c_str());
      continue;
    }
    const planner::ExhaustiveSearchDef def = exhaustive_def({radians(40)}, std::min(plans[0].cost, plans[1].cost), 20000);
    const double cpu_start = planner::thread_cpu_seconds();
    const planner::ExhaustiveResult best = planner::exhaustive_search(problem.start, problem.request, def);
    cpu.push_back(planner::thread_cpu_seconds() - cpu_start);
    const auto structures = find_structures(problem.start);
    std::printf("  #%d [%s] + [%s]: bound %.2f, awr %.2f, search %.2f, exhaustive ", k, one_line(structures[0].shape).c_str(),
                one_line(structures[1].shape).c_str(), bound.cost, plans[0].cost, plans[1].cost);
    print_exhaustive(best, cpu.back());
    if (best.optimum) {
      awr_ratio.push_back(plans[0].cost / *best.optimum);
      search_ratio.push_back(plans[1].cost / *best.optimum);
      if (bound.cost > 0.0) bound_ratio.push_back(*best.optimum / bound.cost);
    } else {
      ++(best.gave_up ? gave_up : beyond);
    }
  }
  std::printf("on the %zu problems with an exhaustive plan (%d with none up to 1.25 x the planners' cost, %d given up):\n",
              awr_ratio.size(), beyond, gave_up);
  std::printf("  median awr / exhaustive %.3f (max %.3f), search / exhaustive %.3f (max %.3f), exhaustive / bound %.2f\n",
              percentile(awr_ratio, 0.5), percentile(awr_ratio, 1.0), percentile(search_ratio, 0.5),
              percentile(search_ratio, 1.0), percentile(bound_ratio, 0.5));
  std::printf("  exhaustive search CPU: median %.1f s, max %.1f s\n", percentile(cpu, 0.5), percentile(cpu, 1.0));
  reference_optimality();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> numbers;
  bool list_failures = false, optimality_only = false;
  planner::LocalObjective objective = planner::LocalObjective::kCost;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--failures") list_failures = true;
    else if (arg == "--optimality") optimality_only = true;
    else if (arg == "--objective" && k + 1 < argc) {
      const auto named = planner::local_objective_from(argv[++k]);
      if (!named) {
        std::fprintf(stderr, "--objective expects cost or steps, got \"%s\"\n", argv[k]);
        return 2;
      }
      objective = *named;
    }
    else numbers.push_back(arg);
  }
  const std::uint64_t seed = numbers.size() > 1 ? std::strtoull(numbers[1].c_str(), nullptr, 10) : 1;
  if (optimality_only) {
    optimality(!numbers.empty() ? std::atoi(numbers[0].c_str()) : 30, seed);
    return 0;
  }
  const int problems = !numbers.empty() ? std::atoi(numbers[0].c_str()) : 200;
  const std::array<Contender, 2> compared = contenders(objective);
  reference_job(compared);
  Draw draw(seed);
  Tally tally[2];
  // On problems both planners solve: costs, steps, ratios to the bound and planning-time ratios.
  std::vector<double> costs[2], turns[2], steps[2], cost_ratio[2], step_ratio[2], time_ratio;
  for (int k = 0; k < problems; ++k) {
    const Problem problem = random_problem(draw);
    planner::LocalPlan plans[2];
    for (int p = 0; p < 2; ++p) {
      // One core per problem: the figures are single-thread.
      const double cpu = planner::thread_cpu_seconds();
      plans[p] = planner::plan_local(problem.start, problem.request, compared[p].options(false));
      tally[p].cpus.push_back(planner::thread_cpu_seconds() - cpu);
      tally[p].times.push_back(plans[p].stats.wall_time_s);
      ++tally[p].outcomes[plans[p].success() ? "success" : plans[p].failure_reason()];
      if (list_failures && !plans[p].success()) print_failure(k, problem, compared[p], plans[p]);
    }
    if (!plans[0].success() || !plans[1].success()) continue;
    for (int p = 0; p < 2; ++p) {
      const planner::LocalBound bound =
          planner::local_lower_bound(problem.start, problem.request, compared[p].options(false).max_alpha());
      const int n = count_steps(plans[p].motions).total();
      double turned = 0.0;
      for (const Motion& m : plans[p].motions) {
        if (std::holds_alternative<Rotate>(m)) turned += cost(m);
      }
      turns[p].push_back(turned);
      costs[p].push_back(plans[p].cost);
      steps[p].push_back(n);
      if (bound.cost > 0.0) cost_ratio[p].push_back(plans[p].cost / bound.cost);
      if (bound.steps > 0) step_ratio[p].push_back(n / static_cast<double>(bound.steps));
    }
    time_ratio.push_back(plans[1].stats.wall_time_s / plans[0].stats.wall_time_s);
  }
  std::printf("\nsuite: %d random problems (seed %llu), structures of 1-4 cubes, %g x %g r_C, one thread\n", problems,
              static_cast<unsigned long long>(seed), kWorkspace, kWorkspace);
  for (int p = 0; p < 2; ++p) {
    std::printf("%s:\n", compared[p].label().c_str());
    for (const auto& [what, n] : tally[p].outcomes) {
      std::printf("  %-40s %4d  (%.1f %%)\n", what.c_str(), n, 100.0 * n / problems);
    }
    std::printf("  wall time: median %.1f ms, 90th percentile %.1f ms, max %.1f ms\n", 1e3 * percentile(tally[p].times, 0.5),
                1e3 * percentile(tally[p].times, 0.9), 1e3 * percentile(tally[p].times, 1.0));
    std::printf("  CPU time:  median %.1f ms, 90th percentile %.1f ms, max %.1f ms\n", 1e3 * percentile(tally[p].cpus, 0.5),
                1e3 * percentile(tally[p].cpus, 0.9), 1e3 * percentile(tally[p].cpus, 1.0));
  }
  std::printf("on the %zu problems both solve (median; plan / lower bound of planner/local_bound.hpp where it is above 0):\n",
              costs[0].size());
  for (int p = 0; p < 2; ++p) {
    std::printf("  %-12s cost %.2f rad (of it rotations %.2f), steps %.0f, cost / bound %.2f, steps / bound %.2f\n",
                compared[p].label().c_str(), percentile(costs[p], 0.5), percentile(turns[p], 0.5),
                percentile(steps[p], 0.5), percentile(cost_ratio[p], 0.5), percentile(step_ratio[p], 0.5));
  }
  std::vector<double> cost_gain, step_gain;
  for (std::size_t i = 0; i < costs[0].size(); ++i) {
    cost_gain.push_back(costs[1][i] / costs[0][i]);
    step_gain.push_back(steps[1][i] / steps[0][i]);
  }
  std::printf("  %s / awr: cost %.3f, steps %.3f, planning wall time %.1fx (medians of per-problem ratios)\n",
              compared[1].label().c_str(), percentile(cost_gain, 0.5), percentile(step_gain, 0.5),
              percentile(time_ratio, 0.5));
  return 0;
}
