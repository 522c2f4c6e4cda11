#include "tools/lab/lcm_log/event_log.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <iterator>

#include "core/error.hpp"

namespace mmc::lcm_log {

EventLogWriter::EventLogWriter(const std::filesystem::path& path, Mode mode)
    : path_(path), log_(lcm_eventlog_create(path.c_str(), mode == Mode::kAppend ? "a" : "w")) {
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

namespace {

constexpr std::uint32_t kSyncWord = 0xEDA1DA01;
constexpr std::size_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;
constexpr std::int32_t kMaxChannelLength = 256;  // LCM allows 63; other tools' logs a little more

std::uint64_t big_endian(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int k = 0; k < bytes; ++k) v = (v << 8) | p[k];
  return v;
}

}  // namespace

EventLogReader::EventLogReader(const std::filesystem::path& path) : path_(path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw UserError(path.string() + ": is a directory, not a log file");
  in_.open(path, std::ios::binary);
  if (!in_) throw UserError(path.string() + ": cannot open the log file: " + std::strerror(errno));
  size_ = std::filesystem::file_size(path, error);
  if (error) throw UserError(path.string() + ": cannot read the log file: " + error.message());
}

void EventLogReader::read(std::uint64_t position, void* into, std::size_t bytes) {
  if (position != stream_at_) {  // reading on in order needs no seek, which would drop the buffer
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(position));
  }
  in_.read(static_cast<char*>(into), static_cast<std::streamsize>(bytes));
  if (!in_) throw UserError(path_.string() + ": cannot read the log file at byte " + std::to_string(position));
  stream_at_ = position + bytes;
}

std::uint64_t EventLogReader::next_sync_word(std::uint64_t from) {
  constexpr std::uint8_t kSync[4] = {0xED, 0xA1, 0xDA, 0x01};
  std::vector<std::uint8_t> chunk;
  while (from + 4 <= size_) {
    chunk.resize(static_cast<std::size_t>(std::min<std::uint64_t>(size_ - from, 1 << 16)));
    read(from, chunk.data(), chunk.size());
    const auto found = std::search(chunk.begin(), chunk.end(), std::begin(kSync), std::end(kSync));
    if (found != chunk.end()) return from + static_cast<std::uint64_t>(found - chunk.begin());
    if (chunk.size() < 4) break;
    from += chunk.size() - 3;  // a sync word may straddle two chunks
  }
  return size_;
}

void EventLogReader::skip_to(std::uint64_t position) {
  if (!skipping_) ++skipped_places_;
  skipping_ = true;
  skipped_bytes_ += position - at_;
  at_ = position;
}

std::optional<LogEvent> EventLogReader::next() {
  while (at_ + kHeaderBytes <= size_) {
    std::uint8_t header[kHeaderBytes];
    read(at_, header, kHeaderBytes);
    if (big_endian(header, 4) != kSyncWord) {
      skip_to(next_sync_word(at_ + 1));
      continue;
    }
    const auto timestamp = static_cast<std::int64_t>(big_endian(header + 12, 8));
    const auto channel_length = static_cast<std::int32_t>(big_endian(header + 20, 4));
    const auto data_length = static_cast<std::int32_t>(big_endian(header + 24, 4));
    const std::uint64_t left = size_ - at_ - kHeaderBytes;
    if (channel_length < 1 || channel_length > kMaxChannelLength || data_length < 0 ||
        static_cast<std::uint64_t>(channel_length) + static_cast<std::uint64_t>(data_length) > left) {
      skip_to(next_sync_word(at_ + 1));  // a damaged event, or a sync word inside data
      continue;
    }
    LogEvent e;
    e.timestamp = timestamp;
    e.channel.resize(static_cast<std::size_t>(channel_length));
    e.data.resize(static_cast<std::size_t>(data_length));
    read(at_ + kHeaderBytes, e.channel.data(), e.channel.size());
    if (!e.data.empty()) read(at_ + kHeaderBytes + e.channel.size(), e.data.data(), e.data.size());
    at_ += kHeaderBytes + e.channel.size() + e.data.size();
    skipping_ = false;
    ++events_;
    return e;
  }
  if (at_ < size_) skip_to(size_);  // cut off mid-event
  if (events_ == 0) {
    throw UserError(path_.string() + ": not an LCM log: no event in its " + std::to_string(size_) + " bytes");
  }
  return std::nullopt;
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
