#include "common/render/surface.h"

#include <cstring>

#include "absl/strings/str_cat.h"
#include "common/io/file.h"

namespace neuroaction::render {
namespace {

// Beyond this Cairo's pixman backend refuses the surface anyway; a clear
// message beats a nil surface.
constexpr int kMaxSide = 32767;

}  // namespace

absl::StatusOr<SurfacePtr> CreateImageSurface(int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    return absl::InvalidArgumentError(
        absl::StrCat("image size ", width, "x", height, " is invalid: expected 1..", kMaxSide, " pixels per side"));
  }
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return absl::ResourceExhaustedError(absl::StrCat("cannot create a ", width, "x", height, " image surface: ",
                                                     cairo_status_to_string(cairo_surface_status(surface.get()))));
  }
  ContextPtr cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  return surface;
}

absl::Status WritePng(cairo_surface_t* surface, const std::string& path) {
  cairo_surface_flush(surface);
  // Encoded in memory, then written like every other file (io::WriteFile:
  // checked, synced, renamed into place).
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(
      surface,
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  if (status != CAIRO_STATUS_SUCCESS) {
    return absl::InternalError(absl::StrCat("cannot encode PNG '", path, "': ", cairo_status_to_string(status)));
  }
  return io::WriteFile(path, png);
}

absl::StatusOr<SurfacePtr> ReadPng(const std::string& path) {
  SurfacePtr surface(cairo_image_surface_create_from_png(path.c_str()));
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status != CAIRO_STATUS_SUCCESS) {
    return absl::NotFoundError(absl::StrCat("cannot read PNG '", path, "': ", cairo_status_to_string(status)));
  }
  return surface;
}

Pixel PixelAt(cairo_surface_t* surface, int x, int y) {
  cairo_surface_flush(surface);
  const unsigned char* row =
      cairo_image_surface_get_data(surface) + static_cast<ptrdiff_t>(y) * cairo_image_surface_get_stride(surface);
  uint32_t word;
  std::memcpy(&word, row + static_cast<ptrdiff_t>(x) * 4, sizeof(word));
  // Cairo stores native-endian 0xAARRGGBB words with premultiplied colour.
  const bool has_alpha = cairo_image_surface_get_format(surface) == CAIRO_FORMAT_ARGB32;
  const uint32_t alpha = has_alpha ? (word >> 24) & 0xff : 0xff;
  const auto channel = [&](int shift) -> uint8_t {
    const uint32_t premultiplied = (word >> shift) & 0xff;
    if (alpha == 0) return 0;
    return static_cast<uint8_t>((premultiplied * 255 + alpha / 2) / alpha);
  };
  return {channel(16), channel(8), channel(0), static_cast<uint8_t>(alpha)};
}

}  // namespace neuroaction::render
