#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sfnn {

// Creates `dir` and its parents; throws IoError naming the folder if that fails.
void ensure_directory(const std::string& dir);
// `name` in folder `dir`.
std::string path_in(const std::string& dir, const std::string& name);
// The one way every output file is written: `write_temporary` writes a temporary file in the same
// folder (named ".tmp-<pid>-<n>-<file name>", so a library that picks its format by extension
// still sees it), which is renamed onto `path` only once it is whole. On any failure the
// temporary is removed and IoError names `path`; a reader never sees a half-written file.
void write_file_atomically(
    const std::string& path,
    const std::function<void(const std::string& temporary)>& write_temporary);
// write_file_atomically with `content` as the bytes (text or binary).
void write_text_file(const std::string& path, const std::string& content);
// Before a command writes into `dir`: creates it, removes `manifests` (files written last, whose
// presence says the outputs are whole) and then `outputs` of an earlier run ("scan_*" names every
// file starting "scan_"), and temporaries a killed run left. So a failed run never leaves its
// outputs beside another run's manifest, nor mixed with another run's files.
void prepare_output_folder(const std::string& dir, const std::vector<std::string>& manifests,
                           const std::vector<std::string>& outputs);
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
