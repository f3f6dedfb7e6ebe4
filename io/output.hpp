// Where results go, and the exit statuses that say how a command ended (docs/reliability.md
// "Outputs" and "Exit statuses").
//
// A regular file (or a path that does not exist yet) is written under a temporary name and
// renamed into place, so that a driver that fails or is killed leaves no partial file under the
// final name. A symbolic link is followed and its target replaced the same way; the link stays.
// A FIFO or a device is written through, never replaced. A folder is refused.
#pragma once

#include <fstream>
#include <iosfwd>
#include <string>

namespace uam {

namespace exit_code {
inline constexpr int kOk = 0;
inline constexpr int kCheckFailed = 1;  // a check, map cell or cross-check pair failed
inline constexpr int kBadInput = 2;     // bad usage, or an input line that is invalid
inline constexpr int kIoError = 3;      // a file could not be read or written (stdout too)
inline constexpr int kOutOfMemory = 4;  // an allocation failed outside a per-line answer
}  // namespace exit_code

/// Writes `content` to `path` as above; creates parent folders. Returns false, with the reason
/// in *error, on failure.
bool write_file_atomically(const std::string& path, const std::string& content, std::string* error);

/// Whether two paths name the same existing file (same device and inode).
bool same_file(const std::string& a, const std::string& b);

/// Whether `path` is an existing folder.
bool is_folder(const std::string& path);

/// One run of a command into a results folder. While it lives, `<folder>/.uam-incomplete`
/// names the command; finish() replaces it by `<folder>/manifest.json`, the list of files this
/// run wrote. A run that is killed leaves the marker, so the folder says its set is incomplete,
/// and the next run into it says so on stderr. Files not in the manifest are older runs'.
class ResultsRun {
 public:
  ResultsRun(const std::string& folder, const std::string& command, std::ostream& err);
  ResultsRun(const ResultsRun&) = delete;
  ResultsRun& operator=(const ResultsRun&) = delete;
  ~ResultsRun();
  /// Writes the manifest and removes the marker; false, with the reason, on failure.
  bool finish(std::string* error);

 private:
  std::string folder_, command_;
  bool active_ = false;
};

/// A streamed output file with the semantics of write_file_atomically: open(), write to
/// stream(), then commit() renames it into place (regular files) or just flushes it (FIFOs,
/// devices). An output that is never committed leaves the old contents in place.
class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  bool open(const std::string& path, std::string* error);
  std::ofstream& stream() { return out_; }
  bool commit(std::string* error);

 private:
  std::ofstream out_;
  std::string target_, temporary_;  // temporary_ empty: written through
};

}  // namespace uam
