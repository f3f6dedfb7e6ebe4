// `uam view`'s API as the page uses it, on 2D poses of the generic regime:
//   viewer-trails/direct     answer_eval on the page's trail request (sam, uam-rest and uam-mid,
//                            121 times each), in process
//   viewer-trails/http       the same body POSTed to /api/eval on loopback (one kept connection)
//   viewer-existence/http    a 64 x 48 uam-mid existence grid for a dragged vertex over HTTP
// A drag frame costs one of each over HTTP: docs/performance.md compares it with a 60 Hz frame.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <thread>

#include "bench/inputs.hpp"
#include "viewer/api.hpp"
#include "viewer/server.hpp"

// After Eigen: httplib.h brings <resolv.h>, whose macro _res would rename a parameter of Eigen.
#include <httplib.h>

namespace uam::bench {
namespace {

constexpr int kTrailSamples = 121;  // frames of a trail (viewer/assets/app.js TRAIL_SAMPLES)

std::string poses_text(const std::vector<Vertices<2>>& poses) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (std::size_t p = 0; p < poses.size(); ++p) {
    s << (p ? ", [" : "[");
    for (int i = 0; i < 3; ++i)
      s << (i ? ", [" : "[") << poses[p](0, i) << ", " << poses[p](1, i) << "]";
    s << "]";
  }
  return s.str() + "]";
}

std::string times_text() {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (int i = 0; i < kTrailSamples; ++i)
    s << (i ? ", " : "") << static_cast<double>(i) / (kTrailSamples - 1);
  return s.str() + "]";
}

const std::vector<Vertices<2>>& configuration() {
  static const auto set = pose_set<2>(Method::kUamMid, sampling::Regime::kGeneric);
  return set.front();
}

const std::string& trails_body() {
  static const std::string body = [] {
    const auto& p = configuration();
    const std::string two = poses_text({p[0], p[2]}), three = poses_text(p);
    std::string b;
    for (const char* m : {"sam", "uam-rest", "uam-mid"})
      b += std::string("{\"id\": \"") + m + "\", \"method\": \"" + m +
           "\", \"poses\": " + (std::string(m) == "uam-mid" ? three : two) +
           ", \"times\": " + times_text() + "}\n";
    return b;
  }();
  return body;
}

const std::string& existence_body() {
  static const std::string body =
      "{\"method\": \"uam-mid\", \"poses\": " + poses_text(configuration()) +
      ", \"times\": [], \"drag\": {\"pose\": 1, \"vertex\": 0}, \"grid\": {\"x\": [-3, 3], "
      "\"y\": [-2.25, 2.25], \"nx\": 64, \"ny\": 48}}";
  return body;
}

// A server on a free loopback port for the benchmark's lifetime, serving an empty asset folder.
class LoopbackServer {
 public:
  LoopbackServer() : server_(options()) {
    std::string error;
    if (!server_.bind(&error)) throw std::runtime_error(error);
    thread_ = std::thread([this] { server_.run(); });
  }
  ~LoopbackServer() {
    server_.stop();
    thread_.join();
  }
  int port() const { return server_.port(); }

 private:
  static viewer::ServerOptions options() {
    viewer::ServerOptions o;
    o.port = 0;
    o.assets = viewer::find_assets("");
    return o;
  }
  viewer::Server server_;
  std::thread thread_;
};

void BM_TrailsDirect(benchmark::State& state) {
  const auto far = viewer::Clock::now() + std::chrono::hours(1);
  for (auto _ : state) {
    auto answer = viewer::answer_eval(trails_body(), far);
    benchmark::DoNotOptimize(answer);
  }
}
BENCHMARK(BM_TrailsDirect)->Name("viewer-trails/direct")->Unit(benchmark::kMicrosecond);

void BM_Http(benchmark::State& state, const char* path, const std::string& (*body)(),
             const char* type) {
  LoopbackServer server;
  httplib::Client client("127.0.0.1", server.port());
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);  // as browsers do
  for (auto _ : state) {
    auto res = client.Post(path, body(), type);
    if (!res || res->status != 200) {
      state.SkipWithError("the request failed");
      break;
    }
    benchmark::DoNotOptimize(res->body);
  }
}
BENCHMARK_CAPTURE(BM_Http, trails, "/api/eval", &trails_body, "application/x-ndjson")
    ->Name("viewer-trails/http")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Http, existence, "/api/existence", &existence_body, "application/json")
    ->Name("viewer-existence/http")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace uam::bench
