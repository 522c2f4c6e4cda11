// mmc replay log.lcm: publish a recorded LCM log again, as it was received; with --rerun planner,
// plan every recorded plan again, with --rerun vision process every recorded frame again, and say
// where the outputs differ (tools/analysis/rerun/).

#include <poll.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <lcm/lcm-cpp.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "tools/analysis/rerun/planner_rerun.hpp"
#include "tools/analysis/rerun/vision_rerun.hpp"
#include "vision/vision_config.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/lcm_log/replayer.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/node/node_bus.hpp"

namespace mmc::tools {
namespace {

// The lab of --config, or the one mmcd --record kept beside the log.
lab::LabConfig rerun_lab(const cli::ArgParser& p) {
  const std::filesystem::path kept = std::filesystem::path(p.positional("log")).parent_path() / "config" / "lab.json";
  if (p.has("--config")) return lab::read_lab_config(p.get("--config"));
  if (!std::filesystem::exists(kept)) {
    throw cli::UsageError("mmc replay --rerun: no --config, and " + kept.string() + " (where mmcd --record keeps the lab) does not exist");
  }
  return lab::read_lab_config(kept);
}

std::optional<std::ofstream> rerun_out(const cli::ArgParser& p) {
  std::optional<std::ofstream> out;
  if (p.has("--out")) {
    out.emplace(p.get("--out"));
    if (!*out) throw UserError("mmc replay: cannot write " + p.get("--out"));
  }
  return out;
}

// Every camera frame through the vision again; exit 0 when each frame is the same, 1 when one differs.
int rerun_vision(const cli::ArgParser& p) {
  const lab::LabConfig lab = rerun_lab(p);
  const vision::VisionConfig config = p.has("--vision") ? vision::read_vision_config(p.get("--vision")) : lab.vision;
  const auto* lcm_source = std::get_if<vision::LcmFrameSpec>(&lab.vision.source);
  const std::string channel = lcm_source ? lcm_source->channel : vision::LcmFrameSpec{}.channel;
  std::optional<std::ofstream> out = rerun_out(p);
  const rerun::VisionComparison c = rerun::rerun_vision(p.positional("log"), config.pipeline, channel, [&](const rerun::FrameComparison& f) {
    if (!out) return;
    *out << nlohmann::json{{"frame_seq", f.frame_seq}, {"utime", f.utime}, {"same", f.same()},
                           {"tags", {{"recorded", f.recorded_tags}, {"rerun", f.rerun_tags}}},
                           {"cubes", {{"recorded", f.recorded_cubes}, {"rerun", f.rerun_cubes}}},
                           {"same_structures", f.same_structures}, {"max_pose_difference", f.max_pose_difference}}
                .dump()
         << '\n';
  });
  std::printf("%d frames of %s processed again (%d without the vision node's messages, not compared; %d rejected%s)\n",
              c.frames, channel.c_str(), c.unrecorded, c.rejected,
              c.rejected > 0 ? (": " + c.first_rejection).c_str() : "");
  std::printf("tags found: %ld recorded, %ld rerun; frames that differ: %d (tags %d, cubes tracked %d, structures %d); "
              "largest pose difference %.4f r_C\n",
              c.recorded_tags, c.rerun_tags, c.differing, c.tags_differ, c.cubes_differ, c.structures_differ, c.max_pose_difference);
  return c.differing == 0 ? cli::kExitOk : cli::kExitFailure;
}

// Every recorded plan planned again; exit 0 when each is the same, 1 when one differs.
int rerun_planner(const cli::ArgParser& p) {
  const std::filesystem::path log = p.positional("log");
  const std::filesystem::path record = log.parent_path() / "config";
  const lab::LabConfig lab = rerun_lab(p);
  std::optional<Target> goal;
  if (p.has("--goal")) {
    goal = read_target_file(p.get("--goal"));
  } else if (std::filesystem::exists(record / "goal.json")) {
    goal = read_target_file(record / "goal.json");
  }
  const rerun::RecordedPlans recorded = rerun::recorded_plans(log, lab, goal);
  std::optional<std::ofstream> out = rerun_out(p);
  for (const std::string& why : recorded.skipped) std::printf("skipped %s\n", why.c_str());
  int differ = 0;
  for (const rerun::RecordedPlan& plan : recorded.plans) {
    const rerun::PlanComparison c = rerun::rerun_plan(plan, lab);
    differ += c.same() ? 0 : 1;
    const auto outcome = [](bool success, const std::string& failure, double cost, int motions, double planning_s) {
      return (success ? fmt::format("success, {:.2f} rad, {} motions", cost, motions) : "failure (" + failure + ")") +
             fmt::format(" in {:.1f} s", planning_s);
    };
    std::printf("plan %lld (%s): %s; recorded %s, rerun %s%s\n", static_cast<long long>(c.seq), c.strategy.c_str(),
                c.same() ? "same" : "DIFFERS",
                outcome(c.recorded_success, c.recorded_failure, c.recorded_cost, c.recorded_motions, c.recorded_planning_s).c_str(),
                outcome(c.rerun_success, c.rerun_failure, c.rerun_cost, c.rerun_motions, c.rerun_planning_s).c_str(),
                c.first_difference >= 0 ? fmt::format(", first different motion {}", c.first_difference).c_str() : "");
    if (out) *out << rerun::to_json(c).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
  }
  std::printf("%zu plans planned again: %zu the same, %d different; %zu skipped\n", recorded.plans.size(),
              recorded.plans.size() - static_cast<std::size_t>(differ), differ, recorded.skipped.size());
  return differ == 0 ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace

int run_replay(const Args& args) {
  cli::ArgParser p("mmc replay", "Publish the messages of an LCM event log again, in order and spaced as they "
                                 "were received (divided by --speed), waiting at most 1 s between two.");
  p.add_positional("log", "the log file (mmc record, lcm-logger)");
  p.add_option("--speed", "X", "replay X times faster than recorded", "1", cli::Range::positive());
  p.add_option("--channels", "REGEX", "replay only channels matching this regular expression (whole name)");
  p.add_option("--lcm-url", "URL", "LCM provider URL (default: LCM's own default)", "");
  p.add_option("--rerun", "planner|vision", "publish nothing: plan every recorded plan again from what it was planned "
                                            "from, or process every recorded camera frame again, and say where the "
                                            "outputs differ from the recorded ones (exit 1 when one does)");
  p.add_option("--config", "LAB.json", "with --rerun: the lab whose planner, model and vision to use (default: "
                                       "config/lab.json beside the log, as mmcd --record keeps it)");
  p.add_option("--goal", "TARGET.json", "with --rerun planner: the target of plans for mmcd's --goal (default: "
                                        "config/goal.json beside the log)");
  p.add_option("--vision", "VISION.json", "with --rerun vision: these vision settings instead of the lab's");
  p.add_option("--out", "FILE.jsonl", "with --rerun: one JSON object per plan or frame, recorded beside rerun");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  if (p.has("--rerun")) {
    if (p.get("--rerun") == "planner") return rerun_planner(p);
    if (p.get("--rerun") == "vision") return rerun_vision(p);
    throw cli::UsageError("--rerun: unknown part \"" + p.get("--rerun") + "\" (planner or vision)");
  }
  lcm_log::ReplayOptions options;
  options.speed = p.get_double("--speed");
  if (p.has("--channels")) options.channels = lcm_log::ChannelFilter(p.get("--channels"), "--channels");
  lcm_log::EventLogReader log(p.positional("log"));

  node::NodeBus bus("mmc replay", p.get("--lcm-url"));
  lcm::LCM& lcm = bus.lcm();
  // Waits on the stop signal, so SIGINT/SIGTERM ends a replay at once.
  const auto wait = [&](double seconds) {
    pollfd fd{bus.stop().fd(), POLLIN, 0};
    poll(&fd, 1, static_cast<int>(std::ceil(seconds * 1000.0)));
    return bus.stop().poll() == 0;
  };
  const lcm_log::ReplayStats stats = lcm_log::replay_log(log, lcm, options, wait);
  std::fprintf(stderr, "mmc replay: %lld messages published, %lld on other channels skipped%s\n",
               static_cast<long long>(stats.published), static_cast<long long>(stats.skipped),
               stats.stopped ? " (stopped)" : "");
  if (stats.capped_gaps > 0) {
    std::fprintf(stderr, "mmc replay: %lld gaps between events longer than %g s (jumps of the log's clock) were cut to %g s\n",
                 static_cast<long long>(stats.capped_gaps), options.max_gap_s, options.max_gap_s);
  }
  if (log.skipped_bytes() > 0) {
    std::fprintf(stderr, "mmc replay: %llu bytes in %llu places were not events (damaged, or cut off) and were skipped\n",
                 static_cast<unsigned long long>(log.skipped_bytes()), static_cast<unsigned long long>(log.skipped_places()));
  }
  return cli::kExitOk;
}

}  // namespace mmc::tools
