#include "ui/png_encoder.hpp"

#include <isa-l/igzip_lib.h>
#include <png.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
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
// the whole compressed as one zlib stream by Intel's ISA-L (igzip) at level 1. On the figure-8's
// frames with every panel this takes 2.1–2.8 ms where libdeflate's level 1 took 8.9–10.7 ms (which
// costs the same per byte even on a frame of zeros), for a file 6% larger. Unfiltered rows, because
// runs of one colour are runs of bytes for the match finder, while SUB turns them into runs of
// zeros broken at every edge (10% smaller at the same speed).
// Buffers kept per thread from frame to frame: fresh megabytes each frame cost as much kernel time
// (page faults) as the compression. Caches only: no result depends on them.
struct Scratch {
  std::vector<unsigned char> rows;  // each with its filter byte
  std::vector<unsigned char> idat;  // sized for the worst case, `idat_size` of it used
  std::size_t idat_size = 0;
  std::vector<unsigned char> level_buffer;  // igzip's hash tables for level 1
};

Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

// `channels`: 3 (RGB) or 4 (RGBA, the alpha dropped)
bool compress_rows(const unsigned char* pixels, int channels, int width, int height,
                   Scratch& scratch) {
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  const std::size_t in_stride =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  std::vector<unsigned char>& rows = scratch.rows;
  // igzip reads a little past its input (its hashes and match compares look ahead, then are cut
  // at the end): zeros there, so that the bytes it writes depend on the pixels alone
  constexpr std::size_t kPadding = 64;
  const std::size_t size = (stride + 1) * static_cast<std::size_t>(height);
  rows.resize(size + kPadding);
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    const unsigned char* in = pixels + y * in_stride;
    unsigned char* out = rows.data() + y * (stride + 1);
    out[0] = 0;  // None
    if (channels == 3) {
      std::memcpy(out + 1, in, stride);
    } else {
      // four bytes copied per pixel, three kept: the fourth is overwritten by the next pixel
      // (after the last one, by the next row's filter byte or the padding at the end)
      for (std::size_t x = 0; x < static_cast<std::size_t>(width); ++x) {
        std::memcpy(out + 1 + 3 * x, in + 4 * x, 4);
      }
    }
  }
  std::fill(rows.begin() + static_cast<std::ptrdiff_t>(size), rows.end(), 0);
  // stateless compression needs room for all of it: at worst stored blocks (5 bytes of header
  // each 64 KiB) within the zlib header and trailer
  const std::size_t bound = size + 5 * (size / 65535 + 1) + 64;
  if (bound > std::numeric_limits<std::uint32_t>::max()) return false;  // igzip counts in 32 bits
  if (scratch.idat.size() < bound) scratch.idat.resize(bound);
  // igzip's hash tables cleared each time (20 µs), so that no frame's bytes can depend on the
  // frame before; the stream zeroed before its init, which leaves fields such as hist_bits alone
  // (valgrind: uninitialised reads, and files compressed with another window)
  scratch.level_buffer.assign(ISAL_DEF_LVL1_DEFAULT, 0);
  isal_zstream stream{};
  isal_deflate_stateless_init(&stream);
  stream.level = 1;
  stream.level_buf = scratch.level_buffer.data();
  stream.level_buf_size = static_cast<std::uint32_t>(scratch.level_buffer.size());
  stream.gzip_flag = IGZIP_ZLIB;
  stream.next_in = rows.data();
  stream.avail_in = static_cast<std::uint32_t>(size);
  stream.next_out = scratch.idat.data();
  stream.avail_out = static_cast<std::uint32_t>(scratch.idat.size());
  if (isal_deflate_stateless(&stream) != COMP_OK) return false;
  scratch.idat_size = stream.total_out;
  return true;
}

// libpng writes the signature, the header and the chunks (with their CRCs); its setjmp error
// handling is kept free of objects with destructors; false on failure
bool write_png(int width, int height, const unsigned char* idat, std::size_t idat_size,
               Sink* sink) {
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
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), idat, idat_size);
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  png_destroy_write_struct(&png, &info);
  return true;
}

void encode(const unsigned char* pixels, int channels, int width, int height,
            std::vector<unsigned char>& png) {
  if (pixels == nullptr) throw std::invalid_argument("encode_png: null pixels");
  if (width < 1 || height < 1 || width > (1 << 24) || height > (1 << 24)) {
    throw std::invalid_argument("encode_png: bad size " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  png.clear();
  png.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));  // ~1/3 of raw
  Sink sink{&png, false, "libpng could not allocate its structures"};
  Scratch& scratch = thread_scratch();
  if (!compress_rows(pixels, channels, width, height, scratch)) {
    png.clear();
    throw std::runtime_error("PNG encoding failed: igzip could not compress the rows");
  }
  if (!write_png(width, height, scratch.idat.data(), scratch.idat_size, &sink)) {
    png.clear();
    throw std::runtime_error(std::string("PNG encoding failed: ") + sink.message);
  }
}

}  // namespace

void encode_png(const unsigned char* rgb, int width, int height, std::vector<unsigned char>& png) {
  encode(rgb, 3, width, height, png);
}

void encode_png_from_rgba(const unsigned char* rgba, int width, int height,
                          std::vector<unsigned char>& png) {
  encode(rgba, 4, width, height, png);
}

std::vector<unsigned char> encode_png(const unsigned char* rgb, int width, int height) {
  std::vector<unsigned char> png;
  encode_png(rgb, width, height, png);
  return png;
}

}  // namespace omnicaster
