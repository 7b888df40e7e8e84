#pragma once
// The CPU renderer's pictures without Embree or TBB: the tracer (illum/tracer.h) on the
// portable BVH (illum/bvh_scene.h), for builds that have neither (the web page's ray-traced
// view). The same pixels as illum::render (tests/cpu/portable_tracer_test.cpp says how close).

#include <functional>

#include "illum/image.h"
#include "illum/render_options.h"
#include "illum/scene.h"

namespace illum {

/// Renders the scene as illum::render does (illum/cpu/render.h: shadows, mirrors, glass,
/// textures, samples, overlays), on the portable backend. Throws InputError (the size, the
/// samples) and Interrupted (RenderOptions::cancelled).
Image renderPortable(const Scene& scene, const RenderOptions& options = {});

}  // namespace illum
