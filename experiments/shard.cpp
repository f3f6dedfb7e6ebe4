#include "experiments/shard.hpp"

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

namespace uam {

std::optional<Shard> parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  Shard s;
  auto number = [](std::string_view digits, std::int64_t* value) {
    if (digits.empty()) return false;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), *value);
    return ec == std::errc() && end == digits.data() + digits.size();
  };
  if (!number(text.substr(0, slash), &s.index) || !number(text.substr(slash + 1), &s.count))
    return std::nullopt;
  if (s.count < 1 || s.count > kMaxShards || s.index < 0 || s.index >= s.count) return std::nullopt;
  return s;
}

bool covers_every_shard(const std::vector<Shard>& shards, std::string* error) {
  if (shards.empty()) {
    *error = "no shard outputs given";
    return false;
  }
  const std::int64_t n = shards.front().count;
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  for (const Shard& s : shards) {
    if (s.count != n) {
      *error = "shards of different splits: " + shards.front().name() + " and " + s.name();
      return false;
    }
    if (seen[static_cast<std::size_t>(s.index)]) {
      *error = "shard " + s.name() + " is given twice";
      return false;
    }
    seen[static_cast<std::size_t>(s.index)] = true;
  }
  for (std::int64_t i = 0; i < n; ++i) {
    if (!seen[static_cast<std::size_t>(i)]) {
      *error = "shard " + Shard{i, n}.name() + " is missing";
      return false;
    }
  }
  return true;
}

nlohmann::json read_shard_output(const std::string& path, std::vector<Shard>* shards) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot be read");
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) throw std::runtime_error("is not JSON");
  if (!doc.is_object() || !doc.contains("shard"))
    throw std::runtime_error("is not the output of a --shard run");
  shards->push_back(
      {doc["shard"]["index"].get<std::int64_t>(), doc["shard"]["count"].get<std::int64_t>()});
  return doc;
}

std::int64_t read_every_shard(
    const std::vector<std::string>& paths,
    const std::function<void(const nlohmann::json& doc, std::size_t k)>& take, std::ostream& err) {
  std::vector<Shard> shards;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    try {
      take(read_shard_output(paths[k], &shards), k);
    } catch (const std::exception& e) {
      err << "uam merge: " << paths[k] << " " << e.what() << "\n";
      return 0;
    }
  }
  std::string error;
  if (!covers_every_shard(shards, &error)) {
    err << "uam merge: " << error << "\n";
    return 0;
  }
  return static_cast<std::int64_t>(shards.size());
}

}  // namespace uam
