#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace illum::cpu {

Progress::Progress(std::size_t total, bool enabled, std::string label)
    : total_(total), label_(std::move(label)), start_(std::chrono::steady_clock::now()) {
  if (enabled && total_ > 0 && isatty(STDERR_FILENO)) thread_ = std::thread([this] { run(); });
}

Progress::~Progress() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Progress::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; });
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (stop_) {
      if (shown_) draw(elapsed, true);
      return;
    }
    if (elapsed >= 1.0) draw(elapsed, false);  // short renders print nothing
  }
}

void Progress::draw(double elapsed, bool final) {
  const std::size_t done = final ? total_ : done_.load(std::memory_order_relaxed);
  const double f = static_cast<double>(done) / static_cast<double>(total_);
  const int width = 30, filled = static_cast<int>(f * width);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
  bar[width] = '\0';
  if (final) {
    std::fprintf(stderr, "\r%s [%s] 100%%  %.1f s          \n", label_.c_str(), bar, elapsed);
  } else {
    const double left = f > 0.0 ? elapsed * (1.0 - f) / f : 0.0;
    std::fprintf(stderr, "\r%s [%s] %3d%%  %.1f s, about %.0f s left   ", label_.c_str(), bar,
                 static_cast<int>(f * 100.0), elapsed, left + 0.5);
  }
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace illum::cpu
