#pragma once
// LCM log files in LCM's own event log format, so that lcm-logplayer, lcm-spy and every
// other LCM tool read what `mmc record` writes, and `mmc replay` / `mmc log-summary` read what
// lcm-logger writes. Writing goes through liblcm's lcm_eventlog_* API; reading parses the
// format itself (each event: sync word 0xEDA1DA01, event number, timestamp µs, channel length,
// data length, all big-endian, then channel and data), because liblcm trusts the lengths in
// the file — an event claiming 2 GiB of data crashes it — and stops at the first bad event.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <type_traits>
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

/// The event's message as an LCM type, or nullopt when it does not decode as one. LCM's
/// decoders bound each array count by the bytes left; should one throw all the same, that too
/// is a message that does not decode.
template <class Message>
std::optional<Message> decode_event(const LogEvent& event) {
  Message m{};
  try {
    if (m.decode(event.data.data(), 0, static_cast<int>(event.data.size())) < 0) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return m;
}

/// What `convert` makes of the event's message, or nullopt when the message does not decode or
/// `convert` refuses it (std::invalid_argument, as a node rejects it): a damaged message in a
/// log is passed over, never the end of reading it.
template <class Message, class Convert>
auto convert_event(const LogEvent& event, Convert&& convert)
    -> std::optional<std::decay_t<std::invoke_result_t<Convert, const Message&>>> {
  const std::optional<Message> m = decode_event<Message>(event);
  if (!m) return std::nullopt;
  try {
    return convert(*m);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

class EventLogWriter {
 public:
  enum class Mode { kReplace, kAppend };
  /// Creates `path`, replacing it or appending to it if it exists. Throws UserError naming the
  /// file when it cannot.
  explicit EventLogWriter(const std::filesystem::path& path, Mode mode = Mode::kReplace);
  ~EventLogWriter();  // flushes and closes
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;

  /// Appends an event. Throws UserError when the file cannot be written (disk full).
  void write(std::int64_t timestamp, const std::string& channel, const void* data, std::size_t size);
  /// Appends an LCM message, encoded.
  template <class Message>
  void write_message(std::int64_t timestamp, const std::string& channel, const Message& message) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
    message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    write(timestamp, channel, bytes.data(), bytes.size());
  }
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
  /// Opens `path`. Throws UserError naming the file when it cannot be read or is a directory.
  explicit EventLogReader(const std::filesystem::path& path);
  EventLogReader(const EventLogReader&) = delete;
  EventLogReader& operator=(const EventLogReader&) = delete;

  /// The next event, or nullopt at the end of the file. Bytes that are not a valid event (a
  /// damaged event, lengths beyond the file, a recording cut off mid-event) are skipped up to
  /// the next sync word and counted. Throws UserError at the end of a file that held no event
  /// at all: it is not a log.
  std::optional<LogEvent> next();

  /// Bytes skipped so far, and at how many places.
  std::uint64_t skipped_bytes() const { return skipped_bytes_; }
  std::uint64_t skipped_places() const { return skipped_places_; }

 private:
  void skip_to(std::uint64_t position);
  /// Where the next sync word after `from` begins (the file's size when there is none).
  std::uint64_t next_sync_word(std::uint64_t from);
  void read(std::uint64_t position, void* into, std::size_t bytes);

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t at_ = 0;         // where the next event starts
  std::uint64_t stream_at_ = 0;  // where in_ reads next
  std::uint64_t events_ = 0;
  std::uint64_t skipped_bytes_ = 0;
  std::uint64_t skipped_places_ = 0;
  bool skipping_ = false;  // the bytes just skipped continue the last skipped stretch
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
