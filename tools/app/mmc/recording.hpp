#pragma once
// Pictures and videos of runs, shared by the mmc commands that take --png and --video.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "sim/sim_params.hpp"
#include "sim/simulator.hpp"
#include "sim/render/video.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/cli/progress_line.hpp"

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

/// Records a run into a video: motions replayed exactly (sim::replay) one after another in one
/// simulator from `start`, every step a frame. Drawing frames takes most of the time, so a
/// progress line on a terminal says how far it got.
class RunRecorder {
 public:
  RunRecorder(const std::filesystem::path& video, double speedup, const Configuration& start,
              const sim::SimParams& params, std::string title);

  /// Replays `motions` from where the run is; `highlight` marks cubes (for example the two a
  /// local plan joins).
  void play(const std::vector<Motion>& motions, std::vector<int> highlight = {});
  /// Holds the last frame for a moment so the end can be seen.
  void finish();

 private:
  void show_progress();

  std::string name_;
  sim::ConfigurationVideo video_;
  sim::Simulator simulator_;
  std::string title_;
  double cost_ = 0.0;
  int motions_ = 0;  // played so far
  int shown_frames_ = 0;
  cli::ProgressLine progress_;
};

/// Writes a picture of `config` titled `title`, with `cost` shown when given.
void write_picture(const std::filesystem::path& png, const Configuration& config, const std::string& title,
                   std::optional<double> cost = std::nullopt);

}  // namespace mmc::tools
