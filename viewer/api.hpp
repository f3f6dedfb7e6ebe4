// The JSON API of `uam view` (docs/viewer.md), apart from HTTP: each function takes a request
// body and answers it. The body of every endpoint but /api/eval is one `uam eval` line (read as
// `uam eval` reads it, include/uam/eval.hpp) with the endpoint's own fields beside it.
//   /api/eval       lines of `uam eval` -> its answers, the same bytes (application/x-ndjson)
//   /api/state      F, F', F'' at the line's times -> vertices, their velocities and
//                   accelerations, and the local acceleration F^-1 F''
//   /api/existence  + "drag": {"pose": i, "vertex": j}, "grid": {"x": [lo, hi], "y": [lo, hi],
//                   "nx": n, "ny": m} (+ in 3D "plane": {"origin", "u", "v"}) -> whether the
//                   motion exists with that vertex moved to each cell's centre
//   /api/measures   the measures of `uam compare` (analysis/measures.hpp) of the line's motion
//   /api/methods    the methods and how many poses each takes
//   /api/shape      a shape file's bytes (?name=FILE.svg, .obj or .ply: the format) -> its paths or
//                   mesh in world coordinates, read by <uam/shape.hpp> as `uam animate` reads it
//   /api/animate    multipart: "request" {"lines": [`uam eval` lines], "format": "glb" (svg, gif,
//                   mp4, png), "frames", "fps", "range": [t0, t1] or "ranges": one per line, "fit"}
//                   and "shape" (a shape file) -> the animation's file, written by
//                   <uam/animate.hpp> as `uam animate` writes it (several motions together)
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace uam::viewer {

using Clock = std::chrono::steady_clock;

struct ApiAnswer {
  int status = 200;  // 200, 400 (invalid input), 503 (past the deadline)
  std::string content_type = "application/json";
  std::string body;
};

/// Largest existence grid, cells per axis: 256 x 256 solves stay well inside a second for the
/// closed forms, and finer than the pixels the overlay is drawn with.
inline constexpr int kMaxGridCells = 256;
/// Largest number of measure samples per smooth piece a request may ask for (the default is
/// kDefaultSamplesPerPiece); the measures' cost is linear in it.
inline constexpr int kMaxMeasureSamples = 5000;
/// Lines of /api/eval answered between two looks at the deadline: a few milliseconds of work.
inline constexpr std::size_t kEvalLinesPerDeadlineCheck = 64;

ApiAnswer answer_eval(const std::string& body, Clock::time_point deadline);
ApiAnswer answer_state(const std::string& body, Clock::time_point deadline);
ApiAnswer answer_existence(const std::string& body, Clock::time_point deadline);
ApiAnswer answer_measures(const std::string& body, Clock::time_point deadline);
ApiAnswer answer_methods();
/// {"name", "dimension", "paths": [[["M", x, y], ["C", x1, y1, x2, y2, x, y], ["Z"], ...], ...]}
/// (commands M, L, Q, C, Z, absolute) or {"name", "dimension": 3, "vertices": [[x, y, z], ...],
/// "triangles": [[i, j, k], ...]}; 400 with the reader's message (file and line) if it does not
/// read.
ApiAnswer answer_shape(const std::string& text, const std::string& name);

/// Motions in one animation download: the page shows at most one of each method.
inline constexpr std::size_t kMaxAnimatedMotions = 32;
/// Frames of an animation download: 40 s at 30 fps; a video of them is written in seconds, so
/// that one download does not hold a worker thread for long.
inline constexpr long kMaxAnimationFrames = 1200;
/// The animation of `request_text`'s lines carrying the shape in `shape_bytes` (a file named
/// `shape_name`: its extension is the format), as the bytes of the file; 400 with the reason.
ApiAnswer answer_animation(const std::string& request_text, const std::string& shape_bytes,
                           const std::string& shape_name, Clock::time_point deadline);

}  // namespace uam::viewer
