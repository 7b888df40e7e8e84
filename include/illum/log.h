#pragma once
// Messages of the library that are not errors (a missing font, a back end's own report):
// handed to a handler the application chooses; by default written to stderr as one line,
// `illum: warning: ...` or `illum: ...`. Errors are thrown (illum/error.h), never logged.

#include <functional>
#include <string>

namespace illum {

/// How serious a message is.
enum class LogLevel {
  Warning,  ///< the work goes on without something (e.g. a figure's labels)
  Error,    ///< a back end reported a failure (an exception follows where the work stops)
};

/// Receives one message: one line, without "illum: " and without a newline. It may be called
/// from any thread, concurrently, so it must be thread-safe.
using LogHandler = std::function<void(LogLevel level, const std::string& message)>;

/// Sets the handler of every later message; an empty handler restores the default (stderr:
/// `illum: warning: message` for a warning, `illum: message` for an error). Thread-safe.
void setLogHandler(LogHandler handler);

/// Hands a message to the current handler (the default one unless setLogHandler set another).
void logMessage(LogLevel level, const std::string& message);

}  // namespace illum
