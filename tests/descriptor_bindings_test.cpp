// Descriptor set 0's table (shading/descriptor_bindings.h) against what the
// shaders see: every kBinding* constant of gpu_types.h's set-0 section has
// exactly one row with its number, every `layout(set = 0, ...)` declaration in
// shaders/ names a row whose descriptor type matches the declaration (uniform
// block: a uniform buffer, dynamic or not; buffer block: a storage buffer), and
// every row is declared by some shader. Also the pool sizes counted from the
// rows, and the write-coverage check PreparedFrame runs on its writes; and
// reduced-normals' set 1 numbers against shaders/reduced_normals.glsl's literals.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "frame/reduced_normals_pass.h"
#include "shading/attachments.h"
#include "shading/descriptor_bindings.h"

namespace vkphong {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const fs::path kShaderDir = fs::path(VKPHONG_SOURCE_DIR) / "shaders";

// gpu_types.h's set-0 constants by name: those between "Descriptor set 0." and "Descriptor set 1".
std::map<std::string, uint32_t> set0_constants() {
  const std::string text = read_text(kShaderDir / "gpu_types.h");
  const size_t begin = text.find("// Descriptor set 0.");
  const size_t end = text.find("// Descriptor set 1");
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  const std::string section = text.substr(begin, end - begin);
  const std::regex constant(R"(VKPHONG_CONST (kBinding\w+) = (\d+);)");
  std::map<std::string, uint32_t> out;
  for (std::sregex_iterator it(section.begin(), section.end(), constant), e; it != e; ++it)
    out[(*it)[1]] = uint32_t(std::stoul((*it)[2]));
  return out;
}

TEST(DescriptorBindings, EveryGpuTypesConstantHasOneRow) {
  const auto constants = set0_constants();
  EXPECT_EQ(constants.size(), kSet0BindingCount);
  for (const auto& [name, number] : constants) {
    int rows = 0;
    for (const DescriptorBindingRow& row : kSet0Bindings) rows += row.binding == number ? 1 : 0;
    EXPECT_EQ(rows, 1) << name << " = " << number;
  }
}

TEST(DescriptorBindings, ShaderDeclarationsMatchTheRows) {
  const auto constants = set0_constants();
  const std::regex declaration(R"(layout\(set = 0, binding = (kBinding\w+)[^)]*\)\s*(uniform|readonly buffer|buffer)\b)");
  std::map<uint32_t, int> declared;
  int files = 0;
  for (const fs::directory_entry& f : fs::directory_iterator(kShaderDir)) {
    const std::string text = read_text(f.path());
    ++files;
    for (std::sregex_iterator it(text.begin(), text.end(), declaration), e; it != e; ++it) {
      const std::string name = (*it)[1];
      ASSERT_TRUE(constants.count(name)) << f.path() << " declares " << name << ", not a set-0 constant";
      const DescriptorBindingRow* row = set0_row(constants.at(name));
      ASSERT_NE(row, nullptr) << name;
      const bool uniform = (*it)[2] == "uniform";
      if (uniform)
        EXPECT_TRUE(row->type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER ||
                    row->type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC)
            << f.path() << ": " << name << " (" << row->what << ") is a uniform block";
      else
        EXPECT_EQ(row->type, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)
            << f.path() << ": " << name << " (" << row->what << ") is a buffer block";
      ++declared[row->binding];
    }
  }
  EXPECT_GT(files, 10);
  for (const DescriptorBindingRow& row : kSet0Bindings)
    EXPECT_GT(declared[row.binding], 0) << "no shader declares binding " << row.binding << " (" << row.what << ")";
}

TEST(DescriptorBindings, PoolSizesCountTheRows) {
  const auto layout = set0_layout_bindings(VK_SHADER_STAGE_VERTEX_BIT);
  ASSERT_EQ(layout.size(), kSet0BindingCount);
  uint32_t total = 0;
  for (const VkDescriptorPoolSize& s : pool_sizes_of(layout)) {
    EXPECT_EQ(s.descriptorCount, set0_descriptors_of(s.type)) << "type " << s.type;
    total += s.descriptorCount;
  }
  EXPECT_EQ(total, kSet0BindingCount);
  // A subset (reduced-normals' set 0) counts only its own rows.
  const auto subset = set0_layout_bindings(VK_SHADER_STAGE_COMPUTE_BIT, {gpu::kBindingFrame, gpu::kBindingLights});
  const auto sizes = pool_sizes_of(subset);
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[0].type, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
  EXPECT_EQ(sizes[1].type, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  EXPECT_EQ(sizes[0].descriptorCount + sizes[1].descriptorCount, 2u);
}

TEST(DescriptorBindings, WriteCoverageNamesWhatIsWrong) {
  const auto layout = set0_layout_bindings(VK_SHADER_STAGE_VERTEX_BIT);
  std::vector<uint32_t> written;
  for (const DescriptorBindingRow& row : kSet0Bindings) written.push_back(row.binding);
  EXPECT_EQ(write_coverage_error(layout, written), "");
  std::vector<uint32_t> missing(written.begin() + 1, written.end());
  EXPECT_NE(write_coverage_error(layout, missing), "");
  std::vector<uint32_t> twice = written;
  twice.push_back(written.back());
  EXPECT_NE(write_coverage_error(layout, twice), "");
  std::vector<uint32_t> extra = written;
  extra.push_back(999);
  EXPECT_NE(write_coverage_error(layout, extra), "");
}

TEST(DescriptorBindings, ReducedNormalsSet1MatchesItsShader) {
  const std::string text = read_text(kShaderDir / "reduced_normals.glsl");
  const std::regex declaration(R"(layout\(set = 1, binding = (\d+)[^)]*\)\s*(uniform|buffer) (\w+ )*(\w+))");
  std::map<std::string, uint32_t> binding_of;  // by block or image name
  for (std::sregex_iterator it(text.begin(), text.end(), declaration), e; it != e; ++it)
    binding_of[(*it)[4]] = uint32_t(std::stoul((*it)[1]));
  ASSERT_TRUE(binding_of.count("ParamsBlock") && binding_of.count("CounterBlock"));
  EXPECT_EQ(binding_of["ParamsBlock"], kReducedNormalsParamsBinding);
  EXPECT_EQ(binding_of["CounterBlock"], kReducedNormalsCountersBinding);
  // The G-buffer's images, then the outputs, each consecutive (one write covers them).
  const char* gbuffer[] = {"g_position", "g_normal", "g_color"};
  ASSERT_EQ(std::size(gbuffer), size_t(kReducedNormalsGBufferAttachments));
  for (uint32_t i = 0; i < std::size(gbuffer); ++i)
    EXPECT_EQ(binding_of[gbuffer[i]], kReducedNormalsGBufferBinding + i) << gbuffer[i];
  EXPECT_EQ(binding_of["out_color"], kReducedNormalsOutputBinding);
  EXPECT_EQ(binding_of["out_normal_depth"], kReducedNormalsOutputBinding + 1);
}

}  // namespace
}  // namespace vkphong
