// PreparedFrame's queries: the timestamps around the frame and the pipeline
// statistics the bench reports.
#include <cstdint>

#include "frame/prepared_frame.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {
namespace {

// The exact counts the bench reports, in this order (VkQueryPipelineStatisticFlagBits order).
constexpr VkQueryPipelineStatisticFlags kStatistics =
    VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_VERTICES_BIT | VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_PRIMITIVES_BIT |
    VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT | VK_QUERY_PIPELINE_STATISTIC_GEOMETRY_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_GEOMETRY_SHADER_PRIMITIVES_BIT | VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT | VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
constexpr int kStatisticCount = 9;

}  // namespace

void PreparedFrame::create_queries() {
  VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qpi.queryCount = 2;
  VK_CHECK(vkCreateQueryPool(ctx_.device(), &qpi, nullptr, timestamps_.put({ctx_.device()})));
  if (ctx_.has_pipeline_statistics()) {
    VkQueryPoolCreateInfo spi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    spi.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    spi.queryCount = 1;
    spi.pipelineStatistics = kStatistics;
    VK_CHECK(vkCreateQueryPool(ctx_.device(), &spi, nullptr, statistics_.put({ctx_.device()})));
  }
}

void PreparedFrame::read_queries(FrameStats& stats) const {
  uint64_t ticks[2] = {0, 0};
  VK_CHECK(vkGetQueryPoolResults(ctx_.device(), timestamps_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  stats.gpu_ms = double(ticks[1] - ticks[0]) * ctx_.properties().limits.timestampPeriod * 1e-6;
  if (statistics_) {
    uint64_t counts[kStatisticCount] = {};
    VK_CHECK(vkGetQueryPoolResults(ctx_.device(), statistics_, 0, 1, sizeof(counts), counts, sizeof(counts),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    stats.has_statistics = true;
    stats.input_vertices = counts[0];
    stats.input_primitives = counts[1];
    stats.vs_invocations = counts[2];
    stats.gs_invocations = counts[3];  // 0 unless a geometry stage runs (hybrid, fast-phong)
    stats.gs_primitives = counts[4];
    stats.clipping_invocations = counts[5];
    stats.clipping_primitives = counts[6];
    stats.fs_invocations = counts[7];
    stats.cs_invocations = counts[8];
  }
}

}  // namespace vkphong
