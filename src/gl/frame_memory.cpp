// keepFrameMemory (include/illum/gl/context.h): glibc returns the top of its heap to the
// system once more than M_TRIM_THRESHOLD bytes are free there (128 KiB by default, raised
// dynamically only after large mmap'd blocks are freed). llvmpipe's per-frame scene memory
// (tens of MiB for a million triangles) then goes back every frame and is faulted in again
// on the next one.

#include "illum/gl/context.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace illum::gl {

void keepFrameMemory() {
#if defined(__GLIBC__)
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
#endif
}

}  // namespace illum::gl
