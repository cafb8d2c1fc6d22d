#pragma once

// Scheduling a run's work: a thread team that takes tasks in order, and the progress line or
// bar a user watches while it runs.

#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/timer.h"

namespace sfnn::experiment {

// The threads for `--threads requested` (0: every core); throws UsageError naming the option.
int worker_count(int requested);

// Runs tasks 0..n-1 as task(i, worker) on `threads` threads, each taking the next index; the first
// exception stops the rest and is rethrown.
template <typename Task>
void parallel_for(int n, int threads, Task&& task) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&](int worker) {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n || failed) return;
      try {
        task(i, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// On a terminal a bar of what is done, running and the time left; elsewhere a line per item.
class Progress {
 public:
  Progress(int total, bool quiet, std::string what = "trials");
  void started() { ++running_; }
  // `item` is done: finished("trial", "girder_b sfnn start 3: 7 scans, found (manhole)").
  void finished(const std::string& item, const std::string& text);

 private:
  int total_;
  bool quiet_;
  bool terminal_;
  std::atomic<int> running_{0};
  int done_ = 0;
  std::mutex mutex_;
  Stopwatch clock_;
  std::string what_;
};

}  // namespace sfnn::experiment
