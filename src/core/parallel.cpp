// illum::parallelFor on TBB, or a plain loop without it (see illum/parallel.h).

#include "illum/parallel.h"

#if ILLUM_WITH_TBB
#include <tbb/parallel_for.h>
#endif

namespace illum {

void parallelFor(int begin, int end, const std::function<void(int)>& body) {
#if ILLUM_WITH_TBB
  tbb::parallel_for(begin, end, [&](int i) { body(i); });
#else
  for (int i = begin; i < end; ++i) body(i);
#endif
}

}  // namespace illum
