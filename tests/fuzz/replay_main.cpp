// The replay driver: a harness's LLVMFuzzerTestOneInput as an ordinary program (the GCC build,
// no libFuzzer), run on each file given and on each file of each folder given (sorted; names
// starting with '.' or ending in ".md" are skipped, so a folder may hold its .gitkeep and
// notes). Each input runs in a child process of its own, with a time limit, so that every
// input that crashes, hangs or throws is reported, not only the first.
//
//   fuzz_replay_<harness> [--timeout=SECONDS] [--no-fork] PATH...
//
// Exit status 0 when every input passes (also when the folders are empty), 1 when one or more
// fail: a signal (crash, sanitizer abort), a non-zero exit, an exception escaping the
// harness (anything but InputError and bad_alloc, which the harnesses catch), or the time
// limit (default 60 s). 2 for a bad usage or a path that does not exist.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace fs = std::filesystem;

namespace {

bool skipped(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.empty() || name[0] == '.' ||
         (name.size() > 3 && name.substr(name.size() - 3) == ".md");
}

// Runs the harness on one file in this process; the exit status of a child.
int runOne(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read: %s\n", path.c_str(), std::strerror(errno));
    return 2;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  try {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: uncaught exception: %s\n", path.c_str(), e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "%s: uncaught exception of an unknown type\n", path.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int timeout = 60;
  bool fork = true;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--timeout=", 0) == 0) {
      timeout = std::atoi(a.c_str() + 10);
    } else if (a == "--no-fork") {
      fork = false;
    } else if (a.rfind("--", 0) == 0) {
      std::fprintf(stderr, "usage: %s [--timeout=SECONDS] [--no-fork] FILE-OR-FOLDER...\n",
                   argv[0]);
      return 2;
    } else {
      std::error_code ec;
      if (fs::is_directory(a, ec)) {
        std::vector<std::string> inFolder;
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(a, ec))
          if (e.is_regular_file() && !skipped(e.path())) inFolder.push_back(e.path().string());
        std::sort(inFolder.begin(), inFolder.end());
        files.insert(files.end(), inFolder.begin(), inFolder.end());
      } else if (fs::exists(a, ec)) {
        files.push_back(a);
      } else {
        std::fprintf(stderr, "%s: no such file or folder\n", a.c_str());
        return 2;
      }
    }
  }
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);

  int failed = 0;
  for (const std::string& f : files) {
    int status = 0;
    std::string why;
    if (!fork) {
      status = runOne(f);
      if (status) why = "exit status " + std::to_string(status);
    } else {
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid < 0) {
        std::perror("fork");
        return 2;
      }
      if (pid == 0) {
        alarm(static_cast<unsigned>(timeout));  // SIGALRM ends a hang
        const int rc = runOne(f);
        std::fflush(nullptr);
        std::exit(rc);  // normal exit: the harnesses' scratch folders are removed
      }
      int ws = 0;
      while (waitpid(pid, &ws, 0) < 0 && errno == EINTR) {
      }
      if (WIFSIGNALED(ws)) {
        const int sig = WTERMSIG(ws);
        why = sig == SIGALRM ? "timed out after " + std::to_string(timeout) + " s (hang)"
                             : std::string("killed by signal ") + std::to_string(sig) + " (" +
                                   strsignal(sig) + ")";
        status = 1;
      } else if (WIFEXITED(ws) && WEXITSTATUS(ws) != 0) {
        why = "exit status " + std::to_string(WEXITSTATUS(ws));
        status = 1;
      }
    }
    if (status) {
      ++failed;
      std::fprintf(stderr, "FAIL %s: %s\n", f.c_str(), why.c_str());
    } else {
      std::fprintf(stderr, "ok   %s\n", f.c_str());
    }
  }
  std::fprintf(stderr, "%zu input(s), %d failed\n", files.size(), failed);
  return failed ? 1 : 0;
}
