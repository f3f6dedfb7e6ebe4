// A deterministic split of one run into N shards (`--shard I/N`, I = 0 .. N-1), for a
// scheduler's job array: every shard draws the same configurations the unsharded run would have
// drawn at the same positions, so `uam merge` of all N shards writes what one run writes.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uam {

struct Shard {
  std::int64_t index = 0, count = 1;

  bool sharded() const { return count > 1; }
  /// Whether item k of a run (a chunk of configurations, or a slice) belongs to this shard:
  /// items are dealt round-robin, k mod N.
  bool owns(std::int64_t k) const { return k % count == index; }
  /// The range [begin, end) of n items that this shard owns when split into N contiguous
  /// blocks, the first n mod N one larger.
  std::int64_t begin(std::int64_t n) const {
    return index * (n / count) + std::min(index, n % count);
  }
  std::int64_t end(std::int64_t n) const { return Shard{index + 1, count}.begin(n); }
  /// "I/N".
  std::string name() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "I/N" with 0 <= I < N <= kMaxShards; nothing on any other text.
std::optional<Shard> parse_shard(std::string_view text);

/// Whether `shards`, read from the outputs to merge, are each of 0/N .. N-1/N exactly once;
/// else false with *error saying which is missing or repeated.
bool covers_every_shard(const std::vector<Shard>& shards, std::string* error);

/// The JSON a shard wrote to `path`, its shard appended to *shards; throws std::runtime_error
/// saying what is wrong (unreadable, not JSON, or not written by a --shard run).
nlohmann::json read_shard_output(const std::string& path, std::vector<Shard>* shards);

/// Reads the output of each shard at `paths` (read_shard_output) and hands it to `take` with its
/// index k in `paths`, which throws std::runtime_error on content that does not belong to the run;
/// then checks that the shards form the whole split (covers_every_shard). Returns the number of
/// shards, or 0 with the reason on `err` ("uam merge: PATH what").
std::int64_t read_every_shard(
    const std::vector<std::string>& paths,
    const std::function<void(const nlohmann::json& doc, std::size_t k)>& take, std::ostream& err);

/// The largest N accepted: far beyond a job array's size, and small enough that every count
/// stays exact in the JSON that shards write.
inline constexpr std::int64_t kMaxShards = 1 << 20;

}  // namespace uam
