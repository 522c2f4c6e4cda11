#pragma once
// The live view's HTTP server (cpp-httplib): the page at "/", the snapshot as JSON at
// "/state", and the same as server-sent events at "/events", one event per new version.
//
//   LiveSnapshot snapshot(facts);
//   LiveServer server(snapshot, "127.0.0.1", 8080);   // serving from now on, on its own threads
//   ... feed the snapshot from the bus ...
//                                                     // destroyed: event streams end, server joined

#include <memory>
#include <string>
#include <thread>

#include "tools/lab/live_view/live_snapshot.hpp"

namespace httplib {
class Server;
}

namespace mmc::live_view {

class LiveServer {
 public:
  /// Listens on `host`:`port` (port 0: any free one); a UserError when it cannot.
  LiveServer(LiveSnapshot& snapshot, const std::string& host, int port);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  /// The port it listens on.
  int port() const { return port_; }

 private:
  LiveSnapshot& snapshot_;
  std::unique_ptr<httplib::Server> server_;
  int port_ = 0;
  std::thread thread_;
};

}  // namespace mmc::live_view
