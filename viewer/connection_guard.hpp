// An httplib server that stalled clients cannot freeze (docs/viewer.md, "Stalled clients").
//
// httplib serves each connection on a worker of a fixed pool and bounds each read, not the
// request: a client that sends its headers and then a byte every few seconds holds a worker
// for as long as it likes, and a handful of such clients leave none for anyone else. Here
//  - each open connection has its own thread, up to `max_connections`; past that a new
//    connection is answered 503 at once and closed, by spare threads kept for the purpose;
//  - a request must arrive whole (request line, headers and body) within `transfer_seconds`
//    of its first byte, and its answer be taken within as long, or the connection is closed;
//  - a connection idle between requests is closed after httplib's keep-alive timeout.
#pragma once

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstddef>

namespace uam::viewer {

/// Connections the kernel holds for accept(): a burst of this many is taken without a retry.
inline constexpr int kListenBacklog = 1024;

struct ConnectionLimits {
  /// Open connections served at once; the next is answered 503.
  std::size_t max_connections = 256;
  /// Longest a request may take to arrive whole, and its answer to be taken.
  double transfer_seconds = 10.0;
};

class GuardedServer : public httplib::Server {
 public:
  explicit GuardedServer(ConnectionLimits limits);

  /// After bind: a listen backlog of kListenBacklog. httplib 0.11 listens with one of 5, past
  /// which a burst of new connections has its handshakes dropped, and their clients retry them
  /// 1 s, 3 s, 7 s later. False if the socket refuses.
  bool widen_listen_backlog();

  /// Connections answered 503 because `max_connections` were open (for the tests and logs).
  std::size_t refused_connections() const { return refused_.load(); }

 private:
  // httplib calls this (a private virtual of httplib::Server) on a worker for each accepted
  // socket, and expects it closed on return.
  bool process_and_close_socket(socket_t sock) override;
  void serve(socket_t sock);

  ConnectionLimits limits_;
  std::atomic<std::size_t> open_{0};
  std::atomic<std::size_t> refused_{0};
};

}  // namespace uam::viewer
