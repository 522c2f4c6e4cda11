// What a node refuses is counted and logged without flooding the log
// (tools/lab/lcm_bridge/subscription.hpp): one line per reason, then one per ten seconds with the
// count, bus text made printable, and a flood of distinct reasons kept to a bounded table.

#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tools/lab/lcm_bridge/subscription.hpp"

namespace mmc::lcm_bridge {
namespace {

using std::chrono::seconds;
using std::chrono::steady_clock;

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(Rejections, AlternatingReasonsLogOneLineEachPerTenSecondsWithTheCount) {
  std::ostringstream log;
  steady_clock::time_point now{};
  Rejections r(log, "coil-driver", [&] { return now; });
  for (int k = 0; k < 1000; ++k) r.add("MMC_FIELD_CMD", k % 2 == 0 ? "too strong" : "latched");
  EXPECT_EQ(r.total(), 1000u);
  EXPECT_EQ(lines(log.str()), 2u) << log.str();
  now += seconds(11);
  r.add("MMC_FIELD_CMD", "latched");
  EXPECT_NE(log.str().find("coil-driver: rejected a message on MMC_FIELD_CMD: latched (501 so far)"), std::string::npos)
      << log.str();
}

TEST(Rejections, BusTextIsPrintableAndDistinctReasonsShareOneEntryBeyondABound) {
  std::ostringstream log;
  steady_clock::time_point now{};
  Rejections r(log, "mmcd", [&] { return now; });
  r.add("MMC_GOAL", std::string("bad\x1b[2J\n\0name", 13));
  EXPECT_NE(log.str().find("mmcd: rejected a message on MMC_GOAL: bad?[2J??name\n"), std::string::npos) << log.str();
  for (int k = 0; k < 10000; ++k) r.add("MMC_GOAL", "unknown strategy " + std::to_string(k));
  EXPECT_EQ(r.total(), 10001u);
  EXPECT_LE(lines(log.str()), 66u);
  EXPECT_NE(log.str().find("MMC_GOAL: other reasons"), std::string::npos);
}

}  // namespace
}  // namespace mmc::lcm_bridge
