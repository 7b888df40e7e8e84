// Headless OpenGL through EGL: the EGL device platform where a GPU driver offers one
// (NVIDIA), otherwise Mesa's surfaceless platform (llvmpipe on a machine with no GPU).

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "illum/gl/context.h"

namespace illum::gl {
namespace {

// EGL initialises a display once per process (a second eglInitialize does nothing, and
// eglTerminate ends every context on it): the contexts made on a display are counted, and
// the display is terminated when the last one goes, so that several contexts may live at once.
std::mutex gDisplaysMutex;
std::map<EGLDisplay, int> gDisplayContexts;

// Initialises d for one more context; false when EGL cannot.
bool acquireDisplay(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(gDisplaysMutex);
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor)) return false;
  ++gDisplayContexts[d];
  return true;
}

// One context fewer on d (acquired): terminates it when none is left.
void releaseDisplay(EGLDisplay d) {
  std::lock_guard<std::mutex> lock(gDisplaysMutex);
  const auto it = gDisplayContexts.find(d);
  if (it != gDisplayContexts.end() && --it->second > 0) return;
  if (it != gDisplayContexts.end()) gDisplayContexts.erase(it);
  eglTerminate(d);
}

class EglContext : public Context {
 public:
  // Takes over the display acquired for the context.
  EglContext(EGLDisplay d, EGLContext c, std::string kind)
      : display_(d), context_(c), kind_(kind) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    releaseDisplay(display_);
    eglReleaseThread();  // frees this thread's EGL state (libglvnd keeps it otherwise)
  }
  void makeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw GlError("cannot make the EGL context current");
  }
  std::string description() const override {
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return kind_ + " (" + (r ? r : "?") + ")";
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string kind_;
};

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// A 3.3 core or compatibility context on an initialised display without a config or
// surface (EGL_KHR_no_config_context + EGL_KHR_surfaceless_context); nullptr if it fails.
EGLContext makeContext(EGLDisplay d, Profile profile) {
  if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
  const EGLint bit = profile == Profile::Core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                              : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            3,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            bit,
                            EGL_NONE};
  EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (c == EGL_NO_CONTEXT) return c;
  if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
    eglDestroyContext(d, c);
    return EGL_NO_CONTEXT;
  }
  return c;
}

std::unique_ptr<Context> tryDisplay(EGLDisplay d, const std::string& kind, Profile profile) {
  if (d == EGL_NO_DISPLAY) return nullptr;
  if (!acquireDisplay(d)) return nullptr;
  EGLContext c = makeContext(d, profile);
  if (c == EGL_NO_CONTEXT) {
    releaseDisplay(d);  // terminated unless another context uses it
    return nullptr;
  }
  return std::make_unique<EglContext>(d, c, kind);
}

std::unique_ptr<Context> tryDevices(Profile profile) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_EXT_platform_device") ||
      !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration"))
    return nullptr;
  EGLint n = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &n) || n <= 0) return nullptr;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(n));
  eglQueryDevicesEXT(n, devices.data(), &n);
  for (EGLDeviceEXT dev : devices) {
    // Mesa lists its software rasteriser as a device too: leave it to the surfaceless path.
    const char* ext = eglQueryDeviceStringEXT(dev, EGL_EXTENSIONS);
    if (hasExtension(ext, "EGL_MESA_device_software")) continue;
    auto ctx = tryDisplay(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, dev, nullptr),
                          "EGL device", profile);
    if (ctx) return ctx;
  }
  return nullptr;
}

std::unique_ptr<Context> trySurfaceless(Profile profile) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) return nullptr;
  return tryDisplay(
      eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
      "EGL surfaceless", profile);
}

}  // namespace

std::unique_ptr<Context> createHeadlessContext(Profile profile) {
  const char* force = std::getenv("ILLUM_EGL_PLATFORM");
  const std::string f = force ? force : "";
  if (!f.empty() && f != "device" && f != "surfaceless")
    throw GlError("ILLUM_EGL_PLATFORM must be \"device\" or \"surfaceless\", got \"" + f + "\"");
  if (!epoxy_has_egl()) throw GlError("no EGL library found (install libegl1 and libegl-mesa0)");
  std::unique_ptr<Context> ctx;
  if (f != "surfaceless") ctx = tryDevices(profile);
  if (!ctx && f != "device") ctx = trySurfaceless(profile);
  if (!ctx)
    throw GlError(f == "device" ? "no EGL device offers an OpenGL 3.3 context"
                                : "cannot create a headless OpenGL 3.3 context through EGL "
                                  "(install libegl-mesa0 and libgl1-mesa-dri for llvmpipe)");
  return ctx;
}

}  // namespace illum::gl
