// LCM event logs: recording, replaying and summarising, in process over memq:// and as the
// mmc record / mmc replay commands over UDP multicast in a private network namespace
// (tools/app/mmc/record_command.cpp, replay_command.cpp), and mmc log-summary
// (tools/app/mmc/log_summary_command.cpp) on a written log.

#include <unistd.h>

#include <csignal>
#include <chrono>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/sim_truth_t.hpp>
#include <nlohmann/json.hpp>

#include "core/structures.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/lcm_log/event_log.hpp"
#include "tools/lab/lcm_log/log_export.hpp"
#include "tools/lab/lcm_log/log_summary.hpp"
#include "tools/lab/lcm_log/recorder.hpp"
#include "tools/lab/lcm_log/replayer.hpp"

namespace mmc {
namespace {

heartbeat_t beat(std::int64_t seq, const std::string& node) {
  heartbeat_t h{};
  h.utime = seq;
  h.seq = seq;
  h.node = node;
  h.status = heartbeat_t::STATUS_OK;
  h.message = "beat " + std::to_string(seq);
  return h;
}

std::vector<lcm_log::LogEvent> read_all(const std::filesystem::path& path) {
  lcm_log::EventLogReader log(path);
  std::vector<lcm_log::LogEvent> events;
  while (auto e = log.next()) events.push_back(*e);
  return events;
}

// Channel and bytes, without the receive time.
std::vector<std::pair<std::string, std::vector<std::uint8_t>>> contents(const std::vector<lcm_log::LogEvent>& events,
                                                                       const lcm_log::ChannelFilter& filter = {}) {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> out;
  for (const lcm_log::LogEvent& e : events) {
    if (filter.accepts(e.channel)) out.emplace_back(e.channel, e.data);
  }
  return out;
}

TEST(LcmLog, RecordsTheChosenChannelsInOrderAndReplaysThemInOrder) {
  const testing::TempDir dir;
  const auto path = dir.path() / "a.lcm";
  lcm::LCM bus("memq://");
  {
    lcm_log::LogRecorder recorder(bus, path, lcm_log::ChannelFilter("TEST_.*", "--channels"));
    for (int k = 0; k < 30; ++k) {
      const heartbeat_t h = beat(k, "n");
      bus.publish(k % 3 == 0 ? "TEST_A" : (k % 3 == 1 ? "TEST_B" : "OTHER"), &h);
      bus.handle();
    }
    EXPECT_EQ(recorder.events(), 20);
    EXPECT_EQ(recorder.channels(), 2u);
  }
  const std::vector<lcm_log::LogEvent> events = read_all(path);
  ASSERT_EQ(events.size(), 20u);
  for (std::size_t i = 0; i < events.size(); ++i) {
    heartbeat_t h;
    ASSERT_GE(h.decode(events[i].data.data(), 0, static_cast<int>(events[i].data.size())), 0);
    const int k = static_cast<int>(i / 2 * 3 + i % 2);  // 0, 1, 3, 4, 6, ...
    EXPECT_EQ(h.seq, k);
    EXPECT_EQ(events[i].channel, k % 3 == 0 ? "TEST_A" : "TEST_B");
    if (i > 0) {
      EXPECT_GE(events[i].timestamp, events[i - 1].timestamp);
    }
  }

  // Replayed onto a bus: the same messages in the same order; the filter drops TEST_B.
  lcm_log::EventLogReader log(path);
  lcm::LCM replay_bus("memq://");
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seen;
  lcm_bridge::RawSubscription all(replay_bus, ".*", [&](const std::string& channel, const lcm_recv_buf_t& b) {
    const auto* bytes = static_cast<const std::uint8_t*>(b.data);
    seen.emplace_back(channel, std::vector<std::uint8_t>(bytes, bytes + b.data_size));
  });
  lcm_log::ReplayOptions options;
  options.speed = 1000.0;
  options.channels = lcm_log::ChannelFilter("TEST_A", "--channels");
  std::vector<double> waits;
  const lcm_log::ReplayStats stats = lcm_log::replay_log(log, replay_bus, options, [&](double s) {
    waits.push_back(s);
    return true;
  });
  while (replay_bus.handleTimeout(0) > 0) {
  }
  EXPECT_EQ(stats.published, 10);
  EXPECT_EQ(stats.skipped, 10);
  EXPECT_EQ(seen, contents(events, lcm_log::ChannelFilter("TEST_A", "x")));
  for (double w : waits) EXPECT_GE(w, 0.0);
  EXPECT_THROW(lcm_log::ChannelFilter("TEST_(", "--channels"), UserError);
}

// A log whose second event is stamped a day later made mmc replay sleep for a day: no wait is
// longer than max_gap_s, and each cut one is counted. The wait function only records (no sleep).
TEST(LcmLog, ReplayCutsForwardJumpsOfTheLogsClockAndCountsThem) {
  const testing::TempDir dir;
  const auto path = dir.path() / "jump.lcm";
  constexpr std::int64_t kDay = 86'400'000'000;  // µs
  {
    lcm_log::EventLogWriter log(path);
    const heartbeat_t h = beat(0, "n");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(h.getEncodedSize()));
    h.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    // A day later, 0.1 s after that, back before the start, then the end of int64.
    for (const std::int64_t utime : {std::int64_t{1'000'000}, 1'000'000 + kDay, 1'100'000 + kDay, std::int64_t{0},
                                     std::numeric_limits<std::int64_t>::max()}) {
      log.write(utime, "TEST_A", bytes.data(), bytes.size());
    }
  }
  lcm_log::EventLogReader log(path);
  lcm::LCM bus("memq://");
  std::vector<double> waits;
  const lcm_log::ReplayStats stats = lcm_log::replay_log(log, bus, {}, [&](double s) {
    waits.push_back(s);
    return true;
  });
  EXPECT_EQ(stats.published, 5);
  EXPECT_EQ(stats.capped_gaps, 2);  // the day, and the jump to the end of int64
  ASSERT_EQ(waits.size(), 5u);
  // Due 0, 1, 1.1, 1.1 and 2.1 s after the start; nothing has slept, so no wait is longer.
  for (const double w : waits) EXPECT_LE(w, 2.1 + 1e-9);
  EXPECT_LE(waits[1], 1.0 + 1e-9);
}

TEST(LcmLog, SummaryCountsChannelsAndDecodesPlansAndStates) {
  const testing::TempDir dir;
  const auto path = dir.path() / "run.lcm";
  Configuration c;
  c.workspace = {0.02, 0.02};
  c.cube_radius = 0.001;
  c.cubes = {{CubeType::kRed, {{0.005, 0.005}, 0.0}, std::nullopt}, {CubeType::kBlue, {{0.015, 0.015}, 0.0}, std::nullopt}};
  {
    lcm_log::EventLogWriter log(path);
    for (int k = 0; k < 11; ++k) {
      if (k == 6) c.cubes[1].pose.position = {0.005, 0.007};  // joined north of cube 0
      log.write_message(1000000 + k * 100000, "MMC_STATE", lcm_bridge::to_lcm(c, find_structures(c), {k, k}));
    }
    plan_t plan{};
    plan.seq = 0;
    plan.goal_seq = -1;
    plan.state_seq = 3;
    plan.success = true;
    plan.cost = 12.5;
    plan.motions = {lcm_bridge::to_lcm(Rotate{0.5}), lcm_bridge::to_lcm(PivotWalk{0.3, 2})};
    plan.num_motions = 2;
    log.write_message(1350000, "MMC_PLAN", plan);
    log.write_message(1400000, "MMC_HEARTBEAT", beat(0, "mmcd"));
    sim_truth_t truth{};
    truth.state = lcm_bridge::to_lcm(c, find_structures(c), {11, 11});
    log.write_message(1450000, "MMC_SIM_TRUTH", truth);
    const std::uint8_t junk[3] = {1, 2, 3};
    log.write(1500000, "MMC_PLAN", junk, sizeof junk);
  }
  const lcm_log::LogSummary s = lcm_log::summarize_log(path);
  EXPECT_EQ(s.events, 15);
  EXPECT_NEAR(s.duration_s(), 1.0, 1e-9);
  ASSERT_EQ(s.channels.size(), 4u);
  EXPECT_EQ(s.channels[3].channel, "MMC_STATE");
  EXPECT_EQ(s.channels[3].messages, 11);
  EXPECT_NEAR(s.channels[3].rate_hz(), 10.0, 1e-9);
  // The true table's last structures: the two cubes joined.
  ASSERT_TRUE(s.last_truth.has_value());
  EXPECT_EQ(s.truths, 1);
  EXPECT_EQ(s.last_truth->total(), 1);
  ASSERT_EQ(s.plans.size(), 1u);
  EXPECT_EQ(s.plans[0].motions, 2);
  EXPECT_DOUBLE_EQ(s.plans[0].cost, 12.5);
  EXPECT_NEAR(s.plans[0].at_s, 0.35, 1e-9);
  ASSERT_EQ(s.state_changes.size(), 2u);
  EXPECT_EQ(s.state_changes[1].seq, 6);
  EXPECT_EQ(s.state_changes[1].shapes.total(), 1);
  EXPECT_EQ(s.nodes.at("mmcd").message, "beat 0");
  EXPECT_EQ(s.undecodable, 1);
  std::ostringstream text;
  lcm_log::print_summary(text, s);
  EXPECT_NE(text.str().find("MMC_STATE                      11    10.0 Hz"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("success, cost 12.5 rad, 2 motions"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("true table (MMC_SIM_TRUTH): 1 states, the last: 1x["), std::string::npos) << text.str();
}

// Exit codes of the namespaced body.
enum RoundTrip { kOk = 0, kNoLcm = 10, kRecorderSilent = 11, kBadExit = 12, kFirstLog = 13, kSecondLog = 14 };

// Waits until a recorder's heartbeat shows it is listening.
bool wait_for_node(lcm::LCM& lcm, lcm_bridge::Inbox<heartbeat_t>& beats, const std::string& node, int pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    lcm.handleTimeout(20);
    for (const heartbeat_t& h : beats.messages()) {
      if (h.node == node && h.pid == pid) return true;
    }
  }
  return false;
}

// A log of `count` heartbeats, as bytes.
std::vector<std::uint8_t> heartbeat_log(const std::filesystem::path& scratch, int count, int first_seq) {
  {
    lcm_log::EventLogWriter log(scratch);
    for (int k = 0; k < count; ++k) {
      const heartbeat_t h = beat(first_seq + k, "vision");
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(h.getEncodedSize()));
      h.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      log.write(1000 + k, "MMC_HEARTBEAT", bytes.data(), bytes.size());
    }
  }
  std::ifstream in(scratch, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

TEST(LcmLog, TheReaderSkipsDamagedEventsToTheNextSyncWordAndCountsWhatItSkipped) {
  const testing::TempDir dir;
  const std::vector<std::uint8_t> good = heartbeat_log(dir.path() / "a.lcm", 100, 0);
  const std::vector<std::uint8_t> more = heartbeat_log(dir.path() / "b.lcm", 100, 100);
  // 100 events; one whose channel length is −1; one claiming 0x7fffffff bytes of data; 100 more;
  // then a tail cut off mid-event.
  std::vector<std::uint8_t> damaged = good;
  for (const std::uint32_t channel_length : {0xffffffffu, 13u}) {
    std::vector<std::uint8_t> event(more.begin(), more.begin() + 28 + 13 + 10);
    for (int k = 0; k < 4; ++k) event[20 + k] = static_cast<std::uint8_t>(channel_length >> (24 - 8 * k));
    if (channel_length == 13u) event[24] = 0x7f, event[25] = event[26] = event[27] = 0xff;
    damaged.insert(damaged.end(), event.begin(), event.end());
  }
  damaged.insert(damaged.end(), more.begin(), more.end());
  damaged.insert(damaged.end(), more.begin(), more.begin() + 40);
  const auto path = dir.path() / "damaged.lcm";
  write_bytes(path, damaged);

  lcm_log::EventLogReader log(path);
  std::vector<std::int64_t> seqs;
  while (const auto e = log.next()) {
    heartbeat_t h;
    ASSERT_EQ(h.decode(e->data.data(), 0, static_cast<int>(e->data.size())), static_cast<int>(e->data.size()));
    seqs.push_back(h.seq);
  }
  ASSERT_EQ(seqs.size(), 200u);
  for (std::size_t k = 0; k < seqs.size(); ++k) EXPECT_EQ(seqs[k], static_cast<std::int64_t>(k));
  EXPECT_EQ(log.skipped_bytes(), 2u * 51u + 40u);
  EXPECT_EQ(log.skipped_places(), 2u);  // the two damaged events are one stretch, the tail another

  const testing::ProcessResult summary = testing::run_process({MMC_BINARY, "log-summary", path.string()});
  EXPECT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_NE(summary.out.find("200 messages"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("142 bytes in 2 places were not events"), std::string::npos) << summary.out;
}

TEST(LcmLog, AFileThatIsNotALogIsAnError) {
  const testing::TempDir dir;
  write_bytes(dir.path() / "empty.lcm", {});
  std::vector<std::uint8_t> garbage(5000);
  for (std::size_t k = 0; k < garbage.size(); ++k) garbage[k] = static_cast<std::uint8_t>(k * 7919 % 251);
  write_bytes(dir.path() / "garbage.lcm", garbage);
  std::filesystem::create_directory(dir.path() / "logs");
  for (const char* name : {"empty.lcm", "garbage.lcm", "logs"}) {
    const std::string file = (dir.path() / name).string();
    const testing::ProcessResult r = testing::run_process({MMC_BINARY, "log-summary", file});
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_TRUE(r.err.find("not an LCM log") != std::string::npos || r.err.find("is a directory") != std::string::npos)
        << r.err;
  }
}

TEST(LcmLog, LogSummaryCommandPrintsTheSummaryAndRejectsBadInput) {
  const testing::TempDir dir;
  const auto path = dir.path() / "beats.lcm";
  {
    lcm_log::EventLogWriter log(path);
    for (int k = 0; k < 5; ++k) {
      const heartbeat_t h = beat(k, "vision");
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(h.getEncodedSize()));
      h.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      log.write(2000000 + k * 500000, "MMC_HEARTBEAT", bytes.data(), bytes.size());
    }
  }
  const testing::ProcessResult ok = testing::run_process({MMC_BINARY, "log-summary", path.string()});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("5 messages over 2.0 s"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("MMC_HEARTBEAT                   5     2.0 Hz"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("vision"), std::string::npos) << ok.out;

  const testing::ProcessResult few = testing::run_process({MMC_BINARY, "log-summary", path.string(), "--changes", "1"});
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_NE(few.err.find("--changes must be at least 2"), std::string::npos) << few.err;
  const std::string missing = (dir.path() / "none.lcm").string();
  const testing::ProcessResult none = testing::run_process({MMC_BINARY, "log-summary", missing});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find(missing), std::string::npos) << none.err;

  const testing::ProcessResult json = testing::run_process({MMC_BINARY, "log-summary", path.string(), "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json summary = nlohmann::json::parse(json.out);
  EXPECT_EQ(summary.at("events"), 5);
  EXPECT_EQ(summary.at("duration_s"), 2.0);
  EXPECT_EQ(summary.at("channels").at(0).at("channel"), "MMC_HEARTBEAT");
  EXPECT_EQ(summary.at("nodes").at("vision").at("beats"), 5);
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A log exports as one table per channel: units in the column names, a row per cube, a row for a
// state with no cube (nothing dropped), types found by fingerprint on any channel, unknown
// messages counted; CSV and JSON Lines hold the same values.
TEST(LogExport, EveryChannelBecomesATableWithUnitsAndARowPerCube) {
  const testing::TempDir dir;
  const auto path = dir.path() / "run.lcm";
  Configuration c;
  c.workspace = {0.02, 0.01};
  c.cube_radius = 0.001;
  c.cubes = {{CubeType::kRed, {{0.005, 0.004}, 0.5}, std::nullopt}, {CubeType::kBlue, {{0.015, 0.006}, -1.0}, std::nullopt}};
  {
    lcm_log::EventLogWriter log(path);
    log.write_message(1000, "MMC_STATE", lcm_bridge::to_lcm(c, find_structures(c), {10, 1}));
    Configuration empty = c;
    empty.cubes.clear();
    log.write_message(2000, "MMC_STATE", lcm_bridge::to_lcm(empty, {}, {20, 2}));
    log.write_message(3000, "ELSEWHERE", beat(3, "a, \"quoted\" node"));
    const std::uint8_t junk[12] = {1, 2, 3};
    log.write(4000, "SOMEONE_ELSE", junk, sizeof junk);
  }
  const auto csv = dir.path() / "csv";
  const testing::ProcessResult r = testing::run_process({MMC_BINARY, "log-export", path.string(), "--out", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 messages exported"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SOMEONE_ELSE"), std::string::npos) << r.out;
  const std::vector<std::string> state = lines_of(csv / "MMC_STATE.csv");
  ASSERT_EQ(state.size(), 4u) << "a header, two cubes, one empty state";
  EXPECT_EQ(state[0].rfind("log_utime_us,utime_us,seq,width_m,height_m,cube_radius_m,field_azimuth_rad,elevation,"
                           "structures,cube_id,cube_type,x_m,y_m,theta_rad,",
                           0),
            0u)
      << state[0];
  EXPECT_EQ(state[1].rfind("1000,10,1,0.02,0.01,0.001,", 0), 0u) << state[1];
  EXPECT_NE(state[2].find(",1,1,0.015,0.006,-1,"), std::string::npos) << state[2];
  EXPECT_EQ(state[3].rfind("2000,20,2,", 0), 0u) << state[3];
  EXPECT_NE(state[3].find(",0,,,,,"), std::string::npos) << "no cube: empty cube columns: " << state[3];
  const std::vector<std::string> beats = lines_of(csv / "ELSEWHERE.csv");
  ASSERT_EQ(beats.size(), 2u);
  EXPECT_EQ(beats[0], "log_utime_us,utime_us,seq,node,pid,status,message");
  EXPECT_NE(beats[1].find(",\"a, \"\"quoted\"\" node\","), std::string::npos) << beats[1];

  const auto jsonl = dir.path() / "jsonl";
  ASSERT_EQ(testing::run_process({MMC_BINARY, "log-export", path.string(), "--out", jsonl.string(), "--format", "jsonl",
                                  "--channels", "MMC_.*"})
                .exit_code,
            0);
  EXPECT_FALSE(std::filesystem::exists(jsonl / "ELSEWHERE.jsonl")) << "--channels";
  const std::vector<std::string> rows = lines_of(jsonl / "MMC_STATE.jsonl");
  ASSERT_EQ(rows.size(), 3u);
  const nlohmann::json second = nlohmann::json::parse(rows[1]);
  EXPECT_EQ(second.at("cube_id"), 1);
  EXPECT_EQ(second.at("x_m"), 0.015);
  EXPECT_EQ(second.at("theta_rad"), -1.0);
  EXPECT_TRUE(nlohmann::json::parse(rows[2]).at("x_m").is_null());

  const testing::ProcessResult bad =
      testing::run_process({MMC_BINARY, "log-export", path.string(), "--out", jsonl.string(), "--format", "xml"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--format must be csv or jsonl"), std::string::npos) << bad.err;
}

TEST(LcmLog, RecordThenReplayThroughTheCommandsPreservesMessagesAndOrder) {
  const testing::TempDir dir;
  const std::string first = (dir.path() / "first.lcm").string();
  const std::string second = (dir.path() / "second.lcm").string();
  const std::string url = testing::kTestLcmUrl;
  const auto run = testing::run_in_private_network([&] {
    lcm::LCM lcm(url);
    if (!lcm.good()) return static_cast<int>(kNoLcm);
    lcm_bridge::Inbox<heartbeat_t> beats(lcm, "MMC_HEARTBEAT");
    {
      testing::ChildProcess recorder({MMC_BINARY, "record", "--out", first, "--channels", "TEST_.*", "--lcm-url", url});
      if (!wait_for_node(lcm, beats, "record", recorder.pid())) return static_cast<int>(kRecorderSilent);
      for (int k = 0; k < 60; ++k) {
        const heartbeat_t h = beat(k, "test");
        lcm.publish(k % 2 == 0 ? "TEST_A" : "TEST_B", &h);
        lcm.publish("NOT_RECORDED", &h);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (recorder.stop(SIGTERM, 10.0) != 0) return static_cast<int>(kBadExit);
    }
    const auto recorded = contents(read_all(first));
    if (recorded.size() != 60 || recorded.front().first != "TEST_A" || recorded.back().first != "TEST_B") {
      return static_cast<int>(kFirstLog);
    }
    testing::ChildProcess recorder({MMC_BINARY, "record", "--out", second, "--lcm-url", url});
    if (!wait_for_node(lcm, beats, "record", recorder.pid())) return static_cast<int>(kRecorderSilent);
    const testing::ProcessResult replay =
        testing::run_process({MMC_BINARY, "replay", first, "--speed", "4", "--lcm-url", url});
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (replay.exit_code != 0 || recorder.stop(SIGTERM, 10.0) != 0) return static_cast<int>(kBadExit);
    const auto replayed = contents(read_all(second), lcm_log::ChannelFilter("TEST_.*", "test"));
    return replayed == recorded ? static_cast<int>(kOk) : static_cast<int>(kSecondLog);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kOk) << "10 no LCM, 11 recorder silent, 12 bad exit, 13 first log wrong, 14 replay differs";
}

}  // namespace
}  // namespace mmc

namespace mmc {
namespace {

// The library under mmc log-export (tools/lab/lcm_log/log_export.hpp, the command
// tools/app/mmc/log_export_command.cpp): what it wrote and what it could not, counted.
TEST(LogExport, TheSummaryCountsRowsPerFileAndWhatWasNotExported) {
  const testing::TempDir dir;
  const auto path = dir.path() / "run.lcm";
  {
    lcm_log::EventLogWriter log(path);
    for (int k = 0; k < 3; ++k) log.write_message(1000 + k, "MMC_HEARTBEAT", beat(k, "vision"));
    const std::uint8_t junk[3] = {9, 9, 9};
    log.write(2000, "OTHER", junk, sizeof junk);
    log.write_message(3000, "TWICE", beat(7, "x"));
    field_cmd_t field{};
    log.write_message(3001, "TWICE", field);
  }
  lcm_log::ExportOptions options;
  options.out_dir = dir.path() / "out";
  const lcm_log::ExportSummary summary = lcm_log::export_log(path, options);
  EXPECT_EQ(summary.messages, 5);
  EXPECT_EQ(summary.rows.at("MMC_HEARTBEAT.csv"), 3);
  EXPECT_EQ(summary.rows.at("TWICE.csv"), 1);
  EXPECT_EQ(summary.rows.at("TWICE.field_cmd_t.csv"), 1) << "a second type on a channel gets its own file";
  EXPECT_EQ(summary.unknown.at("OTHER"), 1);
  EXPECT_EQ(summary.undecodable, 0);
  EXPECT_TRUE(std::filesystem::exists(options.out_dir / "TWICE.field_cmd_t.csv"));
  EXPECT_THROW(lcm_log::export_log(dir.path() / "none.lcm", options), UserError);
}

// The timeline of a run: every panel titled, a panel without messages says so, a plan is a
// marker with its cost, the true cubes are drawn; only .svg is written.
TEST(LogPlot, ARunsTimelineHasItsPanelsMarkersAndCubes) {
  const testing::TempDir dir;
  const auto path = dir.path() / "run.lcm";
  {
    lcm_log::EventLogWriter log(path);
    for (int k = 0; k < 3; ++k) {
      field_cmd_t field{};
      field.azimuth = 0.3 * k;
      log.write_message(1'000'000 + 100'000 * k, "MMC_FIELD_CMD", field);
    }
    plan_t plan{};
    plan.success = true;
    plan.cost = 12.5;
    plan.num_motions = 2;
    plan.motions.resize(2);
    log.write_message(1'150'000, "MMC_PLAN", plan);
    sim_truth_t truth{};
    truth.state.num_cubes = 1;
    truth.state.cubes.resize(1);
    truth.state.cubes[0].x = 0.004;
    log.write_message(1'200'000, "MMC_SIM_TRUTH", truth);
  }
  const auto svg = dir.path() / "run.svg";
  const testing::ProcessResult r = testing::run_process({MMC_BINARY, "log-plot", path.string(), "--out", svg.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(svg);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(text.rfind("<svg ", 0), 0u);
  for (const char* expected : {"field azimuth", "coil currents", "coil temperatures", "cube x: tracked", "no data in this log",
                               "plan 0: 2 motions, cost 12.5 rad", "cube 0 true", "</svg>"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected;
  }
  // A PNG is the same figure drawn by rsvg-convert (librsvg2-bin, installed by the bootstrap script).
  const auto png_path = dir.path() / "run.png";
  const testing::ProcessResult png = testing::run_process({MMC_BINARY, "log-plot", path.string(), "--out", png_path.string()});
  ASSERT_EQ(png.exit_code, 0) << png.err;
  std::ifstream png_in(png_path, std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(png_in), {});
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const auto byte = [&](std::size_t k) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[k])); };
  EXPECT_EQ((byte(16) << 24) | (byte(17) << 16) | (byte(18) << 8) | byte(19), 1200u);  // the SVG's width
  const testing::ProcessResult pdf =
      testing::run_process({MMC_BINARY, "log-plot", path.string(), "--out", (dir.path() / "run.pdf").string()});
  EXPECT_EQ(pdf.exit_code, 2);
  EXPECT_NE(pdf.err.find("must end in .svg or .png"), std::string::npos) << pdf.err;
}

}  // namespace
}  // namespace mmc
