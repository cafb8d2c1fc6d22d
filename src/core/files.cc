#include "core/files.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/error.h"

namespace fs = std::filesystem;

namespace sfnn {
namespace {

constexpr const char* kTemporaryPrefix = ".tmp-";

}  // namespace

std::string path_in(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError(dir + ": cannot create output folder: " +
                  (ec ? ec.message() : std::string("not a folder")));
  }
}

void write_file_atomically(
    const std::string& path,
    const std::function<void(const std::string& temporary)>& write_temporary) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const std::string temporary =
      (target.parent_path() / (kTemporaryPrefix + std::to_string(getpid()) + "-" +
                               std::to_string(counter++) + "-" + target.filename().string()))
          .string();
  std::error_code ec;
  try {
    write_temporary(temporary);
    if (!fs::is_regular_file(temporary, ec))
      throw IoError(path + ": cannot write: nothing was written");
    fs::rename(temporary, path, ec);
    if (ec) throw IoError(path + ": cannot write: " + ec.message());
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
}

void write_text_file(const std::string& path, const std::string& content) {
  write_file_atomically(path, [&](const std::string& temporary) {
    FILE* out = std::fopen(temporary.c_str(), "wb");
    if (!out) throw IoError(path + ": cannot write: " + std::strerror(errno));
    const bool written = std::fwrite(content.data(), 1, content.size(), out) == content.size() &&
                         std::fflush(out) == 0;
    const int error = errno;
    const bool closed = std::fclose(out) == 0;
    if (!written || !closed) {
      throw IoError(path + ": write failed: " + std::strerror(written ? errno : error));
    }
  });
}

void prepare_output_folder(const std::string& dir, const std::vector<std::string>& manifests,
                           const std::vector<std::string>& outputs) {
  ensure_directory(dir);
  std::error_code ec;
  auto remove = [&](const fs::path& file) {
    fs::remove(file, ec);
    if (ec)
      throw IoError(file.string() + ": cannot remove the earlier run's file: " + ec.message());
  };
  for (const std::string& name : manifests) remove(fs::path(dir) / name);
  std::vector<std::string> prefixes = {kTemporaryPrefix};
  for (const std::string& name : outputs) {
    if (!name.empty() && name.back() == '*')
      prefixes.push_back(name.substr(0, name.size() - 1));
    else
      remove(fs::path(dir) / name);
  }
  std::vector<fs::path> matching;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    for (const std::string& prefix : prefixes) {
      if (file.rfind(prefix, 0) == 0 && entry.is_regular_file()) matching.push_back(entry.path());
    }
  }
  for (const fs::path& file : matching) remove(file);
}

void require_readable_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw MissingInputError(what + " '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) {
    throw MissingInputError(what + " '" + path + "' is a folder, not a file");
  }
  if (!fs::is_regular_file(path, ec)) {
    throw MissingInputError(what + " '" + path +
                            "' is not a regular file (a device, FIFO or socket)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw MissingInputError(what + " '" + path + "' cannot be opened: " + std::strerror(errno));
}

std::string read_text_file(const std::string& path, const std::string& what,
                           std::uint64_t max_bytes) {
  require_readable_file(path, what);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw DataError(what + " '" + path + "' has " + std::to_string(size) + " bytes; the limit is " +
                    std::to_string(max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw MissingInputError(what + " '" + path + "' cannot be read");
  return text;
}

std::string resolve_relative_to(const std::string& base_file, const std::string& relative) {
  const fs::path rel(relative);
  if (rel.is_absolute()) return relative;
  return (fs::path(base_file).parent_path() / rel).lexically_normal().string();
}

}  // namespace sfnn
