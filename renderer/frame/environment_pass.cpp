#include "frame/environment_pass.h"

#include <cmath>
#include <cstring>
#include <vector>

#include "shaders/gpu_types.h"
#include "shading/embedded_spirv.h"
#include "vk/barrier.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/handle.h"

namespace vkphong {
namespace {

constexpr uint32_t kHeader = 10;  // environment.glsl: 9 SH coefficients, the level description
constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

struct PassConstants {  // environment_common.glsl's PassBlock
  uint32_t a[4];
  uint32_t b[4];
};

// The level's first element after the header: the sizes before it, total (1 + 1/4 + ... + 4^-(k-1)).
uint32_t level_first(int w0, int h0, int level) {
  uint32_t total = uint32_t(w0) * uint32_t(h0), quarter = 1u << (2 * level);
  return (total / quarter) * (quarter - 1u) * 4u / 3u;
}

}  // namespace

int EnvironmentPass::top_width(int map_width) {
  int w = 8;
  while (w * 2 <= map_width && w * 2 <= kMaxTopWidth) w *= 2;
  return w;
}

int EnvironmentPass::level_count(int top_width) {
  int n = 0;
  for (int w = top_width; w >= 8; w /= 2) ++n;
  return n;
}

EnvironmentPass::EnvironmentPass(const vk::Context& ctx, const EnvironmentMap* map) {
  if (!map) {
    result_ = vk::Buffer(ctx, kHeader * 16, kStorage);
    std::memset(result_.mapped(), 0, kHeader * 16);
    return;
  }
  run(ctx, *map);
}

namespace {

// The passes' shared objects: one descriptor set of the three buffers (the
// loaded map, the averaged levels, the result), its layout and the three pipelines.
struct EnvironmentPassObjects {
  vk::UniqueDescriptorSetLayout set_layout;
  vk::UniquePipelineLayout layout;
  vk::UniqueDescriptorPool pool;
  VkDescriptorSet set = VK_NULL_HANDLE;
  vk::UniquePipeline resample, prefilter, sh;
};

constexpr VkShaderStageFlags kEnvironmentStage = VK_SHADER_STAGE_COMPUTE_BIT;

void create_environment_layouts(VkDevice device, EnvironmentPassObjects& o) {
  VkDescriptorSetLayoutBinding bindings[3];
  for (uint32_t i = 0; i < 3; ++i) bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kEnvironmentStage, nullptr};
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.bindingCount = 3;
  dci.pBindings = bindings;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &dci, nullptr, o.set_layout.put({device})));
  VkPushConstantRange push{kEnvironmentStage, 0, sizeof(PassConstants)};
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  const VkDescriptorSetLayout layouts[1] = {o.set_layout};
  lci.setLayoutCount = 1;
  lci.pSetLayouts = layouts;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &push;
  VK_CHECK(vkCreatePipelineLayout(device, &lci, nullptr, o.layout.put({device})));
}

void create_environment_set(VkDevice device, const VkBuffer (&buffers)[3], EnvironmentPassObjects& o) {
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 1;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &size;
  VK_CHECK(vkCreateDescriptorPool(device, &dpi, nullptr, o.pool.put({device})));
  const VkDescriptorSetLayout layouts[1] = {o.set_layout};
  VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dsai.descriptorPool = o.pool;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = layouts;
  VK_CHECK(vkAllocateDescriptorSets(device, &dsai, &o.set));
  VkDescriptorBufferInfo infos[3];
  VkWriteDescriptorSet writes[3];
  for (uint32_t i = 0; i < 3; ++i) {
    infos[i] = {buffers[i], 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = o.set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device, 3, writes, 0, nullptr);
}

vk::UniquePipeline create_environment_pipeline(VkDevice device, VkPipelineLayout layout, const char* file) {
  const vk::UniqueShaderModule module = create_shader_module(device, embedded_spirv(file, Precision::Fp32, false));
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", nullptr};
  ci.layout = layout;
  vk::UniquePipeline pipeline;
  VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, pipeline.put({device})));
  return pipeline;
}

// The level sizes: the top level's W x H (environment_pass.h's top_width) and how many halvings.
struct EnvironmentLevels {
  int w0, h0, count;
};

// Each level's map, averaged from the loaded one; then each level's lobe,
// exponent (W_k / 8)^2, into the result; then SH9 from the level closest to
// 64 texels across (smooth enough for l <= 2, small enough for one workgroup).
void record_environment_passes(VkCommandBuffer cmd, const EnvironmentPassObjects& o, const EnvironmentMap& map,
                               EnvironmentLevels l) {
  auto groups = [](int n) { return uint32_t((n + 7) / 8); };
  auto push = [&](const PassConstants& pc) { vkCmdPushConstants(cmd, o.layout, kEnvironmentStage, 0, sizeof(pc), &pc); };
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, o.layout, 0, 1, &o.set, 0, nullptr);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, o.resample);
  for (int k = 0; k < l.count; ++k) {
    const int w = l.w0 >> k, h = l.h0 >> k;
    push({{uint32_t(map.width), uint32_t(map.height), 0u, 0u}, {uint32_t(w), uint32_t(h), level_first(l.w0, l.h0, k), 0u}});
    vkCmdDispatch(cmd, groups(w), groups(h), 1);
  }
  constexpr VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  vk::memory_barrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, o.prefilter);
  for (int k = 0; k < l.count; ++k) {
    const int w = l.w0 >> k, h = l.h0 >> k;
    const float m = float(w) * float(w) / 64.0f;
    uint32_t bits;
    std::memcpy(&bits, &m, 4);
    const uint32_t first = level_first(l.w0, l.h0, k);
    push({{uint32_t(w), uint32_t(h), first, 0u}, {uint32_t(w), uint32_t(h), kHeader + first, bits}});
    vkCmdDispatch(cmd, groups(w), groups(h), 1);
  }
  int sh_level = 0;
  while (sh_level + 1 < l.count && (l.w0 >> sh_level) > 64) ++sh_level;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, o.sh);
  push({{uint32_t(l.w0 >> sh_level), uint32_t(l.h0 >> sh_level), level_first(l.w0, l.h0, sh_level), 0u}, {}});
  vkCmdDispatch(cmd, 1, 1, 1);
}

}  // namespace

void EnvironmentPass::run(const vk::Context& ctx, const EnvironmentMap& map) {
  const EnvironmentLevels l{top_width(map.width), top_width(map.width) / 2, level_count(top_width(map.width))};
  const uint32_t level_texels = level_first(l.w0, l.h0, l.count);
  std::vector<glm::vec4> source(size_t(map.width) * map.height);
  for (size_t i = 0; i < source.size(); ++i) source[i] = glm::vec4(map.rgb[3 * i], map.rgb[3 * i + 1], map.rgb[3 * i + 2], 1.0f);
  source_ = vk::Buffer::with_data(ctx, source, kStorage);
  levels_ = vk::Buffer(ctx, VkDeviceSize(level_texels) * 16, kStorage);
  result_ = vk::Buffer(ctx, VkDeviceSize(kHeader + level_texels) * 16, kStorage);
  glm::vec4* header = static_cast<glm::vec4*>(result_.mapped());
  std::memset(header, 0, kHeader * 16);
  header[9] = glm::vec4(float(l.w0), float(l.h0), float(l.count), 0.0f);

  VkDevice device = ctx.device();
  EnvironmentPassObjects o;
  create_environment_layouts(device, o);
  create_environment_set(device, {source_.handle(), levels_.handle(), result_.handle()}, o);
  o.resample = create_environment_pipeline(device, o.layout, "environment_resample.comp");
  o.prefilter = create_environment_pipeline(device, o.layout, "environment_prefilter.comp");
  o.sh = create_environment_pipeline(device, o.layout, "environment_sh.comp");
  VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qpi.queryCount = 2;
  vk::UniqueQueryPool timestamps;
  VK_CHECK(vkCreateQueryPool(device, &qpi, nullptr, timestamps.put({device})));
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, timestamps, 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps, 0);
    record_environment_passes(cmd, o, map, l);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps, 1);
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  });
  uint64_t ticks[2] = {0, 0};
  VK_CHECK(vkGetQueryPoolResults(device, timestamps, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  prefilter_ms_ = double(ticks[1] - ticks[0]) * ctx.properties().limits.timestampPeriod * 1e-6;
  source_ = vk::Buffer();
  levels_ = vk::Buffer();
}

}  // namespace vkphong
