#pragma once
// Camera frames of the simulated table, rendered on a thread of their own and published as
// JPEG camera_frame_t messages, so the simulation never waits for a frame.
//
// The caller hands over the table's state at the camera's frame rate; when the renderer is
// still busy with the previous frame, the newer state replaces the one waiting (a slow machine
// gets fewer frames, never late ones). A frame's utime is the lab time of the state it shows,
// so its tracker sees the cubes move at their simulated speeds whatever the time scale.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "core/configuration.hpp"
#include "tools/lab/sim_node/table_camera.hpp"

namespace mmc::sim_node {

class CameraFeed {
 public:
  /// Publishes on `channel` through its own LCM instance at `lcm_url`. Throws UserError when
  /// LCM cannot be opened.
  CameraFeed(TableCamera camera, const std::string& lcm_url, std::string channel, int jpeg_quality);
  /// Finishes the frame being rendered and stops the thread.
  ~CameraFeed();
  CameraFeed(const CameraFeed&) = delete;
  CameraFeed& operator=(const CameraFeed&) = delete;

  /// The table at lab time `utime` (µs), for the next frame; cubes marked in `hidden` show no tag.
  void submit(Configuration config, std::int64_t utime, std::vector<bool> hidden = {});

  std::int64_t frames_published() const { return published_; }
  /// States replaced before they were rendered.
  std::int64_t states_skipped() const { return skipped_; }

 private:
  struct Pending {
    Configuration config;
    std::int64_t utime = 0;
    std::vector<bool> hidden;
  };
  void run();

  TableCamera camera_;
  lcm::LCM lcm_;  // used on the render thread only
  std::string channel_;
  int jpeg_quality_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Pending> pending_;
  bool stopping_ = false;
  std::atomic<std::int64_t> published_ = 0;
  std::atomic<std::int64_t> skipped_ = 0;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace mmc::sim_node
