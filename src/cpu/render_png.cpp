// A render streamed into a PNG file, band by band (include/illum/cpu/render.h, renderPng).

#include <algorithm>

#include "illum/cpu/render.h"
#include "illum/io/output_file.h"
#include "illum/io/png_writer.h"

namespace illum {

void renderPng(const Scene& scene, const RenderOptions& options, const std::string& path,
               bool srgb) {
  // Bands of about 4 million pixels, a whole number of the renderer's 16-pixel tiles (a
  // 1920x1080 picture is one band).
  const int band = std::max(16, (4 << 20) / std::max(1, options.width) / 16 * 16);
  OutputFile out(path);  // opened first: a folder that cannot hold it fails before rendering
  PngEncoder png(options.width, options.height,
                 [&out](const char* d, std::size_t n) { out.write(d, n); });
  renderBands(scene, options, band, [&](Image& rows, int) {
    const Image8 bytes = to8bit(rows, srgb);
    png.addRows(bytes.rgb.data(), bytes.height);
  });
  png.finish();
  out.commit();
}

}  // namespace illum
