// POST /api/animate (viewer/api.hpp): the motions on screen carrying the loaded shape, written
// by <uam/animate.hpp> as `uam animate` writes them, and answered as the file's bytes.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <uam/animate.hpp>
#include <uam/engine.hpp>
#include <uam/eval.hpp>
#include <uam/shape.hpp>

#include "viewer/api.hpp"

namespace uam::viewer {
namespace {

using json = nlohmann::json;

ApiAnswer invalid(const std::string& message) {
  return {400, "application/json",
          json{{"exists", false}, {"reason", "invalid-input"}, {"message", message}}.dump(
              -1, ' ', false, json::error_handler_t::replace)};
}

const char* content_type(animate::Format format) {
  switch (format) {
    case animate::Format::kSvg:
      return "image/svg+xml";
    case animate::Format::kGlb:
      return "model/gltf-binary";
    case animate::Format::kGif:
      return "image/gif";
    case animate::Format::kMp4:
      return "video/mp4";
    case animate::Format::kPng:
      return "image/png";
  }
  return "application/octet-stream";
}

// A file of this process's own in the temporary folder, removed when it goes out of scope.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& extension) {
    static std::atomic<unsigned long> counter{0};
    path_ = std::filesystem::temp_directory_path() / ("uam-view-" + std::to_string(::getpid()) +
                                                      "-" + std::to_string(counter++) + extension);
  }
  ~TemporaryFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace

ApiAnswer answer_animation(const std::string& request_text, const std::string& shape_bytes,
                           const std::string& shape_name, Clock::time_point deadline) {
  const json request = json::parse(request_text, nullptr, false);
  if (!request.is_object()) return invalid("the request part is not a JSON object");
  const std::string format_name = request.value("format", std::string("glb"));
  const auto format = animate::format_of("animation." + format_name);
  if (!format) return invalid("format: one of svg, glb, gif, mp4, png, not '" + format_name + "'");
  const json lines = request.value("lines", json::array());
  if (!lines.is_array() || lines.empty() || lines.size() > kMaxAnimatedMotions)
    return invalid("lines: 1 to " + std::to_string(kMaxAnimatedMotions) + " `uam eval` lines");
  const json frames_field = request.value("frames", json(120));
  const json fps_field = request.value("fps", json(30.0));
  if (!frames_field.is_number_integer() || frames_field.get<long>() < animate::kMinFrames ||
      frames_field.get<long>() > kMaxAnimationFrames)
    return invalid("frames: an integer from " + std::to_string(animate::kMinFrames) + " to " +
                   std::to_string(kMaxAnimationFrames));
  if (!fps_field.is_number() || !(fps_field.get<double>() >= 1.0) ||
      !(fps_field.get<double>() <= 240.0))
    return invalid("fps: a number from 1 to 240");
  // The frames' times: each line's own range, one for all, or each motion's key times.
  const auto read_range = [](const json& r) -> std::optional<std::array<double, 2>> {
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
      return std::nullopt;
    return std::array<double, 2>{r[0].get<double>(), r[1].get<double>()};
  };
  std::vector<std::optional<std::array<double, 2>>> ranges(lines.size());
  if (request.contains("ranges")) {
    const json& rs = request["ranges"];
    if (!rs.is_array() || rs.size() != lines.size())
      return invalid("ranges: one [first, last] per line");
    for (std::size_t i = 0; i < rs.size(); ++i)
      if (!(ranges[i] = read_range(rs[i])))
        return invalid("ranges: each one [first, last], the times of the first and last frames");
  } else if (request.contains("range")) {
    const auto range = read_range(request["range"]);
    if (!range) return invalid("range: [first, last], the times of the first and last frames");
    ranges.assign(lines.size(), range);
  }
  const bool fit = request.value("fit", false);

  const Result<shape::Shape> shape = shape::read_shape_text(shape_bytes, shape_name);
  if (!shape) return invalid(shape.failure().message);
  std::vector<animate::SampledAnimation> motions;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    json with_times = lines[i];
    if (with_times.is_object() && !with_times.contains("times"))
      with_times["times"] = json::array({0.0});
    std::string id, error;
    const auto r = read_eval_request(with_times.dump(), &id, &error);
    if (!r) return invalid("a line: " + error);
    const Result<SolvedMotion> motion = solve(r->problem);
    if (!motion)
      return invalid("no " + r->problem.method + " motion through these poses: " +
                     reason_name(motion.failure().reason) + ": " + motion.failure().message);
    const shape::Shape placed =
        fit ? shape::fitted_to_pose(*shape, r->problem.poses.front()) : *shape;
    auto sampled = animate::sample_animation(*motion, placed, frames_field.get<int>(),
                                             fps_field.get<double>(), ranges[i]);
    if (!sampled) return invalid(r->problem.method + ": " + sampled.failure().message);
    motions.push_back(std::move(*sampled));
  }
  if (Clock::now() > deadline)
    return {503, "application/json",
            json{{"exists", false},
                 {"reason", "timeout"},
                 {"message",
                  "the request ran past its time limit (uam view --request-seconds) "
                  "before the animation was written"}}
                .dump()};
  const TemporaryFile file("." + format_name);
  std::string error;
  if (!animate::write_animation(motions, file.path(), {}, &error))
    return {500, "application/json", json{{"message", error}}.dump()};
  std::ifstream in(file.path(), std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) return {500, "application/json", json{{"message", "cannot read the animation"}}.dump()};
  return {200, content_type(*format), bytes.str()};
}

}  // namespace uam::viewer
