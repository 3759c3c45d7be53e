// One frame of the 3D view: build the triangles on the CPU; clear to the floor's colour and draw
// the floor's layers in painter's order without depth (sky band, grid, patches, shadows and bands,
// trails and rims, fog) and the world's obstacles lit with depth; then the robot — steer arrows and
// grip rings, then the lit solids with depth — anti-aliased:
// its screen rectangle supersampled 2×2 and averaged over the floor, or the whole frame
// multisampled and resolved into the output framebuffer.
#include "ui/scene/scene_renderer.hpp"

#include <glad/gl.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include "ui/gl_objects.hpp"
#include "ui/scene/backdrop.hpp"
#include "ui/scene/camera.hpp"
#include "ui/scene/palette.hpp"
#include "ui/scene/scene_geometry.hpp"
#include "ui/scene/shaders.hpp"

namespace omnicaster {

namespace {

using Antialiasing = SceneRendererOptions::Antialiasing;

void set_matrix(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();  // column-major, as GL wants it
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}

// a float attribute of an interleaved vertex struct
void attribute(GLuint index, GLint size, GLsizei stride, std::size_t offset) {
  glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offset));
  glEnableVertexAttribArray(index);
}

void check_complete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string("scene: the ") + what +
                             " framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
}

// the light comes from above and over the viewer's left shoulder, so what faces the camera is lit
Eigen::Vector3d light_direction(const CameraMatrices& camera) {
  Eigen::Vector2d towards_eye = (camera.eye - camera.target).head<2>();
  if (camera.orthographic || towards_eye.norm() < 1e-6) towards_eye = {-0.45, -0.9};
  towards_eye.normalize();
  const double turn = 0.6;  // [rad], to the viewer's left
  const Eigen::Vector2d h(std::cos(turn) * towards_eye.x() - std::sin(turn) * towards_eye.y(),
                          std::sin(turn) * towards_eye.x() + std::cos(turn) * towards_eye.y());
  return Eigen::Vector3d(0.55 * h.x(), 0.55 * h.y(), 0.83).normalized();
}

// A pixel rectangle in GL's window coordinates (origin bottom left).
struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const Rect&) const = default;
};

// the screen rectangle the robot and its arrows cover (2 px of margin), clipped to the frame;
// the whole frame if part of them is behind the eye (every vertex projected: the corners of their
// box in the world would cover up to twice the area on screen)
template <typename Vertex>
bool extend_rect(const std::vector<Vertex>& vertices, const CameraMatrices& camera, int width,
                 int height, Eigen::Array4d& box) {
  const Eigen::Matrix4f view_proj = camera.view_proj.cast<float>();
  const float near_w = static_cast<float>(0.5 * camera.near_plane);
  for (const Vertex& v : vertices) {
    const Eigen::Vector4f clip =
        view_proj * Eigen::Vector4f(v.position[0], v.position[1], v.position[2], 1.0f);
    if (clip.w() < near_w) return false;
    // window coordinates, y up
    const double x = (clip.x() / clip.w() + 1.0) * 0.5 * width;
    const double y = (clip.y() / clip.w() + 1.0) * 0.5 * height;
    box = box.min(Eigen::Array4d(x, y, INFINITY, INFINITY))
              .max(Eigen::Array4d(-INFINITY, -INFINITY, x, y));
  }
  return true;
}

Rect robot_rect(const SceneGeometry& geometry, const CameraMatrices& camera, int width,
                int height) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Array4d box(inf, inf, -inf, -inf);  // x0, y0, x1, y1
  if (!extend_rect(geometry.solids.vertices(), camera, width, height, box) ||
      !extend_rect(geometry.robot_floor.vertices(), camera, width, height, box)) {
    return {0, 0, width, height};
  }
  if (!(box[0] <= box[2] && box[1] <= box[3])) return {};
  Rect r;
  r.x = std::clamp(static_cast<int>(std::floor(box[0])) - 2, 0, width);
  r.y = std::clamp(static_cast<int>(std::floor(box[1])) - 2, 0, height);
  r.width = std::clamp(static_cast<int>(std::ceil(box[2])) + 2, 0, width) - r.x;
  r.height = std::clamp(static_cast<int>(std::ceil(box[3])) + 2, 0, height) - r.y;
  return r;
}

Rect intersection(const Rect& a, const Rect& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.width, b.x + b.width);
  const int y1 = std::min(a.y + a.height, b.y + b.height);
  if (x1 <= x0 || y1 <= y0) return {};
  return {x0, y0, x1 - x0, y1 - y0};
}

// `region` (top-down pixels) in GL's bottom-up rows, whole pixels covering it
Rect region_rect(const ViewRegion& region, int height) {
  const int x0 = static_cast<int>(std::floor(region.x));
  const int x1 = static_cast<int>(std::ceil(region.x + region.w));
  const int top = static_cast<int>(std::floor(region.y));
  const int bottom = static_cast<int>(std::ceil(region.y + region.h));
  return {x0, height - bottom, x1 - x0, bottom - top};
}

}  // namespace

struct SceneRenderer::Gl {
  explicit Gl(const SceneRendererOptions& options)
      : antialiasing(options.antialiasing),
        cull_back_faces(options.cull_back_faces),
        line("line", shaders::kLineVertex, shaders::kLineFragment),
        flat("flat", shaders::kFlatVertex, shaders::kFlatFragment),
        lit("lit", shaders::kLitVertex, shaders::kLitFragment),
        composite("composite", shaders::kFullScreenVertex, shaders::kCompositeFragment),
        downsample("downsample", shaders::kFullScreenVertex, shaders::kDownsampleFragment) {
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::clamp(options.samples, 1, std::max(1, static_cast<int>(max_samples)));
    if (antialiasing == Antialiasing::none) samples = 1;
    if (antialiasing == Antialiasing::robot) samples = 4;  // 2×2 supersampling
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);

    // vertex layouts: line (ends, side, width, rgba), flat (position, rgba), lit (position,
    // normal, rgb); one buffer each, refilled per draw
    glBindVertexArray(line_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo.get());
    attribute(0, 3, sizeof(LineVertex), offsetof(LineVertex, a));
    attribute(1, 3, sizeof(LineVertex), offsetof(LineVertex, b));
    attribute(2, 3, sizeof(LineVertex), offsetof(LineVertex, before));
    attribute(3, 3, sizeof(LineVertex), offsetof(LineVertex, after));
    attribute(4, 1, sizeof(LineVertex), offsetof(LineVertex, end));
    attribute(5, 1, sizeof(LineVertex), offsetof(LineVertex, side));
    attribute(6, 1, sizeof(LineVertex), offsetof(LineVertex, width_px));
    attribute(7, 4, sizeof(LineVertex), offsetof(LineVertex, colour));
    glBindVertexArray(flat_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, flat_vbo.get());
    attribute(0, 3, sizeof(FlatVertex), offsetof(FlatVertex, position));
    attribute(1, 4, sizeof(FlatVertex), offsetof(FlatVertex, colour));
    glBindVertexArray(lit_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, lit_vbo.get());
    attribute(0, 3, sizeof(LitVertex), offsetof(LitVertex, position));
    attribute(1, 3, sizeof(LitVertex), offsetof(LitVertex, normal));
    attribute(2, 3, sizeof(LitVertex), offsetof(LitVertex, colour));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    // the uniforms that never change
    glUseProgram(lit.get());
    glUniform3f(lit.uniform("u_light"), 0.60f, 0.60f, 0.58f);
    glUniform3f(lit.uniform("u_sky_ambient"), 0.46f, 0.47f, 0.50f);
    glUniform3f(lit.uniform("u_ground_ambient"), 0.30f, 0.29f, 0.28f);
    glUseProgram(composite.get());
    glUniform1i(composite.uniform("u_frame"), 0);
    glUseProgram(downsample.get());
    glUniform1i(downsample.uniform("u_frame"), 0);
    glUseProgram(0);

    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
      throw std::runtime_error("scene: GL error " + std::to_string(error) +
                               " while creating the renderer");
    }
  }

  // the multisampled target and its resolve texture, grown to at least w×h
  void reserve_target(int w, int h) {
    if (w <= target_width && h <= target_height) return;
    w = std::max(w, target_width);
    h = std::max(h, target_height);
    if (w > max_size || h > max_size) {
      throw std::invalid_argument("scene: frame " + std::to_string(w) + "x" + std::to_string(h) +
                                  " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_size));
    }
    glBindRenderbuffer(GL_RENDERBUFFER, colour.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, depth.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, target.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              depth.get());
    check_complete("multisampled");
    glBindTexture(GL_TEXTURE_2D, resolved.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_target.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolved.get(), 0);
    check_complete("resolve");
    glBindFramebuffer(GL_FRAMEBUFFER, output);
    target_width = w;
    target_height = h;
  }

  // the supersampled target (colour texture, depth), grown to at least w×h
  void reserve_supersampled(int w, int h) {
    if (w <= super_width && h <= super_height) return;
    w = std::max(w, super_width);
    h = std::max(h, super_height);
    if (w > max_size || h > max_size) {
      throw std::invalid_argument("scene: supersampled robot " + std::to_string(w) + "x" +
                                  std::to_string(h) + " exceeds GL_MAX_RENDERBUFFER_SIZE " +
                                  std::to_string(max_size));
    }
    glBindTexture(GL_TEXTURE_2D, super_colour.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, super_depth.get());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, super_target.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, super_colour.get(),
                           0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              super_depth.get());
    check_complete("supersampled");
    glBindFramebuffer(GL_FRAMEBUFFER, output);
    super_width = w;
    super_height = h;
  }

  // the robot drawn at 2×2 samples per pixel of its rectangle `r`, then averaged over framebuffer
  // 0 (premultiplied: the target starts transparent black)
  void draw_robot_supersampled(const CameraMatrices& camera, const Rect& r, int width, int height) {
    reserve_supersampled(2 * r.width, 2 * r.height);
    glBindFramebuffer(GL_FRAMEBUFFER, super_target.get());
    glViewport(-2 * r.x, -2 * r.y, 2 * width, 2 * height);
    // the whole target cleared: on llvmpipe a fill per tile, where a clear of part of it would
    // shade every pixel like a draw (the target may be larger than this rectangle needs)
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2 * r.width, 2 * r.height);
    draw_robot(camera);
    glBindFramebuffer(GL_FRAMEBUFFER, output);
    glViewport(0, 0, width, height);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    draw_texture_at(downsample, super_colour.get(), r);
    glDisable(GL_BLEND);
  }

  // `program` (a full-screen pass reading `texture` as u_frame, shifted by u_offset) over
  // the output framebuffer's rectangle `at`
  void draw_texture_at(const GlProgram& program, GLuint texture, const Rect& at) {
    glBindFramebuffer(GL_FRAMEBUFFER, output);
    glScissor(at.x, at.y, at.width, at.height);
    glUseProgram(program.get());
    glUniform2i(program.uniform("u_offset"), at.x, at.y);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glBindVertexArray(empty_vao.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  template <typename Vertex>
  static void upload(GLuint vbo, const std::vector<Vertex>& vertices) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STREAM_DRAW);
  }

  void draw_flat(const std::vector<FlatVertex>& vertices, const Eigen::Matrix4d& view_proj) {
    if (vertices.empty()) return;
    glUseProgram(flat.get());
    set_matrix(flat.uniform("u_view_proj"), view_proj);
    glBindVertexArray(flat_vao.get());
    upload(flat_vbo.get(), vertices);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  }

  // lines, faded out about fade.xy from fade.z to fade.w (0: not at all)
  void draw_lines(const std::vector<LineVertex>& vertices, const Eigen::Matrix4d& view_proj,
                  int width, int height, const Eigen::Vector4d& fade = Eigen::Vector4d::Zero()) {
    if (vertices.empty()) return;
    glUseProgram(line.get());
    set_matrix(line.uniform("u_view_proj"), view_proj);
    glUniform2f(line.uniform("u_viewport"), static_cast<float>(width), static_cast<float>(height));
    const Eigen::Vector4f f = fade.cast<float>();
    glUniform4f(line.uniform("u_fade"), f.x(), f.y(), f.z(), f.w());
    glBindVertexArray(line_vao.get());
    upload(line_vbo.get(), vertices);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  }

  // the floor's layers, blended in painter's order without depth
  void draw_floor(const CameraMatrices& camera, int width, int height) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    draw_flat(backdrop.sky, Eigen::Matrix4d::Identity());
    draw_lines(backdrop.minor_grid.vertices(), camera.view_proj, width, height,
               {backdrop.minor_fade_centre.x(), backdrop.minor_fade_centre.y(),
                0.6 * kMinorGridRadius, kMinorGridRadius});
    draw_lines(backdrop.grid.vertices(), camera.view_proj, width, height,
               {backdrop.fade_centre.x(), backdrop.fade_centre.y(), backdrop.fade_start,
                backdrop.fade_end});
    draw_flat(geometry.floor_overlays.vertices(), camera.view_proj);
    draw_lines(geometry.floor_lines.vertices(), camera.view_proj, width, height);
    glEnable(GL_DEPTH_CLAMP);  // the fog's outer rings lie beyond the far plane
    draw_flat(backdrop.fog.vertices(), camera.view_proj);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_BLEND);
    draw_lit(geometry.world_solids.vertices(), camera);  // the obstacles stand on the floor
  }

  // the robot: its steer arrows, grip rings and truss (blended), then its solids with depth,
  // then the truss faintly over them
  void draw_robot(const CameraMatrices& camera) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    draw_flat(geometry.robot_floor.vertices(), camera.view_proj);
    glDisable(GL_BLEND);
    draw_lit(geometry.solids.vertices(), camera);
    if (geometry.see_through.vertices().empty()) return;
    glEnable(GL_BLEND);
    draw_flat(geometry.see_through.vertices(), camera.view_proj);
    glDisable(GL_BLEND);
  }

  // lit solids with depth, back faces culled if asked
  void draw_lit(const std::vector<LitVertex>& solids, const CameraMatrices& camera) {
    if (solids.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (cull_back_faces) {
      glEnable(GL_CULL_FACE);  // LitMesh winds every triangle counter-clockwise from outside
      glCullFace(GL_BACK);
      glFrontFace(GL_CCW);
    }
    glUseProgram(lit.get());
    set_matrix(lit.uniform("u_view_proj"), camera.view_proj);
    const Eigen::Vector3f light = light_direction(camera).cast<float>();
    glUniform3f(lit.uniform("u_light_direction"), light.x(), light.y(), light.z());
    glBindVertexArray(lit_vao.get());
    upload(lit_vbo.get(), solids);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(solids.size()));
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
  }

  // the multisampled target's (0, 0, w, h) resolved, then drawn into the output framebuffer at `at`
  void resolve_into_default(const Rect& at) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_target.get());
    glScissor(0, 0, at.width, at.height);
    glBlitFramebuffer(0, 0, at.width, at.height, 0, 0, at.width, at.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glDisable(GL_BLEND);
    draw_texture_at(composite, resolved.get(), at);
  }

  Antialiasing antialiasing;
  bool cull_back_faces;
  GlProgram line, flat, lit, composite, downsample;
  GlName empty_vao{GlName::Kind::vertex_array};
  GlName line_vao{GlName::Kind::vertex_array};
  GlName line_vbo{GlName::Kind::buffer};
  GlName flat_vao{GlName::Kind::vertex_array};
  GlName flat_vbo{GlName::Kind::buffer};
  GlName lit_vao{GlName::Kind::vertex_array};
  GlName lit_vbo{GlName::Kind::buffer};
  GlName target{GlName::Kind::framebuffer};  // multisampled
  GlName colour{GlName::Kind::renderbuffer};
  GlName depth{GlName::Kind::renderbuffer};
  GlName resolve_target{GlName::Kind::framebuffer};
  GlName resolved{GlName::Kind::texture};
  GlName super_target{GlName::Kind::framebuffer};  // the robot supersampled 2×2
  GLuint output = 0;  // the frame's framebuffer: the one bound for drawing when draw() began
  GlName super_colour{GlName::Kind::texture};
  GlName super_depth{GlName::Kind::renderbuffer};
  int super_width = 0;  // allocated so far
  int super_height = 0;
  int samples = 1;
  GLint max_size = 0;
  int target_width = 0;  // allocated so far
  int target_height = 0;
  SceneGeometry geometry;  // reused between frames
  Backdrop backdrop;
};

SceneRenderer::SceneRenderer(const SceneRendererOptions& options)
    : gl_(std::make_unique<Gl>(options)) {
  stats_.samples = gl_->samples;
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::draw(const Snapshot& snapshot, int width, int height, const ViewRegion& region,
                         ScenePixels pixels, const std::optional<std::array<float, 3>>& surround) {
  // the camera first: it checks the size, pose and view
  const CameraMatrices camera =
      camera_matrices(snapshot.camera, snapshot.pose, width, height, region);
  Gl& g = *gl_;
  GLint bound = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  g.output = static_cast<GLuint>(bound);
  build_scene_geometry(snapshot, g.geometry);
  build_backdrop(camera, snapshot.camera, snapshot.pose, width, height, g.backdrop);
  stats_.triangles = g.geometry.triangle_count() + g.backdrop.sky.size() / 3 +
                     g.backdrop.minor_grid.triangle_count() + g.backdrop.grid.triangle_count() +
                     g.backdrop.fog.triangle_count();
  const Rect frame{0, 0, width, height};
  const bool whole_frame = g.antialiasing == Antialiasing::frame;
  // what is drawn after the clear: the frame, or the region alone where the panels hide the rest
  // (GL's rows count from the bottom); the multisampled frame resolves whole
  const Rect drawn = pixels == ScenePixels::region && !region.empty() && !whole_frame
                         ? intersection(frame, region_rect(region, height))
                         : frame;
  if (whole_frame) g.reserve_target(width, height);

  // the floor, into the multisampled target (frame) or straight into the output framebuffer
  glBindFramebuffer(GL_FRAMEBUFFER, whole_frame ? g.target.get() : g.output);
  glViewport(0, 0, width, height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, width, height);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  const bool surrounded = surround && !(drawn == frame);
  if (surrounded) {
    glClearColor((*surround)[0], (*surround)[1], (*surround)[2], 1.0f);
  } else {
    glClearColor(palette::kFloor.r, palette::kFloor.g, palette::kFloor.b, 1.0f);
  }
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glScissor(drawn.x, drawn.y, drawn.width, drawn.height);
  if (surrounded) {
    glClearColor(palette::kFloor.r, palette::kFloor.g, palette::kFloor.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  g.draw_floor(camera, width, height);

  // the robot
  if (g.antialiasing == Antialiasing::robot) {
    const Rect r = intersection(robot_rect(g.geometry, camera, width, height), drawn);
    stats_.antialiased_pixels = static_cast<long>(r.width) * r.height;
    if (!r.empty()) g.draw_robot_supersampled(camera, r, width, height);
  } else {
    g.draw_robot(camera);
    stats_.antialiased_pixels = whole_frame ? static_cast<long>(width) * height : 0;
    if (whole_frame) g.resolve_into_default(frame);
  }

  // leave the state documented in the header
  glBindFramebuffer(GL_FRAMEBUFFER, g.output);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
}

}  // namespace omnicaster
