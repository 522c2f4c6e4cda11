#include "tools/lab/sim_node/camera_feed.hpp"

#include "core/error.hpp"
#include "tools/lab/lcm_bridge/vision_convert.hpp"

namespace mmc::sim_node {

CameraFeed::CameraFeed(TableCamera camera, const std::string& lcm_url, std::string channel, int jpeg_quality)
    : camera_(std::move(camera)), lcm_(lcm_url), channel_(std::move(channel)), jpeg_quality_(jpeg_quality) {
  if (!lcm_.good()) throw UserError("sim-node: cannot open LCM at \"" + lcm_url + "\"");
  thread_ = std::thread([this] { run(); });
}

CameraFeed::~CameraFeed() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void CameraFeed::submit(Configuration config, std::int64_t utime, std::vector<bool> hidden) {
  {
    const std::lock_guard lock(mutex_);
    if (pending_) ++skipped_;
    pending_ = Pending{std::move(config), utime, std::move(hidden)};
  }
  wake_.notify_one();
}

void CameraFeed::run() {
  for (std::int64_t seq = 0;; ++seq) {
    Pending next;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || pending_; });
      if (stopping_) return;
      next = std::move(*pending_);
      pending_.reset();
    }
    const cv::Mat image = camera_.render(next.config, static_cast<std::uint64_t>(seq) + 1, next.hidden);
    const camera_frame_t frame = lcm_bridge::to_lcm_jpeg(image, {next.utime, seq}, "sim", jpeg_quality_);
    lcm_.publish(channel_, &frame);
    ++published_;
  }
}

}  // namespace mmc::sim_node
