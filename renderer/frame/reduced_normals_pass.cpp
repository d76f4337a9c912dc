#include "frame/reduced_normals_pass.h"

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "shaders/gpu_types.h"
#include "shading/attachments.h"
#include "shading/descriptor_bindings.h"
#include "shading/embedded_spirv.h"
#include "shading/specialization_info.h"
#include "util/error.h"
#include "vk/barrier.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {
namespace {

constexpr VkFormat kGBufferFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // the frame's colour format, as PipelineSet's
constexpr uint32_t kLocalSize = 8;                                   // local_size_x/y of both compute shaders

struct Params {  // shaders/reduced_normals.glsl ParamsBlock
  uint32_t size_step[4];
  float thresholds[4];
};

uint32_t groups(uint32_t n) { return (n + kLocalSize - 1) / kLocalSize; }

}  // namespace

bool ReducedNormalsPass::storage_supported(const vk::Context& ctx, VkFormat format, bool linear) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &p);
  return ((linear ? p.linearTilingFeatures : p.optimalTilingFeatures) & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT) != 0;
}

namespace {

// What the passes need of the device: rgba32f storage images, and subgroup
// arithmetic in compute (the fill pass counts its pixels with subgroupAdd, no
// workgroup barrier).
void require_reduced_normals_support(const vk::Context& ctx, int step) {
  if (step < 2) fail(ErrorKind::Usage, "reduced-normals step " + std::to_string(step) + ": must be 2 or more");
  if (!ReducedNormalsPass::storage_supported(ctx, kGBufferFormat, false))
    fail(ErrorKind::Device, "reduced-normals needs rgba32f storage images, which " + ctx.device_name() + " lacks");
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(ctx.physical_device(), &properties);
  if (!(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
      !(subgroup.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT))
    fail(ErrorKind::Device, "reduced-normals needs subgroup arithmetic in compute shaders, which " +
                                ctx.device_name() + " lacks");
}

constexpr VkShaderStageFlags kReducedNormalsStage = VK_SHADER_STAGE_COMPUTE_BIT;

// Set 0: the lighting buffers, a subset of the graphics pipelines' set 0
// (shading/descriptor_bindings.h's rows, compute stage).
std::array<std::pair<uint32_t, VkDescriptorBufferInfo>, 4> reduced_normals_set0(const ReducedNormalsPass::Buffers& buffers) {
  return {{{gpu::kBindingFrame, {buffers.frame, 0, VK_WHOLE_SIZE}},
           {gpu::kBindingLights, {buffers.lights, 0, VK_WHOLE_SIZE}},
           {gpu::kBindingMaterials, {buffers.materials, 0, VK_WHOLE_SIZE}},
           {gpu::kBindingEnvironment, {buffers.environment, 0, VK_WHOLE_SIZE}}}};
}

}  // namespace

ReducedNormalsPass::ReducedNormalsPass(const vk::Context& ctx, const Specialization& specialization,
                                       Precision precision, bool aov, int width, int height, int step,
                                       const Buffers& buffers, const std::vector<vk::Image>& outputs)
    : ctx_(ctx), width_(width), height_(height), step_(step) {
  require_reduced_normals_support(ctx, step);
  for (int i = 0; i < kReducedNormalsGBufferAttachments; ++i)
    gbuffer_.emplace_back(ctx, width, height, kGBufferFormat,
                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT, VK_IMAGE_ASPECT_COLOR_BIT);

  Params params{{uint32_t(width), uint32_t(height), uint32_t(step), 0u},
                {kReducedNormalsMinCos, kReducedNormalsMaxDepthGap, kReducedNormalsMaxColourGap, 0.0f}};
  params_ = vk::Buffer(ctx, sizeof(params), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  std::memcpy(params_.mapped(), &params, sizeof(params));
  counters_ = vk::Buffer(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  create_sets(buffers, outputs);
  create_pipelines(specialization, precision, aov);
}

void ReducedNormalsPass::create_sets(const Buffers& buffers, const std::vector<vk::Image>& outputs) {
  VkDevice device = ctx_.device();
  constexpr VkShaderStageFlags cs = kReducedNormalsStage;
  const auto set0_buffers = reduced_normals_set0(buffers);
  std::vector<uint32_t> set0_numbers;
  for (const auto& b : set0_buffers) set0_numbers.push_back(b.first);
  const std::vector<VkDescriptorSetLayoutBinding> set0 = set0_layout_bindings(cs, set0_numbers);
  if (const std::string e = write_coverage_error(set0, set0_numbers); !e.empty())
    throw std::logic_error("reduced-normals set 0: " + e);
  // Set 1: params, counters, the G-buffer, the outputs.
  std::vector<VkDescriptorSetLayoutBinding> set1 = {
      {kReducedNormalsParamsBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, cs, nullptr},
      {kReducedNormalsCountersBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr}};
  const uint32_t images = uint32_t(gbuffer_.size() + outputs.size());
  for (uint32_t i = 0; i < images; ++i)
    set1.push_back({kReducedNormalsGBufferBinding + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, cs, nullptr});
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.bindingCount = uint32_t(set0.size());
  dci.pBindings = set0.data();
  VK_CHECK(vkCreateDescriptorSetLayout(device, &dci, nullptr, set_layouts_[0].put({device})));
  dci.bindingCount = uint32_t(set1.size());
  dci.pBindings = set1.data();
  VK_CHECK(vkCreateDescriptorSetLayout(device, &dci, nullptr, set_layouts_[1].put({device})));
  const VkDescriptorSetLayout set_layouts[2] = {set_layouts_[0], set_layouts_[1]};
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  lci.setLayoutCount = 2;
  lci.pSetLayouts = set_layouts;
  VK_CHECK(vkCreatePipelineLayout(device, &lci, nullptr, layout_.put({device})));

  std::vector<VkDescriptorSetLayoutBinding> both = set0;  // the pool: both sets' descriptors, counted
  both.insert(both.end(), set1.begin(), set1.end());
  const std::vector<VkDescriptorPoolSize> sizes = pool_sizes_of(both);
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 2;
  dpi.poolSizeCount = uint32_t(sizes.size());
  dpi.pPoolSizes = sizes.data();
  VK_CHECK(vkCreateDescriptorPool(device, &dpi, nullptr, pool_.put({device})));
  VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dsai.descriptorPool = pool_;
  dsai.descriptorSetCount = 2;
  dsai.pSetLayouts = set_layouts;
  VK_CHECK(vkAllocateDescriptorSets(device, &dsai, sets_));
  write_sets(buffers, outputs);
}

void ReducedNormalsPass::write_sets(const Buffers& buffers, const std::vector<vk::Image>& outputs) const {
  const auto set0_buffers = reduced_normals_set0(buffers);
  const VkDescriptorBufferInfo infos[] = {{params_.handle(), 0, VK_WHOLE_SIZE}, {counters_.handle(), 0, VK_WHOLE_SIZE}};
  std::vector<VkDescriptorImageInfo> image_infos;
  for (const vk::Image& g : gbuffer_) image_infos.push_back({VK_NULL_HANDLE, g.view(), VK_IMAGE_LAYOUT_GENERAL});
  for (const vk::Image& o : outputs) image_infos.push_back({VK_NULL_HANDLE, o.view(), VK_IMAGE_LAYOUT_GENERAL});
  std::vector<VkWriteDescriptorSet> writes;
  auto buffer_write = [&](VkDescriptorSet set, uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* info) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = info;
    writes.push_back(w);
  };
  for (const auto& b : set0_buffers) buffer_write(sets_[0], b.first, set0_row(b.first)->type, &b.second);
  buffer_write(sets_[1], kReducedNormalsParamsBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &infos[0]);
  buffer_write(sets_[1], kReducedNormalsCountersBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &infos[1]);
  VkWriteDescriptorSet iw{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  iw.dstSet = sets_[1];
  iw.dstBinding = kReducedNormalsGBufferBinding;  // consecutive bindings of one type: one write covers them all
  iw.descriptorCount = uint32_t(image_infos.size());
  iw.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  iw.pImageInfo = image_infos.data();
  writes.push_back(iw);
  static_assert(kReducedNormalsOutputBinding == kReducedNormalsGBufferBinding + kReducedNormalsGBufferAttachments,
                "outputs follow the G-buffer");
  vkUpdateDescriptorSets(ctx_.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void ReducedNormalsPass::create_pipelines(const Specialization& specialization, Precision precision, bool aov) {
  VkDevice device = ctx_.device();
  const SpecializationInfo si(specialization);  // the lighting's constants, as the graphics pipelines get them
  for (auto [file, pipeline] : {std::pair{"reduced_normals_lattice.comp", &lattice_},
                                std::pair{"reduced_normals_fill.comp", &fill_}}) {
    const vk::UniqueShaderModule module = create_shader_module(device, embedded_spirv(file, precision, aov));
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module,
                "main", si.get()};
    ci.layout = layout_;
    VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, pipeline->put({device})));
  }
}

void ReducedNormalsPass::begin_gbuffer(VkCommandBuffer cmd, const vk::Image& depth) const {
  std::vector<VkRenderingAttachmentInfo> atts;
  for (const vk::Image& g : gbuffer_) {
    // The previous submission's compute reads are done (the fence); the old contents are discarded.
    vk::image_barrier(cmd, g.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    att.imageView = g.view();
    att.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};  // surface id 0: nothing drawn
    atts.push_back(att);
  }
  VkRenderingAttachmentInfo depth_att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth_att.imageView = depth.view();
  depth_att.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth_att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;  // the forward draws test against it
  depth_att.clearValue.depthStencil = {0.0f, 0};     // reversed depth, as the forward pass
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {uint32_t(width_), uint32_t(height_)}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = uint32_t(atts.size());
  ri.pColorAttachments = atts.data();
  ri.pDepthAttachment = &depth_att;
  vkCmdBeginRendering(cmd, &ri);
}

void ReducedNormalsPass::light(VkCommandBuffer cmd, const std::vector<vk::Image>& outputs,
                               const vk::Image& depth) const {
  vkCmdEndRendering(cmd);
  constexpr VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  constexpr VkAccessFlags2 rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  for (const vk::Image& g : gbuffer_)
    vk::image_barrier(cmd, g.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, compute, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  for (const vk::Image& o : outputs)  // every pixel is written below: nothing to keep
    vk::image_barrier(cmd, o.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE, compute, rw);
  vk::image_barrier(cmd, depth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT,
                    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  vkCmdFillBuffer(cmd, counters_.handle(), 0, VK_WHOLE_SIZE, 0u);
  vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, compute, rw);

  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 2, sets_, 0, nullptr);
  const uint32_t s = uint32_t(step_), per_row = (uint32_t(width_) + s - 1) / s;  // lattice pixels per row, at most
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, lattice_);
  vkCmdDispatch(cmd, groups(per_row), groups(uint32_t(height_)), 1);
  // The fill pass reads the lit lattice pixels.
  vk::memory_barrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute, rw);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, fill_);
  vkCmdDispatch(cmd, groups((per_row + 1) * (s - 1)), groups(uint32_t(height_)), 1);

  for (const vk::Image& o : outputs)
    vk::image_barrier(cmd, o.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  vk::memory_barrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                 VK_ACCESS_2_HOST_READ_BIT);
}

ReducedNormalsCounts ReducedNormalsPass::counts() const {
  const uint32_t* c = static_cast<const uint32_t*>(counters_.mapped());
  return {c[0], c[1]};
}

}  // namespace vkphong
