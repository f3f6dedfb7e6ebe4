// uam view: the local web viewer (viewer/server.hpp, docs/viewer.md). Serves until Ctrl-C.
#include <pthread.h>
#include <signal.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/command.hpp"
#include "io/output.hpp"
#include "viewer/server.hpp"

namespace uam::cli {
namespace {

struct ViewOptions {
  viewer::ServerOptions server;
  std::string assets;
  double max_body_mib = 16.0;
  bool open = false;
};

// Opens the URL in the desktop's browser, if there is one; the URL is printed either way.
void open_in_browser(const std::string& url) {
  const std::string command = "xdg-open '" + url + "' >/dev/null 2>&1 &";
  if (std::system(command.c_str()) != 0)
    std::cerr << "uam view: could not start a browser; open " << url << " by hand\n";
}

int run_view(ViewOptions o) {
  o.server.assets = viewer::find_assets(o.assets);
  if (o.server.assets.empty()) {
    std::cerr << "uam view: the page's files are not found (looked in <prefix>/share/uam/viewer "
                 "and the source tree's viewer/assets); give --assets DIR\n";
    return exit_code::kBadInput;
  }
  o.server.max_body_bytes = static_cast<std::size_t>(o.max_body_mib * 1024 * 1024);
  // SIGINT and SIGTERM are taken by one thread (sigwait), which stops the server: no handler
  // runs inside the server's threads, which inherit the mask set here.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  viewer::Server server(o.server);
  std::string error;
  if (!server.bind(&error)) {
    std::cerr << "uam view: " << error << "\n";
    return exit_code::kBadInput;
  }
  const std::string url =
      "http://" +
      (o.server.host.find(':') != std::string::npos ? "[" + o.server.host + "]" : o.server.host) +
      ":" + std::to_string(server.port()) + "/";
  std::cout << "uam view: serving " << url << " (files from " << o.server.assets
            << "); Ctrl-C stops" << std::endl;
  if (o.open) open_in_browser(url);
  std::thread watcher([&server, &stop_signals] {
    int signal = 0;
    sigwait(&stop_signals, &signal);
    server.stop();
  });
  server.run();
  // The server may also have stopped by itself: wake the watcher so that it can be joined.
  pthread_kill(watcher.native_handle(), SIGTERM);
  watcher.join();
  std::cout << "uam view: stopped" << std::endl;
  return exit_code::kOk;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto* view = app.add_subcommand(
      "view",
      "Serve the interactive viewer (2D and 3D poses, every motion, existence overlay) on a "
      "local web page, and its JSON API (POST /api/eval answers `uam eval` lines).");
  auto o = std::make_shared<ViewOptions>();
  view->add_option("--host", o->server.host,
                   "address to listen on (another than loopback only when you ask)")
      ->capture_default_str();
  view->add_option("--port", o->server.port, "port to listen on (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  view->add_flag("--open", o->open, "open the page in the desktop's browser");
  view->add_option("--assets", o->assets,
                   "folder of the page's files (default: the installed "
                   "or source tree's)")
      ->check(CLI::ExistingDirectory);
  view->add_option("--max-body-mib", o->max_body_mib, "largest request body, MiB (larger: 413)")
      ->check(CLI::Range(0.001, 1024.0))
      ->capture_default_str();
  view->add_option("--request-seconds", o->server.request_seconds,
                   "longest an API request may compute (longer: 503 with a message)")
      ->check(CLI::Range(0.001, 3600.0))
      ->capture_default_str();
  view->add_option("--transfer-seconds", o->server.transfer_seconds,
                   "longest a request may take to arrive whole, and its answer to be taken "
                   "(longer: the connection is closed)")
      ->check(CLI::Range(0.001, 3600.0))
      ->capture_default_str();
  view->add_option("--max-connections", o->server.max_connections,
                   "connections served at once (more: 503 at once)")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  return {view, [o](const std::string&) { return run_view(*o); }};
}

}  // namespace uam::cli
