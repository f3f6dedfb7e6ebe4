// `uam view`'s server over real HTTP on loopback: /api/eval answers as `uam eval` does (the
// same bytes), the other endpoints agree with /api/eval and with the math, bad requests get
// 400 / 404 / 413 / 503, nothing outside the asset folder is served, concurrent clients
// get their own answers, and stalled, trickling or flooding clients leave others served.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <uam/engine.hpp>
#include <uam/eval.hpp>

#include "comparison/catalog.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "viewer/api.hpp"
#include "viewer/server.hpp"

// After Eigen: httplib.h brings <resolv.h>, whose macro _res would rename a parameter of Eigen.
#include <httplib.h>

namespace uam {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// An asset folder with a page, a file in a subfolder, and beside it (outside) a secret file
// that a link inside points to.
fs::path make_assets(const std::string& name) {
  const fs::path root = fs::path(::testing::TempDir()) / name;
  fs::remove_all(root);
  fs::create_directories(root / "assets" / "sub");
  std::ofstream(root / "assets" / "index.html") << "<!doctype html><title>uam</title>";
  std::ofstream(root / "assets" / "sub" / "page.js") << "const x = 1;";
  std::ofstream(root / "secret.txt") << "SECRET";
  fs::create_symlink(root / "secret.txt", root / "assets" / "link.txt");
  return root / "assets";
}

class RunningServer {
 public:
  explicit RunningServer(viewer::ServerOptions o) : server_(o) {
    std::string error;
    EXPECT_TRUE(server_.bind(&error)) << error;
    thread_ = std::thread([this] { server_.run(); });
  }
  ~RunningServer() {
    server_.stop();
    thread_.join();
  }
  int port() const { return server_.port(); }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port());
    c.set_read_timeout(60, 0);
    return c;
  }

 private:
  viewer::Server server_;
  std::thread thread_;
};

viewer::ServerOptions options(const std::string& name) {
  viewer::ServerOptions o;
  o.port = 0;
  // Far above any request here, however slow the build (the sanitized one solves a 3D
  // uam-spline in seconds): only the time-limit test sets its own.
  o.request_seconds = 600.0;
  o.assets = make_assets(name).string();
  return o;
}

// The raw response to a request line sent as is (a client library would clean the path).
std::string raw_get(int port, const std::string& target) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string request =
      "GET " + target + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n";
  EXPECT_EQ(::write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
  std::string response;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;)
    response.append(buffer, static_cast<std::size_t>(n));
  ::close(fd);
  return response;
}

// Poses in world coordinates and general position: a random triangle (tetrahedron) and its
// images under random affinities near the identity.
template <int D>
std::vector<Vertices<D>> world_poses(sampling::ConfigurationSampler<D>& s, int n) {
  std::vector<Vertices<D>> poses{s.random_pose()};
  for (int i = 1; i < n; ++i) {
    Eigen::Matrix<double, D, 1> shift;
    for (int k = 0; k < D; ++k) shift(k) = s.uniform(-1.0, 1.0);
    poses.push_back(sampling::transformed<D>(sampling::affine<D>(s.perturbed_identity(0.4), shift),
                                             poses.back()));
  }
  return poses;
}

template <int D>
json poses_json(const std::vector<Vertices<D>>& poses) {
  json out = json::array();
  for (const auto& p : poses) {
    json pose = json::array();
    for (int c = 0; c <= D; ++c) {
      json point = json::array();
      for (int k = 0; k < D; ++k) point.push_back(p(k, c));
      pose.push_back(point);
    }
    out.push_back(pose);
  }
  return out;
}

std::string run_eval_on(const std::string& body) {
  std::istringstream in(body);
  std::ostringstream out;
  run_eval(in, out);
  return out.str();
}

// Lines of every kind: each method on random 2D and 3D poses, at times inside and outside
// [0, 1], with malformed and blank lines among them.
std::string mixed_lines(int count, unsigned seed) {
  sampling::ConfigurationSampler<2> s2(seed);
  sampling::ConfigurationSampler<3> s3(seed + 1);
  const std::vector<std::pair<std::string, int>> methods = {
      {"sam", 2},   {"uam-rest", 2}, {"uam-mid", 3}, {"lerp", 2},    {"polar", 2},
      {"alexa", 2}, {"bisam", 3},    {"polysam", 4}, {"polyuam", 3}, {"uam-spline", 5}};
  std::string body;
  for (int i = 0; i < count; ++i) {
    const auto& [method, n] = methods[static_cast<std::size_t>(i) % methods.size()];
    if (i % 17 == 5) {
      body += "{\"id\": " + std::to_string(i) + ", \"method\": \"sam\", \"poses\": [[1,2]]}\n";
      continue;
    }
    if (i % 23 == 7) {
      body += "\n";
      continue;
    }
    json line = {{"id", i}, {"method", method}};
    line["poses"] =
        i % 2 ? poses_json<2>(world_poses<2>(s2, n)) : poses_json<3>(world_poses<3>(s3, n));
    line["times"] = method == "sam" || method.rfind("uam", 0) == 0
                        ? json{-0.5, 0.0, 0.25, 0.5, 1.0, 1.75}
                        : json{0.0, 0.3, 0.5, 1.0};
    body += line.dump() + "\n";
  }
  return body;
}

TEST(ViewerServer, EvalAnswersWithTheBytesOfUamEval) {
  RunningServer server(options("viewer-eval"));
  auto client = server.client();
  // More lines than one deadline check takes, so that the groups are put back together.
  const std::string body = mixed_lines(3 * static_cast<int>(viewer::kEvalLinesPerDeadlineCheck) + 5,
                                       testing::test_seed() + 301);
  const auto res = client.Post("/api/eval", body, "application/x-ndjson");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/x-ndjson");
  EXPECT_EQ(res->body, run_eval_on(body));
  EXPECT_NE(res->body.find("\"reason\":\"invalid-input\""), std::string::npos);
  // A last line without its newline, and an empty body.
  const std::string last = body.substr(0, body.size() - 1);
  const auto res2 = client.Post("/api/eval", last, "application/x-ndjson");
  ASSERT_TRUE(res2);
  EXPECT_EQ(res2->body, run_eval_on(last));
  const auto empty = client.Post("/api/eval", "", "application/x-ndjson");
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->status, 200);
  EXPECT_EQ(empty->body, "");
}

TEST(ViewerServer, ServesTheAssetsAndNothingOutsideThem) {
  RunningServer server(options("viewer-files"));
  auto client = server.client();
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<title>uam</title>"), std::string::npos);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  auto script = client.Get("/sub/page.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  for (const char* path : {"/nothing.html", "/api/nothing", "/sub/", "/link.txt"}) {
    auto res = client.Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 404) << path;
    EXPECT_EQ(res->body.find("SECRET"), std::string::npos) << path;
  }
  for (const char* target : {"/../secret.txt", "/sub/../../secret.txt", "/%2e%2e/secret.txt",
                             "/sub/%2E%2E/%2E%2E/secret.txt", "/..%2fsecret.txt",
                             "/sub/..%5c..%5csecret.txt", "/%00/../secret.txt"}) {
    const std::string response = raw_get(server.port(), target);
    EXPECT_EQ(response.find("SECRET"), std::string::npos) << target;
    EXPECT_TRUE(response.rfind("HTTP/1.1 404", 0) == 0 || response.rfind("HTTP/1.1 400", 0) == 0)
        << target << ": " << response.substr(0, 40);
  }
}

TEST(ViewerServer, RefusesABodyOverItsLimitWith413) {
  RunningServer server(options("viewer-limit"));
  auto client = server.client();
  const std::size_t limit = viewer::ServerOptions{}.max_body_bytes;
  EXPECT_EQ(limit, std::size_t{16} << 20);
  const auto over = client.Post("/api/eval", std::string(limit + 1, ' '), "application/x-ndjson");
  ASSERT_TRUE(over);
  EXPECT_EQ(over->status, 413);
  // At the limit the body is read, and its (blank) lines answered like `uam eval` does.
  std::string at(limit, ' ');
  at[limit / 2] = '\n';
  const auto res = client.Post("/api/eval", at, "application/x-ndjson");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->body, run_eval_on(at));
}

TEST(ViewerServer, CutsOffARequestPastItsTimeLimitWith503) {
  auto o = options("viewer-timeout");
  o.request_seconds = 0.02;
  RunningServer server(o);
  auto client = server.client();
  std::string body;
  for (int i = 0; i < 400; ++i) body += mixed_lines(10, 7 + static_cast<unsigned>(i));
  const auto res = client.Post("/api/eval", body, "application/x-ndjson");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 503);
  const json answer = json::parse(res->body);
  EXPECT_EQ(answer["reason"], "timeout");
  EXPECT_NE(answer["message"].get<std::string>().find("--request-seconds"), std::string::npos);
  // The server still answers what fits in its time.
  const auto small = client.Post("/api/eval", mixed_lines(2, 3), "application/x-ndjson");
  ASSERT_TRUE(small);
  EXPECT_EQ(small->status, 200);
}

TEST(ViewerServer, ServesConcurrentClientsTheirOwnAnswers) {
  RunningServer server(options("viewer-concurrent"));
  constexpr int kClients = 8;
  const int requests = testing::sample_count("UAM_VIEWER_REQUESTS", 12);
  std::vector<std::thread> clients;
  std::atomic<int> right{0};
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      auto client = server.client();
      for (int r = 0; r < requests; ++r) {
        const std::string body = mixed_lines(20, 1000u * static_cast<unsigned>(c) + r);
        const auto res = client.Post("/api/eval", body, "application/x-ndjson");
        if (res && res->status == 200 && res->body == run_eval_on(body)) ++right;
      }
    });
  for (auto& t : clients) t.join();
  EXPECT_EQ(right, kClients * requests);
}

// A socket connected to the server on loopback, or -1.
int connect_raw(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

bool send_text(int fd, const std::string& text) {
  return ::send(fd, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size());
}

// The headers of a 100 kB upload and the first byte of its body.
const std::string kStalledUpload =
    "POST /api/eval HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/x-ndjson\r\n"
    "Content-Length: 100000\r\n\r\n ";

const std::string kSamLine =
    "{\"id\":1,\"method\":\"sam\",\"poses\":[[[0,0],[1,0],[0,1]],[[1,0],[2,0.5],[0.8,1.2]]],"
    "\"times\":[0.5]}\n";

// Everything the server sends until it closes the connection, waiting at most `seconds`
// for each read; `closed` says whether it did close.
std::string read_until_closed(int fd, double seconds, bool* closed) {
  timeval tv{static_cast<time_t>(seconds), 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string got;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n > 0) {
      got.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    *closed = n == 0 || errno == ECONNRESET;
    return got;
  }
}

// A normal request from a client that waits at most 2 s: the issue's bound on how long a
// well-formed request may wait while others stall.
void expect_answered_within_two_seconds(int port) {
  httplib::Client client("127.0.0.1", port);
  client.set_connection_timeout(2, 0);
  client.set_read_timeout(2, 0);
  client.set_write_timeout(2, 0);
  const auto res = client.Post("/api/eval", kSamLine, "application/x-ndjson");
  ASSERT_TRUE(res) << "no answer within 2 s: " << httplib::to_string(res.error());
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->body, run_eval_on(kSamLine));
}

TEST(ViewerServer, StalledAndTricklingUploadsLeaveOthersServed) {
  auto o = options("viewer-stalled");
  o.transfer_seconds = 60.0;  // the stalled uploads outlast the test: nothing is freed by time
  RunningServer server(o);
  constexpr int kStalled = 64;
  constexpr int kTrickling = 64;
  std::vector<int> stalled;
  for (int i = 0; i < kStalled + kTrickling; ++i) {
    const int fd = connect_raw(server.port());
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(send_text(fd, kStalledUpload));
    stalled.push_back(fd);
  }
  std::atomic<bool> done{false};
  std::thread trickle([&] {  // a byte of body every 50 ms on each trickling upload
    while (!done) {
      for (int i = kStalled; i < kStalled + kTrickling; ++i) send_text(stalled[i], " ");
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // every upload has begun
  expect_answered_within_two_seconds(server.port());
  expect_answered_within_two_seconds(server.port());
  done = true;
  trickle.join();
  for (int fd : stalled) ::close(fd);
}

TEST(ViewerServer, ClosesAnUploadThatTricklesPastTheTransferTime) {
  auto o = options("viewer-trickle");
  o.transfer_seconds = 0.5;
  RunningServer server(o);
  const int fd = connect_raw(server.port());
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(send_text(fd, kStalledUpload));
  // A byte every 50 ms keeps every read far inside any per-read timeout; 100 kB at this pace
  // would take 80 minutes. The server must close the connection at its whole-request bound.
  const auto start = std::chrono::steady_clock::now();
  bool sending = true;
  while (sending && std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    sending = send_text(fd, " ");
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 0) > 0) break;  // the server answered or closed
  }
  bool closed = false;
  const std::string got = read_until_closed(fd, 5.0, &closed);
  EXPECT_TRUE(closed || !sending) << got;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  // Whatever was answered is not a success.
  EXPECT_EQ(got.find("HTTP/1.1 200"), std::string::npos) << got;
  ::close(fd);
  expect_answered_within_two_seconds(server.port());
}

TEST(ViewerServer, AnswersConnectionsPastItsLimitWith503) {
  auto o = options("viewer-cap");
  o.transfer_seconds = 60.0;
  o.max_connections = 8;
  RunningServer server(o);
  std::vector<int> held;
  for (std::size_t i = 0; i < o.max_connections; ++i) {
    const int fd = connect_raw(server.port());
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(send_text(fd, kStalledUpload));
    held.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // every one has its thread
  for (int i = 0; i < 8; ++i) {
    const int fd = connect_raw(server.port());
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(send_text(fd, "GET / HTTP/1.1\r\nHost: localhost\r\n\r\n"));
    bool closed = false;
    const std::string got = read_until_closed(fd, 2.0, &closed);
    EXPECT_TRUE(closed);
    EXPECT_EQ(got.rfind("HTTP/1.1 503", 0), 0u) << got;
    EXPECT_NE(got.find("--max-connections"), std::string::npos) << got;
    ::close(fd);
  }
  // The held uploads end when their clients close; their room is given to others.
  for (int fd : held) ::close(fd);
  bool served = false;
  for (int attempt = 0; attempt < 40 && !served; ++attempt) {
    httplib::Client client("127.0.0.1", server.port());
    client.set_read_timeout(2, 0);
    const auto res = client.Post("/api/eval", kSamLine, "application/x-ndjson");
    served = res && res->status == 200 && res->body == run_eval_on(kSamLine);
    if (!served) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(served);
}

TEST(ViewerServer, AFloodOfConnectionsThatCloseAtOnceLeavesOthersServed) {
  RunningServer server(options("viewer-flood"));
  constexpr int kConnections = 2000;
  int opened = 0;
  for (int i = 0; i < kConnections; ++i) {
    const int fd = connect_raw(server.port());
    if (fd < 0) continue;  // the listen backlog was full: refused by the kernel, not a hang
    ++opened;
    if (i % 2) send_text(fd, "GET / HTTP/1.1\r\n");  // half of them with a part of a request
    ::close(fd);
  }
  EXPECT_GT(opened, kConnections / 2);
  expect_answered_within_two_seconds(server.port());
}

json post_json(httplib::Client& client, const char* path, const json& body, int status = 200) {
  const auto res = client.Post(path, body.dump(), "application/json");
  EXPECT_TRUE(res);
  if (!res) return json();
  EXPECT_EQ(res->status, status) << path << ": " << res->body;
  return json::parse(res->body);
}

template <int D>
Vertices<D> frame_of(const json& frame) {
  Vertices<D> v;
  for (int c = 0; c <= D; ++c)
    for (int k = 0; k < D; ++k) v(k, c) = frame[c][k].get<double>();
  return v;
}

// /api/state's vertices are /api/eval's frames; its velocities and accelerations are their
// central differences; the local acceleration is constant along a UAM.
template <int D>
void expect_states_agree_with_eval(httplib::Client& client, const std::string& method, int n,
                                   unsigned seed, const std::vector<double>& key_times = {}) {
  sampling::ConfigurationSampler<D> s(seed);
  for (int trial = 0; trial < testing::sample_count("UAM_VIEWER_TRIALS", 5); ++trial) {
    const auto poses = world_poses<D>(s, n);
    const double h = 1e-4;
    const std::vector<double> ts = {0.1, 0.35, 0.6, 0.9};
    json line = {{"id", trial}, {"method", method}, {"poses", poses_json<D>(poses)}};
    json times = json::array();
    for (double t : ts) times.push_back(t), times.push_back(t - h), times.push_back(t + h);
    line["times"] = times;
    if (!key_times.empty()) line["key_times"] = key_times;
    const json state = post_json(client, "/api/state", line);
    const auto eval = client.Post("/api/eval", line.dump() + "\n", "application/x-ndjson");
    ASSERT_TRUE(eval);
    const json frames = json::parse(eval->body);
    if (!frames["exists"].get<bool>()) {
      EXPECT_FALSE(state["exists"].get<bool>());
      EXPECT_EQ(state["reason"], frames["reason"]);
      continue;
    }
    ASSERT_TRUE(state["exists"].get<bool>()) << state.dump();
    const double scale = sampling::scale_of<D>(poses);
    Hom<D> k0 = Hom<D>::Zero();
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const json& st = state["states"][3 * i];
      const auto x = frame_of<D>(frames["frames"][3 * i]);
      const auto before = frame_of<D>(frames["frames"][3 * i + 1]);
      const auto after = frame_of<D>(frames["frames"][3 * i + 2]);
      EXPECT_LT((frame_of<D>(st["vertices"]) - x).cwiseAbs().maxCoeff(), 1e-12 * scale);
      const Vertices<D> v = (after - before) / (2 * h);
      const Vertices<D> a = (after - 2 * x + before) / (h * h);
      EXPECT_LT((frame_of<D>(st["velocities"]) - v).norm(), 1e-6 * (1 + v.norm())) << method;
      EXPECT_LT((frame_of<D>(st["accelerations"]) - a).norm(), 1e-4 * (1 + a.norm())) << method;
      Hom<D> k;
      for (int r = 0; r <= D; ++r)
        for (int c = 0; c <= D; ++c) k(r, c) = st["local_acceleration"][r][c].get<double>();
      if (i == 0) k0 = k;
      if (method == "uam-mid" || method == "uam-rest") {  // one piece: K constant
        EXPECT_LT((k - k0).norm(), 1e-9 * (1 + k0.norm())) << method << " t=" << ts[i];
      }
    }
  }
}

TEST(ViewerServer, StatesAreTheFramesOfEvalWithTheirDerivatives) {
  RunningServer server(options("viewer-state"));
  auto client = server.client();
  const unsigned seed = testing::test_seed() + 302;
  expect_states_agree_with_eval<2>(client, "uam-mid", 3, seed);
  expect_states_agree_with_eval<3>(client, "uam-mid", 3, seed + 1);
  expect_states_agree_with_eval<2>(client, "sam", 2, seed + 2);
  expect_states_agree_with_eval<2>(client, "polyuam", 4, seed + 3);
  expect_states_agree_with_eval<3>(client, "bisam", 3, seed + 6);
  expect_states_agree_with_eval<3>(client, "uam-spline", 5, seed + 4);
  expect_states_agree_with_eval<2>(client, "uam-mid", 3, seed + 7, {0.0, 0.3, 1.0});
  expect_states_agree_with_eval<3>(client, "uam-spline", 4, seed + 8, {0.0, 0.2, 0.7, 1.0});
  // A comparison motion outside [0, 1], and a malformed line, are invalid input.
  sampling::ConfigurationSampler<2> s(seed + 5);
  json line = {
      {"method", "lerp"}, {"poses", poses_json<2>(world_poses<2>(s, 2))}, {"times", {1.5}}};
  EXPECT_EQ(post_json(client, "/api/state", line, 400)["reason"], "invalid-input");
  const auto bad = client.Post("/api/state", "{\"method\": \"sam\"", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(json::parse(bad->body)["reason"], "invalid-input");
}

// Each existence cell says what /api/eval says of the poses with the vertex at that cell.
TEST(ViewerServer, ExistenceCellsAgreeWithEvalAtTheirCentres) {
  RunningServer server(options("viewer-existence"));
  auto client = server.client();
  sampling::ConfigurationSampler<2> s(testing::test_seed() + 303);
  int both = 0;
  for (int trial = 0; trial < 6; ++trial) {
    auto poses = world_poses<2>(s, 3);
    // The last two grids are of uam-mid at key times, a search each cell: smaller.
    const bool keyed = trial >= 4;
    const int nx = keyed ? 9 : 23, ny = keyed ? 7 : 17;
    const double x0 = -3, x1 = 3.5, y0 = -2.5, y1 = 3;
    json request = {{"id", trial},
                    {"method", trial % 2 || keyed ? "uam-mid" : "bisam"},
                    {"poses", poses_json<2>(poses)},
                    {"times", json::array()},
                    {"drag", {{"pose", 1}, {"vertex", trial % 3}}},
                    {"grid", {{"x", {x0, x1}}, {"y", {y0, y1}}, {"nx", nx}, {"ny", ny}}}};
    if (keyed) request["key_times"] = {0.0, 0.3, 1.0};
    const json grid = post_json(client, "/api/existence", request);
    ASSERT_EQ(grid["cells"].size(), static_cast<std::size_t>(nx * ny));
    std::string lines;
    for (int row = 0; row < ny; ++row)
      for (int col = 0; col < nx; ++col) {
        poses[1].col(trial % 3) << x0 + (col + 0.5) * (x1 - x0) / nx,
            y0 + (row + 0.5) * (y1 - y0) / ny;
        json line = {
            {"method", request["method"]}, {"poses", poses_json<2>(poses)}, {"times", {0.5}}};
        if (keyed) line["key_times"] = request["key_times"];
        lines += line.dump() + "\n";
      }
    const auto eval = client.Post("/api/eval", lines, "application/x-ndjson");
    ASSERT_TRUE(eval);
    std::istringstream answers(eval->body);
    std::string answer;
    int cell = 0, existing = 0;
    for (; std::getline(answers, answer); ++cell) {
      const json a = json::parse(answer);
      const int code = grid["cells"][static_cast<std::size_t>(cell)].get<int>();
      const std::string legend = grid["legend"][static_cast<std::size_t>(code)];
      EXPECT_EQ(legend, a["exists"].get<bool>() ? "exists" : a["reason"].get<std::string>())
          << "cell " << cell;
      existing += code == 0;
    }
    EXPECT_EQ(cell, nx * ny);
    EXPECT_EQ(grid["existing"], existing);
    both += existing > 0 && existing < nx * ny;
  }
  EXPECT_GT(both, 0);  // some grid had cells of both kinds
  // A 3D grid needs its plane; a vertex that is not one is invalid input.
  sampling::ConfigurationSampler<3> s3(testing::test_seed() + 304);
  json request = {{"method", "uam-mid"},
                  {"poses", poses_json<3>(world_poses<3>(s3, 3))},
                  {"times", json::array()},
                  {"drag", {{"pose", 0}, {"vertex", 2}}},
                  {"grid", {{"x", {-1, 1}}, {"y", {-1, 1}}, {"nx", 4}, {"ny", 4}}}};
  EXPECT_EQ(post_json(client, "/api/existence", request, 400)["reason"], "invalid-input");
  request["plane"] = {{"origin", {0, 0, 0}}, {"u", {1, 0, 0}}, {"v", {0, 0.6, 0.8}}};
  EXPECT_EQ(post_json(client, "/api/existence", request)["cells"].size(), 16u);
  request["drag"]["vertex"] = 4;
  EXPECT_EQ(post_json(client, "/api/existence", request, 400)["reason"], "invalid-input");
}

TEST(ViewerServer, MeasuresSeparateTheUamFromTheBlend) {
  RunningServer server(options("viewer-measures"));
  auto client = server.client();
  sampling::ConfigurationSampler<2> s(testing::test_seed() + 305);
  const auto poses = world_poses<2>(s, 3);
  json line = {{"method", "uam-mid"}, {"poses", poses_json<2>(poses)}, {"times", json::array()}};
  const json uam = post_json(client, "/api/measures", line);
  if (!uam["exists"].get<bool>()) GTEST_SKIP() << "no UAM through these poses";
  EXPECT_LT(uam["local_acceleration_deviation_max"].get<double>(),
            1e-8 * (1 + uam["local_acceleration_mean_norm"].get<double>()));
  line["method"] = "bisam";  // two SAM spans: K jumps between them
  const json blend = post_json(client, "/api/measures", line);
  EXPECT_GT(blend["local_acceleration_deviation_max"].get<double>(), 1e-3);
  line["samples"] = 3;
  EXPECT_EQ(post_json(client, "/api/measures", line, 400)["reason"], "invalid-input");
  const auto methods = client.Get("/api/methods");
  ASSERT_TRUE(methods);
  EXPECT_EQ(json::parse(methods->body)["methods"].size(), uam::methods().size());
}

}  // namespace
}  // namespace uam

namespace uam {
namespace {

TEST(ViewerServer, ShapesAreReadAsUamAnimateReadsThem) {
  RunningServer server(options("viewer-shape"));
  auto client = server.client();
  const std::string svg =
      "<svg xmlns='http://www.w3.org/2000/svg'><g transform='translate(1 2)'>"
      "<path d='M 0 0 q 1 1 2 0 C 3 1 4 1 5 0 z'/></g></svg>";
  const auto res = client.Post("/api/shape?name=s.svg", svg, "text/plain");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const json answer = json::parse(res->body);
  EXPECT_EQ(answer["dimension"], 2);
  // The reader's own points: translate(1 2), relative q, y flipped into the world.
  EXPECT_EQ(answer["paths"][0][0], json::parse(R"(["M", 1.0, -2.0])"));
  EXPECT_EQ(answer["paths"][0][1], json::parse(R"(["Q", 2.0, -3.0, 3.0, -2.0])"));
  EXPECT_EQ(answer["paths"][0][2], json::parse(R"(["C", 4.0, -3.0, 5.0, -3.0, 6.0, -2.0])"));
  EXPECT_EQ(answer["paths"][0][3], json::parse(R"(["Z"])"));
  const auto mesh =
      client.Post("/api/shape?name=t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "text/plain");
  ASSERT_TRUE(mesh);
  ASSERT_EQ(mesh->status, 200);
  EXPECT_EQ(json::parse(mesh->body)["triangles"], json::parse("[[0, 1, 2]]"));
  for (const auto& [name, text, words] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"bad.svg", "<svg xmlns='http://www.w3.org/2000/svg'>\n<path d='M 0 nan'/></svg>",
            "bad.svg: line 2, <path>"},
           {"bad.obj", "v 0 0 0\nv 1 x 0\n", "bad.obj: line 2"},
           {"shape.stl", "solid\n", "unknown shape format"}}) {
    const auto refused = client.Post("/api/shape?name=" + name, text, "text/plain");
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 400);
    EXPECT_NE(json::parse(refused->body)["message"].get<std::string>().find(words),
              std::string::npos)
        << refused->body;
  }
}

TEST(ViewerServer, AnimationsAreWrittenAsUamAnimateWritesThem) {
  RunningServer server(options("viewer-animate"));
  auto client = server.client();
  const std::string line =
      R"({"method": "uam-mid", "poses": [[[0, 0], [1, 0], [0, 1]], [[1, 0], [2, 0.5], [1, 1]],)"
      R"( [[2, 1], [3, 1], [2, 2.5]]]})";
  const std::string sam =
      R"({"method": "sam", "poses": [[[0, 0], [1, 0], [0, 1]], [[2, 1], [3, 1], [2, 2.5]]]})";
  const std::string svg =
      "<svg xmlns='http://www.w3.org/2000/svg'><polygon points='0,0 1,0 0,-1'/></svg>";
  const auto post = [&](const std::string& request, const std::string& shape,
                        const std::string& name) {
    const httplib::MultipartFormDataItems items = {
        {"request", request, "request.json", "application/json"},
        {"shape", shape, name, "application/octet-stream"}};
    return client.Post("/api/animate", items);
  };
  const auto glb = post(R"({"lines": [)" + line + "," + sam +
                            R"(], "format": "glb", "frames": 12, "fps": 24, "fit": true})",
                        svg, "s.svg");
  ASSERT_TRUE(glb);
  ASSERT_EQ(glb->status, 200) << glb->body;
  EXPECT_EQ(glb->get_header_value("Content-Type"), "model/gltf-binary");
  ASSERT_GE(glb->body.size(), 20u);
  EXPECT_EQ(glb->body.substr(0, 4), "glTF");
  // The JSON chunk names a node pair per motion.
  EXPECT_NE(glb->body.find("\"motion uam-mid\""), std::string::npos);
  EXPECT_NE(glb->body.find("\"shape sam\""), std::string::npos);
  const auto animation =
      post(R"({"lines": [)" + line + R"(], "format": "svg", "frames": 5})", svg, "s.svg");
  ASSERT_TRUE(animation);
  ASSERT_EQ(animation->status, 200) << animation->body;
  EXPECT_NE(animation->body.find("@keyframes"), std::string::npos);
  for (const auto& [request, shape, name, words] :
       std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
           {R"({"lines": [)" + line + R"(], "format": "avi"})", svg, "s.svg", "format"},
           {R"({"lines": [)" + line + R"(], "frames": 1})", svg, "s.svg", "frames"},
           {R"({"lines": []})", svg, "s.svg", "lines"},
           {R"({"lines": [)" + line + R"(], "ranges": [[1, 0]]})", svg, "s.svg", "range"},
           {R"({"lines": [)" + line + "]}", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n", "t.obj", "3D"},
           {"not json", svg, "s.svg", "JSON"}}) {
    const auto refused = post(request, shape, name);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 400) << request;
    EXPECT_NE(json::parse(refused->body)["message"].get<std::string>().find(words),
              std::string::npos)
        << refused->body;
  }
  const auto not_a_form = client.Post("/api/animate", "{}", "application/json");
  ASSERT_TRUE(not_a_form);
  EXPECT_EQ(not_a_form->status, 400);
}

}  // namespace
}  // namespace uam
