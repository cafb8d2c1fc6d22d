#include "core/files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/error.h"

namespace fs = std::filesystem;

namespace sfnn {

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError(dir + ": cannot create output folder: " +
                  (ec ? ec.message() : std::string("not a folder")));
  }
}

void write_text_file(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path + ": cannot write: " + std::strerror(errno));
    out << content;
    out.flush();
    if (!out) throw IoError(path + ": write failed: " + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw IoError(path + ": cannot write: " + ec.message());
}

void require_readable_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw MissingInputError(what + " '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) {
    throw MissingInputError(what + " '" + path + "' is a folder, not a file");
  }
  if (!fs::is_regular_file(path, ec)) {
    throw MissingInputError(what + " '" + path + "' is not a regular file (a device, FIFO or socket)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MissingInputError(what + " '" + path + "' cannot be opened: " + std::strerror(errno));
}

std::string read_text_file(const std::string& path, const std::string& what,
                           std::uint64_t max_bytes) {
  require_readable_file(path, what);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw DataError(what + " '" + path + "' has " + std::to_string(size) +
                    " bytes; the limit is " + std::to_string(max_bytes));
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
