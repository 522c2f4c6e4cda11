// mmcd end to end in a private network namespace: a sim lab assembles a target from a seeded
// start, replans when the world departs from the plan, and stops cleanly on SIGTERM with the
// coils at zero — each checked from the lab's own messages, not from the daemon's claims.

#include <dirent.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/sim_truth_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "core/version.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/analysis/calibration/calibration_routine.hpp"
#include "tools/analysis/calibration/log_fit_problem.hpp"
#include "tools/analysis/calibration/sim_fit.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/message_auth.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc {
namespace {

const std::string kDomino = std::string(MMC_SOURCE_DIR) + "/tools/examples/targets/domino.json";

// mmcd's time limit for a goal (wall s) and how long the test follows it: far beyond the 15-40 s
// a normal build needs, so that load only slows a run down and never fails it.
constexpr const char* kGoalTimeLimit = "240";
constexpr double kFollowSeconds = 270.0;

// What the test saw of a run of mmcd.
struct LabRun {
  lcm::LCM lcm{testing::kTestLcmUrl};
  lcm_bridge::Inbox<workspace_state_t> states{lcm, "MMC_STATE"};
  lcm_bridge::Inbox<sim_truth_t> truth{lcm, "MMC_SIM_TRUTH"};
  lcm_bridge::Inbox<plan_t> plans{lcm, "MMC_PLAN"};
  lcm_bridge::Inbox<coil_status_t> coils{lcm, "MMC_COIL_STATUS"};

  /// Handles messages until the daemon exits (or `until` returns true); returns its exit code.
  template <class Until>
  std::optional<int> follow(testing::ChildProcess& mmcd, double seconds, Until&& until) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      lcm.handleTimeout(20);
      if (const std::optional<int> code = mmcd.poll()) return code;
      if (until()) return std::nullopt;
    }
    return std::nullopt;
  }
};

bool holds(const workspace_state_t& state, const Polyomino& target) {
  return lcm_bridge::shapes_from_lcm(state).contains(target);
}

// Whether the last truth the test saw holds the domino: how a run is judged.
bool truth_holds_domino(const LabRun& seen) {
  return !seen.truth.empty() && holds(seen.truth.messages().back().state, read_target_file(kDomino).shape);
}

void print_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::fprintf(stderr, "---- %s\n%s----\n", path.c_str(), std::string(std::istreambuf_iterator<char>(in), {}).c_str());
}

std::vector<std::string> daemon_argv(const std::filesystem::path& lab, const std::string& extra = "",
                                     const std::vector<std::string>& more = {}) {
  std::vector<std::string> argv = {MMC_MMCD, "--config", lab.string(), "--goal", kDomino, "--timeout", kGoalTimeLimit};
  if (!extra.empty()) argv.push_back(extra);
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

process::SpawnOptions logged_to(const std::filesystem::path& log) {
  process::SpawnOptions options;
  options.log_file = log;
  return options;
}

enum Assembly { kOk = 0, kNoLcm = 10, kBadExit = 11, kNoPlan = 12, kTruthWithout = 13, kStateWithout = 14, kNoReplan = 15 };
constexpr const char* kAssemblyCodes = "10 no LCM, 11 bad exit, 12 no plan, 13 truth without the target, "
                                       "14 state without the target, 15 no replan";

// Runs the domino goal to its end and checks the run; `replans` is the least number of plans
// beyond the first.
int assemble(const std::filesystem::path& lab_file, const std::filesystem::path& log, std::size_t replans) {
  LabRun run;
  if (!run.lcm.good()) return kNoLcm;
  const Polyomino target = read_target_file(kDomino).shape;
  testing::ChildProcess mmcd(daemon_argv(lab_file, "--exit-when-done"), logged_to(log));
  const std::optional<int> code = run.follow(mmcd, kFollowSeconds, [] { return false; });
  if (code != 0) return kBadExit;
  if (run.plans.empty() || !run.plans.messages().front().success) return kNoPlan;
  if (run.truth.empty() || !holds(run.truth.messages().back().state, target)) return kTruthWithout;
  if (run.states.empty() || !holds(run.states.messages().back(), target)) return kStateWithout;
  if (run.plans.size() < 1 + replans) return kNoReplan;
  // Each replan starts from a state after the one before.
  for (std::size_t k = 1; k < run.plans.size(); ++k) {
    if (run.plans.messages()[k].state_seq <= run.plans.messages()[k - 1].state_seq) return kNoReplan;
  }
  return kOk;
}

TEST(Mmcd, AssemblesADominoFromASeededStart) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] { return assemble(lab, log, 0); });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kOk) << kAssemblyCodes;
  if (run.exit_code != kOk) print_file(log);
}

TEST(Mmcd, AJoinPulledApartIsPlannedAgainFromTheTrackedState) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 3}, {"allow_contacts", false}};
  o.disturbance = {{"separate_first_join", 0.008}};  // the first join is pulled apart again
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] { return assemble(lab, log, 0); });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kOk) << kAssemblyCodes;
  std::ifstream in(log);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  // Drift, spent motions or the check from the tracked state: whichever saw the join undone first.
  EXPECT_NE(text.find(": planned again from state"), std::string::npos);
  if (run.exit_code != kOk) print_file(log);
}

enum Hand { kHandOk = 0, kHandNoLcm = 10, kHandBadExit = 11, kNoOffGraphPlan = 12, kNoLaterPlan = 13, kHandTruthWithout = 14 };

// A start the planner cannot begin from — a red-blue pair side by side, which no cut of the
// vertical domino makes, and no field motion parts — is not the end of the goal: mmcd asks for
// the pair to be pulled apart, the table's emulated hand does it, and the goal is planned
// again and assembled, as the true table shows.
TEST(Mmcd, StructuresInNoAssemblyArePulledApartByHandAndTheGoalGoesOn) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.hand = {{"delay", 2.0}};
  o.initial = {{"configuration", "start.json"}};
  Configuration start;
  start.workspace = {o.width, o.height};
  start.cube_radius = 0.001;
  start.cubes = {{CubeType::kRed, {{0.010, 0.010}, 0.0}, std::nullopt},
                 {CubeType::kBlue, {{0.012, 0.010}, 0.0}, std::nullopt}};
  write_json_file(dir.path() / "start.json", to_json(start));
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] {
    LabRun seen;
    if (!seen.lcm.good()) return static_cast<int>(kHandNoLcm);
    testing::ChildProcess mmcd(daemon_argv(lab, "--exit-when-done"), logged_to(log));
    if (seen.follow(mmcd, kFollowSeconds, [] { return false; }) != 0) return static_cast<int>(kHandBadExit);
    const auto& plans = seen.plans.messages();
    if (plans.empty() || plans.front().success || plans.front().failure.find("not a node") == std::string::npos) {
      return static_cast<int>(kNoOffGraphPlan);
    }
    if (!plans.back().success) return static_cast<int>(kNoLaterPlan);
    if (!truth_holds_domino(seen)) return static_cast<int>(kHandTruthWithout);
    return static_cast<int>(kHandOk);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kHandOk) << "10 no LCM, 11 bad exit, 12 the first plan did not fail off the graph, "
                                       "13 no later plan succeeded, 14 the true table does not hold the domino";
  std::ifstream in(log);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(text.find("asking for cubes 0 1 to be pulled apart by hand"), std::string::npos);
  EXPECT_NE(text.find("the hand pulled 2 cubes apart"), std::string::npos);
  if (run.exit_code != kHandOk) print_file(log);
}

enum Restart { kKept = 0, kRestartNoLcm = 10, kNoRecorder = 11, kNotRestarted = 12, kRestartBadExit = 13, kLost = 14 };

TEST(Mmcd, ARecorderKilledMidRunIsRestartedAndTheLogKeepsWhatCameBefore) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto log = dir.path() / "mmcd.log";
  const auto record = dir.path() / "run";
  const auto run = testing::run_in_private_network([&] {
    LabRun seen;
    if (!seen.lcm.good()) return static_cast<int>(kRestartNoLcm);
    lcm_bridge::Inbox<heartbeat_t> beats(seen.lcm, "MMC_HEARTBEAT");
    testing::ChildProcess mmcd(daemon_argv(lab, "--exit-when-done", {"--record", record.string()}), logged_to(log));
    const auto recorder_pid = [&]() -> std::optional<int> {
      for (auto it = beats.messages().rbegin(); it != beats.messages().rend(); ++it) {
        if (it->node == "record") return it->pid;
      }
      return std::nullopt;
    };
    // Once the first plan is in the log, the recorder dies without a word.
    const auto plan_recorded = [&] {
      if (seen.plans.empty() || !recorder_pid() || !std::filesystem::exists(record / "lab.lcm")) return false;
      try {
        lcm_log::EventLogReader reader(record / "lab.lcm");
        while (const auto e = reader.next()) {
          if (e->channel == "MMC_PLAN") return true;
        }
      } catch (const UserError&) {  // no event yet
      }
      return false;
    };
    if (seen.follow(mmcd, 120.0, plan_recorded) || !plan_recorded()) return static_cast<int>(kNoRecorder);
    const int first = *recorder_pid();
    const std::int64_t first_plan_seq = seen.plans.messages().front().seq;
    kill(first, SIGKILL);
    if (seen.follow(mmcd, 60.0, [&] { return recorder_pid() && *recorder_pid() != first; })) {
      return static_cast<int>(kRestartBadExit);
    }
    if (recorder_pid() == first) return static_cast<int>(kNotRestarted);
    if (seen.follow(mmcd, kFollowSeconds, [] { return false; }) != 0) return static_cast<int>(kRestartBadExit);
    // The log holds the first plan (recorded before the kill) and what came after the restart.
    bool first_plan = false;
    std::int64_t after_restart = 0;
    lcm_log::EventLogReader reader(record / "lab.lcm");
    while (const auto e = reader.next()) {
      if (e->channel == "MMC_PLAN") {
        plan_t p;
        if (p.decode(e->data.data(), 0, static_cast<int>(e->data.size())) > 0 && p.seq == first_plan_seq) first_plan = true;
      }
      if (e->channel == "MMC_HEARTBEAT") {
        heartbeat_t h;
        if (h.decode(e->data.data(), 0, static_cast<int>(e->data.size())) > 0 && h.node == "record" && h.pid != first) {
          ++after_restart;
        }
      }
    }
    return first_plan && after_restart > 0 ? static_cast<int>(kKept) : static_cast<int>(kLost);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kKept) << "10 no LCM, 11 no plan or recorder, 12 not restarted, 13 bad exit, 14 the log lost what came before";
  if (run.exit_code != kKept) print_file(log);
}

// A plan that runs out of time is made again with each other strategy before the goal fails:
// nine cubes cannot be planned in 0.1 s, so the log shows all three strategies tried, in order.
TEST(Mmcd, APlanOutOfTimeIsMadeAgainWithTheOtherStrategies) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  const Target target = read_target_file(std::string(MMC_SOURCE_DIR) + "/tools/examples/targets/checker_3x3.json");
  o.cubes.clear();
  for (const Cell& c : target.shape.cells()) o.cubes.push_back(c.type);
  o.planner = {{"timeout", 0.1}, {"strategy", "min-dist"}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] {
    testing::ChildProcess mmcd({MMC_MMCD, "--config", lab.string(), "--goal",
                                std::string(MMC_SOURCE_DIR) + "/tools/examples/targets/checker_3x3.json", "--timeout",
                                "150", "--exit-when-done"},
                               logged_to(log));
    return mmcd.stop(0, 180.0);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, 1);  // the goal failed
  std::ifstream in(log);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const std::size_t first = text.find("plan 1: failure: time limit");
  const std::size_t second = text.find("plan 2: planning from state", first == std::string::npos ? 0 : first);
  const std::size_t third = text.find("plan 3: planning from state", second == std::string::npos ? 0 : second);
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos) << text;
  ASSERT_NE(third, std::string::npos) << text;
  EXPECT_NE(text.find("strategy grow-largest", second), std::string::npos);
  EXPECT_NE(text.find("strategy grow-smallest", third), std::string::npos);
  EXPECT_NE(text.find("goal \"3x3 checkerboard\" failed: the planner failed: time limit"), std::string::npos);
  EXPECT_EQ(text.find("plan 4:"), std::string::npos);
}

enum CoilRestart { kCoilOk = 0, kCoilNoLcm = 10, kNoCoilDriver = 11, kCoilNotRestarted = 12, kCoilBadExit = 13, kCoilTruthWithout = 14 };

// The coil driver killed while a plan runs (the coils' own watchdog drops the currents) is
// restarted, and the goal is still assembled, as the true table shows: whatever the table did
// meanwhile is planned again from, or pulled apart by hand.
TEST(Mmcd, ACoilDriverKilledMidPlanIsRestartedAndTheGoalIsStillAssembled) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  o.hand = {{"delay", 2.0}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] {
    LabRun seen;
    if (!seen.lcm.good()) return static_cast<int>(kCoilNoLcm);
    lcm_bridge::Inbox<heartbeat_t> beats(seen.lcm, "MMC_HEARTBEAT");
    testing::ChildProcess mmcd(daemon_argv(lab, "--exit-when-done"), logged_to(log));
    const auto driver_pid = [&]() -> std::optional<int> {
      for (auto it = beats.messages().rbegin(); it != beats.messages().rend(); ++it) {
        if (it->node == "coil-driver") return it->pid;
      }
      return std::nullopt;
    };
    // Once a plan is out and the coils carry its field, the coil driver dies without a word.
    const auto executing = [&] { return !seen.plans.empty() && seen.plans.messages().front().success && driver_pid(); };
    if (seen.follow(mmcd, 120.0, executing) || !executing()) return static_cast<int>(kNoCoilDriver);
    const int first = *driver_pid();
    kill(first, SIGKILL);
    if (seen.follow(mmcd, 60.0, [&] { return driver_pid() && *driver_pid() != first; })) return static_cast<int>(kCoilBadExit);
    if (driver_pid() == first) return static_cast<int>(kCoilNotRestarted);
    if (seen.follow(mmcd, kFollowSeconds, [] { return false; }) != 0) return static_cast<int>(kCoilBadExit);
    if (!truth_holds_domino(seen)) return static_cast<int>(kCoilTruthWithout);
    return static_cast<int>(kCoilOk);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kCoilOk) << "10 no LCM, 11 no plan or coil driver, 12 not restarted, 13 bad exit, "
                                       "14 the true table does not hold the domino";
  if (run.exit_code != kCoilOk) print_file(log);
}

enum GoalRun { kGoalTaken = 0, kGoalNoLcm = 10, kNotReady = 11, kGoalNotSent = 12, kStrangerTaken = 13, kNoPlan2 = 14 };

// With a lab key, `mmc goal` (tools/app/mmc/goal_command.cpp) sets mmcd's goal; the same goal signed
// with another key is refused.
TEST(Mmcd, TakesTheOperatorsSignedGoalAndRefusesAStrangers) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  nlohmann::json doc = read_json_file(lab);
  doc["auth_key"] = "lab.key";
  write_json_file(lab, doc);
  lcm_bridge::AuthKey::generate().write(dir.path() / "lab.key");
  const auto stranger_lab = dir.path() / "stranger_lab.json";
  doc["auth_key"] = "stranger.key";
  write_json_file(stranger_lab, doc);
  lcm_bridge::AuthKey::generate().write(dir.path() / "stranger.key");
  const auto log = dir.path() / "mmcd.log";
  const auto log_text = [&] {
    std::ifstream in(log);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto run = testing::run_in_private_network([&] {
    LabRun seen;
    if (!seen.lcm.good()) return static_cast<int>(kGoalNoLcm);
    lcm_bridge::Inbox<heartbeat_t> beats(seen.lcm, "MMC_HEARTBEAT");
    testing::ChildProcess mmcd({MMC_MMCD, "--config", lab.string(), "--timeout", "150"}, logged_to(log));
    const auto daemon_beats = [&] {
      for (const heartbeat_t& h : beats.messages()) {
        if (h.node == "mmcd") return true;
      }
      return false;
    };
    if (seen.follow(mmcd, 60.0, daemon_beats) || !daemon_beats()) return static_cast<int>(kNotReady);
    const testing::ProcessResult stranger = testing::run_process({MMC_BINARY, "goal", "--lab", stranger_lab.string(), kDomino});
    if (stranger.exit_code != 0) return static_cast<int>(kGoalNotSent);
    const auto refused = [&] { return log_text().find("MMC_GOAL: not authenticated") != std::string::npos; };
    if (seen.follow(mmcd, 30.0, refused) || !refused()) return static_cast<int>(kStrangerTaken);
    if (log_text().find("goal \"vertical domino\"") != std::string::npos) return static_cast<int>(kStrangerTaken);
    const testing::ProcessResult operator_goal = testing::run_process({MMC_BINARY, "goal", "--lab", lab.string(), kDomino});
    if (operator_goal.exit_code != 0) return static_cast<int>(kGoalNotSent);
    if (seen.follow(mmcd, 120.0, [&] { return !seen.plans.empty(); }) || seen.plans.empty()) return static_cast<int>(kNoPlan2);
    mmcd.stop(SIGTERM, 60.0);
    return static_cast<int>(kGoalTaken);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kGoalTaken) << "10 no LCM, 11 mmcd not ready, 12 mmc goal failed, 13 a stranger's goal was taken, 14 no plan for the operator's goal";
  if (run.exit_code != kGoalTaken) print_file(log);
}

enum Fault { kFailedFast = 0, kFaultNoLcm = 10, kFaultNeverMoving = 11, kFaultExit = 12, kFaultNotSaid = 13 };

// A daemon stalled past the coil watchdog finds the coils latched off when it resumes: the goal
// fails at once, saying so, instead of re-planning against a table that cannot move.
TEST(Mmcd, ALatchedCoilFaultEndsTheGoalWithItsReason) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] {
    LabRun seen;
    if (!seen.lcm.good()) return static_cast<int>(kFaultNoLcm);
    testing::ChildProcess mmcd(daemon_argv(lab, "--exit-when-done"), logged_to(log));
    const auto moving = [&] {
      return !seen.plans.empty() && !seen.coils.empty() && seen.coils.messages().back().link_ok &&
             std::hypot(seen.coils.messages().back().current[0], seen.coils.messages().back().current[1]) > 0.5;
    };
    if (seen.follow(mmcd, 120.0, moving) || !moving()) return static_cast<int>(kFaultNeverMoving);
    // Stalled for four times the example coils' 0.5 s watchdog.
    mmcd.signal(SIGSTOP);
    std::this_thread::sleep_for(std::chrono::seconds(2));
    mmcd.signal(SIGCONT);
    if (seen.follow(mmcd, 60.0, [] { return false; }) != 1) return static_cast<int>(kFaultExit);
    std::ifstream in(log);
    const std::string text(std::istreambuf_iterator<char>(in), {});
    return text.find("failed: the coil driver latched a fault (watchdog") != std::string::npos ? static_cast<int>(kFailedFast)
                                                                                              : static_cast<int>(kFaultNotSaid);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kFailedFast) << "10 no LCM, 11 never moving, 12 did not exit 1, 13 the fault was not the reason";
  if (run.exit_code != kFailedFast) print_file(log);
}

TEST(Mmcd, ARecordFolderThatHoldsARunIsRefused) {
  const testing::TempDir dir;
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), {});
  std::filesystem::create_directories(dir.path() / "run");
  std::ofstream(dir.path() / "run" / "lab.lcm") << "an earlier run";
  const testing::ProcessResult r = testing::run_process(daemon_argv(lab, "", {"--record", (dir.path() / "run").string()}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("already holds a recorded run"), std::string::npos) << r.err;
  std::ifstream in(dir.path() / "run" / "lab.lcm");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "an earlier run");
}

// The calibration loop of a lab: mmcd plays the calibration routine on a table with the
// literature's friction (nominal fraction 0.35; the planner's model has 0.02) and records it;
// the fit from that recording — the commands sent and the poses the vision tracked — finds the
// table's friction. The recording's lab times must match the table's for that: the lab runs
// slower than its time scale, and the camera's frames lag the table.
TEST(Mmcd, ARecordedCalibrationRoutineFitsTheTablesFriction) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 2}, {"allow_contacts", false}};
  o.physics = {{"friction", {{"nominal_fraction", 0.35}}}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const auto routine = dir.path() / "routine.json";
  const std::vector<Motion> motions = calibration::calibration_routine(3, 1);
  write_json_file(routine, to_json(motions));
  const auto log = dir.path() / "mmcd.log";
  const auto record = dir.path() / "run";
  const auto run = testing::run_in_private_network([&] {
    LabRun seen;
    testing::ChildProcess mmcd({MMC_MMCD, "--config", lab.string(), "--run-motions", routine.string(), "--exit-when-done",
                                "--timeout", kGoalTimeLimit, "--record", record.string()},
                               logged_to(log));
    return seen.follow(mmcd, kFollowSeconds, [] { return false; }).value_or(100);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  if (run.exit_code != 0) print_file(log);
  ASSERT_EQ(run.exit_code, 0) << "mmcd's exit code (100: still running at the test's limit)";
  EXPECT_TRUE(read_json_file(record / "result.json").at("played").get<bool>());
  // The record says what ran: the version, and the files as they were read.
  EXPECT_EQ(read_json_file(record / "result.json").at("mmc_version"), mmc_version());
  const nlohmann::json provenance = read_json_file(record / "provenance.json");
  EXPECT_EQ(provenance.at("mmc_version"), mmc_version());
  EXPECT_EQ(provenance.at("config").at("lab.json"), std::filesystem::absolute(lab).string());
  // ...and a lab that runs from the record alone (tests/lab/lab_bundle_test.cpp has the rest).
  const lab::LabConfig copied = lab::read_lab_config(record / "config" / "lab.json");
  EXPECT_EQ(copied.vision_file, record / "config" / "vision.json");
  EXPECT_EQ(read_json_file(record / "config" / "table_physics.json").at("friction").at("nominal_fraction"), 0.35);
  const calibration::FitProblem problem = calibration::fit_problem_from_log(record / "lab.lcm");
  // Every command is placed at the lab time it was for: the field changes over as long a time
  // as the routine's does (a lab that ran slower than its time scale would stretch it).
  const auto changing_for = [](const auto& samples) {
    std::optional<double> first, last;
    for (std::size_t k = 1; k < samples.size(); ++k) {
      if (samples[k].field == samples[k - 1].field) continue;
      if (!first) first = samples[k - 1].time;
      last = samples[k].time;
    }
    return last.value_or(0.0) - first.value_or(0.0);
  };
  const FieldTrajectory routine_field = expand(motions, {}, sim::SimParams{}.trajectory_options());
  EXPECT_NEAR(changing_for(problem.commands), changing_for(routine_field.samples()), 0.1);
  calibration::FitOptions options;
  options.parameters = {calibration::FitParameter::kNominalFraction};
  options.max_evaluations = 40;
  options.fit_start = false;  // the pivot step needs no better start (tests/tools/calibration_test.cpp fits one)
  const calibration::FitResult fit = calibration::fit_sim_params(problem, {}, options);
  EXPECT_NEAR(fit.values.at(0).fitted, 0.35, 0.035);
  EXPECT_LT(fit.rms_fitted, 0.5 * fit.rms_start);
  // ...and mmc calibrate-sim's file is the physics the lab then plans with.
  const auto fitted = dir.path() / "fitted.json";
  const testing::ProcessResult cli = testing::run_mmc({"calibrate-sim", (record / "lab.lcm").string(), "--out", fitted.string(),
                                                       "--fit", "friction.nominal_fraction", "--max-evaluations", "40",
                                                       "--start-evaluations", "0"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  nlohmann::json calibrated = read_json_file(lab);
  calibrated["sim_params"] = fitted.string();
  write_json_file(dir.path() / "calibrated.json", calibrated);
  EXPECT_NEAR(lab::read_lab_config(dir.path() / "calibrated.json").sim_params.friction.nominal_fraction, 0.35, 0.035);
}

// Processes other than this one whose command line mentions `text`.
int processes_mentioning(const std::string& text) {
  int found = 0;
  DIR* proc = opendir("/proc");
  while (dirent* entry = readdir(proc)) {
    const std::string pid = entry->d_name;
    if (pid.find_first_not_of("0123456789") != std::string::npos || std::stoi(pid) == getpid()) continue;
    std::ifstream in("/proc/" + pid + "/cmdline");
    const std::string cmdline(std::istreambuf_iterator<char>(in), {});
    if (cmdline.find(text) != std::string::npos) ++found;
  }
  closedir(proc);
  return found;
}

enum Stop { kStopped = 0, kStopNoLcm = 10, kNeverMoving = 11, kStopBadExit = 12, kNoStatus = 13, kNotZero = 14, kLeftOver = 15 };

TEST(Mmcd, SigtermMidPlanStopsCleanlyWithTheCoilsAtZero) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const double zero_tolerance = read_json_file(dir.path() / "coils.json").at("zero_current_tolerance").get<double>();
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] {
    LabRun seen;
    if (!seen.lcm.good()) return static_cast<int>(kStopNoLcm);
    testing::ChildProcess mmcd(daemon_argv(lab), logged_to(log));
    // Mid-plan: a plan is out and the emulated coils carry current.
    const auto moving = [&] {
      if (seen.plans.empty() || seen.coils.empty()) return false;
      const coil_status_t& s = seen.coils.messages().back();
      return s.link_ok && std::hypot(s.current[0], s.current[1], s.current[2]) > 0.5;
    };
    if (seen.follow(mmcd, 120.0, moving) || !moving()) return static_cast<int>(kNeverMoving);
    seen.coils.take();
    mmcd.signal(SIGTERM);
    const std::optional<int> code = seen.follow(mmcd, 60.0, [] { return false; });
    if (code != 0) return static_cast<int>(kStopBadExit);
    if (seen.coils.empty()) return static_cast<int>(kNoStatus);
    // The last word of the coil driver: the emulated device measures (near) zero current.
    const coil_status_t& last = seen.coils.messages().back();
    for (double i : last.current) {
      if (!last.link_ok || !(std::abs(i) <= zero_tolerance)) return static_cast<int>(kNotZero);
    }
    // No node outlives the daemon.
    return processes_mentioning(dir.path().string()) == 0 ? static_cast<int>(kStopped) : static_cast<int>(kLeftOver);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kStopped)
      << "10 no LCM, 11 never moving, 12 bad exit, 13 no coil status, 14 currents not zero, 15 nodes left over";
  if (run.exit_code != kStopped) print_file(log);
}

}  // namespace
}  // namespace mmc

namespace mmc {
namespace {

TEST(MmcdCommandLine, VersionNeedsNoLabAndAMissingLabIsNamed) {
  const testing::ProcessResult version = testing::run_process({MMC_MMCD, "--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, "mmcd " + std::string(mmc_version()) + "\n");
  const testing::ProcessResult bare = testing::run_process({MMC_MMCD});
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_NE(bare.err.find("--config LAB.json is required"), std::string::npos) << bare.err;
}

}  // namespace
}  // namespace mmc
