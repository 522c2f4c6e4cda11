#include "tools/lcm_log/event_log.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"

namespace mmc::lcm_log {

EventLogWriter::EventLogWriter(const std::filesystem::path& path)
    : path_(path), log_(lcm_eventlog_create(path.c_str(), "w")) {
  if (log_ == nullptr) throw UserError(path.string() + ": cannot create the log file: " + std::strerror(errno));
}

EventLogWriter::~EventLogWriter() { lcm_eventlog_destroy(log_); }

void EventLogWriter::write(std::int64_t timestamp, const std::string& channel, const void* data, std::size_t size) {
  lcm_eventlog_event_t event{};
  event.timestamp = timestamp;
  event.channellen = static_cast<std::int32_t>(channel.size());
  event.datalen = static_cast<std::int32_t>(size);
  event.channel = const_cast<char*>(channel.c_str());  // the writer only reads them
  event.data = const_cast<void*>(data);
  if (lcm_eventlog_write_event(log_, &event) != 0) {
    throw UserError(path_.string() + ": cannot write to the log file: " + std::strerror(errno));
  }
  ++events_;
}

void EventLogWriter::flush() { std::fflush(log_->f); }

EventLogReader::EventLogReader(const std::filesystem::path& path) : log_(lcm_eventlog_create(path.c_str(), "r")) {
  if (log_ == nullptr) throw UserError(path.string() + ": cannot open the log file: " + std::strerror(errno));
}

EventLogReader::~EventLogReader() { lcm_eventlog_destroy(log_); }

std::optional<LogEvent> EventLogReader::next() {
  lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log_);
  if (event == nullptr) return std::nullopt;
  const auto* bytes = static_cast<const std::uint8_t*>(event->data);
  LogEvent e{event->timestamp, std::string(event->channel, static_cast<std::size_t>(event->channellen)),
             std::vector<std::uint8_t>(bytes, bytes + event->datalen)};
  lcm_eventlog_free_event(event);
  return e;
}

ChannelFilter::ChannelFilter(const std::string& expression, const std::string& option) {
  try {
    regex_.emplace(expression, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw UserError(option + ": \"" + expression + "\" is not a regular expression: " + e.what());
  }
}

bool ChannelFilter::accepts(const std::string& channel) const {
  return !regex_ || std::regex_match(channel, *regex_);
}

}  // namespace mmc::lcm_log
