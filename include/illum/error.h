#pragma once
// Errors in illum: the library never exits. Bad user input (scene files, mesh files,
// option values) is reported as InputError with a one-line message that names where the
// problem is (file:line:column or the field) and what was expected.

#include <stdexcept>
#include <string>

namespace illum {

/// Bad user input; what() is one line, e.g. `scene.json:12:5: "shine" must be in [0,1], got 1.5`.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Rendering was interrupted on request (e.g. Ctrl-C); no output should be written.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

}  // namespace illum
