// illum's errors (include/illum/error.h) as Python exceptions: illum.Error the base of all,
// illum.InputError (also a ValueError) for bad input with its location, illum.BackendError
// (also a RuntimeError) for a failing back end or no OpenGL context; Interrupted is Python's
// KeyboardInterrupt. The library's log messages become Python warnings.

#include "bindings.h"  // first: Python.h before the standard headers

#include <atomic>
#include <cstdio>

#include "illum/error.h"
#include "illum/log.h"

namespace illum::python {
namespace {

// The exception types, created once with the module and kept for the life of the process.
PyObject* errorType = nullptr;
PyObject* inputErrorType = nullptr;
PyObject* backendErrorType = nullptr;
PyObject* warningType = nullptr;
std::atomic<bool> logToPython{false};

PyObject* newException(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("illum.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // add_object keeps a reference of its own
  return type;
}

}  // namespace

void checkRange(const std::string& what, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    throw InputError(what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got " + std::to_string(v));
}

void checkMemory(int w, int h, double perPixel, long long maxMemoryMiB) {
  const double bytes = perPixel * w * h;
  if (bytes > static_cast<double>(maxMemoryMiB) * (1 << 20)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "a picture of %dx%d needs about %.0f MiB of memory, more than max_memory "
                  "(%lld MiB)",
                  w, h, bytes / (1 << 20), maxMemoryMiB);
    throw InputError(buf);
  }
}

void registerErrors(py::module_& m) {
  errorType =
      newException(m, "Error", "The base of every error illum raises; its message is one line.",
                   PyExc_Exception);
  py::tuple inputBases = py::make_tuple(py::handle(errorType), py::handle(PyExc_ValueError));
  inputErrorType = newException(
      m, "InputError",
      "Bad input: a scene, a part of one or an argument. The message says where, as the\n"
      "command line does: 'scene.json:12:5: \"shine\" must be in [0,1], got 1.5'.",
      inputBases.ptr());
  py::tuple backendBases = py::make_tuple(py::handle(errorType), py::handle(PyExc_RuntimeError));
  backendErrorType = newException(
      m, "BackendError",
      "A library a renderer stands on failed (Embree, zlib) or no OpenGL context could be\n"
      "made; the message says which and why.",
      backendBases.ptr());
  warningType = newException(m, "IllumWarning",
                             "A message of the library that is not an error (a missing font: the "
                             "figures lose their labels).",
                             PyExc_UserWarning);

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted&) {
      // A render stopped because a signal handler raised: that exception is the one to see.
      if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const InputError& e) {
      PyErr_SetString(inputErrorType, e.what());
    } catch (const Error& e) {  // BackendError, gl::GlError, and any other illum::Error
      PyErr_SetString(backendErrorType, e.what());
    }
  });
}

void routeLogToWarnings(py::module_& m) {
  logToPython = true;
  setLogHandler([](LogLevel level, const std::string& message) {
    // From any thread: Python is entered with the GIL, unless the interpreter is going away.
    if (!logToPython || !Py_IsInitialized()) {
      std::fprintf(stderr, "illum: %s%s\n", level == LogLevel::Warning ? "warning: " : "",
                   message.c_str());
      return;
    }
    py::gil_scoped_acquire gil;
    if (PyErr_WarnEx(warningType, message.c_str(), 1) != 0) PyErr_Clear();
  });
  m.def(
      "_stop_log_routing",
      [] {
        logToPython = false;
        setLogHandler({});
      },
      "Gives the library's messages back to stderr (called at interpreter exit).");
}

}  // namespace illum::python
