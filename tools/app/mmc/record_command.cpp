// mmc record --out log.lcm: record LCM traffic into an LCM event log.

#include <chrono>
#include <cstdio>
#include <iostream>

#include <lcm/lcm-cpp.hpp>

#include "core/error.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/lcm_log/recorder.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/node/node_bus.hpp"
#include "tools/lab/node/node_loop.hpp"

namespace mmc::tools {

int run_record(const Args& args) {
  cli::ArgParser p("mmc record", "Record every LCM message (or those of the chosen channels) into a log file in "
                                 "LCM's event log format, until SIGINT/SIGTERM or the duration.");
  p.add_required_option("--out", "LOG.lcm", "the log file to write (replaced if it exists, unless --append)");
  p.add_flag("--append", "append to the log file instead of replacing it: a restarted recorder keeps what came before");
  p.add_option("--channels", "REGEX", "record only channels matching this regular expression (whole name)");
  p.add_option("--duration", "S", "stop after S seconds", std::nullopt, cli::Range::positive());
  p.add_option("--lcm-url", "URL", "LCM provider URL (default: LCM's own default)", "");
  p.set_epilog("The file is read by mmc replay, mmc log-summary, lcm-logplayer and lcm-spy.");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const lcm_log::ChannelFilter channels =
      p.has("--channels") ? lcm_log::ChannelFilter(p.get("--channels"), "--channels") : lcm_log::ChannelFilter();
  std::optional<double> duration;
  if (p.has("--duration")) duration = p.get_double("--duration");

  node::NodeBus bus("mmc record", p.get("--lcm-url"));
  lcm::LCM& lcm = bus.lcm();
  lcm_log::LogRecorder recorder(lcm, p.get("--out"), channels,
                                p.flag("--append") ? lcm_log::EventLogWriter::Mode::kAppend
                                                  : lcm_log::EventLogWriter::Mode::kReplace);
  node::NodeLoop loop(lcm, bus.stop(), "record");
  const auto began = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(); };
  loop.every(0.02, [&] {
    if (recorder.error() || (duration && elapsed() >= *duration)) loop.request_stop();
  });
  loop.run();
  if (recorder.error()) throw UserError("mmc record: " + *recorder.error());
  std::fprintf(stderr, "mmc record: %lld messages on %zu channels in %.1f s -> %s\n",
               static_cast<long long>(recorder.events()), recorder.channels(), elapsed(), p.get("--out").c_str());
  return cli::kExitOk;
}

}  // namespace mmc::tools
