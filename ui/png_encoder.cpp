#include "ui/png_encoder.hpp"

#include <libdeflate.h>
#include <png.h>

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <memory>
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

// The image data: each row unfiltered (a leading filter byte 0, then its bytes; PNG spec §9.2),
// the whole compressed as one zlib stream by libdeflate at level 1. On the tour's frames, flat
// colours over large areas, this is 25% faster than the SUB filter at level 2 and 10% smaller:
// runs of one colour are runs of bytes for the match finder, while SUB turns them into runs of
// zeros broken at every edge.
// Buffers and the compressor, kept per thread from frame to frame: fresh megabytes each frame cost
// as much kernel time (page faults) as libdeflate saves. Caches only: no result depends on them.
struct Scratch {
  std::vector<unsigned char> rows;  // each with its filter byte
  std::vector<unsigned char> idat;
  std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor{
      nullptr, libdeflate_free_compressor};
};

Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

bool compress_rows(const unsigned char* rgb, int width, int height, Scratch& scratch) {
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  std::vector<unsigned char>& rows = scratch.rows;
  rows.resize((stride + 1) * static_cast<std::size_t>(height));
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    const unsigned char* in = rgb + y * stride;
    unsigned char* out = rows.data() + y * (stride + 1);
    out[0] = 0;  // None
    std::memcpy(out + 1, in, stride);
  }
  if (!scratch.compressor) scratch.compressor.reset(libdeflate_alloc_compressor(1));
  if (!scratch.compressor) return false;
  std::vector<unsigned char>& idat = scratch.idat;
  idat.resize(libdeflate_zlib_compress_bound(scratch.compressor.get(), rows.size()));
  const std::size_t size = libdeflate_zlib_compress(scratch.compressor.get(), rows.data(),
                                                    rows.size(), idat.data(), idat.size());
  idat.resize(size);
  return size > 0;
}

// libpng writes the signature, the header and the chunks (with their CRCs); its setjmp error
// handling is kept free of objects with destructors; false on failure
bool write_png(int width, int height, const std::vector<unsigned char>& idat, Sink* sink) {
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
  png_set_write_fn(png, sink, on_write, on_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // the compressed rows as one IDAT chunk, then IEND (png_write_end would expect the rows
  // written through libpng)
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), idat.data(), idat.size());
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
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
  png.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));  // ~1/3 of raw
  Sink sink{&png, false, "libpng could not allocate its structures"};
  Scratch& scratch = thread_scratch();
  if (!compress_rows(rgb, width, height, scratch)) {
    png.clear();
    throw std::runtime_error("PNG encoding failed: libdeflate could not compress the rows");
  }
  if (!write_png(width, height, scratch.idat, &sink)) {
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
