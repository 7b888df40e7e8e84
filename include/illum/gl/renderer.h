#pragma once
// The real-time OpenGL renderer (OpenGL 3.3 core, GLSL 330): the same scenes, models and
// formulas as the CPU renderer — the shaders embed include/illum/shading/illumination.glsl.
// Assumes a current context (see context.h); meshes are uploaded once by setScene. For
// pictures without a window, illum/gl/headless.h owns a context and a renderer.

#include <memory>
#include <optional>
#include <vector>

#include "illum/gl/framebuffer.h"
#include "illum/image.h"
#include "illum/overlay.h"
#include "illum/render_options.h"
#include "illum/scene.h"

namespace illum::gl {

/// Where the model is evaluated.
enum class Shading {
  PerPixel,   ///< in the fragment shader (default; equals the CPU renderer)
  PerVertex,  ///< in the vertex shader, colours interpolated (Gouraud, fixed-function OpenGL)
};

/// Parses "per-pixel" or "per-vertex"; throws InputError listing both otherwise.
Shading parseShading(const std::string& name);

/// Unlit overlays drawn over the lit surfaces (see illum/overlay.h).
using Overlay = OverlayGeometry;

/// Whether the renderer drops, on the CPU and before drawing, the triangles of a mesh that
/// cannot give a pixel this frame (illum/screen_culling.h: outside the view, between pixel
/// centres, back faces of solids). The pixels are the same; a software rasteriser, whose
/// geometry stage runs on one thread, then gets a fraction of the triangles.
enum class CpuCulling {
  Auto,    ///< for meshes of 20,000 triangles or more on a software rasteriser (default)
  Always,  ///< for every mesh (tests)
  Never,   ///< hand every triangle to OpenGL
};

/// Options of one frame.
struct DrawOptions {
  int width = 800, height = 600;   ///< viewport size in pixels (default 800x600)
  std::optional<Model> model;      ///< overrides the scene's model when set
  int components = AllComponents;  ///< component mask (default all)
  Shading shading = Shading::PerPixel;
  bool wireframe = false;  ///< polygons as lines (default filled)
  /// Resolution of the tessellation that stands in for exact spheres in per-vertex mode
  /// (Gouraud needs vertices; default 32, as a typical glutSolidSphere call).
  int sphereResolution = 32;
  /// Culls the back faces of meshes that bound a solid (illum/mesh_topology.h) while the
  /// camera and its near plane are outside their bounding box: from there only front faces
  /// can be seen, so the pixels are the same and fewer triangles are rasterised (default
  /// on; never in wireframe).
  bool cullSolids = true;
  /// CPU culling of large meshes (never in wireframe or on a multisampled framebuffer).
  CpuCulling cpuCulling = CpuCulling::Auto;
};

/// The convex polyhedron around the unit sphere whose back faces the renderer draws for an
/// exact sphere (mapped by the sphere's transform): the fragment shader ray-casts the sphere
/// on the pixels it covers. Tighter than a cube (2.2 times the sphere's projected area), so
/// fewer fragments are evaluated for nothing.
Mesh sphereProxy();

/// Draws scenes with the current context.
class Renderer {
 public:
  /// Compiles the shaders; throws GlError with the driver's log if one fails. With
  /// findSolids (default) each upload checks whether the mesh bounds a solid, so that
  /// frames can cull its back faces (about 0.07 s per million triangles, repaid within a
  /// few frames; HeadlessRenderer, which draws one frame a picture, leaves it off).
  explicit Renderer(bool findSolids = true);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// A mesh uploaded into GPU buffers.
  struct MeshHandle {
    int id = -1;
  };

  /// Uploads the scene's meshes into buffers (once; call again when the geometry changes).
  void setScene(const Scene& scene);
  /// Draws the scene (materials, lights and camera are read each frame, without allocating)
  /// into the bound framebuffer; clears it with the background first. The scene must have
  /// the objects setScene saw (asserted).
  void draw(const Scene& scene, const DrawOptions& options);

  // The same, piece by piece (the program API's immediate style):
  /// Uploads a mesh; the handle stays valid until releaseMesh or the renderer's end.
  MeshHandle uploadMesh(const Mesh& mesh);
  /// Frees an uploaded mesh.
  void releaseMesh(MeshHandle handle);
  /// Starts a frame with the camera, lights, model, ambient and background of `frame`
  /// (its objects are ignored): viewport, clear, per-frame uniforms.
  void beginFrame(const Scene& frame, const DrawOptions& options);
  /// Draws an uploaded mesh placed by worldFromObject, with material m.
  void drawMesh(MeshHandle handle, const Material& m, const glm::mat4& worldFromObject);
  /// Draws an exact sphere: the unit sphere mapped by worldFromObject.
  void drawSphere(const Material& m, const glm::mat4& worldFromObject);
  /// Switches per-pixel / per-vertex evaluation for the draws that follow in this frame.
  void setShading(Shading shading);
  /// Ends the frame (restores the state overlays and UI expect).
  void endFrame();
  /// How many mesh draws of the current or last frame culled their back faces.
  int culledDraws() const;
  /// How many mesh triangles the current or last frame handed to OpenGL (after CPU culling).
  std::size_t submittedTriangles() const;
  /// True when the context is a software rasteriser (llvmpipe, softpipe, SwiftShader).
  bool softwareRasterizer() const;
  /// Draws unlit overlays with the scene's camera (after draw()).
  void drawOverlay(const Scene& scene, const Overlay& overlay, const DrawOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What the OpenGL renderer leaves out of this scene (it draws the local model with the
/// materials' plain colours): one note per kind, e.g. "shadows, mirrors and refraction need
/// the CPU renderer"; empty when it draws the scene whole.
std::vector<std::string> glOmissions(const Scene& scene);

}  // namespace illum::gl
