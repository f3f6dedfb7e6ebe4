// Result files are written under a temporary name and renamed into place, so that a driver
// that fails leaves no partial file behind.
#pragma once

#include <string>

namespace uam {

/// Writes `content` to `path` (via path + ".tmp" and a rename); creates parent folders.
/// Returns false, with the reason in *error, on failure.
bool write_file_atomically(const std::string& path, const std::string& content, std::string* error);

}  // namespace uam
