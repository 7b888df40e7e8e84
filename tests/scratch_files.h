#pragma once
// Scratch files of the tests, under ILLUM_TEST_TMP/<folder>/ (one folder a test file).

#include <filesystem>
#include <fstream>
#include <string>

namespace illum::test {

/// The path of `name` in the test file's scratch folder, which is created.
inline std::string scratchPath(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(ILLUM_TEST_TMP) / folder;
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

/// Writes `bytes` to scratchPath(folder, name) and returns that path.
inline std::string writeScratch(const std::string& folder, const std::string& name,
                                const std::string& bytes) {
  const std::string path = scratchPath(folder, name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace illum::test
