#include "study/schedule.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

#include "core/error.h"
#include "core/log.h"
#include "core/threads.h"

namespace sfnn::experiment {

int worker_count(int requested) {
  if (const std::string problem = thread_count_problem(requested); !problem.empty()) {
    throw UsageError("--threads: " + problem);
  }
  return thread_team(requested);
}

Progress::Progress(int total, bool quiet, std::string what)
    : total_(total), quiet_(quiet), terminal_(isatty(2) != 0), what_(std::move(what)) {}

void Progress::finished(const std::string& item, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  --running_;
  ++done_;
  if (quiet_) return;
  const double elapsed = clock_.seconds();
  const double left = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
  char line[256];
  if (terminal_) {
    const int width = 30;
    const int filled = total_ > 0 ? width * done_ / total_ : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::snprintf(line, sizeof line, "\r[%s] %d/%d %s, %d running, %.0f s left   ", bar.c_str(),
                  done_, total_, what_.c_str(), running_.load(), left);
    std::fputs(line, stderr);
    if (done_ == total_) std::fputs("\n", stderr);
  } else {
    std::snprintf(line, sizeof line, "%s %d/%d: %s", item.c_str(), done_, total_, text.c_str());
    log_info(line);
  }
}

}  // namespace sfnn::experiment
