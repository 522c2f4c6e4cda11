#include "tools/analysis/rerun/vision_rerun.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include <mmc/camera_frame_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/tag_detections_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "core/error.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/vision_convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::rerun {
namespace {

// What the vision node published for one frame.
struct Published {
  std::optional<int> tags;
  std::optional<workspace_state_t> state;
};

// The node's messages by the capture time of their frame: one pass, as the log may hold them
// before or after the frame (they are sent once it is processed).
std::map<std::int64_t, Published> published_by_frame(const std::filesystem::path& log) {
  std::map<std::int64_t, Published> out;
  lcm_log::EventLogReader reader(log);
  while (const std::optional<lcm_log::LogEvent> e = reader.next()) {
    if (e->channel == "MMC_TAGS") {
      if (const auto m = lcm_log::decode_event<tag_detections_t>(*e)) out[m->frame_utime].tags = m->num_detections;
    } else if (e->channel == "MMC_STATE") {
      const auto m = lcm_log::convert_event<workspace_state_t>(*e, [](const workspace_state_t& s) {
        lcm_bridge::configuration_from_lcm(s);  // what the comparison reads of it, checked here
        lcm_bridge::shapes_from_lcm(s);
        return s;
      });
      if (m) out[m->utime].state = *m;
    }
  }
  return out;
}

// Tracked positions by cube id.
std::map<int, Vec2> positions_of(const workspace_state_t& m) {
  const Configuration config = lcm_bridge::configuration_from_lcm(m);
  std::map<int, Vec2> out;
  for (std::size_t k = 0; k < m.cubes.size(); ++k) out.emplace(m.cubes[k].id, config.cubes[k].pose.position);
  return out;
}

}  // namespace

VisionComparison rerun_vision(const std::filesystem::path& log, const vision::PipelineConfig& config,
                              const std::string& channel, const std::function<void(const FrameComparison&)>& on_frame) {
  const std::map<std::int64_t, Published> published = published_by_frame(log);
  const double r = config.cube_radius;
  vision::VisionPipeline pipeline(config);
  Elevation elevation = Elevation::kNeutral;  // from the field commands, as the node has it
  VisionComparison out;
  lcm_log::EventLogReader reader(log);
  while (const std::optional<lcm_log::LogEvent> e = reader.next()) {
    if (e->channel == "MMC_FIELD_CMD") {
      const auto m = lcm_log::convert_event<field_cmd_t>(
          *e, [](const field_cmd_t& c) { return lcm_bridge::elevation_from_lcm(c.elevation); });
      if (m) elevation = *m;
      continue;
    }
    if (e->channel != channel) continue;
    const auto frame = lcm_log::decode_event<camera_frame_t>(*e);
    if (!frame) continue;
    vision::FrameReport report;
    try {
      report = pipeline.process(lcm_bridge::image_from_lcm(*frame), frame->utime);
    } catch (const std::exception& error) {  // as the node: counted, never the end
      if (out.rejected++ == 0) out.first_rejection = error.what();
      continue;
    }
    ++out.frames;
    FrameComparison c;
    c.frame_seq = frame->seq;
    c.utime = frame->utime;
    c.rerun_tags = static_cast<int>(report.detections.size());
    const workspace_state_t rerun = lcm_bridge::to_lcm(report, elevation, {frame->utime, 0});
    const std::map<int, Vec2> rerun_positions = positions_of(rerun);
    c.rerun_cubes = static_cast<int>(rerun_positions.size());
    const auto seen = published.find(frame->utime);
    c.recorded = seen != published.end() && seen->second.tags && seen->second.state;
    if (!c.recorded) {
      ++out.unrecorded;
      continue;
    }
    c.recorded_tags = *seen->second.tags;
    const std::map<int, Vec2> recorded_positions = positions_of(*seen->second.state);
    c.recorded_cubes = static_cast<int>(recorded_positions.size());
    c.same_structures = lcm_bridge::shapes_from_lcm(*seen->second.state) == lcm_bridge::shapes_from_lcm(rerun);
    for (const auto& [id, position] : recorded_positions) {
      if (const auto other = rerun_positions.find(id); other != rerun_positions.end()) {
        c.max_pose_difference = std::max(c.max_pose_difference, (position - other->second).norm() / r);
      }
    }
    out.recorded_tags += c.recorded_tags;
    out.rerun_tags += c.rerun_tags;
    out.tags_differ += c.recorded_tags != c.rerun_tags ? 1 : 0;
    out.cubes_differ += c.recorded_cubes != c.rerun_cubes ? 1 : 0;
    out.structures_differ += c.same_structures ? 0 : 1;
    out.differing += c.same() ? 0 : 1;
    out.max_pose_difference = std::max(out.max_pose_difference, c.max_pose_difference);
    if (on_frame) on_frame(c);
  }
  return out;
}

}  // namespace mmc::rerun
