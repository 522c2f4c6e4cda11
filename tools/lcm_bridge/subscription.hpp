#pragma once
// Typed LCM subscriptions with RAII: unsubscribed when destroyed.
//
// LCM's C++ API (1.3) takes member-function handlers only; this wraps a std::function. The
// handler runs inside lcm.handle() on the caller's thread.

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
      : lcm_(lcm), handler_(std::move(handler)) {
    subscription_ = lcm_.subscribe(channel, &Subscription::on_message, this);
  }
  ~Subscription() {
    if (subscription_ != nullptr) lcm_.unsubscribe(subscription_);
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

 private:
  void on_message(const lcm::ReceiveBuffer*, const std::string&, const Message* message) {
    handler_(*message);
  }

  lcm::LCM& lcm_;
  Handler handler_;
  lcm::Subscription* subscription_ = nullptr;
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

}  // namespace mmc::lcm_bridge
