// Headless rendering end to end: an OSMesa context, a GL 3.3 core triangle, an ImGui window, the
// pixels read back top-down, a PNG written atomically; determinism, errors, and frame timings.
#include <glad/gl.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <png.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/files/output_file.hpp"
#include "app/platform/osmesa_context.hpp"
#include "ui/gl_objects.hpp"
#include "ui/imgui_frame.hpp"
#include "ui/png_encoder.hpp"

namespace omnicaster {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr std::array<float, 3> kClear = {0.1f, 0.2f, 0.3f};
constexpr std::array<float, 3> kTriangle = {1.0f, 0.5f, 0.0f};
// the triangle, in normalised device coordinates: upper right, so a flipped image fails
constexpr std::array<float, 6> kTriangleNdc = {0.2f, 0.1f, 0.8f, 0.1f, 0.5f, 0.9f};
constexpr float kDt = 1.0f / 30.0f;

std::filesystem::path output_dir() {
#ifdef OMNICASTER_TEST_OUTPUT_DIR
  const std::filesystem::path dir = OMNICASTER_TEST_OUTPUT_DIR;
#else
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "omnicaster_headless";
#endif
  std::filesystem::create_directories(dir);
  return dir;
}

// a colour channel as the framebuffer stores it
int unorm8(float c) {
  return static_cast<int>(c * 255.0f + 0.5f);
}

std::array<int, 3> pixel(const std::vector<unsigned char>& rgb, int width, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void expect_colour(const std::array<int, 3>& got, const std::array<float, 3>& want, int tolerance,
                   const std::string& where) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got[c], unorm8(want[c]), tolerance) << where << ", channel " << c;
  }
}

// NDC → top-down pixel coordinates of a width×height image
std::array<int, 2> to_pixel(float x_ndc, float y_ndc, int width, int height) {
  return {static_cast<int>((x_ndc + 1.0f) * 0.5f * width),
          static_cast<int>((1.0f - y_ndc) * 0.5f * height)};
}

// a flat-coloured triangle: one VAO, one VBO, a two-stage GL 3.3 core program
class Triangle {
 public:
  Triangle()
      : program_("triangle",
                 "#version 330 core\n"
                 "layout(location = 0) in vec2 p;\n"
                 "void main() { gl_Position = vec4(p, 0.0, 1.0); }\n",
                 "#version 330 core\n"
                 "uniform vec3 colour;\n"
                 "out vec4 frag;\n"
                 "void main() { frag = vec4(colour, 1.0); }\n"),
        colour_(program_.uniform("colour")) {
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
    glBufferData(GL_ARRAY_BUFFER, sizeof kTriangleNdc, kTriangleNdc.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    glEnableVertexAttribArray(0);
    glBindVertexArray(0);
  }

  void draw() const {
    glUseProgram(program_.get());
    glUniform3f(colour_, kTriangle[0], kTriangle[1], kTriangle[2]);
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
  }

 private:
  GlProgram program_;
  GLint colour_;
  GlName vao_{GlName::Kind::vertex_array};
  GlName vbo_{GlName::Kind::buffer};
};

// one frame in the loop's phases: clear, scene, panels, render
void render_frame(const OsmesaContext& gl, ImguiFrame& ui, const Triangle& triangle) {
  // clear and scene
  glViewport(0, 0, gl.width(), gl.height());
  glClearColor(kClear[0], kClear[1], kClear[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  triangle.draw();

  // panels
  ui.begin_frame(gl.width(), gl.height(), kDt);
  ImGui::SetNextWindowPos(ImVec2(20.0f, 20.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(360.0f, 120.0f), ImGuiCond_Always);
  ImGui::Begin("Status");
  ImGui::Text("sim time 1.234 s   real-time factor 1.00");
  ImGui::Text("\xce\xb2 = 0.52 rad   \xcf\x86\xcc\x87 = 3.1 rad/s   \xce\xba = 1.73");
  ImGui::End();
  ui.end_frame();
}

// decodes a PNG with libpng's simplified API, as RGB
std::vector<unsigned char> decode_png(const std::vector<unsigned char>& png, int& width,
                                      int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, png.data(), png.size())) {
    throw std::runtime_error(std::string("decode: ") + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("decode: ") + image.message);
  }
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
  return rgb;
}

void write_png_file(const std::filesystem::path& path, const std::vector<unsigned char>& png) {
  write_output_file(path.string(),
                    std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

TEST(Headless, TriangleStatusWindowAndPng) {
  OsmesaContext gl(kWidth, kHeight);
  std::printf("GL_VERSION %s, GL_RENDERER %s\n", gl.gl_version().c_str(), gl.gl_renderer().c_str());
  EXPECT_NE(gl.gl_version().find("Core Profile"), std::string::npos) << gl.gl_version();
  ImguiFrame ui;
  const Triangle triangle;

  // a window with a set size is drawn from its first frame
  render_frame(gl, ui, triangle);
  const std::vector<unsigned char> rgb = gl.read_rgb();
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  // the triangle at its centroid, the clear colour in the corner and at the mirrored centroid
  const float cx = (kTriangleNdc[0] + kTriangleNdc[2] + kTriangleNdc[4]) / 3.0f;
  const float cy = (kTriangleNdc[1] + kTriangleNdc[3] + kTriangleNdc[5]) / 3.0f;
  const auto [tx, ty] = to_pixel(cx, cy, kWidth, kHeight);
  expect_colour(pixel(rgb, kWidth, tx, ty), kTriangle, 1, "triangle centroid");
  expect_colour(pixel(rgb, kWidth, kWidth - 1, kHeight - 1), kClear, 1, "bottom-right corner");
  const auto [mx, my] = to_pixel(cx, -cy, kWidth, kHeight);
  expect_colour(pixel(rgb, kWidth, mx, my), kClear, 1, "mirrored centroid (rows top-down)");

  // the Status window: it exists, its background covers the clear colour, its text is drawn
  ImGuiWindow* window = ImGui::FindWindowByName("Status");
  ASSERT_NE(window, nullptr);
  EXPECT_FALSE(window->Hidden);
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const std::array<float, 3> over_clear = {bg.x * bg.w + kClear[0] * (1.0f - bg.w),
                                           bg.y * bg.w + kClear[1] * (1.0f - bg.w),
                                           bg.z * bg.w + kClear[2] * (1.0f - bg.w)};
  const int wx = static_cast<int>(window->Pos.x + window->Size.x) - 8;
  const int wy = static_cast<int>(window->Pos.y + window->Size.y) - 8;
  expect_colour(pixel(rgb, kWidth, wx, wy), over_clear, 2, "Status window background");
  int bright = 0;
  for (int y = static_cast<int>(window->Pos.y) + 24; y < wy; ++y) {
    for (int x = static_cast<int>(window->Pos.x); x < wx; ++x) {
      bright += pixel(rgb, kWidth, x, y)[0] > 200;
    }
  }
  EXPECT_GT(bright, 200) << "no text in the Status window";

  // the PNG: written atomically, and it decodes to the same pixels
  const std::vector<unsigned char> png = encode_png(rgb.data(), kWidth, kHeight);
  const std::filesystem::path path = output_dir() / "headless_smoke.png";
  write_png_file(path, png);
  std::printf("wrote %s (%zu bytes)\n", path.c_str(), png.size());
  int width = 0;
  int height = 0;
  EXPECT_EQ(decode_png(png, width, height), rgb);
  EXPECT_EQ(width, kWidth);
  EXPECT_EQ(height, kHeight);
  EXPECT_EQ(std::filesystem::file_size(path), png.size());
}

TEST(Headless, SameInputsSameBytes) {
  OsmesaContext gl(kWidth, kHeight);
  const Triangle triangle;
  // two sessions of three frames each, in fresh ImGui contexts
  std::array<std::array<std::vector<unsigned char>, 3>, 2> frames;
  for (auto& session : frames) {
    ImguiFrame ui;
    for (auto& frame : session) {
      render_frame(gl, ui, triangle);
      frame = gl.read_rgb();
    }
  }
  // frame k of one session is frame k of the other, to the byte, PNG included
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(frames[0][k] == frames[1][k]) << "frame " << k;
    EXPECT_TRUE(encode_png(frames[0][k].data(), kWidth, kHeight) ==
                encode_png(frames[1][k].data(), kWidth, kHeight))
        << "frame " << k;
  }
  // from the second frame on, unchanged inputs draw an unchanged image (the first frame of a
  // new window lacks its resize grip)
  EXPECT_TRUE(frames[0][1] == frames[0][2]);
}

// the triangle and the clear colour where they belong in a frame of the context's size
void expect_scene(const OsmesaContext& gl, const std::vector<unsigned char>& rgb,
                  const std::string& when) {
  const int w = gl.width();
  const int h = gl.height();
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(w) * h * 3) << when;
  const auto [tx, ty] = to_pixel(0.5f, 0.35f, w, h);
  expect_colour(pixel(rgb, w, tx, ty), kTriangle, 1, "triangle " + when);
  expect_colour(pixel(rgb, w, w - 1, h - 1), kClear, 1, "bottom-right corner " + when);
  expect_colour(pixel(rgb, w, w - 1, 0), kClear, 1, "top-right corner " + when);
  const auto [mx, my] = to_pixel(0.5f, -0.35f, w, h);
  expect_colour(pixel(rgb, w, mx, my), kClear, 1, "mirrored triangle " + when);
}

TEST(Headless, ResizeKeepsDrawing) {
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  const Triangle triangle;
  // smaller (the frame is a corner of the buffer), larger than ever (the buffer grows), back
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{1920, 1080}, std::pair{333, 777},
                             std::pair{kWidth, kHeight}}) {
    gl.resize(w, h);
    render_frame(gl, ui, triangle);
    render_frame(gl, ui, triangle);
    const std::vector<unsigned char> rgb = gl.read_rgb();
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    expect_scene(gl, rgb, "at " + size);
    write_png_file(output_dir() / ("headless_resized_" + size + ".png"),
                   encode_png(rgb.data(), w, h));
  }

  // a refused size leaves the old one working
  const std::vector<unsigned char> before = gl.read_rgb();
  EXPECT_THROW(gl.resize(0, 360), std::runtime_error);
  EXPECT_THROW(gl.resize(640, 16385), std::runtime_error);
  EXPECT_EQ(gl.width(), kWidth);
  EXPECT_EQ(gl.height(), kHeight);
  render_frame(gl, ui, triangle);
  EXPECT_TRUE(gl.read_rgb() == before);
}

// resident memory in kB, from /proc
long resident_kb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  long pages = 0;
  long resident = 0;
  if (f != nullptr) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

TEST(Headless, ResizingBackAndForthDoesNotLeak) {
  // OSMesa keeps every size it was made current with (≈ 11 MB each at 1920×1080)
  OsmesaContext gl(1920, 1080);
  gl.resize(kWidth, kHeight);
  glClear(GL_COLOR_BUFFER_BIT);
  std::vector<unsigned char> rgb = gl.read_rgb();
  const long before = resident_kb();
  for (int i = 0; i < 20; ++i) {
    gl.resize(i % 2 ? 1920 : kWidth, i % 2 ? 1080 : kHeight);
    glClear(GL_COLOR_BUFFER_BIT);
    gl.read_rgb(rgb);
  }
  EXPECT_LT(resident_kb() - before, 20 * 1024) << "kB grown over 20 resizes";
}

TEST(Headless, ClearErrors) {
  try {
    OsmesaContext bad(0, 720);
    ADD_FAILURE() << "a 0x720 context was created";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad framebuffer size 0x720"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(OsmesaContext(20000, 10), std::runtime_error);

  OsmesaContext gl(64, 64);
  try {
    ImguiFrame ui("/nonexistent/DejaVuSans.ttf");
    ADD_FAILURE() << "a missing font was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/DejaVuSans.ttf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos);
  }
  EXPECT_THROW(ImguiFrame("/etc/hostname"), std::runtime_error);  // not a font
  ImguiFrame ui;
  EXPECT_THROW(ui.begin_frame(64, 64, 0.0f), std::invalid_argument);
  EXPECT_THROW(ui.end_frame(), std::logic_error);
  EXPECT_THROW(encode_png(nullptr, 4, 4), std::invalid_argument);
  const std::vector<unsigned char> rgb(12, 0);
  EXPECT_THROW(encode_png(rgb.data(), 0, 4), std::invalid_argument);
}

TEST(Headless, FailedPngWriteLeavesNoFile) {
  std::vector<unsigned char> rgb(static_cast<std::size_t>(kWidth) * kHeight * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<unsigned char>(i * 7919 >> 5);
  const std::vector<unsigned char> png = encode_png(rgb.data(), kWidth, kHeight);
  const std::filesystem::path dir = output_dir() / "failed_write";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);

  // a directory that does not exist: the path is in the message
  try {
    write_png_file(dir / "missing" / "frame.png", png);
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "missing" / "frame.png").string()),
              std::string::npos)
        << e.what();
  }

  // a full disk, as a file size limit: the write fails midway and nothing is left
  rlimit old_limit{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_png_file(dir / "frame.png", png);
  } catch (const std::runtime_error&) {
    threw = true;
  }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "a partial or temporary file was left";
}

TEST(Headless, FrameTimings) {
  OsmesaContext gl(kWidth, kHeight);
  ImguiFrame ui;
  const Triangle triangle;
  std::vector<unsigned char> rgb;
  std::vector<unsigned char> png;
  std::vector<double> render_ms;
  std::vector<double> readback_ms;
  std::vector<double> encode_ms;
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
  };
  for (int i = 0; i < 22; ++i) {
    const auto t0 = Clock::now();
    render_frame(gl, ui, triangle);
    glFinish();
    const auto t1 = Clock::now();
    gl.read_rgb(rgb);
    const auto t2 = Clock::now();
    encode_png(rgb.data(), kWidth, kHeight, png);
    const auto t3 = Clock::now();
    if (i < 2) continue;  // warm-up: shader compiles, first allocations
    render_ms.push_back(ms(t1 - t0));
    readback_ms.push_back(ms(t2 - t1));
    encode_ms.push_back(ms(t3 - t2));
  }
  std::printf(
      "1280x720, median of 20: render %.2f ms, readback %.2f ms, render+readback %.2f ms, "
      "PNG encode %.2f ms (%zu bytes)\n",
      median(render_ms), median(readback_ms), median(render_ms) + median(readback_ms),
      median(encode_ms), png.size());
  EXPECT_FALSE(png.empty());

  // a busier image for the encoder: gradients, a grid and per-pixel noise (worse than a scene)
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * kWidth + x) * 3;
      const unsigned noise = (static_cast<unsigned>(x) * 73856093u ^ y * 19349663u) >> 28;
      const bool line = x % 40 == 0 || y % 40 == 0;
      rgb[i] = static_cast<unsigned char>(line ? 200 : x * 255 / kWidth + noise);
      rgb[i + 1] = static_cast<unsigned char>(line ? 200 : y * 255 / kHeight + noise);
      rgb[i + 2] = static_cast<unsigned char>(line ? 200 : 96 + noise);
    }
  }
  encode_ms.clear();
  for (int i = 0; i < 20; ++i) {
    const auto t0 = Clock::now();
    encode_png(rgb.data(), kWidth, kHeight, png);
    encode_ms.push_back(ms(Clock::now() - t0));
  }
  std::printf("1280x720 busy image, median of 20: PNG encode %.2f ms (%zu bytes)\n",
              median(encode_ms), png.size());
}

}  // namespace
}  // namespace omnicaster
