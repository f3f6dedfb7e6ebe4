// `uam eval` against the solver it wraps, on the same 2D uam-mid cases with 3 times each:
//   eval-line/plain     one line through eval_line (plain-line reader, answer printed)
//   eval-line/json      the same line through the JSON reader alone (the reader before the
//                       plain one)
//   solve-evaluate      the solve and the 3 evaluations alone, no text
//   python-batch-loop   the same on bench/python_batch.py's poses, into one array
//   run-eval/<threads>  run_eval over 4096 lines in a stream (batched, in parallel)
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <uam/eval.hpp>
#include <vector>

#include "bench/inputs.hpp"

namespace uam::bench {
namespace {

constexpr double kTimes[] = {0.25, 0.5, 0.75};

const std::vector<std::vector<Vertices<2>>>& cases() {
  static const auto set = pose_set<2>(Method::kUamMid, sampling::Regime::kGeneric);
  return set;
}

// The eval line of each case, its numbers to 17 digits as a client would print them.
const std::vector<std::string>& lines() {
  static const std::vector<std::string> out = [] {
    std::vector<std::string> l;
    int id = 0;
    for (const auto& poses : cases()) {
      std::ostringstream s;
      s.precision(17);
      s << "{\"id\": " << id++ << ", \"method\": \"uam-mid\", \"poses\": [";
      for (std::size_t p = 0; p < poses.size(); ++p) {
        s << (p ? ", [" : "[");
        for (int i = 0; i < 3; ++i)
          s << (i ? ", [" : "[") << poses[p](0, i) << ", " << poses[p](1, i) << "]";
        s << "]";
      }
      s << "], \"times\": [0.25, 0.5, 0.75]}";
      l.push_back(s.str());
    }
    return l;
  }();
  return out;
}

template <bool kPlain>
void BM_EvalLine(benchmark::State& state) {
  const auto& l = lines();
  std::size_t i = 0;
  bool invalid = false, exists = false;
  for (auto _ : state) {
    auto answer = kPlain ? eval_line(l[i], &invalid, &exists)
                         : eval_line_by_json_reader(l[i], &invalid, &exists);
    benchmark::DoNotOptimize(answer);
    if (++i == l.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EvalLine<true>)->Name("eval-line/plain");
BENCHMARK(BM_EvalLine<false>)->Name("eval-line/json");

void BM_SolveEvaluate(benchmark::State& state) {
  const auto& c = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto m = solve<2>(Method::kUamMid, c[i]);
    if (m)
      for (double t : kTimes) {
        auto v = m->vertices(t);
        benchmark::DoNotOptimize(v);
      }
    if (++i == c.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveEvaluate)->Name("solve-evaluate");

// The C++ loop that bench/python_batch.py holds uam.vertices_many against: the same poses
// (python_batch_poses), each solved and its vertices at the 3 times written to one array,
// through the public API.
void BM_PythonBatchLoop(benchmark::State& state) {
  static const auto batch = [] {
    std::vector<std::vector<Vertices<2>>> b;
    for (int i = 0; i < kPythonBatchSize; ++i) b.push_back(python_batch_poses(i));
    return b;
  }();
  std::vector<Vertices<2>> out(batch.size() * std::size(kTimes));
  std::size_t i = 0;
  std::int64_t solved = 0;
  for (auto _ : state) {
    const auto m = solve<2>(Method::kUamMid, batch[i]);
    if (m) {
      ++solved;
      for (std::size_t j = 0; j < std::size(kTimes); ++j)
        out[i * std::size(kTimes) + j] = m->vertices(kTimes[j]);
    }
    if (++i == batch.size()) i = 0;
  }
  benchmark::DoNotOptimize(out.data());
  state.SetItemsProcessed(state.iterations());
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PythonBatchLoop)->Name("python-batch-loop");

// run_eval on all cores: 4096 lines per iteration, real time.
void BM_RunEval(benchmark::State& state) {
  std::string input;
  for (int k = 0; k < 4096; ++k)
    input += lines()[static_cast<std::size_t>(k) % lines().size()] + "\n";
  for (auto _ : state) {
    std::istringstream in(input);
    std::ostringstream out;
    const EvalSummary s = run_eval(in, out);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations() * 4096);
}
BENCHMARK(BM_RunEval)->Name("run-eval")->UseRealTime();

}  // namespace
}  // namespace uam::bench
