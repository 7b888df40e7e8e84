// keepFrameMemory: memory freed at the top of the heap stays in the process.

#include <gtest/gtest.h>

#include <vector>

#include "illum/gl/context.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

TEST(FrameMemory, FreedMemoryStaysInTheProcess) {
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "glibc's own allocator only";
#else
  illum::gl::keepFrameMemory();
  // 64 MiB in small blocks (from the heap, not mmap), as a frame's scene memory, then freed:
  // glibc's default would hand the top of the heap back at once (128 KiB threshold).
  std::vector<char*> blocks;
  for (int i = 0; i < 64 * 64; ++i) blocks.push_back(static_cast<char*>(std::malloc(16 * 1024)));
  for (char* b : blocks) b[0] = 1;
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
  EXPECT_GT(mallinfo2().keepcost, 32u * 1024 * 1024);
#endif
}
