#include "core/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace sfnn {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::kInfo)};
std::mutex g_mutex;

void emit(LogLevel level, const char* prefix, const std::string& message) {
  if (static_cast<int>(level) > g_level.load()) return;
  const std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "%s%s\n", prefix, message.c_str());
}
}  // namespace

void set_log_level(LogLevel level) { g_level.store(static_cast<int>(level)); }
LogLevel log_level() { return static_cast<LogLevel>(g_level.load()); }

void log_warning(const std::string& message) { emit(LogLevel::kWarning, "warning: ", message); }
void log_info(const std::string& message) { emit(LogLevel::kInfo, "", message); }
void log_debug(const std::string& message) { emit(LogLevel::kDebug, "debug: ", message); }

}  // namespace sfnn
