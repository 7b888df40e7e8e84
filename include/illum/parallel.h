#pragma once
// One parallel loop for the portable layers: TBB's when illum is built with it
// (ILLUM_WITH_TBB, the default on Debian), a plain loop otherwise (WebAssembly).

#include <functional>

namespace illum {

/// Calls body(i) once for every i in [begin, end), concurrently on several threads when built
/// with TBB, in increasing order otherwise; returns when all calls have. `body` must be safe to
/// call concurrently for distinct i, and write only what i owns: the result is then the same
/// either way.
void parallelFor(int begin, int end, const std::function<void(int)>& body);

}  // namespace illum
