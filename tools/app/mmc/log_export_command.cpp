// mmc log-export LOG.lcm --out DIR: an LCM event log as flat tables, one per channel.

#include <iostream>

#include <fmt/format.h>

#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/lcm_log/log_export.hpp"

namespace mmc::tools {

int run_log_export(const Args& args) {
  cli::ArgParser p("mmc log-export", "Export an LCM event log as flat tables: one file per channel, columns "
                                     "named with their units, one row per message (or per cube, tag detection, "
                                     "plan motion, goal cell). See tools/lab/lcm_log/log_export.hpp.");
  p.add_positional("log", "the log file (mmc record, mmcd --record, lcm-logger)");
  p.add_required_option("--out", "DIR", "where the tables go (made if missing; files there are replaced)");
  p.add_option("--format", "F", "csv or jsonl", "csv");
  p.add_option("--channels", "REGEX", "export only channels matching this regular expression (whole name)");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  lcm_log::ExportOptions options;
  const std::string format = p.get("--format");
  if (format != "csv" && format != "jsonl") throw cli::UsageError("mmc log-export: --format must be csv or jsonl, got " + format);
  options.format = format == "csv" ? lcm_log::ExportFormat::kCsv : lcm_log::ExportFormat::kJsonLines;
  if (p.has("--channels")) options.channels = lcm_log::ChannelFilter(p.get("--channels"), "--channels");
  options.out_dir = p.get("--out");
  const lcm_log::ExportSummary summary = lcm_log::export_log(p.positional("log"), options);
  std::cout << fmt::format("{} messages exported into {}:\n", summary.messages, options.out_dir.string());
  for (const auto& [file, rows] : summary.rows) std::cout << fmt::format("  {:<32} {:>8} rows\n", file, rows);
  for (const auto& [channel, count] : summary.unknown) {
    std::cout << fmt::format("  {:<32} {:>8} messages of no mmc type (another program's, or damaged), not exported\n",
                             channel, count);
  }
  if (summary.undecodable > 0) std::cout << summary.undecodable << " messages did not decode as their type\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
