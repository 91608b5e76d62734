#include "bake/scene/render_settings.hpp"

namespace np::bake {

RenderSettings read_render_settings(yaml::MapReader r) {
  using yaml::Range;
  RenderSettings s;
  s.frame_size_px = static_cast<int>(r.integer("frame_size_px", s.frame_size_px, 8, 4096));
  if (s.frame_size_px % 2 != 0) {
    r.error("frame_size_px", "frame size " + std::to_string(s.frame_size_px) + " px is odd",
            "use an even number such as " + std::to_string(s.frame_size_px + 1));
  }
  s.supersample = static_cast<int>(r.integer("supersample", s.supersample, 1, 4));

  yaml::MapReader colors = r.map("colors");
  const auto rgb = colors.numbers("noodle_rgb", {s.noodle_rgb.begin(), s.noodle_rgb.end()}, 3, Range::unit());
  s.noodle_rgb = {rgb[0], rgb[1], rgb[2]};
  s.color_variation = colors.number("variation", s.color_variation, Range::between(0.0, 0.5));
  colors.finish();

  yaml::MapReader light = r.map("light");
  const auto dir = light.numbers("direction", {s.light_dir.begin(), s.light_dir.end()}, 3);
  if (dir[2] <= 0.0) light.error("direction", "the light must come from above (z > 0)", "give a positive z component");
  s.light_dir = {dir[0], dir[1], dir[2]};
  s.ambient = light.number("ambient", s.ambient, Range::unit());
  s.diffuse = light.number("diffuse", s.diffuse, Range::between(0.0, 2.0));
  s.specular = light.number("specular", s.specular, Range::between(0.0, 2.0));
  s.shininess = light.number("shininess", s.shininess, Range::positive());
  s.tube_shininess = light.number("tube_shininess", s.tube_shininess, Range::positive());
  light.finish();

  s.occlusion = r.number("occlusion", s.occlusion, Range::unit());
  r.finish();
  return s;
}

RenderSettings render_settings_from_scene_text(const std::string& scene_yaml, const std::string& name,
                                               Diagnostics& diag) {
  if (scene_yaml.empty()) return RenderSettings{};
  const std::optional<yaml::Document> doc = yaml::load_string(scene_yaml, name, diag);
  if (!doc) return RenderSettings{};
  if (!doc->root.IsMap()) return RenderSettings{};
  return read_render_settings(yaml::MapReader(doc->root["render"], name, "render", diag));
}

}  // namespace np::bake
