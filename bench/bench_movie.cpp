// The movie features' cost (issue 14), in one run on one machine, printed as one JSON object:
//  - 720p end to end (render_movie to an MP4, default FXAA) with the shadow on and off,
//    alternated three times each, best of each;
//  - a bare OSMesa floor: a minimal loop drawing 8,000 Lambert-shaded triangles at 720p into
//    the default framebuffer and reading them back, no anti-aliasing, no encoding; twice: the
//    mesh a third of the image high (creature-sized, the rest a cleared background) and the
//    mesh filling the whole frame (every pixel shaded, as a movie frame's ground and sky are);
//  - a montage of four tiles at 1080p (render_montage to an MP4).
//   bench_movie FLIGHT.rec FRAMES
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "recording/recording.h"
#include "render/gl/gl.h"
#include "render/gl/gl_context.h"
#include "render/montage.h"
#include "render/render_job.h"

using namespace flyer;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Frames per second of the floor: a UV sphere of 8,000 triangles, `scale` times half the image
// high (0.33: a third of it; 2.1: past every corner, so every pixel is shaded).
struct Floor {
  double fps = 0.0;
  double covered = 0.0;  ///< Share of the pixels the mesh shades (the rest: the cleared colour).
};
Floor osmesa_floor(int width, int height, int frames, float scale) {
  GlContext context(width, height);
  const char* vs = R"(#version 330 core
layout(location = 0) in vec3 p;
uniform float aspect;
uniform float scale;
out vec3 n;
void main() { n = p; gl_Position = vec4(p.x * scale / aspect, p.y * scale, p.z * 0.1 + 0.5, 1.0); })";
  const char* fs = R"(#version 330 core
in vec3 n;
out vec4 color;
void main() { color = vec4(vec3(0.2 + 0.8 * max(dot(normalize(n), normalize(vec3(0.3, 0.4, 0.8))), 0.0)), 1.0); })";
  const GLuint program = gl::make_program("floor", vs, fs);
  std::vector<float> v;
  const int stacks = 40, slices = 100;  // 2 x 40 x 100 = 8,000 triangles
  auto at = [](int i, int j, std::vector<float>& out) {
    const double th = kPi * i / 40.0, ph = 2.0 * kPi * j / 100.0;
    out.insert(out.end(), {float(std::sin(th) * std::cos(ph)), float(std::cos(th)),
                           float(std::sin(th) * std::sin(ph))});
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      for (auto [a, b] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}})
        at(i + a, j + b, v);
    }
  }
  GLuint vao, vbo;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glUseProgram(program);
  glUniform1f(glGetUniformLocation(program, "aspect"), float(width) / height);
  glUniform1f(glGetUniformLocation(program, "scale"), scale);
  glEnable(GL_DEPTH_TEST);
  glViewport(0, 0, width, height);
  std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * height * 4);
  auto frame = [&] {
    glClearColor(0.8f, 0.86f, 0.92f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 3));
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  };
  frame();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) frame();
  const double fps = frames / seconds_since(t0);
  gl::check("floor");
  std::size_t shaded = 0;
  for (std::size_t i = 0; i < pixels.size(); i += 4) shaded += pixels[i + 2] != 235;  // clear blue
  return {fps, static_cast<double>(shaded) / (pixels.size() / 4)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_movie FLIGHT.rec FRAMES\n");
    return 2;
  }
  const FlightRecording r = read_recording_file(argv[1]);
  const int frames = std::atoi(argv[2]);
  const auto out = std::filesystem::temp_directory_path() / "flyer_bench_movie.mp4";
  RenderOptions o;  // 1280x720, FXAA, chase, trails, text line
  o.seconds = static_cast<double>(frames) / o.fps;
  double best_on = 0.0, best_off = 0.0;
  for (int round = 0; round < 3; ++round) {
    for (bool shadow : {true, false}) {
      o.shadow = shadow;
      const RenderResult res = render_movie(r, o, out, {});
      double& best = shadow ? best_on : best_off;
      best = std::max(best, res.frames / res.wall_s);
    }
  }
  const Floor floor = osmesa_floor(1280, 720, frames, 0.33f);
  const Floor filled = osmesa_floor(1280, 720, frames, 2.1f);
  MontageOptions m;
  m.render.width = 1920;
  m.render.height = 1080;
  m.render.seconds = o.seconds;
  const std::vector<FlightRecording> four(4, r);
  const RenderResult mont = render_montage(four, {"A", "B", "C", "D"}, m, out);
  std::filesystem::remove(out);
  std::printf(
      "{\"frames\": %d, \"shadow_on_fps\": %.1f, \"shadow_off_fps\": %.1f, \"floor_fps\": %.1f, "
      "\"floor_covered\": %.3f, \"floor_filled_fps\": %.1f, \"floor_filled_covered\": %.3f, "
      "\"montage_1080p_4_fps\": %.1f}\n",
      frames, best_on, best_off, floor.fps, floor.covered, filled.fps, filled.covered,
      mont.frames / mont.wall_s);
  return 0;
}
