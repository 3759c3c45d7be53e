#include "ui/gl_objects.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace omnicaster {

GlName::GlName(Kind kind) : kind_(kind) {
  switch (kind_) {
    case Kind::buffer:
      glGenBuffers(1, &name_);
      break;
    case Kind::vertex_array:
      glGenVertexArrays(1, &name_);
      break;
    case Kind::framebuffer:
      glGenFramebuffers(1, &name_);
      break;
    case Kind::renderbuffer:
      glGenRenderbuffers(1, &name_);
      break;
    case Kind::texture:
      glGenTextures(1, &name_);
      break;
  }
}

GlName::~GlName() {
  release();
}

GlName::GlName(GlName&& other) noexcept
    : kind_(other.kind_), name_(std::exchange(other.name_, 0)) {}

GlName& GlName::operator=(GlName&& other) noexcept {
  if (this != &other) {
    release();
    kind_ = other.kind_;
    name_ = std::exchange(other.name_, 0);
  }
  return *this;
}

void GlName::release() {
  if (name_ == 0) return;
  switch (kind_) {
    case Kind::buffer:
      glDeleteBuffers(1, &name_);
      break;
    case Kind::vertex_array:
      glDeleteVertexArrays(1, &name_);
      break;
    case Kind::framebuffer:
      glDeleteFramebuffers(1, &name_);
      break;
    case Kind::renderbuffer:
      glDeleteRenderbuffers(1, &name_);
      break;
    case Kind::texture:
      glDeleteTextures(1, &name_);
      break;
  }
  name_ = 0;
}

namespace {

GLuint compile(const std::string& program_name, GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error("scene shader '" + program_name + "' (" +
                             (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             ") does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const char* vertex_source,
                     const char* fragment_source)
    : name_(name) {
  const GLuint vs = compile(name_, GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compile(name_, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program_, length, nullptr, log.data());
    glDeleteProgram(program_);
    throw std::runtime_error("scene program '" + name_ + "' does not link: " + log.data());
  }
}

GlProgram::~GlProgram() {
  glDeleteProgram(program_);
}

GLint GlProgram::uniform(const char* uniform_name) const {
  const GLint location = glGetUniformLocation(program_, uniform_name);
  if (location < 0) {
    throw std::runtime_error("scene program '" + name_ + "' has no uniform '" + uniform_name + "'");
  }
  return location;
}

}  // namespace omnicaster
