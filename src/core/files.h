#pragma once

#include <cstdint>
#include <string>

namespace sfnn {

// Creates `dir` and its parents; throws IoError naming the folder if that fails.
void ensure_directory(const std::string& dir);
// Writes `content` to `path` through a temporary file and a rename, so a reader never sees a
// half-written file; throws IoError naming the file.
void write_text_file(const std::string& path, const std::string& content);
// The largest config, URDF or table the project reads (README "Limits"); meshes have their own.
constexpr std::uint64_t kMaxTextFileBytes = std::uint64_t{64} << 20;
// The whole file (any bytes); throws MissingInputError naming it when it cannot be read, and
// DataError when it is larger than `max_bytes`.
std::string read_text_file(const std::string& path, const std::string& what,
                           std::uint64_t max_bytes = kMaxTextFileBytes);
// Throws MissingInputError "<what> '<path>' does not exist" unless `path` is a readable regular
// file: a folder, FIFO or device is refused before it is opened (opening a FIFO would block).
void require_readable_file(const std::string& path, const std::string& what);
// `relative` resolved against the folder that holds `base_file` (absolute paths unchanged).
std::string resolve_relative_to(const std::string& base_file, const std::string& relative);

}  // namespace sfnn
