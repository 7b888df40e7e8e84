#pragma once
// What the fuzz harnesses share: a scratch folder of the process for the files the readers
// take by path, and the policy on exceptions.
//
// Policy: bad input throwing illum::InputError is expected, and so is std::bad_alloc (memory
// is bounded by the fuzzer's -rss_limit_mb / -malloc_limit_mb, which report huge allocations
// themselves). Everything else is a finding: a crash, a sanitizer report, a hang (-timeout) or
// any other exception, which the harness lets escape (libFuzzer and replay_main.cpp report it).
//
// The harnesses build both with libFuzzer (build-fuzz/, clang, -fsanitize=fuzzer) and, with
// replay_main.cpp, as ordinary programs of the GCC build that replay tests/fuzz/regressions/.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>

#include "illum/error.h"

namespace illum_fuzz {

/// A folder of this process ($ILLUM_FUZZ_TMP, else $TMPDIR, else /tmp, then
/// illum-fuzz-XXXXXX), removed when the process exits normally.
inline const std::string& scratchDir() {
  static const std::string dir = [] {
    const char* base = std::getenv("ILLUM_FUZZ_TMP");
    if (!base || !*base) base = std::getenv("TMPDIR");
    if (!base || !*base) base = "/tmp";
    std::error_code ec;
    std::filesystem::create_directories(base, ec);
    std::string pattern = std::string(base) + "/illum-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) {
      std::perror("illum-fuzz: mkdtemp");
      std::abort();
    }
    static std::string removeAtExit;
    removeAtExit = pattern;
    std::atexit([] {
      std::error_code e;
      std::filesystem::remove_all(removeAtExit, e);
    });
    return pattern;
  }();
  return dir;
}

/// Writes the bytes to scratchDir()/name (replacing it) and returns its path.
inline std::string writeScratch(const std::string& name, const std::uint8_t* data,
                                std::size_t size) {
  const std::string path = scratchDir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(("illum-fuzz: " + path).c_str());
    std::abort();
  }
  if (size && std::fwrite(data, 1, size, f) != size) {
    std::perror(("illum-fuzz: " + path).c_str());
    std::abort();
  }
  std::fclose(f);
  return path;
}

/// Runs f(); InputError and bad_alloc are expected outcomes (returns false), anything else
/// escapes to the caller. Returns true when f() completed.
template <class F>
bool expectingInputErrors(F&& f) {
  try {
    f();
    return true;
  } catch (const illum::InputError&) {
    return false;
  } catch (const std::bad_alloc&) {
    return false;
  }
}

/// True when the environment variable is set to something other than "" or "0".
inline bool envFlag(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::string(v) != "0";
}

}  // namespace illum_fuzz
