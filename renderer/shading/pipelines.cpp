#include "shading/pipelines.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "shaders/gpu_types.h"
#include "shading/descriptor_bindings.h"
#include "shading/embedded_spirv.h"
#include "shading/specialization_info.h"
#include "shading/vertex_formats.h"
#include "vk/check.h"
#include "vk/context.h"

#include "shading/attachments.h"

namespace vkphong {
namespace {

// A forward model in a frame with one RGBA beauty attachment (BeautyLayout::Rgba)
// runs the AOV build of its shaders: its location 0 is that attachment, and
// the layers' outputs meet none.
bool aov_build(const PipelineVariant& v) {
  return v.aov || (v.beauty == BeautyLayout::Rgba && shading_model_info(v.model).stage != LightingStage::Deferred);
}
Spirv spirv(const char* file, const PipelineVariant& v) { return embedded_spirv(file, v.precision, aov_build(v)); }

// What distinguishes one shading model's pipeline from another's.
struct ShadingModelProgram {
  Spirv vertex, fragment;
  uint32_t stride;
  std::vector<VkVertexInputAttributeDescription> attributes;
  std::optional<Spirv> geometry;  // per-triangle work between the two, if the model has any
  // Colour attachments (all of the PipelineSet's colour format) when not the
  // frame's own (beauty, + AOVs with --aov): a G-buffer's.
  std::optional<uint32_t> color_attachments;
};

ShadingModelProgram program_for(const PipelineVariant& v) {
  constexpr VkFormat v3 = VK_FORMAT_R32G32B32_SFLOAT, v4 = VK_FORMAT_R32G32B32A32_SFLOAT;
  // The models that light in the vertex stage (gouraud.vert, hybrid.vert) light
  // with vertex normals and read no tangent; phong.vert passes it on for normal maps.
  const std::vector<VkVertexInputAttributeDescription> lit_per_vertex = {
      {0, 0, v3, offsetof(SmoothVertex, position)},
      {1, 0, v3, offsetof(SmoothVertex, normal)},
      {2, 0, v4, offsetof(SmoothVertex, color)},
      {3, 0, v4, offsetof(SmoothVertex, uv)}};
  std::vector<VkVertexInputAttributeDescription> smooth = lit_per_vertex;
  smooth.push_back({4, 0, v4, offsetof(SmoothVertex, tangent)});
  // flat.vert's: the provoked triangle's values (location 4: where it is lit).
  const std::vector<VkVertexInputAttributeDescription> per_triangle = {
      {0, 0, v3, offsetof(FlatVertex, position)},
      {1, 0, v3, offsetof(FlatVertex, normal)},
      {2, 0, v4, offsetof(FlatVertex, color)},
      {3, 0, v4, offsetof(FlatVertex, uv)},
      {4, 0, v3, offsetof(FlatVertex, centroid)}};
  const ShadingModelInfo& m = shading_model_info(v.model);
  // A deferred model's BLEND draws cannot be deferred: they are Phong, forward.
  if (m.stage == LightingStage::Deferred && v.blend) {
    PipelineVariant phong = v;
    phong.model = ShadingModel::Phong;
    return program_for(phong);
  }
  const bool vertex_lit = m.stage == LightingStage::Vertex || m.stage == LightingStage::VertexAndFragment;
  // The per-draw values as flat varyings or as uniform loads (Specialization::flat_constants):
  // a model's own shader pair for each, where it has two (lavapipe carries every
  // declared output in every vertex).
  const bool flat = v.specialization.flat_constants && m.flat_constants_vertex;
  // Or the pair with only position and normal in (and out), for a scene that
  // needs no more (the vertex-lit ones carry the front colour only).
  const bool lean = !flat && m.lean_vertex && !aov_build(v) && v.specialization.untextured_white() &&
                    (m.stage == LightingStage::Fragment || !v.specialization.double_sided);
  const char* fragment = flat ? m.flat_constants_fragment : lean ? m.lean_fragment : m.fragment;
  // Only Phong takes tiled lights (frame/tiled_lighting.cpp); its tiled pair
  // carries the lists' code, which the other pipelines are better without.
  if (v.specialization.tiled_lights) fragment = lean ? "phong_tiled_lean.frag" : "phong_tiled.frag";
  ShadingModelProgram p{spirv(flat ? m.flat_constants_vertex : lean ? m.lean_vertex : m.vertex, v),
                        spirv(fragment, v),
                        m.per_triangle_inputs ? uint32_t(sizeof(FlatVertex)) : uint32_t(sizeof(SmoothVertex)),
                        m.per_triangle_inputs ? per_triangle : vertex_lit ? lit_per_vertex : smooth};
  if (lean) {  // only what the lean vertex shaders declare: position, normal, and flat's centroid
    auto undeclared = [&](const VkVertexInputAttributeDescription& a) {
      return a.location >= 2 && !(m.per_triangle_inputs && a.location == 4);
    };
    p.attributes.erase(std::remove_if(p.attributes.begin(), p.attributes.end(), undeclared), p.attributes.end());
  }
  if (m.geometry) p.geometry = spirv(m.geometry, v);
  // A deferred model's draws fill its G-buffer (frame/reduced_normals_pass lights it).
  if (m.stage == LightingStage::Deferred) p.color_attachments = uint32_t(kReducedNormalsGBufferAttachments);
  return p;
}

}  // namespace

PipelineSet::PipelineSet(const vk::Context& ctx, VkFormat color_format, VkFormat plane_format, VkFormat depth_format,
                         VkPipelineCache cache, VkSampleCountFlagBits samples)
    : device_(ctx.device()), color_format_(color_format), plane_format_(plane_format), depth_format_(depth_format),
      samples_(samples), cache_(cache),
      independent_blend_(ctx.has_independent_blend()) {
  constexpr VkShaderStageFlags stages = kGraphicsStages;
  const std::vector<VkDescriptorSetLayoutBinding> bindings = set0_layout_bindings(stages);  // descriptor_bindings.h
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.bindingCount = uint32_t(bindings.size());
  dci.pBindings = bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(device_, &dci, nullptr, set_layout_.put({device_})));
  VkDescriptorSetLayoutBinding maps[gpu::kMapCount];
  for (uint32_t i = 0; i < gpu::kMapCount; ++i)
    maps[i] = {gpu::kBindingMaps + i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kGraphicsStages, nullptr};
  dci.bindingCount = gpu::kMapCount;
  dci.pBindings = maps;
  VK_CHECK(vkCreateDescriptorSetLayout(device_, &dci, nullptr, texture_set_layout_.put({device_})));
  const VkDescriptorSetLayout set_layouts[2] = {set_layout_, texture_set_layout_};

  VkPushConstantRange push{stages, 0, sizeof(gpu::DrawConstants)};
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  lci.setLayoutCount = 2;
  lci.pSetLayouts = set_layouts;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &push;
  VK_CHECK(vkCreatePipelineLayout(device_, &lci, nullptr, layout_.put({device_})));
}

int PipelineSet::created_count() const { return int(pipelines_.size()); }

VkPipeline PipelineSet::get(const PipelineVariant& variant) {
  vk::UniquePipeline& p = pipelines_[variant.key()];
  if (!p) {
    auto start = std::chrono::steady_clock::now();
    p = create(variant);
    creation_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  return p;
}

// Over 60 lines on purpose: one VkGraphicsPipelineCreateInfo, each state
// struct filled once and pointed to by the next (split, they would need storage
// that outlives the helper for every pointer).
vk::UniquePipeline PipelineSet::create(const PipelineVariant& variant) const {
  ShadingModelProgram program = program_for(variant);
  const vk::UniqueShaderModule vs = create_shader_module(device_, program.vertex);
  const vk::UniqueShaderModule fs = create_shader_module(device_, program.fragment);
  const vk::UniqueShaderModule gs = program.geometry ? create_shader_module(device_, *program.geometry)
                                                     : vk::UniqueShaderModule();

  const SpecializationInfo specialization(variant.specialization);  // every stage gets every constant
  std::vector<VkPipelineShaderStageCreateInfo> stages = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs, "main",
       specialization.get()},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main",
       specialization.get()}};
  if (gs)
    stages.push_back({VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_GEOMETRY_BIT,
                      gs, "main", specialization.get()});

  VkVertexInputBindingDescription binding{0, program.stride, VK_VERTEX_INPUT_RATE_VERTEX};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &binding;
  vertex_input.vertexAttributeDescriptionCount = uint32_t(program.attributes.size());
  vertex_input.pVertexAttributeDescriptions = program.attributes.data();

  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = variant.topology == Topology::Points  ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST
                      : variant.topology == Topology::Lines ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST
                                                            : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_BACK_BIT;  // dynamic: double-sided materials draw both faces
  // glTF's counter-clockwise front faces stay counter-clockwise under the
  // y-flipped projection (Vulkan measures winding in y-down framebuffer space).
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  // MSAA: coverage per sample, the fragment shader once per pixel (no sample shading).
  multisample.rasterizationSamples = samples_;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = variant.blend ? VK_FALSE : VK_TRUE;  // BLEND: test against the opaque depth only
  depth.depthCompareOp = VK_COMPARE_OP_GREATER;  // reversed depth: 1 at znear, 0 at infinity
  // The frame's attachments (planar beauty, or the AOV layers), or a deferred model's G-buffer.
  const AttachmentLayout layout = frame_attachments(variant.aov, variant.beauty);
  const uint32_t attachments = program.color_attachments.value_or(uint32_t(layout.size()));
  VkPipelineColorBlendAttachmentState attachment{};
  attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                              VK_COLOR_COMPONENT_A_BIT;
  if (variant.blend) {
    // "Over": RGB with (src alpha, 1 - src alpha), A with (1, 1 - src alpha) so
    // that A stays coverage-like. The term layers blend alike (their alpha is
    // the fragment's); the normal/depth layer keeps the opaque surface's. The
    // beauty's A plane blends as a colour, 1 x src alpha (outputs.glsl): the
    // same, exactly.
    attachment.blendEnable = VK_TRUE;
    attachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    attachment.colorBlendOp = VK_BLEND_OP_ADD;
    attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  std::vector<VkPipelineColorBlendAttachmentState> blend_states(attachments, attachment);
  // normal/depth: not written, so the opaque surface's stays (needs independentBlend;
  // without it the layer blends like the others).
  if (variant.blend && variant.aov && independent_blend_) blend_states[1] = VkPipelineColorBlendAttachmentState{};
  std::vector<VkFormat> formats(attachments, color_format_);
  if (!program.color_attachments) {
    for (uint32_t a = 0; a < attachments; ++a) {
      if (layout[a].components == 1) formats[a] = plane_format_;
      else if (layout[a].components == 2)
        formats[a] = plane_format_ == VK_FORMAT_R16_SFLOAT ? VK_FORMAT_R16G16_SFLOAT : VK_FORMAT_R32G32_SFLOAT;
    }
  }
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = attachments;
  blend.pAttachments = blend_states.data();
  VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_CULL_MODE};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 3;
  dynamic.pDynamicStates = dynamic_states;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = attachments;
  rendering.pColorAttachmentFormats = formats.data();
  rendering.depthAttachmentFormat = depth_format_;

  VkGraphicsPipelineCreateInfo pci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  pci.pNext = &rendering;
  pci.stageCount = uint32_t(stages.size());
  pci.pStages = stages.data();
  pci.pVertexInputState = &vertex_input;
  pci.pInputAssemblyState = &assembly;
  pci.pViewportState = &viewport;
  pci.pRasterizationState = &raster;
  pci.pMultisampleState = &multisample;
  pci.pDepthStencilState = &depth;
  pci.pColorBlendState = &blend;
  pci.pDynamicState = &dynamic;
  pci.layout = layout_;
  vk::UniquePipeline pipeline;
  VK_CHECK(vkCreateGraphicsPipelines(device_, cache_, 1, &pci, nullptr, pipeline.put({device_})));
  return pipeline;  // the shader modules are destroyed here: the pipeline no longer needs them
}

}  // namespace vkphong
