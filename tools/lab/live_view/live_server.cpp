#include "tools/lab/live_view/live_server.hpp"

#include <optional>

#include <httplib.h>

#include "core/error.hpp"
#include "tools/lab/live_view/live_page.hpp"

namespace mmc::live_view {
namespace {

// How long an event stream waits for news before it sends a comment: a closed page is noticed
// by the failed write, and proxies keep the stream open.
constexpr std::chrono::milliseconds kKeepAlive{1000};

}  // namespace

LiveServer::LiveServer(LiveSnapshot& snapshot, const std::string& host, int port)
    : snapshot_(snapshot), server_(std::make_unique<httplib::Server>()) {
  server_->Get("/", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(live_page(snapshot_.json()), "text/html; charset=utf-8");
  });
  server_->Get("/state", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(snapshot_.json(), "application/json");
  });
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    // The first call sends the view as it is; later ones what is newer.
    auto seen = std::make_shared<std::optional<std::uint64_t>>();
    res.set_chunked_content_provider("text/event-stream", [this, seen](std::size_t, httplib::DataSink& sink) {
      if (snapshot_.stopped()) return false;
      std::string event = ": waiting\n\n";
      if (!*seen || snapshot_.wait_newer(**seen, kKeepAlive)) {
        *seen = snapshot_.version();
        event = "data: " + snapshot_.json() + "\n\n";
      }
      return !snapshot_.stopped() && sink.write(event.data(), event.size());
    });
  });
  port_ = port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (port_ <= 0) throw UserError("mmc view: cannot listen on " + host + ":" + std::to_string(port));
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

LiveServer::~LiveServer() {
  snapshot_.stop();
  server_->stop();
  thread_.join();
}

}  // namespace mmc::live_view
