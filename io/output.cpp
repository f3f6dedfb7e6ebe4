#include "io/output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <system_error>
#include <vector>

namespace uam {

namespace {

namespace fs = std::filesystem;

enum class Kind { kMissing, kRegular, kSpecial, kFolder };

constexpr int kMaxLinkHops = 40;  // as the kernel's MAXSYMLINKS

// What `path` is, following symbolic links; *resolved is the path to write (a link's target).
Kind kind_of(const std::string& path, std::string* resolved, std::string* error) {
  std::error_code ec;
  *resolved = path;
  // Follow the links by hand: a dangling link's target is the file to create.
  for (int hops = 0; fs::is_symlink(fs::symlink_status(*resolved, ec)); ++hops) {
    const fs::path link(*resolved), to = fs::read_symlink(link, ec);
    if (ec || hops == kMaxLinkHops) {
      *error = "cannot follow the link " + path + (ec ? ": " + ec.message() : ": too many links");
      return Kind::kFolder;
    }
    *resolved = (to.is_absolute() ? to : link.parent_path() / to).string();
  }
  const fs::file_status st = fs::status(*resolved, ec);
  if (!fs::exists(st)) return Kind::kMissing;
  if (fs::is_directory(st)) {
    *error = path + " is a folder, not a file";
    return Kind::kFolder;
  }
  return fs::is_regular_file(st) ? Kind::kRegular : Kind::kSpecial;
}

// The files written by the live ResultsRun (drivers may write from worker threads).
struct Written {
  std::mutex mutex;
  std::string folder;  // empty: no run is recording
  std::vector<std::string> files;
};
Written& written() {
  static Written w;
  return w;
}

void record_written(const std::string& path) {
  Written& w = written();
  const std::lock_guard<std::mutex> lock(w.mutex);
  if (w.folder.empty()) return;
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(path, ec), fs::absolute(w.folder, ec), ec);
  if (!ec && !rel.empty() && *rel.begin() != "..") w.files.push_back(rel.generic_string());
}

constexpr const char* kMarker = ".uam-incomplete";

std::string temporary_name(const std::string& target) {
  return target + ".tmp." + std::to_string(::getpid());
}

}  // namespace

bool OutputFile::open(const std::string& path, std::string* error) {
  std::string resolved;
  const Kind kind = kind_of(path, &resolved, error);
  if (kind == Kind::kFolder) return false;
  target_ = resolved;
  if (kind == Kind::kSpecial) {
    temporary_.clear();  // a FIFO or device: write through, never replace
    out_.open(target_, std::ios::binary | std::ios::out);
  } else {
    const fs::path t(target_);
    std::error_code ec;
    if (t.has_parent_path()) fs::create_directories(t.parent_path(), ec);
    if (ec) {
      *error = "cannot create folder " + t.parent_path().string() + ": " + ec.message();
      return false;
    }
    temporary_ = temporary_name(target_);
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
  }
  if (!out_) {
    *error = "cannot open " + (temporary_.empty() ? target_ : temporary_) + " for writing";
    temporary_.clear();
    return false;
  }
  return true;
}

bool OutputFile::commit(std::string* error) {
  out_.close();
  if (!out_) {
    *error = "cannot write " + target_ + (temporary_.empty() ? "" : " (via " + temporary_ + ")");
    return false;  // the destructor removes the temporary
  }
  if (temporary_.empty()) {
    record_written(target_);
    return true;
  }
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) {
    *error = "cannot rename " + temporary_ + " to " + target_ + ": " + ec.message();
    return false;
  }
  temporary_.clear();
  record_written(target_);
  return true;
}

OutputFile::~OutputFile() {
  if (temporary_.empty()) return;
  out_.close();
  std::error_code ec;
  fs::remove(temporary_, ec);
}

bool write_file_atomically(const std::string& path, const std::string& content,
                           std::string* error) {
  OutputFile file;
  if (!file.open(path, error)) return false;
  file.stream() << content;
  return file.commit(error);
}

ResultsRun::ResultsRun(const std::string& folder, const std::string& command, std::ostream& err)
    : folder_(folder), command_(command) {
  std::error_code ec;
  const fs::path marker = fs::path(folder) / kMarker;
  if (fs::exists(marker, ec)) {
    std::ifstream in(marker);
    std::string before;
    std::getline(in, before);
    err << "note: the previous run into " << folder << " (" << before
        << ") did not finish; files it wrote that this run does not rewrite are left as they "
           "were (manifest.json lists this run's)\n";
  }
  fs::create_directories(folder, ec);
  fs::remove(fs::path(folder) / "manifest.json", ec);
  std::ofstream(marker) << command << "\n";
  Written& w = written();
  const std::lock_guard<std::mutex> lock(w.mutex);
  w.folder = folder;
  w.files.clear();
  active_ = true;
}

bool ResultsRun::finish(std::string* error) {
  std::vector<std::string> files;
  {
    Written& w = written();
    const std::lock_guard<std::mutex> lock(w.mutex);
    files = w.files;
    w.folder.clear();
  }
  active_ = false;
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const nlohmann::json manifest = {
      {"command", command_},
      {"finished_unix_seconds", std::chrono::duration_cast<std::chrono::seconds>(now).count()},
      {"files", files}};
  if (!write_file_atomically((fs::path(folder_) / "manifest.json").string(),
                             manifest.dump(2) + "\n", error))
    return false;
  std::error_code ec;
  fs::remove(fs::path(folder_) / kMarker, ec);
  return true;
}

ResultsRun::~ResultsRun() {
  if (!active_) return;
  Written& w = written();
  const std::lock_guard<std::mutex> lock(w.mutex);
  w.folder.clear();  // the marker stays: this run did not finish
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

bool is_folder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

}  // namespace uam
