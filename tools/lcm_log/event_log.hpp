#pragma once
// LCM log files in LCM's own event log format (the lcm_eventlog_* C API), so that
// lcm-logplayer, lcm-spy and every other LCM tool read what `mmc record` writes, and
// `mmc replay` / `mmc log-summary` read what lcm-logger writes.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include <lcm/eventlog.h>

namespace mmc::lcm_log {

/// One message as logged: when it was received (µs since the epoch), on which channel, the
/// encoded bytes.
struct LogEvent {
  std::int64_t timestamp = 0;
  std::string channel;
  std::vector<std::uint8_t> data;
  bool operator==(const LogEvent&) const = default;
};

class EventLogWriter {
 public:
  /// Creates (or truncates) `path`. Throws UserError naming the file when it cannot.
  explicit EventLogWriter(const std::filesystem::path& path);
  ~EventLogWriter();  // flushes and closes
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;

  /// Appends an event. Throws UserError when the file cannot be written (disk full).
  void write(std::int64_t timestamp, const std::string& channel, const void* data, std::size_t size);
  /// Pushes buffered events to the file, so a crash loses at most what came after.
  void flush();
  std::int64_t events() const { return events_; }

 private:
  std::filesystem::path path_;
  lcm_eventlog_t* log_;
  std::int64_t events_ = 0;
};

class EventLogReader {
 public:
  /// Opens `path`. Throws UserError naming the file when it cannot.
  explicit EventLogReader(const std::filesystem::path& path);
  ~EventLogReader();
  EventLogReader(const EventLogReader&) = delete;
  EventLogReader& operator=(const EventLogReader&) = delete;

  /// The next event, or nullopt at the end of the file (or where it stops being a valid log:
  /// a recording cut off mid-event ends there).
  std::optional<LogEvent> next();

 private:
  lcm_eventlog_t* log_;
};

/// Channel selection of record and replay: a regular expression (ECMAScript) that must match
/// the whole channel name; every channel when none is given. Throws UserError, naming
/// `option`, for an invalid expression.
class ChannelFilter {
 public:
  ChannelFilter() = default;
  ChannelFilter(const std::string& expression, const std::string& option);
  bool accepts(const std::string& channel) const;

 private:
  std::optional<std::regex> regex_;
};

}  // namespace mmc::lcm_log
