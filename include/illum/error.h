#pragma once
// Errors in illum: the library never exits and never aborts on what a user can give it. Every
// error it throws is an illum::Error with a one-line what(); programmer errors (misuse of the
// API) are asserts. Bad user input (scene files, mesh files, option values) is an InputError
// whose message names where the problem is (file:line:column or the field) and what was
// expected.

#include <stdexcept>
#include <string>

namespace illum {

/// The base of every error illum throws; what() is one line.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Bad user input; what() is one line, e.g. `scene.json:12:5: "shine" must be in [0,1], got 1.5`.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(message) {}
};

/// Rendering was interrupted on request (RenderOptions::cancelled); no output should be written.
class Interrupted : public Error {
 public:
  Interrupted() : Error("interrupted") {}
};

/// A library a renderer stands on failed, not because of the input: Embree (no device, a
/// failed build), zlib; what() says which and why.
class BackendError : public Error {
 public:
  explicit BackendError(const std::string& message) : Error(message) {}
};

}  // namespace illum
