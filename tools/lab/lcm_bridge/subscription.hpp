#pragma once
// Typed (and raw) LCM subscriptions with RAII: unsubscribed when destroyed.
//
// LCM 1.3's C++ API takes member-function handlers only, and its typed dispatch corrupts its
// own stack under UBSan builds; this subscribes through the C API and decodes the message
// itself. The handler runs inside lcm.handle() on the caller's thread.
//
// Nothing from the bus may crash a node: a message that does not decode, that is longer than
// its encoding (junk after a valid message), or that its handler refuses by throwing (a
// malformed goal, a length the decoder could not allocate, ...) is dropped, counted and logged —
// one line per reason, then at most one line per reason every ten seconds with the count.

#include <chrono>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <ostream>
#include <utility>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "tools/lab/lcm_bridge/printable.hpp"

namespace mmc::lcm_bridge {

/// Messages a node refused, by reason, logged without flooding the log.
class Rejections {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  /// `now` is the clock of the rate limit (steady_clock by default).
  explicit Rejections(std::ostream& log = std::cerr, std::string node = "node", Clock now = &std::chrono::steady_clock::now)
      : log_(log), node_(std::move(node)), now_(std::move(now)) {}

  void add(const std::string& channel, const std::string& reason) {
    ++total_;
    // Reasons may carry values from the message; a flood of distinct ones shares one entry.
    std::string key = printable(channel) + ": " + printable(reason);
    if (counts_.size() >= kMaxReasons && !counts_.contains(key)) key = channel + ": other reasons";
    Count& c = counts_[key];
    ++c.total;
    const auto now = now_();
    if (c.total == 1 || now - c.logged >= std::chrono::seconds(10)) {
      log_ << node_ << ": rejected a message on " << key;
      if (c.total > 1) log_ << " (" << c.total << " so far)";
      log_ << std::endl;
      c.logged = now;
    }
  }
  std::size_t total() const { return total_; }

 private:
  static constexpr std::size_t kMaxReasons = 64;
  struct Count {
    std::size_t total = 0;
    std::chrono::steady_clock::time_point logged;
  };
  std::ostream& log_;
  std::string node_;
  Clock now_;
  std::map<std::string, Count> counts_;
  std::size_t total_ = 0;
};

template <class Message>
class Subscription {
 public:
  using Handler = std::function<void(const Message&)>;

  /// Refused messages go to `rejections`, or to a log of this subscription's own on stderr.
  Subscription(lcm::LCM& lcm, const std::string& channel, Handler handler, Rejections* rejections = nullptr)
      : lcm_(lcm.getUnderlyingLCM()), channel_(channel), handler_(std::move(handler)), rejections_(rejections) {
    if (!rejections_) rejections_ = &own_rejections_;
    subscription_ = lcm_subscribe(lcm_, channel.c_str(), &Subscription::on_message, this);
  }
  ~Subscription() {
    if (subscription_ != nullptr) lcm_unsubscribe(lcm_, subscription_);
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  /// Messages on the channel that were dropped (see above).
  std::size_t rejected() const { return rejected_; }

 private:
  static void on_message(const lcm_recv_buf_t* buffer, const char*, void* self_ptr) {
    auto* self = static_cast<Subscription*>(self_ptr);
    try {
      Message message;
      const int used = message.decode(buffer->data, 0, static_cast<int>(buffer->data_size));
      if (used < 0) return self->reject("does not decode as its channel's type");
      if (static_cast<std::size_t>(used) != buffer->data_size) {
        return self->reject(std::to_string(buffer->data_size - static_cast<std::size_t>(used)) +
                            " bytes after the message");
      }
      self->handler_(message);
    } catch (const std::exception& e) {
      self->reject(e.what());
    } catch (...) {
      self->reject("an unknown exception");
    }
  }

  void reject(const std::string& reason) {
    ++rejected_;
    rejections_->add(channel_, reason);
  }

  lcm_t* lcm_;
  std::string channel_;
  Handler handler_;
  Rejections own_rejections_;
  Rejections* rejections_;
  lcm_subscription_t* subscription_ = nullptr;
  std::size_t rejected_ = 0;
};

/// Collects every message of one channel until taken.
template <class Message>
class Inbox {
 public:
  Inbox(lcm::LCM& lcm, const std::string& channel)
      : subscription_(lcm, channel, [this](const Message& m) { messages_.push_back(m); }) {}

  std::vector<Message> take() { return std::exchange(messages_, {}); }
  bool empty() const { return messages_.empty(); }
  std::size_t size() const { return messages_.size(); }
  const std::vector<Message>& messages() const { return messages_; }

 private:
  std::vector<Message> messages_;
  Subscription<Message> subscription_;
};

/// Every message on the channels matching `channel_regex` (LCM's syntax: ".*" is every
/// channel), undecoded — for recording. The handler gets the channel and LCM's receive buffer
/// (its bytes and receive time), valid during the call only.
class RawSubscription {
 public:
  using Handler = std::function<void(const std::string& channel, const lcm_recv_buf_t& buffer)>;

  RawSubscription(lcm::LCM& lcm, const std::string& channel_regex, Handler handler)
      : lcm_(lcm.getUnderlyingLCM()), handler_(std::move(handler)) {
    subscription_ = lcm_subscribe(lcm_, channel_regex.c_str(), &RawSubscription::on_message, this);
  }
  ~RawSubscription() {
    if (subscription_ != nullptr) lcm_unsubscribe(lcm_, subscription_);
  }
  RawSubscription(const RawSubscription&) = delete;
  RawSubscription& operator=(const RawSubscription&) = delete;

 private:
  static void on_message(const lcm_recv_buf_t* buffer, const char* channel, void* self_ptr) {
    static_cast<RawSubscription*>(self_ptr)->handler_(channel, *buffer);
  }

  lcm_t* lcm_;
  Handler handler_;
  lcm_subscription_t* subscription_ = nullptr;
};

}  // namespace mmc::lcm_bridge
