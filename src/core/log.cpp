// The library's log (illum/log.h): one handler for the process, set by the application.

#include "illum/log.h"

#include <cstdio>
#include <mutex>
#include <utility>

namespace illum {
namespace {

std::mutex gMutex;
LogHandler gHandler;  // empty: the default

void toStderr(LogLevel level, const std::string& message) {
  const std::string line =
      std::string(level == LogLevel::Warning ? "illum: warning: " : "illum: ") + message + "\n";
  std::fputs(line.c_str(), stderr);  // one call: lines from several threads stay whole
}

}  // namespace

void setLogHandler(LogHandler handler) {
  std::lock_guard<std::mutex> lock(gMutex);
  gHandler = std::move(handler);
}

void logMessage(LogLevel level, const std::string& message) {
  LogHandler handler;
  {
    std::lock_guard<std::mutex> lock(gMutex);
    handler = gHandler;  // called outside the lock: a handler may log itself
  }
  if (handler)
    handler(level, message);
  else
    toStderr(level, message);
}

}  // namespace illum
