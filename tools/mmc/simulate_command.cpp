// mmc simulate --config C.json --motions M.json: run motions in the simulator.

#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "sim/motion_executor.hpp"
#include "tools/cli/arg_parser.hpp"
#include "tools/mmc/commands.hpp"
#include "tools/mmc/recording.hpp"

namespace mmc::tools {

/// "3 structures: 2x[R/B] 1x[RB]"-style summary with one line per structure.
std::string describe_structures(const std::vector<Structure>& structures, double cube_radius) {
  std::ostringstream s;
  s << structures.size() << " structure" << (structures.size() == 1 ? "" : "s") << ": "
    << shapes_of(structures).to_string() << "\n";
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const Structure& st = structures[k];
    const Vec2 com = st.center_of_mass(cube_radius);
    char line[160];
    std::snprintf(line, sizeof line, "  #%zu  %zu cube%s at (%.2f, %.2f) mm, heading %.1f deg, cubes", k,
                  st.cubes.size(), st.cubes.size() == 1 ? " " : "s", com.x() * 1e3, com.y() * 1e3,
                  wrap_angle(st.frame.theta) * 180.0 / kPi);
    s << line;
    for (int c : st.cubes) s << ' ' << c;
    s << "\n";
  }
  return s.str();
}

int run_simulate(const Args& args) {
  cli::ArgParser p("mmc simulate", "Run field motions on a configuration in the simulator and print the "
                                   "structures at the end.");
  p.add_option("--config", "C.json", "initial configuration (metres, radians)");
  p.add_option("--motions", "M.json", "motions to run ({\"motions\": [...]})");
  p.add_option("--params", "SIM.json", "simulator parameters (defaults otherwise; see sim/sim_params.hpp)");
  p.add_option("--out", "FINAL.json", "write the final configuration (cube order preserved)");
  add_media_options(p, "video of the run", "4");
  p.add_flag("--json", "print a JSON summary instead of text");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const Configuration start = read_configuration_file(p.get("--config"));
  const std::vector<Motion> motions = read_motions_file(p.get("--motions"));
  const sim::SimParams params = p.has("--params") ? sim::read_sim_params_file(p.get("--params")) : sim::SimParams{};

  const MediaRequest media = media_request(p);
  sim::Simulator simulator(start, params);
  const sim::Execution run = sim::execute(simulator, motions);
  const Configuration final_state = simulator.snapshot();
  const std::vector<Structure> structures = simulator.structures();
  if (p.has("--out")) write_json_file(p.get("--out"), to_json(final_state));
  if (media.png) write_picture(*media.png, final_state, p.get("--config"), total_cost(motions));
  if (media.video) {
    RunRecorder recorder(media, start.workspace, p.get("--config"));
    recorder.replay(start, motions, params);
    recorder.finish();
  }

  if (p.flag("--json")) {
    nlohmann::json out = {{"simulated_s", run.duration},
                          {"cost", total_cost(motions)},
                          {"structures", structures.size()},
                          {"shapes", shapes_of(structures).to_string()},
                          {"bonds_broken", simulator.bonds_broken()},
                          {"executed", to_json(run.executed)["motions"]}};
    std::cout << out.dump(2) << "\n";
    return cli::kExitOk;
  }
  std::printf("simulated %.2f s, %zu motions, cost %.3f rad\n", run.duration, motions.size(), total_cost(motions));
  std::cout << describe_structures(structures, final_state.cube_radius);
  return cli::kExitOk;
}

}  // namespace mmc::tools
