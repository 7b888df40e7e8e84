#pragma once
// libg3x's snapshots: files named after the program and the time, in the current folder.

#include <string>

#include "illum/image.h"

namespace illum {

/// libg3x's snapshot name `<name>-YYMMDD-HHMM.NN.<ext>` with the first NN (00..99) free in
/// the current folder.
std::string snapshotName(const std::string& name, const std::string& ext);
/// Writes a snapshot under that name, as PNG for ext "png" and JPEG otherwise; returns the
/// file name. Throws InputError when it cannot be written.
std::string saveSnapshot(const Image8& img, const std::string& name, const std::string& ext);

}  // namespace illum
