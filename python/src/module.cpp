// The compiled part of the `illum` Python package (docs/python.md): illum._illum. The package
// (python/illum/__init__.py) re-exports it with the scene's parts and the Image array type;
// the type stubs are python/illum/__init__.pyi.

#include "bindings.h"  // first: Python.h before the standard headers

namespace py = pybind11;

PYBIND11_MODULE(_illum, m) {
  m.doc() =
      "illum's C++ library for Python: scenes, the CPU and OpenGL renderers, the probe and\n"
      "the course's figures. Use the package `illum`, which wraps this module.";
  m.attr("__version__") = ILLUM_VERSION;
#ifdef ILLUM_PYTHON_GL
  m.attr("has_gl") = true;
#else
  m.attr("has_gl") = false;
#endif
  illum::python::registerErrors(m);
  illum::python::registerScene(m);
  illum::python::registerRender(m);
  illum::python::registerProbe(m);
  illum::python::registerFigures(m);
  illum::python::routeLogToWarnings(m);
}
