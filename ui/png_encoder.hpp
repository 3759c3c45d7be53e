// PNG encoding in memory, with the settings measured fastest on this platform: no row filter and
// ISA-L's igzip at level 1 (4× faster than libdeflate's level 1, 6% larger), one IDAT chunk,
// 8-bit RGB, no time or text chunks (same pixels → same bytes). Pure and thread-safe, so frames
// can be encoded on a worker thread; write the bytes with write_file_atomically
// (app/atomic_file.hpp).
#pragma once

#include <vector>

namespace omnicaster {

// Encodes width×height 8-bit RGB pixels, rows top-down and tightly packed (stride width×3).
// The overload reuses `png`'s storage; its old contents are replaced.
// @throws std::invalid_argument for a non-positive size or a null `rgb`.
// @throws std::runtime_error if igzip or libpng fails (libpng's message included; frames of 4 GiB
// or more are refused).
std::vector<unsigned char> encode_png(const unsigned char* rgb, int width, int height);
void encode_png(const unsigned char* rgb, int width, int height, std::vector<unsigned char>& png);

// The same PNG (RGB) from RGBA pixels (stride width×4), their alpha dropped: the layout
// OpenGL reads back fastest, repacked here where the rows are copied anyway.
void encode_png_from_rgba(const unsigned char* rgba, int width, int height,
                          std::vector<unsigned char>& png);

}  // namespace omnicaster
