// Scenes for Python: JSON text or a file read by the core's reader (illum/scene_file.h,
// illum/io/scene_files.h), with the same located errors as the command line. The package's
// illum.Scene (python/illum/__init__.py) holds one of these.

#include <string>

#include "bindings.h"
#include "illum/io/scene_files.h"
#include "illum/scene_file.h"

namespace illum::python {

const Picker& NativeScene::picker() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!picker_) picker_ = std::make_unique<Picker>(*scene);
  return *picker_;
}

namespace {

std::shared_ptr<NativeScene> wrap(Scene&& scene) {
  auto native = std::make_shared<NativeScene>();
  native->scene = std::make_shared<const Scene>(std::move(scene));
  return native;
}

}  // namespace

void registerScene(py::module_& m) {
  py::class_<NativeScene, std::shared_ptr<NativeScene>>(
      m, "NativeScene", "A scene as the C++ library holds it (illum.Scene wraps one).")
      .def_property_readonly(
          "object_count", [](const NativeScene& s) { return s.scene->objects.size(); },
          "Number of objects.")
      .def_property_readonly(
          "object_names",
          [](const NativeScene& s) {
            py::list names;
            for (const Object& o : s.scene->objects) names.append(o.name);
            return py::tuple(names);
          },
          "The objects' names, in order.")
      .def_property_readonly(
          "source_files",
          [](const NativeScene& s) { return py::tuple(py::cast(s.scene->sourceFiles)); },
          "The files the scene was read from (the scene file, its meshes and images).");

  m.def(
      "parse_scene",
      [](const std::string& text, const std::string& name, const std::string& baseDir) {
        return wrap(parseScene(text, name, baseDir, fileAssets()));
      },
      py::arg("text"), py::arg("name") = "<string>", py::arg("base_dir") = ".",
      py::call_guard<py::gil_scoped_release>(),
      "Reads a scene from JSON text (docs/scene-format.md); mesh and image files are read\n"
      "relative to base_dir. Raises InputError 'name:line:column: message'.");
  m.def(
      "load_scene", [](const std::string& path) { return wrap(loadScene(path)); }, py::arg("path"),
      py::call_guard<py::gil_scoped_release>(),
      "Reads a scene file (and the mesh and image files it names) as `illum render` does.\n"
      "Raises InputError 'path:line:column: message'.");
  m.def(
      "default_scene", [] { return wrap(Scene()); },
      "The scene {}: the default camera and light, no objects (model.md §4).");
}

}  // namespace illum::python
