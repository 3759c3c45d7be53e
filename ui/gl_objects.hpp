// Owning handles for the few GL object kinds the 3D view and the layer cache use, and a linked
// program. Each needs the GL context current that it was made in, at construction and destruction.
#pragma once

#include <glad/gl.h>

#include <string>

namespace omnicaster {

// One GL object name of a kind (glGen* on construction, glDelete* on destruction). Move-only.
class GlName {
 public:
  enum class Kind { buffer, vertex_array, framebuffer, renderbuffer, texture };

  explicit GlName(Kind kind);
  ~GlName();
  GlName(GlName&& other) noexcept;
  GlName& operator=(GlName&& other) noexcept;
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;

  GLuint get() const { return name_; }

 private:
  void release();
  Kind kind_;
  GLuint name_ = 0;
};

// A vertex + fragment program. `name` goes into error messages.
class GlProgram {
 public:
  // @throws std::runtime_error with the compiler's or linker's log.
  GlProgram(const std::string& name, const char* vertex_source, const char* fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint get() const { return program_; }
  // the location of a uniform the program uses
  // @throws std::runtime_error if it has none of that name (a typo, or optimised away).
  GLint uniform(const char* uniform_name) const;

 private:
  std::string name_;
  GLuint program_ = 0;
};

}  // namespace omnicaster
