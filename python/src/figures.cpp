// figure() and decompose() for Python: the course's figures as the command line makes them
// (illum/cpu/figures.h: `illum figure shine|falloff`, `illum decompose`), rendered without
// the GIL and interruptible like render().

#include "bindings.h"  // first: Python.h before the standard headers

#include <optional>

#include "illum/cpu/figures.h"
#include "illum/error.h"
#include "illum/model.h"

namespace illum::python {
namespace {

py::array figure(const std::string& name, std::optional<int> width, std::optional<int> height,
                 bool linear, bool srgb) {
  const bool shine = name == "shine";
  if (!shine && name != "falloff")
    throw InputError("unknown figure \"" + name + "\"; expected one of: shine, falloff");
  // The command line's sizes by default: 1600x600 (shine), 900x600 (falloff).
  RenderOptions o(width.value_or(shine ? 1600 : 900), height.value_or(600));
  checkRange("width", o.width, 1, 32768);
  checkRange("height", o.height, 1, 32768);
  checkMemory(o.width, o.height, 15.0, 4096);  // the float picture and its bytes
  Image image = runInterruptibly([&](const std::function<bool()>& cancelled) {
    if (!shine) return falloffPlot(o.width, o.height);
    RenderOptions withCancel = o;
    withCancel.cancelled = cancelled;
    return shineFigure(withCancel);
  });
  return pictureArray(std::move(image), linear, srgb);
}

py::array decompose(std::shared_ptr<NativeScene> native, int width, int height,
                    const std::optional<std::string>& model, const std::string& components,
                    std::optional<int> spp, bool linear, bool srgb) {
  checkRange("width", width, 1, 32768);
  checkRange("height", height, 1, 32768);
  // As `illum decompose`: four panels and their bytes, and the picture that holds them.
  checkMemory(width, height, 4 * (12.0 + 4.0) + 4 * 15.0, 4096);
  RenderOptions o(width, height);
  if (model) o.model = parseModel(*model);
  o.components = parseComponents(components);
  if (spp) {
    checkRange("spp", *spp, 1, 65536);
    o.samples = *spp;
  }
  const std::shared_ptr<const Scene> scene = native->scene;
  Image image = runInterruptibly([&](const std::function<bool()>& cancelled) {
    RenderOptions withCancel = o;
    withCancel.cancelled = cancelled;
    return decomposition(*scene, withCancel);
  });
  return pictureArray(std::move(image), linear, srgb);
}

}  // namespace

void registerFigures(py::module_& m) {
  m.def("figure", &figure, py::arg("name"), py::arg("width"), py::arg("height"), py::arg("linear"),
        py::arg("srgb"), "A figure of the course (see illum.figure).");
  m.def("decompose", &decompose, py::arg("scene"), py::arg("width"), py::arg("height"),
        py::arg("model"), py::arg("components"), py::arg("spp"), py::arg("linear"), py::arg("srgb"),
        "The four panels of illum decompose (see illum.decompose).");
}

}  // namespace illum::python
