#pragma once

#include <string>

namespace sfnn {

// Creates `dir` and its parents; throws IoError naming the folder if that fails.
void ensure_directory(const std::string& dir);
// Writes `content` to `path` through a temporary file and a rename, so a reader never sees a
// half-written file; throws IoError naming the file.
void write_text_file(const std::string& path, const std::string& content);
// The whole file; throws MissingInputError naming it when it cannot be read.
std::string read_text_file(const std::string& path, const std::string& what);
// Throws MissingInputError "<what> '<path>' does not exist" unless `path` is a readable file.
void require_readable_file(const std::string& path, const std::string& what);
// `relative` resolved against the folder that holds `base_file` (absolute paths unchanged).
std::string resolve_relative_to(const std::string& base_file, const std::string& relative);

}  // namespace sfnn
