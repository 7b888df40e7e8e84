#pragma once
// Opening an input file that must be a regular file (meshes, images): a device such as
// /dev/zero would be read without end, and a FIFO waited on.

#include <cstdint>
#include <cstdio>
#include <string>

namespace illum {

/// Opens `path` for reading if it is a regular file and sets `size` to its size in bytes;
/// otherwise throws InputError `path: <what>: reason` (`what` as "cannot read file").
std::FILE* openRegularFile(const std::string& path, const char* what, std::uint64_t& size);

}  // namespace illum
