#include "frame/frame_renderer.h"

#include <cmath>
#include <cstdio>

#include "frame/environment_layers.h"
#include "frame/gpu_textures.h"
#include "frame/texel_uses.h"
#include "frame/render_target.h"
#include "scene/camera.h"
#include "shading/pipeline_cache.h"
#include "shading/pipelines.h"
#include "util/error.h"
#include "vk/context.h"
#include "vk/image.h"

namespace vkphong {

namespace {

std::string aspect_text(double a) {
  char s[32];
  std::snprintf(s, sizeof s, "%.4g", a);
  return s;
}

// The file's camera the render uses, or null for a framing one.
const Camera* file_camera(const Scene& scene, int index) {
  if (index == RenderSettings::kFramingCamera) return nullptr;
  if (index >= 0) {
    if (size_t(index) >= scene.cameras.size())
      fail(ErrorKind::Usage, "--camera " + std::to_string(index) + ": the scene has " +
                                 std::to_string(scene.cameras.size()) + " camera(s)");
    return &scene.cameras[size_t(index)];
  }
  return scene.cameras.empty() ? nullptr : &scene.cameras[0];
}

}  // namespace

void default_image_size(const Scene& scene, int camera_index, int& width, int& height) {
  width = 1024;
  height = 768;
  const Camera* c = camera_index == RenderSettings::kFramingCamera || (camera_index >= 0 && size_t(camera_index) >= scene.cameras.size())
                        ? nullptr
                        : file_camera(scene, camera_index);
  if (c && native_aspect(*c) > 0.0) height = std::max(1, int(std::lround(width / native_aspect(*c))));
}

Camera choose_camera(const Scene& scene, int index, int width, int height, std::vector<std::string>* notes) {
  if (const Camera* c = file_camera(scene, index)) {
    if (notes && aspect_differs(*c, width, height))
      notes->push_back(c->name + ": made for an aspect of " + aspect_text(native_aspect(*c)) + ", the image's is " +
                       aspect_text(double(width) / height) + ": kept its vertical field of view (" +
                       (c->projection == Camera::Projection::Perspective ? "yfov" : "ymag") +
                       "), the horizontal one follows the image (nothing is stretched)");
    return *c;
  }
  if (notes)
    notes->push_back(std::string(index == RenderSettings::kFramingCamera ? "--camera auto" : "the scene has no camera") +
                     ": placed one in front (+Z), 20 degrees above, framing its vertices");
  return framing_camera(scene, double(width) / height);
}

bool resolve_lighting(Scene& scene, const RenderSettings& settings, std::vector<std::string>* notes) {
  if (!uses_default_lights(scene, settings.lights)) return false;
  const bool own = has_own_lighting(scene);
  int width = settings.width, height = settings.height;
  if (width <= 0 || height <= 0) default_image_size(scene, settings.camera, width, height);
  apply_default_lights(scene, choose_camera(scene, settings.camera, width, height, nullptr));
  if (notes)
    notes->push_back(std::string(own ? "--lights default: the scene's lights replaced" : "the scene has no lights: lit") +
                     " by vkphong's default rig (a key and a fill light fixed to the camera, ambient 0.2; "
                     "--lights scene renders " + (own ? "the file's own" : "it unlit") + ")");
  return true;
}

FrameRenderer::FrameRenderer(const vk::Context& ctx, const FrameRendererOptions& options)
    : ctx_(ctx),
      in_place_readback_(options.in_place_readback),
      cache_(std::make_unique<PipelineCache>(ctx, options.pipeline_cache_path, &cache_warnings_)) {}

FrameRenderer::~FrameRenderer() = default;

PipelineSet& FrameRenderer::pipelines_for(const RenderSettings& settings) {
  // Checked before anything is created: an unsupported count is one error line.
  const VkSampleCountFlagBits samples = checked_sample_count(ctx_, settings.color_format, settings.samples);
  std::unique_ptr<PipelineSet>& set = pipelines_[{settings.color_format, settings.samples}];
  if (!set)
    set = std::make_unique<PipelineSet>(ctx_, vk_color_format(settings.color_format, 4),
                                        vk_color_format(settings.color_format, 1), kDepthFormat, cache_->handle(), samples);
  return *set;
}

int FrameRenderer::pipelines_created() const {
  int n = 0;
  for (const auto& [key, set] : pipelines_) n += set->created_count();
  return n;
}
double FrameRenderer::pipeline_creation_ms() const {
  double ms = 0.0;
  for (const auto& [key, set] : pipelines_) ms += set->creation_ms();
  return ms;
}

std::vector<std::string> FrameRenderer::save_pipeline_cache() {
  std::vector<std::string> warnings = std::move(cache_warnings_);
  cache_warnings_.clear();
  cache_->save(&warnings);
  return warnings;
}

std::unique_ptr<PreparedFrame> FrameRenderer::prepare(const Scene& scene, const RenderSettings& settings,
                                                      Camera* camera_out, std::vector<std::string>* notes) {
  int width = settings.width, height = settings.height;
  if (width <= 0 || height <= 0) default_image_size(scene, settings.camera, width, height);
  Camera camera = choose_camera(scene, settings.camera, width, height, notes);
  if (notes && scene.lights.empty() && scene.ambient == glm::dvec3(0.0) && !settings.environment)
    notes->push_back("the scene has no lights and no extras.ambient: only emission will show");
  if (camera_out) *camera_out = camera;
  PipelineSet& pipelines = pipelines_for(settings);
  const bool in_place =
      in_place_readback_ && vk::Image::host_readable_attachment_supported(ctx_, vk_color_format(settings.color_format, 4)) &&
      vk::Image::host_readable_attachment_supported(ctx_, vk_color_format(settings.color_format, 1));
  const bool same_textures = scene.textures_id != 0 && scene.textures_id == kept_textures_id_;
  auto frame = std::make_unique<PreparedFrame>(ctx_, pipelines, scene, settings, camera, width, height, in_place,
                                               same_textures ? kept_textures_ : nullptr);
  kept_textures_ = frame->textures();
  kept_textures_id_ = scene.textures_id;
  return frame;
}

void FrameRenderer::take_textures(Scene& scene) {
  if (scene.textures_id == 0 || scene.textures_id == kept_textures_id_) return;
  keep_textures(std::make_shared<const GpuTextures>(ctx_, scene.textures, texel_uses(scene), GpuTextures::TakeTexels{}),
                scene.textures_id);
}

void FrameRenderer::keep_textures(std::shared_ptr<const GpuTextures> textures, uint64_t textures_id) {
  kept_textures_ = std::move(textures);
  kept_textures_id_ = textures_id;
}

RenderResult FrameRenderer::render(const Scene& scene, const RenderSettings& settings) {
  RenderResult result;
  std::unique_ptr<PreparedFrame> frame = prepare(scene, settings, &result.camera, &result.notes);
  result.gpu_draw_ms = frame->draw().gpu_ms;
  if (settings.environment) {  // the one cost an environment adds before the first frame
    char note[160];
    std::snprintf(note, sizeof note, "environment %dx%d prefiltered on the device in %.1f ms (timestamps)",
                  settings.environment->width, settings.environment->height, frame->environment_prefilter_ms());
    result.notes.push_back(note);
  }
  result.image = frame->read_image();
  if (settings.aov && settings.environment) {  // its two layers from a second frame (environment_layers.h)
    frame.reset();
    RenderSettings second = settings;
    second.environment_layers = true;
    std::unique_ptr<PreparedFrame> layers = prepare(scene, second);
    char note[160];
    std::snprintf(note, sizeof note, "--aov: the environment's two layers drawn in a second frame (%.1f ms of GPU time)",
                  layers->draw().gpu_ms);
    result.notes.push_back(note);
    merge_environment_layers(result.image, layers->read_image());
  }
  result.pipelines_created = pipelines_created();
  result.pipeline_creation_ms = pipeline_creation_ms();
  return result;
}

}  // namespace vkphong
