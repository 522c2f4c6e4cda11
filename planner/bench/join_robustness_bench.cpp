// Join robustness benchmark: how the joins of global plans end when each is played from a state
// a little off the plan, as on a table that is not the model — the departures of
// planner/join_departure.hpp, by way in. The size suite's instances at n = 8 and n = 10
// (min-dist) are planned; every join of every plan is then replayed from K copies of its own
// start with every structure moved by up to RC (perturb_state, planner/start_perturbation.hpp).
// Usage: mmc_join_robustness_bench [SAMPLES] [SEED] [--perturbation RC] [--copies K]
//                                  [--local-options LOCAL.json] [--robust-perturbation RC]
// (defaults 20 samples per size, seed 1, 0.4 r_C, 6 copies, the default local options and the
// global planner's robustness check at its default 0.1 r_C).

#include <array>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "planner/experiment_suites.hpp"
#include "planner/global_planner.hpp"
#include "planner/join_departure.hpp"
#include "planner/local_planner_options.hpp"
#include "planner/start_perturbation.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace mmc;
using planner::JoinDeparture;

constexpr std::array kDepartures = {JoinDeparture::kNone,      JoinDeparture::kMissed,       JoinDeparture::kWrongFaces,
                                    JoinDeparture::kExtraJoin, JoinDeparture::kWrongPartner, JoinDeparture::kBrokeApart};

struct Settings {
  int samples = 20;
  std::uint64_t seed = 1;
  double perturbation_rc = 0.4;
  int copies = 6;
  planner::LocalPlannerOptions local;
  planner::RobustnessOptions robustness;
};

// Counts of departures, by way in ("all" for the sum).
using Tally = std::map<std::string, std::map<JoinDeparture, int>>;

void replay_joins(const planner::GlobalPlan& plan, const planner::Instance& instance, const Settings& s, Tally& tally) {
  const Configuration* from = &plan.settled_state;
  std::uint64_t copy_seed = instance.perturbation_seed;
  for (const planner::PlanStep& step : plan.steps) {
    const std::string way(planner::to_string(step.plan.slide_in));
    for (int k = 0; k < s.copies; ++k) {
      const Configuration moved = planner::perturb_state(*from, s.perturbation_rc * from->cube_radius, ++copy_seed);
      sim::Simulator sim(moved);
      sim::replay(sim, step.plan.motions);
      const JoinDeparture d = planner::classify_departure(step.plan.final_state, sim.snapshot(),
                                                          step.option.request.cube_a, step.option.request.cube_b);
      ++tally[way][d];
      ++tally["all"][d];
    }
    from = &step.plan.final_state;
  }
}

void print(const Tally& tally) {
  std::printf("%-16s %6s", "way in", "joins");
  for (const JoinDeparture d : kDepartures) std::printf(" %23s", std::string(planner::to_string(d)).c_str());
  std::printf("\n");
  for (const auto& [way, counts] : tally) {
    int total = 0;
    for (const auto& [d, n] : counts) total += n;
    std::printf("%-16s %6d", way.c_str(), total);
    for (const JoinDeparture d : kDepartures) {
      const int n = counts.contains(d) ? counts.at(d) : 0;
      std::printf(" %14d (%5.1f %%)", n, 100.0 * n / total);
    }
    std::printf("\n");
  }
}

int usage(const char* why) {
  std::fprintf(stderr, "%s\nusage: mmc_join_robustness_bench [SAMPLES] [SEED] [--perturbation RC] [--copies K] "
                       "[--local-options LOCAL.json] [--robust-perturbation RC]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) try {
  Settings s;
  int positional = 0;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const bool has_value = k + 1 < argc;
    if (arg == "--perturbation" && has_value) s.perturbation_rc = std::atof(argv[++k]);
    else if (arg == "--copies" && has_value) s.copies = std::atoi(argv[++k]);
    else if (arg == "--local-options" && has_value) s.local = planner::read_local_planner_options_file(argv[++k]);
    else if (arg == "--robust-perturbation" && has_value) s.robustness.perturbation_rc = std::atof(argv[++k]);
    else if (positional == 0) s.samples = std::atoi(argv[k]), ++positional;
    else if (positional == 1) s.seed = std::strtoull(argv[k], nullptr, 10), ++positional;
    else return usage(("unexpected argument \"" + arg + "\"").c_str());
  }
  if (s.samples < 1 || s.copies < 1 || !(s.perturbation_rc >= 0.0 && s.perturbation_rc <= 5.0) ||
      !(s.robustness.perturbation_rc > 0.0 && s.robustness.perturbation_rc <= 5.0)) {
    return usage("SAMPLES and K must be positive, --perturbation within [0, 5], --robust-perturbation within (0, 5]");
  }
  planner::SuiteOptions suite;
  suite.samples = s.samples;
  suite.strategies = {planner::Strategy::kMinDist};
  suite.seed = s.seed;
  suite.points = {"n=8", "n=10"};
  std::printf("joins of the size suite's plans (n = 8 and 10, %d samples each, seed %llu), each replayed from %d "
              "copies of its start moved by up to %.2f r_C\n\n",
              s.samples, static_cast<unsigned long long>(s.seed), s.copies, s.perturbation_rc);
  planner::GlobalPlannerOptions options;
  options.local = s.local;
  options.robustness = s.robustness;
  options.timeout_s = 60.0;
  options.jobs = 1;
  const auto began = std::chrono::steady_clock::now();
  const std::clock_t cpu = std::clock();  // the process: the local planner may run variants on threads
  Tally tally;
  int planned = 0, failed = 0;
  for (const planner::Instance& instance : planner::suite_instances(planner::Suite::kSize, suite)) {
    const planner::GlobalPlan plan = planner::plan_global(instance.start, instance.target.shape, options);
    if (!plan.success) {
      ++failed;
      continue;
    }
    ++planned;
    replay_joins(plan, instance, s, tally);
  }
  print(tally);
  std::printf("\n%d plans (%d instances failed to plan); %.1f s wall, %.1f s CPU\n", planned, failed,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(),
              static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "mmc_join_robustness_bench: %s\n", e.what());
  return 1;
}
