#pragma once
// A progress bar on stderr for long work: shown only on a terminal and only once the work
// has lasted about a second, with the percentage done and an estimate of the time left.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace illum::cpu {

class Progress {
 public:
  /// `total` units of work; nothing is printed unless `enabled` and stderr is a terminal.
  Progress(std::size_t total, bool enabled, std::string label = "rendering");
  ~Progress();
  /// Marks `n` more units done (thread-safe).
  void advance(std::size_t n = 1) { done_.fetch_add(n, std::memory_order_relaxed); }

 private:
  void run();
  void draw(double elapsed, bool final);
  std::size_t total_;
  std::string label_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  bool shown_ = false;
  std::thread thread_;
};

}  // namespace illum::cpu
