// render() for Python: the CPU renderer (illum/cpu/render.h) or the OpenGL one
// (illum/gl/headless.h) on a thread of their own, the GIL released and Ctrl-C polled, the
// picture handed to NumPy without a copy.

#include "bindings.h"  // first: Python.h before the standard headers

#include <pthread.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <exception>
#include <future>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/io/image_file.h"
#include "illum/io/png_writer.h"
#include "illum/model.h"
#ifdef ILLUM_PYTHON_GL
#include "illum/gl/headless.h"
#include "illum/gl/renderer.h"
#endif

namespace illum::python {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "an Image's pixels are packed floats");

namespace {

// The threads that make the pictures: long-lived, so that a render does not pay for a new
// thread, nor for the thread-local state TBB and Embree make for each thread that builds or
// traces (about 0.3 ms of CPU a render, measured: docs/performance.md). A render takes an
// idle one, or starts one when all are busy (renders on several Python threads at once).
// Leaked on purpose, with detached threads: they wait on it until the process ends.
class RenderThreads {
 public:
  static RenderThreads& get() {
    static RenderThreads* threads = [] {
      auto* t = new RenderThreads;
      // A forked child has none of its parent's threads: it starts its own.
      pthread_atfork(nullptr, nullptr, [] { RenderThreads::get().idle_.clear(); });
      return t;
    }();
    return *threads;
  }

  /// Runs `job` on an idle thread of the pool (a new one if none is idle); returns at once.
  void run(std::function<void()> job) {
    Worker* w = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!idle_.empty()) {
        w = idle_.back();
        idle_.pop_back();
      }
    }
    if (!w) {
      w = new Worker;
      std::thread([this, w] { loop(w); }).detach();
    }
    std::lock_guard<std::mutex> lock(w->mutex);
    w->job = std::move(job);
    w->wake.notify_one();
  }

 private:
  struct Worker {
    std::mutex mutex;
    std::condition_variable wake;
    std::function<void()> job;
  };
  std::mutex mutex_;
  std::vector<Worker*> idle_;

  void loop(Worker* w) {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock<std::mutex> lock(w->mutex);
        w->wake.wait(lock, [w] { return static_cast<bool>(w->job); });
        job = std::move(w->job);
        w->job = nullptr;
      }
      job();
      job = nullptr;  // its captures go before the thread is handed out again
      std::lock_guard<std::mutex> lock(mutex_);
      idle_.push_back(w);
    }
  }
};

}  // namespace

Image runInterruptibly(const std::function<Image(const std::function<bool()>& cancelled)>& work) {
  std::atomic<bool> cancel{false};
  const std::function<bool()> cancelled = [&cancel] {
    return cancel.load(std::memory_order_relaxed);
  };
  std::optional<Image> result;
  std::exception_ptr failure;
  std::unique_ptr<py::error_already_set> raised;  // what a signal handler raised
  {
    py::gil_scoped_release released;
    // The job owns the promise; this frame only waits for its future, so it may go as soon as
    // the job has set it (result and failure are written before).
    auto promise = std::make_shared<std::promise<void>>();
    std::future<void> finished = promise->get_future();
    RenderThreads::get().run([&work, &cancelled, &result, &failure, promise] {
      try {
        result.emplace(work(cancelled));
      } catch (...) {
        failure = std::current_exception();
      }
      promise->set_value();
    });
    while (finished.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      if (raised) continue;  // cancelled already: waiting for the renderer to stop
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        raised = std::make_unique<py::error_already_set>();  // takes the pending exception
        cancel = true;
      }
    }
  }
  if (raised) throw std::move(*raised);  // no picture: the render was cut short or dropped
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

py::array floatArray(Image&& image) {
  auto* owned = new Image(std::move(image));
  py::capsule owner(owned, [](void* p) { delete static_cast<Image*>(p); });
  const py::ssize_t w = owned->width, h = owned->height, f = sizeof(float);
  return py::array_t<float>({h, w, py::ssize_t(3)}, {w * 3 * f, 3 * f, f},
                            reinterpret_cast<const float*>(owned->pixels.data()), owner);
}

py::array byteArray(Image8&& image) {
  auto* owned = new Image8(std::move(image));
  py::capsule owner(owned, [](void* p) { delete static_cast<Image8*>(p); });
  const py::ssize_t w = owned->width, h = owned->height;
  return py::array_t<std::uint8_t>({h, w, py::ssize_t(3)}, {w * 3, py::ssize_t(3), py::ssize_t(1)},
                                   owned->rgb.data(), owner);
}

py::array pictureArray(Image&& image, bool linear, bool srgb) {
  if (linear) return floatArray(std::move(image));
  Image8 bytes;
  {
    py::gil_scoped_release released;  // a big picture takes a while to round
    bytes = to8bit(image, srgb);
    image = Image();
  }
  return byteArray(std::move(bytes));
}

namespace {

constexpr int kMaxSide = 32768;  // as `illum render --width/--height`

// An 8-bit or float (height, width, 3) array, rounded as to8bit does (model.md §7).
Image8 bytesOf(const py::array& a, bool srgb) {
  if (a.ndim() != 3 || a.shape(2) != 3)
    throw InputError("expected an image array of shape (height, width, 3), got " +
                     std::string(py::str(py::getattr(a, "shape"))));
  const int h = static_cast<int>(a.shape(0)), w = static_cast<int>(a.shape(1));
  if (w < 1 || h < 1) throw InputError("the image array is empty");
  Image8 out;
  out.width = w;
  out.height = h;
  if (py::isinstance<py::array_t<std::uint8_t>>(a)) {
    if (srgb) throw InputError("srgb=True needs a linear (float) image, got uint8 bytes");
    const auto c = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>(a);
    out.rgb.assign(c.data(), c.data() + c.size());
    return out;
  }
  if (!py::isinstance<py::array_t<float>>(a) && !py::isinstance<py::array_t<double>>(a))
    throw InputError("expected an image array of uint8, float32 or float64, got " +
                     std::string(py::str(py::getattr(a, "dtype"))));
  const auto c = py::array_t<float, py::array::c_style | py::array::forcecast>(a);
  Image f(w, h);
  std::memcpy(f.pixels.data(), c.data(), f.pixels.size() * sizeof(glm::vec3));
  return to8bit(f, srgb);
}

py::array render(std::shared_ptr<NativeScene> native, int width, int height,
                 const std::string& renderer, const std::optional<std::string>& model,
                 const std::string& components, std::optional<int> spp, bool linear,
                 const std::string& shading, bool srgb, long long maxMemory) {
  checkRange("width", width, 1, kMaxSide);
  checkRange("height", height, 1, kMaxSide);
  checkRange("max_memory", maxMemory, 16, 1LL << 24);
  RenderOptions o(width, height);
  if (model) o.model = parseModel(*model);
  o.components = parseComponents(components);
  if (spp) {
    checkRange("spp", *spp, 1, 65536);
    o.samples = *spp;
  }
  if (renderer != "cpu" && renderer != "gl")
    throw InputError("renderer must be \"cpu\" or \"gl\", got \"" + renderer + "\"");
  const bool gl = renderer == "gl";
  if (shading != "per-pixel" && shading != "per-vertex")
    throw InputError("shading must be \"per-pixel\" or \"per-vertex\", got \"" + shading + "\"");
  if (!gl && shading != "per-pixel")
    throw InputError(
        "shading=\"per-vertex\" needs renderer=\"gl\" (the CPU renderer shades per pixel)");
  if (gl && spp && *spp > 1)
    throw InputError("spp needs the CPU renderer (the OpenGL renderer draws one sample per pixel)");
  // The float picture and its bytes (the CPU renderer); RGBA and depth in GL, then the same.
  checkMemory(width, height, gl ? 23.0 : 15.0, maxMemory);
  const std::shared_ptr<const Scene> scene = native->scene;  // alive while rendering
  Image image;
  if (gl) {
#ifdef ILLUM_PYTHON_GL
    const gl::Shading s = gl::parseShading(shading);
    image = runInterruptibly([&](const std::function<bool()>&) {
      return gl::renderGl(*scene, o, s);  // one picture: a context for it, on this thread
    });
#else
    throw InputError("renderer=\"gl\": this illum was built without the OpenGL renderer");
#endif
  } else {
    image = runInterruptibly([&](const std::function<bool()>& cancelled) {
      RenderOptions withCancel = o;
      withCancel.cancelled = cancelled;
      return illum::render(*scene, withCancel);
    });
  }
  return pictureArray(std::move(image), linear, srgb);
}

}  // namespace

void registerRender(py::module_& m) {
  m.def("render", &render, py::arg("scene"), py::arg("width"), py::arg("height"),
        py::arg("renderer"), py::arg("model"), py::arg("components"), py::arg("spp"),
        py::arg("linear"), py::arg("shading"), py::arg("srgb"), py::arg("max_memory"),
        "The picture of the scene as an array (see illum.render).");
  m.def(
      "to8bit", [](const py::array& a, bool srgb) { return byteArray(bytesOf(a, srgb)); },
      py::arg("image"), py::arg("srgb") = false,
      "The image in 8 bits as the renderers write it: clamp to [0,1], then round to the\n"
      "nearest of 0..255 (model.md §7); srgb applies the sRGB curve first.");
  m.def(
      "encode_png",
      [](const py::array& a, bool srgb) {
        const Image8 b = bytesOf(a, srgb);
        std::string png;
        {
          py::gil_scoped_release released;
          png = encodePng(b.rgb.data(), b.width, b.height);
        }
        return py::bytes(png);
      },
      py::arg("image"), py::arg("srgb") = false,
      "The PNG file bytes of an image array (floats rounded as to8bit).");
  m.def(
      "write_png",
      [](const py::array& a, const std::string& path, bool srgb) {
        const Image8 b = bytesOf(a, srgb);
        py::gil_scoped_release released;
        writePng(b, path);
      },
      py::arg("image"), py::arg("path"), py::arg("srgb") = false,
      "Writes an image array to a PNG file, atomically (the file appears whole or not at all).");
}

}  // namespace illum::python
