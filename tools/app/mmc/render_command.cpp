// mmc render --config C.json --png P: a picture of a workspace configuration.

#include <charconv>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/json_io.hpp"
#include "sim/render/picture.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {
namespace {

// "0,3,7" -> {0, 3, 7}, each a cube of a configuration with `cubes` cubes.
std::vector<int> parse_cube_list(const std::string& text, std::size_t cubes, const std::string& config) {
  std::vector<int> list;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    int cube = -1;
    const char* first = text.data() + start;
    const char* last = text.data() + comma;
    const auto [end, ec] = std::from_chars(first, last, cube);
    if (ec != std::errc() || end != last || cube < 0) {
      throw cli::UsageError("mmc render: --highlight expects cube indices like 0,3,7, got \"" + text + "\"");
    }
    if (static_cast<std::size_t>(cube) >= cubes) {
      throw cli::UsageError("mmc render: --highlight: " + config + " has no cube " + std::to_string(cube) +
                            " (it has " + std::to_string(cubes) + ")");
    }
    list.push_back(cube);
    start = comma + 1;
  }
  return list;
}

}  // namespace

int run_render(const Args& args) {
  cli::ArgParser p("mmc render", "Draw a workspace configuration as a PNG picture: walls, cubes "
                                 "coloured by type with their magnet poles, connections, the field "
                                 "compass and elevation, a legend and a scale bar in mm.");
  p.add_required_option("--config", "C.json", "the configuration to draw");
  p.add_required_option("--png", "P.png", "where to write the picture");
  p.add_option("--width", "PX", "image width in pixels; the height follows from the workspace", "1000",
               cli::Range::between(sim::kMinPictureWidth, sim::kMaxPictureWidth));
  p.add_option("--traces", "T.json", "cube paths to draw, {\"traces\": [[[x, y], ...], ...]} in metres, one "
                                     "array per cube in cube order");
  p.add_option("--highlight", "I,J", "cube indices to highlight (halo, bold path)");
  p.add_option("--title", "TEXT", "title line in the panel (default: the configuration file name)");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const std::filesystem::path config_path = p.get("--config");
  const std::filesystem::path png_path = p.get("--png");
  const long long width = p.get_int("--width");
  const Configuration config = read_configuration_file(config_path);

  sim::PictureOverlay overlay;
  overlay.text.title = p.has("--title") ? p.get("--title") : config_path.filename().string();
  if (overlay.text.title.size() > 200) throw cli::UsageError("mmc render: --title is longer than 200 characters (one line in the panel)");
  if (p.has("--traces")) {
    const std::string traces_path = p.get("--traces");
    overlay.traces = sim::read_cube_traces_file(traces_path);
    if (overlay.traces.paths.size() > config.cubes.size()) {
      throw UserError(traces_path + ": /traces: " + std::to_string(overlay.traces.paths.size()) +
                      " paths, but " + config_path.string() + " has only " +
                      std::to_string(config.cubes.size()) + " cubes");
    }
  }
  if (p.has("--highlight")) {
    overlay.highlighted_cubes = parse_cube_list(p.get("--highlight"), config.cubes.size(), config_path.string());
  }

  sim::PictureOptions options;
  options.width = static_cast<int>(width);
  const cv::Mat image = sim::render_picture(config, options, overlay);
  sim::write_png(png_path, image);
  std::cout << "wrote " << png_path.string() << " (" << image.cols << " x " << image.rows << " px)\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
