#pragma once
// Pictures and videos of runs, shared by the mmc commands that take --png and --video.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "sim/sim_params.hpp"
#include "sim/video.hpp"
#include "tools/cli/arg_parser.hpp"

namespace mmc::tools {

/// What the --png, --video and --speedup options of a command asked for.
struct MediaRequest {
  std::optional<std::filesystem::path> png;
  std::optional<std::filesystem::path> video;
  double speedup = 1.0;  // simulated seconds per video second
};

/// Declares --png FINAL.png, --video FILE (described by `video_help`) and --speedup.
void add_media_options(cli::ArgParser& p, const std::string& video_help, const std::string& default_speedup);
/// Reads them back; a non-positive speedup is a usage error.
MediaRequest media_request(const cli::ArgParser& p);

/// Records runs into one video, if a path is given; a no-op otherwise.
class RunRecorder {
 public:
  RunRecorder(const MediaRequest& media, const Workspace& workspace, std::string title);

  /// Runs `motions` from `start` in a fresh simulator, recording every step, and returns the
  /// end state. `highlight` marks cubes (for example the two a local plan joins).
  Configuration replay(const Configuration& start, const std::vector<Motion>& motions, const sim::SimParams& params,
                       std::vector<int> highlight = {});
  /// Holds the last frame for a moment so the end can be seen.
  void finish();

 private:
  std::optional<sim::ConfigurationVideo> video_;
  std::string title_;
  double time_ = 0.0;  // simulated time of the whole recording
  double cost_ = 0.0;
};

/// Writes a picture of `config` titled `title`, with `cost` shown when given.
void write_picture(const std::filesystem::path& png, const Configuration& config, const std::string& title,
                   std::optional<double> cost = std::nullopt);

}  // namespace mmc::tools
