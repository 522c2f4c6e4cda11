// Timelines as SVG (tools/analysis/report/svg_timeline.hpp) and the timeline of a recorded run
// (tools/analysis/report/log_timeline.hpp; the command is tools/app/mmc/log_plot_command.cpp,
// run in tests/lab/lcm_log_test.cpp).

#include "tools/analysis/report/log_timeline.hpp"
#include "tools/analysis/report/svg_timeline.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/separation_request_t.hpp>

#include "coil_driver/faults.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::tools {
namespace {

using ::testing::HasSubstr;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgTimeline, LinesBreakAtNaNTextIsEscapedAndEmptyPanelsSaySo) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Timeline t;
  t.title = "a <run> & more";
  t.panels.push_back({"azimuth", "deg", {{"commanded", "#123456", false, {0, 1, 2, 3}, {10, 20, nan, 30}}},
                      {{25.0, "limit"}}});
  t.panels.push_back({"currents", "A", {}, {}});
  t.markers.push_back({1.5, "plan 0", "#00ff00"});
  const std::string svg = timeline_svg(t);
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_THAT(svg, HasSubstr("a &lt;run&gt; &amp; more"));
  EXPECT_THAT(svg, HasSubstr("no data in this log"));
  EXPECT_THAT(svg, HasSubstr("<title>plan 0</title>"));
  EXPECT_THAT(svg, HasSubstr(">limit</text>"));
  // The NaN starts a new subpath: one "M" for the first two points, one for the last.
  const std::size_t path = svg.find("stroke=\"#123456\" stroke-width=\"1.3\"");
  ASSERT_NE(path, std::string::npos);
  const std::string d = svg.substr(svg.rfind("<path d=\"", path), path - svg.rfind("<path d=\"", path));
  EXPECT_EQ(count(d, "M"), 2u) << d;
  EXPECT_EQ(count(d, "L"), 1u) << d;
}

TEST(LogTimeline, TakesTheFieldTheCoilsAndTheSeparationsFromTheLog) {
  const testing::TempDir dir;
  const auto path = dir.path() / "run.lcm";
  {
    lcm_log::EventLogWriter log(path);
    field_cmd_t field{};
    field.azimuth = 0.5;
    log.write_message(1'000'000, "MMC_FIELD_CMD", field);
    coil_cmd_t coils{};
    coils.field[0] = 0.003;
    coils.field[2] = 0.003;  // tilted 45° out of the table
    log.write_message(1'200'000, "MMC_COIL_CMD", coils);
    coil_status_t status{};
    status.current[1] = 1.25;
    status.temperature[0] = 31.0;
    log.write_message(1'500'000, "MMC_COIL_STATUS", status);
    separation_request_t separate{};
    separate.num_cubes = 2;
    separate.cubes = {0, 1};
    log.write_message(2'000'000, "MMC_SEPARATE", separate);
    // A watchdog trip (and a saturation, which comes and goes with commands and is not marked),
    // then two plans for one goal: the second is a replan.
    status.faults = coil::fault::kWatchdog | coil::fault::kSaturated;
    log.write_message(2'500'000, "MMC_COIL_STATUS", status);
    status.faults = coil::fault::kSaturated;
    log.write_message(2'600'000, "MMC_COIL_STATUS", status);
    plan_t plan{};
    plan.success = true;
    log.write_message(3'000'000, "MMC_PLAN", plan);
    plan.seq = 1;
    log.write_message(3'500'000, "MMC_PLAN", plan);
  }
  const Timeline t = log_timeline(path);
  ASSERT_EQ(t.panels.size(), 7u);
  const TimelineSeries& commanded = t.panels[0].series[0];
  ASSERT_EQ(commanded.y.size(), 1u);
  EXPECT_NEAR(commanded.y[0], degrees(0.5), 1e-9);
  EXPECT_EQ(commanded.t[0], 0.0) << "time from the log's first message";
  const TimelineSeries& made_tilt = t.panels[2].series[0];
  ASSERT_EQ(made_tilt.y.size(), 1u);
  EXPECT_NEAR(made_tilt.y[0], 45.0, 1e-9);
  const TimelineSeries& measured_y = t.panels[3].series[2];
  EXPECT_EQ(measured_y.label, "measured y");
  ASSERT_EQ(measured_y.y.size(), 3u);  // the three statuses
  EXPECT_EQ(measured_y.y[0], 1.25);
  EXPECT_EQ(measured_y.t[0], 0.5);
  EXPECT_EQ(t.panels[4].series[0].y.at(0), 31.0);
  ASSERT_EQ(t.markers.size(), 5u);
  EXPECT_EQ(t.markers[0].t, 1.0);
  EXPECT_THAT(t.markers[0].label, HasSubstr("separate 2 cubes"));
  EXPECT_EQ(t.markers[1].label, "coil faults: " + coil::fault::describe(coil::fault::kWatchdog));
  EXPECT_EQ(t.markers[2].label, "coil faults cleared");
  EXPECT_THAT(t.markers[3].label, HasSubstr("plan 0:"));
  EXPECT_THAT(t.markers[4].label, HasSubstr("replan 1:"));
  EXPECT_TRUE(t.panels[5].series.empty()) << "no cube in this log";
  EXPECT_THROW(log_timeline(dir.path() / "none.lcm"), UserError);
}

}  // namespace
}  // namespace mmc::tools
