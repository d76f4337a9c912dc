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

void EnvironmentPass::run(const vk::Context& ctx, const EnvironmentMap& map) {
  const int w0 = top_width(map.width), h0 = w0 / 2, levels = level_count(w0);
  const uint32_t level_texels = level_first(w0, h0, levels);
  std::vector<glm::vec4> source(size_t(map.width) * map.height);
  for (size_t i = 0; i < source.size(); ++i) source[i] = glm::vec4(map.rgb[3 * i], map.rgb[3 * i + 1], map.rgb[3 * i + 2], 1.0f);
  source_ = vk::Buffer::with_data(ctx, source, kStorage);
  levels_ = vk::Buffer(ctx, VkDeviceSize(level_texels) * 16, kStorage);
  result_ = vk::Buffer(ctx, VkDeviceSize(kHeader + level_texels) * 16, kStorage);
  glm::vec4* header = static_cast<glm::vec4*>(result_.mapped());
  std::memset(header, 0, kHeader * 16);
  header[9] = glm::vec4(float(w0), float(h0), float(levels), 0.0f);

  VkDevice device = ctx.device();
  constexpr VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
  VkDescriptorSetLayoutBinding bindings[3];
  for (uint32_t i = 0; i < 3; ++i) bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, cs, nullptr};
  VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dci.bindingCount = 3;
  dci.pBindings = bindings;
  vk::UniqueDescriptorSetLayout set_layout;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &dci, nullptr, set_layout.put({device})));
  VkPushConstantRange push{cs, 0, sizeof(PassConstants)};
  VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  const VkDescriptorSetLayout layouts[1] = {set_layout};
  lci.setLayoutCount = 1;
  lci.pSetLayouts = layouts;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &push;
  vk::UniquePipelineLayout layout;
  VK_CHECK(vkCreatePipelineLayout(device, &lci, nullptr, layout.put({device})));
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 1;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &size;
  vk::UniqueDescriptorPool pool;
  VK_CHECK(vkCreateDescriptorPool(device, &dpi, nullptr, pool.put({device})));
  VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dsai.descriptorPool = pool;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = layouts;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(device, &dsai, &set));
  VkDescriptorBufferInfo infos[3] = {{source_.handle(), 0, VK_WHOLE_SIZE},
                                     {levels_.handle(), 0, VK_WHOLE_SIZE},
                                     {result_.handle(), 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[3];
  for (uint32_t i = 0; i < 3; ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device, 3, writes, 0, nullptr);
  vk::UniquePipeline pipelines[3];
  const char* files[3] = {"environment_resample.comp", "environment_prefilter.comp", "environment_sh.comp"};
  for (int i = 0; i < 3; ++i) {
    const vk::UniqueShaderModule module = create_shader_module(device, embedded_spirv(files[i], Precision::Fp32, false));
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main",
                nullptr};
    ci.layout = layout;
    VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, pipelines[i].put({device})));
  }
  VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qpi.queryCount = 2;
  vk::UniqueQueryPool timestamps;
  VK_CHECK(vkCreateQueryPool(device, &qpi, nullptr, timestamps.put({device})));

  constexpr VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  constexpr VkAccessFlags2 rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  auto groups = [](int n) { return uint32_t((n + 7) / 8); };
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, timestamps, 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps, 0);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines[0]);
    for (int k = 0; k < levels; ++k) {  // each level's map, from the loaded one
      const int w = w0 >> k, h = h0 >> k;
      PassConstants pc{{uint32_t(map.width), uint32_t(map.height), 0u, 0u}, {uint32_t(w), uint32_t(h), level_first(w0, h0, k), 0u}};
      vkCmdPushConstants(cmd, layout, cs, 0, sizeof(pc), &pc);
      vkCmdDispatch(cmd, groups(w), groups(h), 1);
    }
    vk::memory_barrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, compute, rw);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines[1]);
    for (int k = 0; k < levels; ++k) {  // each level's lobe, exponent (W_k / 8)^2
      const int w = w0 >> k, h = h0 >> k;
      const float m = float(w) * float(w) / 64.0f;
      uint32_t bits;
      std::memcpy(&bits, &m, 4);
      const uint32_t first = level_first(w0, h0, k);
      PassConstants pc{{uint32_t(w), uint32_t(h), first, 0u}, {uint32_t(w), uint32_t(h), kHeader + first, bits}};
      vkCmdPushConstants(cmd, layout, cs, 0, sizeof(pc), &pc);
      vkCmdDispatch(cmd, groups(w), groups(h), 1);
    }
    // SH9 from the level closest to 64 texels across: smooth enough for l <= 2, small enough for one workgroup.
    int sh_level = 0;
    while (sh_level + 1 < levels && (w0 >> sh_level) > 64) ++sh_level;
    PassConstants pc{{uint32_t(w0 >> sh_level), uint32_t(h0 >> sh_level), level_first(w0, h0, sh_level), 0u}, {}};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines[2]);
    vkCmdPushConstants(cmd, layout, cs, 0, sizeof(pc), &pc);
    vkCmdDispatch(cmd, 1, 1, 1);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps, 1);
    vk::memory_barrier(cmd, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | compute,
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
