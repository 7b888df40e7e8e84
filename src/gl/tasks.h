#pragma once
// The gl layer's parallel loops: TBB's natively, plain loops in a WebAssembly build (no
// threads there: docs/web.md). Each task writes only what its range owns, so the results do
// not depend on the split.

#include <cstddef>

#if !defined(__EMSCRIPTEN__)
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>
#endif

namespace illum::tasks {

#if !defined(__EMSCRIPTEN__)

/// A range of indices [begin(), end()), as handed to one task.
using Range = tbb::blocked_range<std::size_t>;
/// Calls body(r) for ranges r covering [begin, end), each at least `grain` long where it can,
/// concurrently (tbb::parallel_for).
template <class Body>
void forRanges(std::size_t begin, std::size_t end, std::size_t grain, const Body& body) {
  tbb::parallel_for(Range(begin, end, grain), body);
}
/// One T per thread (tbb::enumerable_thread_specific): local(), and iteration over all.
template <class T>
using PerThread = tbb::enumerable_thread_specific<T>;
/// Runs tasks beside the calling thread: run(f), then wait() for all (tbb::task_group).
using TaskGroup = tbb::task_group;

#else

/// A range of indices [begin(), end()), as handed to one task.
class Range {
 public:
  Range(std::size_t b, std::size_t e) : b_(b), e_(e) {}
  std::size_t begin() const { return b_; }
  std::size_t end() const { return e_; }

 private:
  std::size_t b_, e_;
};
/// Calls body(Range(begin, end)) once, on this thread (nothing for an empty range).
template <class Body>
void forRanges(std::size_t begin, std::size_t end, std::size_t /*grain*/, const Body& body) {
  if (begin < end) body(Range(begin, end));
}
/// One T (a single thread): local(), and iteration over it.
template <class T>
class PerThread {
 public:
  T& local() { return one_; }
  const T* begin() const { return &one_; }
  const T* end() const { return &one_ + 1; }

 private:
  T one_{};
};
/// Runs each task at once, on this thread.
class TaskGroup {
 public:
  template <class F>
  void run(F&& f) {
    f();
  }
  void wait() {}
};

#endif

}  // namespace illum::tasks
