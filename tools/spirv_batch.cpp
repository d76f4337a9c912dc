// The build's GLSL -> SPIR-V compiler: every shader permutation of a manifest
// in one process, with glslang's library, to the same SPIR-V that
// `glslangValidator -V --target-env vulkan1.3` writes (the same library and
// options; tests/shader_permutations_test.sh compares the two).
// One process instead of one glslangValidator run per permutation: a run spends
// most of its time building glslang's built-in symbol tables (an empty shader
// costs 0.15 s of CPU, the Phong fragment shader 0.21 s), which a process
// builds once per stage.
//
// usage: spirv_batch MANIFEST INCLUDE_DIR...
//   MANIFEST: one permutation a line, "OUTPUT.spv PRECISION AOV SOURCE"
//   (AOV 0 or 1: -DVKPHONG_AOV). Include directories: the source's own
//   folder (an included file's own, for what it includes) first, then these.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Permutation {
  std::string output;
  int precision = 32;
  bool aov = false;
  std::string source;
};

bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

std::string folder_of(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// #include "x": the including file's folder, then the include directories
// (glslangValidator's DirStackFileIncluder, for the quoted form the shaders use).
class Includer : public glslang::TShader::Includer {
 public:
  explicit Includer(std::vector<std::string> dirs) : dirs_(std::move(dirs)) {}

  IncludeResult* includeLocal(const char* name, const char* includer, size_t depth) override {
    std::vector<std::string> dirs{depth <= 1 ? source_dir_ : folder_of(includer)};
    dirs.insert(dirs.end(), dirs_.begin(), dirs_.end());
    return find(name, dirs);
  }
  IncludeResult* includeSystem(const char* name, const char*, size_t) override { return find(name, dirs_); }
  void releaseInclude(IncludeResult* result) override {
    if (result) delete static_cast<std::string*>(result->userData);
    delete result;
  }
  void set_source(const std::string& source) { source_dir_ = folder_of(source); }

 private:
  IncludeResult* find(const char* name, const std::vector<std::string>& dirs) {
    for (const std::string& dir : dirs) {
      auto* text = new std::string;
      std::string path = dir + "/" + name;
      if (read_file(path, *text)) return new IncludeResult(path, text->data(), text->size(), text);
      delete text;
    }
    return nullptr;
  }
  std::vector<std::string> dirs_;
  std::string source_dir_;
};

EShLanguage stage_of(const std::string& source) {
  std::string ext = source.substr(source.find_last_of('.') + 1);
  if (ext == "vert") return EShLangVertex;
  if (ext == "geom") return EShLangGeometry;
  if (ext == "frag") return EShLangFragment;
  return EShLangCompute;
}

bool write_words(const std::string& path, const std::vector<unsigned>& words) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(words.data()), std::streamsize(words.size() * sizeof(unsigned)));
  return bool(out.flush());
}

// glslangValidator -V --target-env vulkan1.3 -DVKPHONG_PRECISION=P [-DVKPHONG_AOV] SOURCE.
bool compile(const Permutation& p, Includer& includer) {
  std::string text;
  if (!read_file(p.source, text)) {
    std::cerr << "spirv_batch: cannot read " << p.source << "\n";
    return false;
  }
  EShLanguage stage = stage_of(p.source);
  std::string preamble = "#define VKPHONG_PRECISION " + std::to_string(p.precision) + "\n";
  if (p.aov) preamble += "#define VKPHONG_AOV\n";  // glslangValidator's -DVKPHONG_AOV
  glslang::TShader shader(stage);
  const char* strings[] = {text.c_str()};
  const char* names[] = {p.source.c_str()};
  shader.setStringsWithLengthsAndNames(strings, nullptr, names, 1);
  shader.setPreamble(preamble.c_str());
  shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
  auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
  includer.set_source(p.source);
  glslang::TProgram program;
  bool ok = shader.parse(GetDefaultResources(), 100, false, messages, includer);
  if (ok) {
    program.addShader(&shader);
    ok = program.link(messages) && program.mapIO();
  }
  if (!ok) {
    std::cerr << "spirv_batch: " << p.source << " fp" << p.precision << (p.aov ? " aov" : "") << ":\n"
              << shader.getInfoLog() << program.getInfoLog();
    return false;
  }
  std::vector<unsigned> spirv;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  glslang::GlslangToSpv(*program.getIntermediate(stage), spirv, &logger, &options);
  if (!write_words(p.output, spirv)) {
    std::cerr << "spirv_batch: cannot write " << p.output << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: spirv_batch MANIFEST INCLUDE_DIR...\n";
    return 2;
  }
  std::string manifest;
  if (!read_file(argv[1], manifest)) {
    std::cerr << "spirv_batch: cannot read " << argv[1] << "\n";
    return 2;
  }
  Includer includer(std::vector<std::string>(argv + 2, argv + argc));
  glslang::InitializeProcess();
  std::istringstream lines(manifest);
  Permutation p;
  int aov = 0;
  bool ok = true;
  while (ok && lines >> p.output >> p.precision >> aov >> p.source) {
    p.aov = aov != 0;
    ok = compile(p, includer);
  }
  glslang::FinalizeProcess();
  return ok ? 0 : 1;
}
