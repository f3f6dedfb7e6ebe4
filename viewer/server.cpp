#include "viewer/server.hpp"

#include <httplib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "viewer/api.hpp"
#include "viewer/connection_guard.hpp"

namespace uam::viewer {
namespace fs = std::filesystem;

struct Server::State {
  explicit State(ServerOptions o)
      : options(std::move(o)), http({options.max_connections, options.transfer_seconds}) {}
  ServerOptions options;
  fs::path assets;  // canonical
  GuardedServer http;
  int port = 0;
};

namespace {

const std::map<std::string, std::string>& content_types() {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"}};
  return types;
}

// The file under `assets` that the (decoded) request path names, or nothing: a segment "..",
// a backslash or a NUL, or a file that resolves (through links) outside the folder.
std::optional<fs::path> asset_file(const fs::path& assets, const std::string& path) {
  if (path.empty() || path[0] != '/') return std::nullopt;
  std::string relative = path.substr(1);
  if (relative.empty() || relative.back() == '/') relative += "index.html";
  fs::path file = assets;
  std::istringstream segments(relative);
  for (std::string s; std::getline(segments, s, '/');) {
    if (s == ".." || s.find('\\') != std::string::npos || s.find('\0') != std::string::npos)
      return std::nullopt;
    if (!s.empty() && s != ".") file /= s;
  }
  std::error_code ec;
  const fs::path real = fs::canonical(file, ec);
  if (ec || !fs::is_regular_file(real, ec)) return std::nullopt;
  const std::string root = assets.string() + "/";
  if (real.string().compare(0, root.size(), root) != 0) return std::nullopt;
  return real;
}

void serve_file(const fs::path& file, httplib::Response& res) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const auto type = content_types().find(file.extension().string());
  res.set_header("Cache-Control", "no-cache");
  res.set_content(bytes.str(), type == content_types().end() ? "application/octet-stream"
                                                             : type->second.c_str());
}

}  // namespace

Server::Server(ServerOptions options) : state_(std::make_unique<State>(std::move(options))) {}

Server::~Server() = default;

bool Server::bind(std::string* error) {
  State& s = *state_;
  std::error_code ec;
  s.assets = fs::canonical(s.options.assets, ec);
  if (ec || !fs::is_regular_file(s.assets / "index.html", ec)) {
    *error = "the asset folder '" + s.options.assets + "' holds no index.html";
    return false;
  }
  const auto limit = std::chrono::duration<double>(s.options.request_seconds);
  const auto api = [limit](ApiAnswer (*answer)(const std::string&, Clock::time_point)) {
    return [answer, limit](const httplib::Request& req, httplib::Response& res) {
      const ApiAnswer a =
          answer(req.body, Clock::now() + std::chrono::duration_cast<Clock::duration>(limit));
      res.status = a.status;
      res.set_content(a.body, a.content_type.c_str());
    };
  };
  s.http.Post("/api/eval", api(&answer_eval));
  s.http.Post("/api/state", api(&answer_state));
  s.http.Post("/api/existence", api(&answer_existence));
  s.http.Post("/api/measures", api(&answer_measures));
  s.http.Post("/api/shape", [](const httplib::Request& req, httplib::Response& res) {
    const ApiAnswer a =
        answer_shape(req.body, req.has_param("name") ? req.get_param_value("name") : "shape");
    res.status = a.status;
    res.set_content(a.body, a.content_type.c_str());
  });
  s.http.Post("/api/animate", [limit](const httplib::Request& req, httplib::Response& res) {
    if (!req.is_multipart_form_data() || !req.has_file("request") || !req.has_file("shape")) {
      res.status = 400;
      res.set_content(R"({"exists": false, "reason": "invalid-input", "message": )"
                      R"("a multipart form with the parts request and shape"})",
                      "application/json");
      return;
    }
    const httplib::MultipartFormData shape = req.get_file_value("shape");
    const ApiAnswer a =
        answer_animation(req.get_file_value("request").content, shape.content,
                         shape.filename.empty() ? std::string("shape") : shape.filename,
                         Clock::now() + std::chrono::duration_cast<Clock::duration>(limit));
    res.status = a.status;
    res.set_content(a.body, a.content_type.c_str());
  });
  s.http.Get("/api/methods", [](const httplib::Request&, httplib::Response& res) {
    const ApiAnswer a = answer_methods();
    res.set_content(a.body, a.content_type.c_str());
  });
  s.http.Get(".*", [&s](const httplib::Request& req, httplib::Response& res) {
    if (req.path.rfind("/api/", 0) == 0) {
      res.status = 404;
      return;
    }
    if (const auto file = asset_file(s.assets, req.path)) {
      serve_file(*file, res);
      return;
    }
    res.status = 404;
  });
  s.http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string what = res.status == 404   ? "no such file or endpoint: " + req.path
                             : res.status == 413 ? "the request body is larger than the limit "
                                                   "(uam view --max-body-mib)"
                                                 : "the request was refused";
    res.set_content(std::to_string(res.status) + " " + what + "\n", "text/plain; charset=utf-8");
  });
  // SO_REUSEADDR, not httplib's default SO_REUSEPORT too, with which a second server on the
  // same port would bind as well and silently share the first one's requests.
  s.http.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // Answers go out as soon as they are written: with Nagle's algorithm an answer's last
  // segment waits for the client's delayed acknowledgement (~40 ms a request on loopback).
  s.http.set_tcp_nodelay(true);
  s.http.set_payload_max_length(s.options.max_body_bytes);
  // A client that stops sending or reading is dropped by GuardedServer (transfer_seconds); the
  // computing time of a request is bounded by request_seconds, above.
  if (s.options.port == 0) {
    s.port = s.http.bind_to_any_port(s.options.host);
    if (s.port <= 0) {
      *error = "cannot listen on " + s.options.host;
      return false;
    }
  } else if (!s.http.bind_to_port(s.options.host, s.options.port)) {
    *error = "cannot listen on " + s.options.host + ":" + std::to_string(s.options.port) +
             " (is the port taken, or the host not an address of this machine?)";
    return false;
  } else {
    s.port = s.options.port;
  }
  if (!s.http.widen_listen_backlog()) {
    *error = "cannot set the listen backlog on " + s.options.host;
    return false;
  }
  return true;
}

int Server::port() const { return state_->port; }

void Server::run() { state_->http.listen_after_bind(); }

void Server::stop() { state_->http.stop(); }

std::string find_assets(const std::string& explicit_folder) {
  if (!explicit_folder.empty()) return explicit_folder;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "uam" / "viewer");
  candidates.push_back(UAM_SOURCE_ASSETS);
  for (const auto& c : candidates)
    if (fs::is_regular_file(c / "index.html", ec)) return c.string();
  return "";
}

}  // namespace uam::viewer
