#include "stimuli/stimulus_set/pictures.h"

#include <cairo.h>
#include <stb_image.h>

#include "facestudy/common/input_error.h"

namespace facestudy::stimulus_set {

Texture LoadTexture(const model::BlendshapeModel& m) {
  Texture t;
  if (m.texture_png.empty()) {
    t.rgba = {200, 160, 140, 255};
    return t;
  }
  int n = 0;
  unsigned char* p =
      stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(m.texture_png.data()),
                            static_cast<int>(m.texture_png.size()), &t.width, &t.height, &n, 4);
  if (!p) throw InputError(m.texture.string(), 0, "is not a readable PNG");
  t.rgba.assign(p, p + static_cast<size_t>(t.width) * t.height * 4);
  stbi_image_free(p);
  return t;
}

Eigen::Matrix2Xf VertexUvs(const model::TriangleMesh& m) {
  Eigen::Matrix2Xf uv = Eigen::Matrix2Xf::Constant(2, m.vertex_count(), 0.5f);
  if (m.uvs.cols() == 0) return uv;
  for (int f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) uv.col(m.faces(k, f)) = m.uvs.col(m.face_uvs(k, f)).cast<float>();
  return uv;
}

std::string ImageGridPng(const std::vector<std::vector<uint8_t>>& images,
                         const std::vector<std::string>& captions, int w, int h, int columns,
                         int scale_down) {
  const int tw = w / scale_down, th = h / scale_down, caption = 18;
  const int rows = static_cast<int>((images.size() + columns - 1) / columns);
  cairo_surface_t* s =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, columns * tw, rows * (th + caption));
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (size_t i = 0; i < images.size(); ++i) {
    cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, tw, th);
    cairo_surface_flush(img);
    unsigned char* d = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        unsigned sum[3] = {0, 0, 0};
        for (int yy = 0; yy < scale_down; ++yy)
          for (int xx = 0; xx < scale_down; ++xx)
            for (int c = 0; c < 3; ++c)
              sum[c] +=
                  images[i]
                        [(static_cast<size_t>(y * scale_down + yy) * w + x * scale_down + xx) * 3 +
                         c];
        const unsigned q = static_cast<unsigned>(scale_down * scale_down);
        uint32_t* px = reinterpret_cast<uint32_t*>(d + y * stride) + x;
        *px = (sum[0] / q) << 16 | (sum[1] / q) << 8 | (sum[2] / q);
      }
    cairo_surface_mark_dirty(img);
    const int cx = static_cast<int>(i % columns) * tw,
              cy = static_cast<int>(i / columns) * (th + caption);
    cairo_set_source_surface(cr, img, cx, cy);
    cairo_paint(cr);
    cairo_surface_destroy(img);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, cx + 4, cy + th + 13);
    cairo_show_text(cr, captions[i].c_str());
  }
  cairo_destroy(cr);
  std::string png;
  cairo_surface_write_to_png_stream(
      s,
      [](void* c, const unsigned char* data, unsigned int len) {
        static_cast<std::string*>(c)->append(reinterpret_cast<const char*>(data), len);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  cairo_surface_destroy(s);
  return png;
}

}  // namespace facestudy::stimulus_set
