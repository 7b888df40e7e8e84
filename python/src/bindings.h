#pragma once
// What the files of the Python module (illum._illum, docs/python.md) share: the scene handle,
// the render runner (the GIL released, Ctrl-C polled) and the arrays that own an image.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "illum/image.h"
#include "illum/picker.h"
#include "illum/render_options.h"
#include "illum/scene.h"

namespace illum::python {

namespace py = pybind11;

/// A scene read by the core (parseScene, loadScene), shared and never changed: renders on
/// other threads keep it alive while Python drops or replaces it.
struct NativeScene {
  std::shared_ptr<const Scene> scene;
  /// The picker of probe(), made at the first probe (under `mutex`).
  const Picker& picker() const;

 private:
  mutable std::mutex mutex_;
  mutable std::unique_ptr<Picker> picker_;
};

/// Registers illum.Error, InputError (a ValueError), BackendError (a RuntimeError) and the
/// translation of illum's C++ errors into them; Interrupted becomes KeyboardInterrupt.
void registerErrors(py::module_& m);
/// Registers NativeScene, parse_scene, load_scene, default_scene.
void registerScene(py::module_& m);
/// Registers render, to8bit, encode_png, write_png.
void registerRender(py::module_& m);
/// Registers probe and its result types.
void registerProbe(py::module_& m);
/// Registers figure and decompose.
void registerFigures(py::module_& m);
/// Routes the library's log messages to Python's warnings (illum.IllumWarning); `stop` undoes
/// it (at interpreter exit).
void routeLogToWarnings(py::module_& m);

/// Throws InputError "`what` must be in [lo, hi], got v" unless lo <= v <= hi.
void checkRange(const std::string& what, long long v, long long lo, long long hi);

/// The command line's check of --max-memory (apps/illum/commands.cpp): throws InputError
/// unless a picture of w x h at `perPixel` bytes each fits `maxMemoryMiB`.
void checkMemory(int w, int h, double perPixel, long long maxMemoryMiB);

/// Runs `work` on one of the module's render threads with the GIL released, the calling thread
/// waiting for it and calling PyErr_CheckSignals every 20 ms (Python runs signal handlers on
/// the main thread only). When a handler raises (Ctrl-C: KeyboardInterrupt), `cancelled` turns
/// true, which the CPU renderer polls before each tile (RenderOptions::cancelled), and once `work`
/// has returned or thrown, that Python exception is raised: no picture is returned. Other
/// errors of `work` are rethrown as they are.
Image runInterruptibly(const std::function<Image(const std::function<bool()>& cancelled)>& work);

/// The image as a float32 array (height, width, 3) over its own pixels, without a copy: the
/// array's base is a capsule that owns the image.
py::array floatArray(Image&& image);
/// The image as a uint8 array (height, width, 3) over its bytes, without a copy (a capsule
/// owns them).
py::array byteArray(Image8&& image);
/// The picture as the caller asked: float32 linear values (`linear`), else to8bit's bytes
/// (clamp, round; `srgb` applies the sRGB curve first; model.md §7).
py::array pictureArray(Image&& image, bool linear, bool srgb);

}  // namespace illum::python
