// The live view: its snapshot of the bus, its page, and the page in a real headless browser
// while mmcd runs a simulated lab, showing every cube (tracked and true).

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/lab/test_lab.hpp"
#include "tests/support/file_text.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/live_view/live_page.hpp"
#include "tools/lab/live_view/live_server.hpp"
#include "tools/lab/live_view/live_snapshot.hpp"

// Last: it defines macros that clash with Eigen, which the headers above bring in.
#include <httplib.h>

namespace mmc {
namespace {

using live_view::LiveSnapshot;

workspace_state_t two_cubes() {
  workspace_state_t s{};
  s.num_cubes = 2;
  s.cubes.resize(2);
  s.cubes[0].id = 0;
  s.cubes[0].type = cube_state_t::TYPE_RED;
  s.cubes[0].x = 0.004;
  s.cubes[1].id = 1;
  s.cubes[1].type = cube_state_t::TYPE_BLUE;
  s.cubes[1].x = std::nan("");  // never drawn where it is not known
  s.num_structures = 2;
  return s;
}

TEST(LiveView, TheSnapshotHoldsTheLatestOfEachChannelAsJson) {
  LiveSnapshot snapshot({0.02, 0.01, 0.0005, std::array<double, 3>{5.0, 5.0, 4.0}});
  EXPECT_EQ(snapshot.version(), 0u);
  auto view = nlohmann::json::parse(snapshot.json());
  EXPECT_TRUE(view.at("tracked").is_null());
  EXPECT_EQ(view.at("max_current"), nlohmann::json({5.0, 5.0, 4.0}));
  snapshot.on_state(two_cubes());
  plan_t plan{};
  plan.success = 1;
  plan.goal_seq = -1;
  plan.failure = "\xff not UTF-8";
  snapshot.on_plan(plan);
  coil_status_t coils{};
  coils.current[0] = std::nan("");
  coils.link_ok = 0;
  snapshot.on_coils(coils);
  heartbeat_t vision{};
  vision.node = "vision";
  snapshot.on_heartbeat(vision);  // not shown
  heartbeat_t mmcd{};
  mmcd.node = "mmcd";
  mmcd.status = heartbeat_t::STATUS_OK;
  mmcd.message = "executing step 1/2 (cube 1:S to cube 0:N)";
  snapshot.on_heartbeat(mmcd);
  EXPECT_EQ(snapshot.version(), 4u);
  view = nlohmann::json::parse(snapshot.json());
  EXPECT_EQ(view.at("version"), 4);
  EXPECT_EQ(view.at("mmcd").at("doing"), "executing step 1/2 (cube 1:S to cube 0:N)");
  EXPECT_EQ(view.at("mmcd").at("status"), "ok");
  EXPECT_EQ(view.at("tracked").at("cubes").size(), 2u);
  EXPECT_EQ(view.at("tracked").at("cubes")[1].at("type"), "blue");
  EXPECT_TRUE(view.at("tracked").at("cubes")[1].at("x").is_null());
  EXPECT_EQ(view.at("plan").at("success"), true);
  EXPECT_EQ(view.at("coils").at("link_ok"), false);
  EXPECT_TRUE(view.at("coils").at("current")[0].is_null());
}

TEST(LiveView, WaitersWakeForNewsAndForGoodAtStop) {
  LiveSnapshot snapshot({0.02, 0.01, 0.0005, std::nullopt});
  EXPECT_FALSE(snapshot.wait_newer(0, std::chrono::milliseconds(1)));
  std::thread feeder([&] { snapshot.on_state(two_cubes()); });
  EXPECT_TRUE(snapshot.wait_newer(0, std::chrono::hours(1)));
  feeder.join();
  snapshot.stop();
  EXPECT_FALSE(snapshot.wait_newer(0, std::chrono::hours(1)));
  EXPECT_TRUE(snapshot.stopped());
}

TEST(LiveView, ThePageCarriesTheSnapshotAndTextCannotEndItsScript) {
  const std::string page = live_view::live_page(R"({"x": "</script><b>"})");
  EXPECT_NE(page.find(R"(const initial = {"x": "<\/script><b>"})"), std::string::npos);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
}

TEST(LiveView, TheServerAnswersStateAndEventsOnAnyFreePort) {
  LiveSnapshot snapshot({0.02, 0.01, 0.0005, std::nullopt});
  snapshot.on_state(two_cubes());
  live_view::LiveServer server(snapshot, "127.0.0.1", 0);
  ASSERT_GT(server.port(), 0);
  httplib::Client client("127.0.0.1", server.port());
  const auto state = client.Get("/state");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 200);
  EXPECT_EQ(nlohmann::json::parse(state->body).at("tracked").at("cubes").size(), 2u);
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find("new EventSource(\"events\")"), std::string::npos);
  // The event stream sends the view at once; the receiver ends the stream after the first event.
  std::string first;
  const auto events = client.Get("/events", [&](const char* data, std::size_t n) {
    first.append(data, n);
    return first.find("\n\n") == std::string::npos;
  });
  EXPECT_EQ(first.rfind("data: {", 0), 0u) << first;
  EXPECT_NE(first.find("\"version\":1"), std::string::npos);
}

std::string browser() {
  for (const char* name : {"chromium-headless-shell", "chromium"}) {
    const std::string path = std::string("/usr/bin/") + name;
    if (access(path.c_str(), X_OK) == 0) return path;
  }
  return "";
}

// Inside a private network: mmcd on a two-cube lab, mmc view beside it, and the browser.
enum Seen { kOk = 0, kNoView = 20, kNoCubes = 21, kNoDom = 22, kWrongDom = 23, kNoScreenshot = 24 };
constexpr const char* kSeenCodes = "20 mmc view did not serve, 21 the view never held every cube and mmcd's status, "
                                   "22 the browser gave no page, 23 the page did not draw every cube and what mmcd does "
                                   "now, 24 no screenshot";

int watch_in_browser(const std::filesystem::path& lab, const std::filesystem::path& dir, const std::string& chromium,
                     const std::filesystem::path& screenshot) {
  process::SpawnOptions daemon_log;
  daemon_log.log_file = dir / "mmcd.log";
  testing::ChildProcess mmcd({MMC_MMCD, "--config", lab.string(), "--goal",
                              std::string(MMC_SOURCE_DIR) + "/tools/examples/targets/domino.json", "--timeout", "600"},
                             daemon_log);
  process::SpawnOptions view_log;
  view_log.log_file = dir / "view.log";
  testing::ChildProcess view({MMC_BINARY, "view", "--lab", lab.string(), "--http", "127.0.0.1:0"}, view_log);
  // Ready when it prints where it serves; then when its view holds both cubes, tracked and true.
  const std::regex serving(R"(serving http://127\.0\.0\.1:([0-9]+)/)");
  std::smatch match;
  int port = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (port == 0 && std::chrono::steady_clock::now() < deadline && view.running()) {
    const std::string log = testing::file_text(dir / "view.log");
    if (std::regex_search(log, match, serving)) port = std::stoi(match[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (port == 0) return kNoView;
  httplib::Client client("127.0.0.1", port);
  const auto full = [](const nlohmann::json& part) { return part.is_object() && part.at("cubes").size() == 2; };
  bool ready = false;
  while (!ready && std::chrono::steady_clock::now() < deadline) {
    if (const auto r = client.Get("/state")) {
      const auto v = nlohmann::json::parse(r->body);
      ready = full(v.at("tracked")) && full(v.at("truth")) && !v.at("field").is_null() && !v.at("mmcd").is_null();
    }
    if (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (!ready) return kNoCubes;
  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";
  const std::vector<std::string> common = {chromium, "--no-sandbox", "--disable-gpu", "--window-size=1100,700"};
  auto dump = common;
  dump.insert(dump.end(), {"--dump-dom", url});
  const testing::ProcessResult dom = testing::run_process(dump);
  if (dom.exit_code != 0 || dom.out.find("<svg") == std::string::npos) return kNoDom;
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = dom.out.find(what); at != std::string::npos; at = dom.out.find(what, at + 1)) ++n;
    return n;
  };
  if (count("class=\"cube tracked red") != 1 || count("class=\"cube tracked blue") != 1 || count("class=\"cube truth\"") != 2 ||
      count(">now<") != 1) {
    std::fprintf(stderr, "%s\n", dom.out.c_str());
    return kWrongDom;
  }
  auto shot = common;
  shot.insert(shot.end(), {"--screenshot=" + screenshot.string(), url});
  testing::run_process(shot);
  if (!std::filesystem::exists(screenshot) || std::filesystem::file_size(screenshot) < 1000) return kNoScreenshot;
  return kOk;
}

TEST(LiveView, ThePageShowsEveryCubeInAHeadlessBrowserWhileTheLoopRuns) {
  const std::string chromium = browser();
  ASSERT_FALSE(chromium.empty()) << "no chromium-headless-shell or chromium (tools/bootstrap.sh installs it)";
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  // Kept after the test, as its picture of what a user sees.
  const std::filesystem::path screenshot = std::filesystem::path(MMC_TEST_OUTPUT_DIR) / "live_view.png";
  std::filesystem::remove(screenshot);
  const auto run = testing::run_in_private_network([&] { return watch_in_browser(lab, dir.path(), chromium, screenshot); });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kOk) << kSeenCodes << "\nmmc view:\n" << testing::file_text(dir.path() / "view.log");
  std::printf("screenshot of the live view: %s\n", screenshot.c_str());
}

}  // namespace
}  // namespace mmc
