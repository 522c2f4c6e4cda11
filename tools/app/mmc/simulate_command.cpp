// mmc simulate --config C.json --motions M.json: run motions, or replay a plan, in the simulator.

#include <cstdio>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "planner/plan_json.hpp"
#include "planner/plan_replay.hpp"
#include "sim/motion_executor.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/app/mmc/recording.hpp"

namespace mmc::tools {

/// "3 structures: 2x[R/B] 1x[RB]"-style summary with one line per structure.
std::string describe_structures(const std::vector<Structure>& structures, double cube_radius) {
  std::ostringstream s;
  s << structures.size() << " structure" << (structures.size() == 1 ? "" : "s") << ": "
    << shapes_of(structures).to_string() << "\n";
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const Structure& st = structures[k];
    const Vec2 com = st.center_of_mass(cube_radius);
    s << fmt::format("  #{}  {} cube{} at ({:.2f}, {:.2f}) mm, heading {:.1f} deg, cubes", k, st.cubes.size(),
                     st.cubes.size() == 1 ? " " : "s", com.x() * 1e3, com.y() * 1e3, degrees(wrap_angle(st.frame.theta)));
    for (int c : st.cubes) s << ' ' << c;
    s << "\n";
  }
  return s.str();
}

namespace {

// "exact", "as planned (not bit for bit)" or "departed: expected ..., got ...".
std::string verdict(const planner::SegmentReplay& r, const planner::PlanSegment& s, const ConnectionTolerance& tolerance) {
  if (r.exact) return "exact";
  if (r.shapes_as_expected) return "as planned (structures), not bit for bit";
  return "departed: expected " + shapes_of(find_structures(*s.expected, tolerance)).to_string() + ", got " +
         shapes_of(find_structures(r.reached, tolerance)).to_string();
}

}  // namespace

int run_simulate(const Args& args) {
  cli::ArgParser p("mmc simulate",
                   "Run field motions on a configuration in the simulator, exactly as the coils play them, and "
                   "print the structures at the end. The motions file may be a plan written by mmc plan or mmc "
                   "connect: it replays from the plan's start and says, per step, whether the state the plan "
                   "expects formed (exit 1 when one did not).");
  p.add_option("--config", "C.json", "initial configuration (metres, radians); a plan's own start by default");
  p.add_option("--motions", "M.json", "motions ({\"motions\": [...]}) or a plan file");
  p.add_flag("--settle", "after every rotation, wait until the cubes align (as the planner does); motions files only");
  p.add_option("--params", "SIM.json", "simulator parameters (defaults otherwise; see sim/sim_params.hpp)");
  p.add_option("--out", "FINAL.json", "write the final configuration (cube order preserved)");
  add_media_options(p, "video of the run", "4");
  p.add_flag("--json", "print a JSON summary instead of text");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const planner::ReplayableFile file = planner::read_replayable_file(p.get("--motions"));
  if (!p.has("--config") && !file.start) {
    throw cli::UsageError("mmc simulate: --config is needed: " + p.get("--motions") + " is not a plan with a start");
  }
  if (file.is_plan && p.flag("--settle")) {
    throw cli::UsageError("mmc simulate: --settle is for motions files; a plan's motions hold their settling waits");
  }
  const Configuration start = p.has("--config") ? read_configuration_file(p.get("--config")) : *file.start;
  const bool from_plan_start = file.start && start == *file.start;
  const sim::SimParams params = p.has("--params") ? sim::read_sim_params_file(p.get("--params")) : sim::SimParams{};
  const MediaRequest media = media_request(p);

  // What runs: the file's segments exactly, or with --settle the motions as the planner runs
  // them (what that executed is then the one segment).
  std::vector<planner::PlanSegment> segments = file.segments;
  if (file.is_plan && !from_plan_start) {
    for (planner::PlanSegment& s : segments) s.expected.reset();
  }
  planner::PlanReplay replay;
  if (p.flag("--settle")) {
    sim::Simulator simulator(start, params);
    segments.front().motions = sim::execute(simulator, segments.front().motions).executed;
    replay.final_state = simulator.snapshot();
    replay.segments.push_back({replay.final_state});
  } else {
    replay = planner::replay_segments(start, segments, params);
  }
  const Configuration& final_state = replay.final_state;
  const std::vector<Structure> structures = find_structures(final_state, params.connection);
  std::vector<Motion> motions;
  for (const planner::PlanSegment& s : segments) motions.insert(motions.end(), s.motions.begin(), s.motions.end());
  if (p.has("--out")) write_json_document(p.get("--out"), formats::kConfiguration, to_json(final_state));
  if (media.png) write_picture(*media.png, final_state, p.get("--motions"), total_cost(motions));
  if (media.video) {
    RunRecorder recorder(*media.video, media.speedup, start, params, p.get("--motions"));
    for (const planner::PlanSegment& s : segments) recorder.play(s.motions);
    recorder.finish();
  }
  bool departed = false;
  for (const planner::SegmentReplay& r : replay.segments) departed = departed || !r.shapes_as_expected;
  const double duration =
      params.time_step * static_cast<double>(expand(motions, start.field, params.trajectory_options()).periods());

  if (p.flag("--json")) {
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (!segments[k].expected) continue;
      steps.push_back({{"segment", segments[k].label},
                       {"exact", replay.segments[k].exact},
                       {"as_planned", replay.segments[k].shapes_as_expected}});
    }
    nlohmann::json out = {{"simulated_s", duration},
                          {"cost", total_cost(motions)},
                          {"structures", structures.size()},
                          {"shapes", shapes_of(structures).to_string()},
                          {"executed", to_json(motions)["motions"]},
                          {"segments", steps}};
    std::cout << out.dump(2) << "\n";
    return departed ? cli::kExitFailure : cli::kExitOk;
  }
  std::printf("simulated %.2f s, %zu motions, cost %.3f rad\n", duration, motions.size(), total_cost(motions));
  if (file.is_plan && !from_plan_start) {
    std::printf("replayed from %s, not from the plan's start: no step is compared\n", p.get("--config").c_str());
  }
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (segments[k].expected) {
      std::printf("  %s: %s\n", segments[k].label.c_str(), verdict(replay.segments[k], segments[k], params.connection).c_str());
    }
  }
  std::cout << describe_structures(structures, final_state.cube_radius);
  return departed ? cli::kExitFailure : cli::kExitOk;
}

}  // namespace mmc::tools
