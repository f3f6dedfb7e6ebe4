// Fuzz target: the output writers (io/output.hpp) on paths and contents an input
// chooses, inside a scratch folder: plain files, nested folders, links (dangling, to folders, in
// loops), FIFOs are left out (a write would block). Invariants: a write either succeeds and the
// file then holds exactly the content, or fails with a message and leaves an existing regular
// file's old content whole; no temporary file is left behind either way; a link stays a link.
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/output.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Names from a small alphabet, so that inputs meet each other's files and links.
std::string name_of(std::uint8_t b) {
  static const char* const kNames[] = {"a", "b", "c", "d/e", "d", "a/b", "..", "."};
  return kNames[b % 8];
}

bool leftovers(const fs::path& root) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (it->path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path root =
      fs::temp_directory_path() / ("uam-output-fuzz-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(root, ec);
  fs::create_directories(root, ec);
  std::size_t i = 0;
  auto next = [&]() -> std::uint8_t { return i < size ? data[i++] : 0; };
  const int steps = next() % 8;
  for (int s = 0; s < steps && i < size; ++s) {
    const std::uint8_t op = next();
    const fs::path target = root / name_of(next());
    if (op % 4 == 0) {  // a link to another name (perhaps dangling, a folder, or itself)
      fs::create_directories(target.parent_path(), ec);
      fs::create_symlink(root / name_of(next()), target, ec);
      continue;
    }
    if (op % 4 == 1) {  // a folder
      fs::create_directories(target, ec);
      continue;
    }
    const std::size_t length = next();
    const std::string content(reinterpret_cast<const char*>(data + i), std::min(length, size - i));
    i += content.size();
    const bool was_link = fs::is_symlink(fs::symlink_status(target, ec));
    const bool was_regular = fs::is_regular_file(target, ec);
    const std::string before = was_regular ? read(target) : std::string();
    std::string error;
    if (uam::write_file_atomically(target.string(), content, &error)) {
      if (!error.empty()) __builtin_trap();
      if (read(target) != content) __builtin_trap();
    } else {
      if (error.empty()) __builtin_trap();
      if (was_regular && read(target) != before) __builtin_trap();
    }
    if (was_link && !fs::is_symlink(fs::symlink_status(target, ec))) __builtin_trap();
    if (leftovers(root)) __builtin_trap();
  }
  fs::remove_all(root, ec);
  return 0;
}
