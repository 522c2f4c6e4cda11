// mmc log-plot LOG.lcm --out run.svg|run.png: the timeline of a recorded run.

#include <filesystem>
#include <iostream>

#include "core/json_reader.hpp"
#include "sim/render/piped_program.hpp"
#include "tools/analysis/report/log_timeline.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {

int run_log_plot(const Args& args) {
  cli::ArgParser p("mmc log-plot", "Draw the timeline of a recorded run as SVG or PNG: field azimuth commanded, made by "
                                   "the coils and seen by the vision; elevation; coil currents and temperatures "
                                   "against their limits; tracked and true cube positions; plans, goals and "
                                   "separations as markers (tools/analysis/report/log_timeline.hpp).");
  p.add_positional("log", "the log file (mmc record, mmcd --record)");
  p.add_required_option("--out", "RUN.svg|RUN.png", "where to write the figure (a PNG is the SVG drawn by rsvg-convert)");
  p.add_option("--coils", "COILS.json", "coil limits to draw (default: config/coils.json beside the log, "
                                        "which mmcd --record writes)");
  p.add_option("--cubes", "N", "draw the positions of the first N cubes", "8", cli::Range::between(0, 64));
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const std::filesystem::path log = p.positional("log");
  const std::filesystem::path out = p.get("--out");
  if (out.extension() != ".svg" && out.extension() != ".png") {
    throw cli::UsageError("mmc log-plot: --out must end in .svg or .png, got " + out.string());
  }
  LogTimelineOptions options;
  options.max_cubes = static_cast<int>(p.get_int("--cubes"));
  const std::filesystem::path beside = log.parent_path() / "config" / "coils.json";
  if (p.has("--coils")) {
    options.coils = coil::read_coil_driver_config(p.get("--coils"));
  } else if (std::filesystem::exists(beside)) {
    options.coils = coil::read_coil_driver_config(beside);
  }
  const std::string svg = timeline_svg(log_timeline(log, options));
  if (out.extension() == ".svg") {
    write_text_file(out, svg);
  } else {
    sim::PipedProgram png(sim::kRsvgConvert, {"--background-color=white", "--format=png", "--output", out.string()}, out.string());
    png.write(svg.data(), svg.size());
    png.finish();
  }
  std::cout << "wrote " << out.string() << (options.coils ? " (coil limits drawn)" : "") << "\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
