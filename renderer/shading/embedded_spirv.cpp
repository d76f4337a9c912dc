#include "shading/embedded_spirv.h"

#include <cstring>
#include <string>

#include "spirv_table.h"
#include "util/error.h"
#include "vk/check.h"

namespace vkphong {

Spirv embedded_spirv(const char* file, Precision precision, bool aov) {
  for (const SpirvEntry& e : kSpirv)
    if (std::strcmp(e.file, file) == 0 && e.precision == precision_bits(precision) && e.aov == int(aov))
      return {e.code, size_t(e.end - e.code) * sizeof(uint32_t)};
  fail(ErrorKind::Device, std::string("no SPIR-V for ") + file + " fp" + std::to_string(precision_bits(precision)) +
                              (aov ? " with AOV" : ""));
}

vk::UniqueShaderModule create_shader_module(VkDevice device, const Spirv& spirv) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = spirv.bytes;
  ci.pCode = spirv.code;
  vk::UniqueShaderModule m;
  VK_CHECK(vkCreateShaderModule(device, &ci, nullptr, m.put({device})));
  return m;
}

}  // namespace vkphong
