#include "tools/lab/sim_node/sim_node.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/lab_clock_t.hpp>
#include <mmc/separation_request_t.hpp>
#include <mmc/sim_truth_t.hpp>

#include "core/error.hpp"
#include "sim/render/picture.hpp"
#include "sim/render/video.hpp"
#include "tools/lab/config/lab_clock.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/node/node_bus.hpp"
#include "tools/lab/node/node_loop.hpp"
#include "tools/lab/sim_node/camera_errors.hpp"
#include "tools/lab/sim_node/camera_feed.hpp"
#include "tools/lab/sim_node/field_playout.hpp"
#include "tools/lab/sim_node/simulated_table.hpp"
#include "tools/lab/sim_node/table_field.hpp"

namespace mmc::sim_node {
namespace {

// How far (wall seconds) the simulator may fall behind the lab clock before the clock slips.
constexpr double kMaxLagWall = 0.1;

std::optional<coil::FieldCommandSettings> command_settings(const lab::LabConfig& lab) {
  if (!lab.coils) return std::nullopt;
  return lab.coils->controller.command;
}

const lab::SimTable& sim_table(const lab::LabConfig& lab) {
  if (!lab.sim) throw UserError(lab.file.string() + ": the table is real (\"kind\": \"real\"): there is nothing to simulate");
  return *lab.sim;
}

TableCamera table_camera(const lab::LabConfig& lab) {
  return TableCamera(sim_table(lab).camera, lab.vision.pipeline.tags, lab.vision.pipeline.calibration.references);
}

// Turns what the lab sends into the table's field — through the coils' true field, which
// differs from the coil driver's model as the lab file says —, at the lab time each command is
// for (tools/lab/sim_node/field_playout.hpp), and counts what it ignored.
class FieldFollower {
 public:
  FieldFollower(const lab::LabConfig& lab, SimulatedTable& table)
      : lab_(lab), table_(table), true_model_(lab.coils ? std::optional(lab::true_field_model(lab)) : std::nullopt) {}

  void on_currents(const coil_cmd_t& m) {
    receive(field_from_currents(*true_model_, lab_.coils->controller.command,
                                coil::Vec3(m.current[0], m.current[1], m.current[2]), lab_.sim->min_field),
            m.field_cmd_lab_time);
  }
  void on_command(const field_cmd_t& m) {
    receive(field_from_command(m, command_settings(lab_), lab_.sim->min_field), m.lab_time);
  }

  /// Applies the commands due by the table's time.
  void play() {
    for (const FieldPlayout::Field& field : playout_.take_due(table_.time())) apply(field);
  }
  std::optional<double> next_due() const { return playout_.next_due(); }
  std::optional<double> hold_until(double wall_now) const { return playout_.hold_until(wall_now); }

  std::int64_t applied() const { return applied_; }
  std::int64_t ignored() const { return ignored_; }

 private:
  void receive(FieldPlayout::Field field, double lab_time) {
    if (const auto now = playout_.receive(field, lab_time, table_.time(), lab::LabClock::wall_seconds())) apply(*now);
  }

  void apply(std::optional<FieldState> field) {
    if (!field) {
      ++ignored_;
      return;
    }
    field->azimuth += lab_.sim->field.azimuth_offset;
    table_.set_field(*field);
    ++applied_;
  }

  const lab::LabConfig& lab_;
  SimulatedTable& table_;
  std::optional<coil::FieldModel> true_model_;
  FieldPlayout playout_;
  std::int64_t applied_ = 0;
  std::int64_t ignored_ = 0;
};

// The emulated operator: carries out MMC_SEPARATE requests `delay` lab seconds after they
// arrive, in order.
class Hand {
 public:
  Hand(double delay, SimulatedTable& table) : delay_(delay), table_(table) {}

  /// Throws std::invalid_argument (a counted rejection) when the request names no cube of the lab.
  void on_request(const separation_request_t& m) {
    const auto n = static_cast<std::int32_t>(table_.snapshot().cubes.size());
    std::vector<int> cubes;
    for (const std::int32_t c : m.cubes) {
      if (c < 0 || c >= n) throw std::invalid_argument("separation request names cube " + std::to_string(c) + " of " + std::to_string(n));
      cubes.push_back(c);
    }
    if (cubes.empty()) throw std::invalid_argument("separation request names no cube");
    pending_.push_back({table_.time() + delay_, std::move(cubes), m.whole != 0});
  }
  /// Does what is due by the table's time.
  void act() {
    while (!pending_.empty() && pending_.front().due <= table_.time()) {
      table_.pull_apart(pending_.front().cubes, pending_.front().whole);
      pending_.erase(pending_.begin());
    }
  }

 private:
  struct Request {
    double due;
    std::vector<int> cubes;
    bool whole;
  };
  double delay_;
  SimulatedTable& table_;
  std::vector<Request> pending_;
};

}  // namespace

int run_sim_node(const lab::LabConfig& lab, const SimNodeOptions& options, std::ostream& log) {
  const lab::SimTable& config = sim_table(lab);
  const Configuration start = lab::initial_configuration(lab, options.seed);
  node::NodeBus bus("sim-node", lab.lcm_url);
  lcm::LCM& lcm = bus.lcm();
  node::NodeLoop loop(lcm, bus.stop(), "sim");
  SimulatedTable table(start, lab::table_physics(lab), {config.separate_first_join}, log);
  CameraErrors camera_errors(config.camera.errors);
  if (camera_errors.has_latency()) camera_errors.record(0.0, start);
  const std::string& camera_channel = std::get<vision::LcmFrameSpec>(lab.vision.source).channel;
  CameraFeed camera(table_camera(lab), lab.lcm_url, camera_channel, config.camera.jpeg_quality);
  std::optional<sim::ConfigurationVideo> video;
  sim::PictureText video_text;
  video_text.title = "simulated table";
  if (options.video) {
    sim::VideoOptions o;
    o.speedup = options.video_speedup;
    video.emplace(*options.video, start.workspace, o);
    video->record(0.0, start, video_text);
  }

  FieldFollower follower(lab, table);
  std::optional<lcm_bridge::Subscription<coil_cmd_t>> currents;
  std::optional<lcm_bridge::Subscription<field_cmd_t>> commands;
  lcm_bridge::Rejections rejections(log, "sim-node");
  std::optional<lcm_bridge::MessageVerifier> verifier;
  if (options.auth_key) verifier.emplace(*options.auth_key);
  if (config.input == lab::SimInput::kCoilCommands) {
    currents.emplace(lcm, "MMC_COIL_CMD", [&](const coil_cmd_t& m) { follower.on_currents(m); }, &rejections);
  } else {
    commands.emplace(
        lcm, "MMC_FIELD_CMD",
        lcm_bridge::authenticated<field_cmd_t>(verifier, [&](const field_cmd_t& m) { follower.on_command(m); }),
        &rejections);
  }

  std::optional<Hand> hand;
  std::optional<lcm_bridge::Subscription<separation_request_t>> separation_requests;
  std::optional<lcm_bridge::MessageVerifier> hand_verifier;  // its own replay window
  if (config.hand_delay) {
    if (options.auth_key) hand_verifier.emplace(*options.auth_key);
    hand.emplace(*config.hand_delay, table);
    separation_requests.emplace(
        lcm, "MMC_SEPARATE",
        lcm_bridge::authenticated<separation_request_t>(hand_verifier, [&](const separation_request_t& m) { hand->on_request(m); }),
        &rejections);
  }

  const std::int64_t start_utime = node::now_utime();
  const auto utime_at = [&](double lab_time) { return start_utime + std::llround(lab_time * 1e6); };
  lab::LabClock clock(lab.time_scale);
  bool slipped = false;
  const auto on_step = [&] {
    if (camera_errors.has_latency()) camera_errors.record(table.time(), table.snapshot());
    if (video) video->record(table.time(), table.snapshot(), video_text);
  };
  node::Sequence clock_seq;
  loop.every(table.time_step() / lab.time_scale, [&] {
    const double behind = clock.now() - table.time();
    if (behind > kMaxLagWall * lab.time_scale) {
      clock.reset_to(table.time() + kMaxLagWall * lab.time_scale);
      if (!slipped) log << "sim-node: the simulator cannot keep up with time_scale " << lab.time_scale
                        << ", or the lab's commands come late: the lab clock slips, and the lab follows it" << std::endl;
      slipped = true;
    }
    double target = clock.now();
    if (const std::optional<double> hold = follower.hold_until(lab::LabClock::wall_seconds())) target = std::min(target, *hold);
    do {
      follower.play();
      table.advance_to(std::min(target, follower.next_due().value_or(target)), on_step);
    } while (table.time() < target);
    follower.play();
    if (hand) hand->act();
    lab_clock_t tick;
    tick.utime = node::now_utime();
    tick.seq = clock_seq.next();
    tick.lab_time = table.time();
    tick.time_scale = lab.time_scale;
    lcm.publish("MMC_LAB_CLOCK", &tick);
  });
  node::Sequence truth_seq;
  loop.every(1.0 / config.truth_rate, [&] {
    const Configuration now = table.snapshot();
    sim_truth_t truth;
    truth.utime = node::now_utime();
    truth.seq = truth_seq.next();
    truth.sim_time = table.time();
    truth.state = lcm_bridge::to_lcm(now, table.structures(), {truth.utime, truth.seq});
    lcm.publish("MMC_SIM_TRUTH", &truth);
  });
  loop.every(1.0 / config.camera.fps, [&] {
    SeenTable seen = camera_errors.frame(table.time(), table.snapshot());
    camera.submit(std::move(seen.config), utime_at(seen.time), std::move(seen.hidden));
  });
  loop.every(1.0, [&] {
    loop.set_status(slipped ? heartbeat_t::STATUS_WARN : heartbeat_t::STATUS_OK,
                    fmt::format("t = {:.1f} s lab time, x{:.1f}", table.time(), lab.time_scale));
  });

  loop.run();
  if (video) {
    video->hold(1.0);
    video->finish();
  }
  log << fmt::format("sim-node: {:.1f} s simulated ({} steps), {} field updates applied, {} ignored (too weak), "
                     "{} camera frames ({} states skipped), {} pulled apart by hand, {}\n",
                     table.time(), table.steps(), follower.applied(), follower.ignored(), camera.frames_published(),
                     camera.states_skipped(), table.hand_separations(), shapes_of(table.structures()).to_string())
      << std::flush;
  return 0;
}

void write_reference_frame(const lab::LabConfig& lab, std::optional<std::uint64_t> seed,
                           const std::filesystem::path& png) {
  sim::write_png(png, table_camera(lab).render(lab::initial_configuration(lab, seed), 1));
}

}  // namespace mmc::sim_node
