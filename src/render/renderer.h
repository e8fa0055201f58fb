// Draws a Scene into the current OpenGL context and reads the image back. It does not care how
// the context was made (GlContext), nor where the scene came from.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "render/font.h"
#include "render/scene.h"
#include "render/video/image.h"

namespace flyer {

/// Anti-aliasing: none, a post-process FXAA pass (cheap: the default for movies), or a 4x
/// multisampled framebuffer (slower on llvmpipe: for stills).
enum class AntiAliasing { kNone, kFxaa, kMsaa };
inline constexpr EnumName<AntiAliasing> kAntiAliasingNames[] = {
    {AntiAliasing::kFxaa, "fxaa"}, {AntiAliasing::kMsaa, "msaa"}, {AntiAliasing::kNone, "none"}};
const char* anti_aliasing_name(AntiAliasing aa);
AntiAliasing anti_aliasing_from_name(const std::string& name);

class Renderer {
 public:
  /// A renderer for `width` x `height` images in the current context.
  Renderer(int width, int height, AntiAliasing aa, const std::string& font_path);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the scene and reads it back into `out` (resized as needed), rows top to bottom, or
  /// bottom to top if `bottom_up`.
  void render(const Scene& scene, Image& out, bool bottom_up = false);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Gl;
  void draw_frame(const Scene& scene);
  void draw_world(const Scene& scene, const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj);
  void draw_lines(const Scene& scene, const Eigen::Matrix4f& view_proj);
  void draw_texts(const Scene& scene);
  const FontAtlas& font(float size);
  std::array<int, 4> creature_box(const Scene& scene, const Eigen::Matrix4f& view_proj,
                                  float focal) const;

  int width_, height_;
  AntiAliasing aa_;
  std::string font_path_;
  std::map<int, std::unique_ptr<FontAtlas>> fonts_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace flyer
