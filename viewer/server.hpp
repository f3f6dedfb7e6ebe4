// The HTTP server of `uam view` (cpp-httplib): the page's files from one asset folder and the
// JSON API of viewer/api.hpp. Each connection is served on its own thread, within bounds that
// stalled clients cannot defeat (viewer/connection_guard.hpp).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace uam::viewer {

struct ServerOptions {
  std::string host = "127.0.0.1";  // loopback unless asked otherwise
  int port = 8765;                 // 0: any free port (port() says which)
  std::string assets;              // the folder served at /; nothing outside it is
  /// Largest request body: 16 MiB holds two `uam eval` lines of the longest (8 MiB) a line may
  /// be; a larger body gets 413 before it is read.
  std::size_t max_body_bytes = std::size_t{16} << 20;
  /// Longest an API request may compute before it is cut off with 503: the page asks for
  /// ~10^3 frames or a 10^4-cell existence grid, each ~10 ms.
  double request_seconds = 10.0;
  /// Longest a request may take to arrive whole (headers and body), and its answer to be
  /// taken: past it the connection is closed. A bound on the whole request, not on each read,
  /// which a client sending a byte every few seconds would never exceed. 10 s carries the
  /// largest body at 13 Mbit/s.
  double transfer_seconds = 10.0;
  /// Connections served at once, each on its own thread; the next is answered 503. Far above
  /// what one page opens (a few), so that stalled clients leave room for everyone else.
  std::size_t max_connections = 256;
};

class Server {
 public:
  explicit Server(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds the address; false with the reason in *error (port taken, bad host, no assets).
  bool bind(std::string* error);
  /// The bound port (after bind()).
  int port() const;
  /// Serves until stop() is called (from any thread).
  void run();
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The folder of the page's files: `explicit_folder` if given, else the first of
/// <executable>/../share/uam/viewer (installed) and the source tree's viewer/assets that holds
/// an index.html; empty if none does.
std::string find_assets(const std::string& explicit_folder);

}  // namespace uam::viewer
