#include "experiments/output.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace uam {

bool write_file_atomically(const std::string& path, const std::string& content,
                           std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) {
    *error = "cannot create folder " + target.parent_path().string() + ": " + ec.message();
    return false;
  }
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      *error = "cannot write " + tmp.string();
      return false;
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    *error = "cannot rename " + tmp.string() + " to " + target.string();
    return false;
  }
  return true;
}

}  // namespace uam
