#pragma once
// Typed (and raw) LCM subscriptions with RAII: unsubscribed when destroyed.
//
// LCM 1.3's C++ API takes member-function handlers only, and its typed dispatch corrupts its
// own stack under UBSan builds; this subscribes through the C API and decodes the message
// itself. A message that does not decode is dropped and counted. The handler runs inside
// lcm.handle() on the caller's thread.

#include <functional>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

namespace mmc::lcm_bridge {

template <class Message>
class Subscription {
 public:
  using Handler = std::function<void(const Message&)>;

  Subscription(lcm::LCM& lcm, const std::string& channel, Handler handler)
      : lcm_(lcm.getUnderlyingLCM()), handler_(std::move(handler)) {
    subscription_ = lcm_subscribe(lcm_, channel.c_str(), &Subscription::on_message, this);
  }
  ~Subscription() {
    if (subscription_ != nullptr) lcm_unsubscribe(lcm_, subscription_);
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  /// Messages on the channel that failed to decode as Message.
  std::size_t undecodable() const { return undecodable_; }

 private:
  static void on_message(const lcm_recv_buf_t* buffer, const char*, void* self_ptr) {
    auto* self = static_cast<Subscription*>(self_ptr);
    Message message;
    if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) {
      ++self->undecodable_;
      return;
    }
    self->handler_(message);
  }

  lcm_t* lcm_;
  Handler handler_;
  lcm_subscription_t* subscription_ = nullptr;
  std::size_t undecodable_ = 0;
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
