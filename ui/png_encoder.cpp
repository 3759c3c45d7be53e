#include "ui/png_encoder.hpp"

#include <png.h>

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace omnicaster {

namespace {

// where libpng's callbacks put bytes and errors; plain data, so longjmp may cross it
struct Sink {
  std::vector<unsigned char>* out;
  bool out_of_memory;
  char message[256];
};

void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, std::size_t size) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->out->insert(sink->out->end(), data, data + size);
  } catch (...) {
    sink->out_of_memory = true;
  }
  // outside the handler: png_error longjmps
  if (sink->out_of_memory) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

// libpng's setjmp error handling, kept free of objects with destructors; false on failure
bool encode_rows(const unsigned char* rgb, int width, int height, Sink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }

  // header, then the fast settings: level 1, SUB filter only
  png_set_write_fn(png, sink, on_write, on_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);

  // rows, top-down
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, rgb + static_cast<std::size_t>(y) * stride);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void encode_png(const unsigned char* rgb, int width, int height, std::vector<unsigned char>& png) {
  if (rgb == nullptr) throw std::invalid_argument("encode_png: null pixels");
  if (width < 1 || height < 1 || width > (1 << 24) || height > (1 << 24)) {
    throw std::invalid_argument("encode_png: bad size " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  png.clear();
  Sink sink{&png, false, "libpng could not allocate its structures"};
  if (!encode_rows(rgb, width, height, &sink)) {
    png.clear();
    throw std::runtime_error(std::string("PNG encoding failed: ") + sink.message);
  }
}

std::vector<unsigned char> encode_png(const unsigned char* rgb, int width, int height) {
  std::vector<unsigned char> png;
  encode_png(rgb, width, height, png);
  return png;
}

}  // namespace omnicaster
