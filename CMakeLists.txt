cmake_minimum_required(VERSION 3.22)
project(vkphong VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Release at -O2, not CMake's -O3: the host code's hot loops (mip chains,
# readback, encoders) ran as fast (docs/performance.md, "The first build"), and
# every translation unit compiles about 10 % faster (a newcomer's first build).
string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
# -Wno-missing-field-initializers: Vulkan structs are initialised as {sType} and zero the rest.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -Werror=switch)  # enum switches have no default

include(cmake/dependencies.cmake)
# glslang's library (glslang-dev, with spirv-tools): tools/spirv_batch.cpp
# compiles every shader permutation in one process at build time.
find_package(glslang CONFIG REQUIRED)

# --- Shaders: GLSL -> SPIR-V at build time, every shader and permutation
# (precision fp16/fp32/fp64 x with/without AOV outputs) compiled by one
# spirv_batch process into a .spv file in the build tree, embedded by the
# assembler (.incbin in spirv_blobs.cpp); spirv_table.h indexes them all.
set(SHADER_INCLUDES shaders/gpu_types.h shaders/bindings.glsl shaders/precision.glsl shaders/lighting.glsl shaders/texturing.glsl
                    shaders/outputs.glsl shaders/highlight_bound.glsl shaders/reduced_normals.glsl
                    shaders/fast_phong_interface.glsl shaders/flat_constants.glsl shaders/baked_constants.glsl shaders/phong_vertex.glsl shaders/phong_fragment.glsl shaders/vertex_lit_vertex.glsl shaders/opaque_uniforms.glsl shaders/vertex_lit_interface.glsl shaders/face_normal.glsl shaders/vertex_lit_fragment.glsl shaders/finite.glsl shaders/maps.glsl shaders/instancing.glsl shaders/skinning.glsl shaders/environment.glsl shaders/environment_common.glsl shaders/tiled_lights.glsl)
set(SHADER_SOURCES shaders/flat.vert shaders/flat.frag shaders/flat_lean.vert shaders/flat_lean.frag shaders/gouraud.vert shaders/gouraud.frag
                   shaders/gouraud_lean.vert shaders/gouraud_lean.frag shaders/phong_lean.vert shaders/phong_lean.frag
                   shaders/phong.vert shaders/phong.frag shaders/phong_tiled.frag shaders/phong_tiled_lean.frag shaders/phong_flat.vert shaders/phong_flat.frag shaders/hybrid.vert shaders/hybrid.geom shaders/hybrid.frag
                   shaders/fast_phong.geom shaders/fast_phong.frag
                   shaders/reduced_normals_gbuffer.frag shaders/reduced_normals_lattice.comp
                   shaders/reduced_normals_fill.comp
                   shaders/environment_resample.comp shaders/environment_prefilter.comp shaders/environment_sh.comp)
set(SHADER_OUT ${CMAKE_BINARY_DIR}/shaders)
file(MAKE_DIRECTORY ${SHADER_OUT})
# The generators the build runs (each once, for milliseconds) compile at -O0:
# half the compile time of -O2.
function(vkphong_build_tool target)
  target_compile_options(${target} PRIVATE -O0)
endfunction()
# light_types.glsl (the light tags, their count constants and loops) is written
# from the C++ table kLightTypes, so shaders and host cannot disagree on it.
add_executable(light_types_glsl renderer/shading/light_types_glsl.cpp)
vkphong_build_tool(light_types_glsl)
target_include_directories(light_types_glsl PRIVATE ${CMAKE_SOURCE_DIR}/renderer)
add_custom_command(
  OUTPUT ${SHADER_OUT}/light_types.glsl
  COMMAND light_types_glsl ${SHADER_OUT}/light_types.glsl
  DEPENDS light_types_glsl
  COMMENT "light_types.glsl from kLightTypes"
  VERBATIM)
list(APPEND SHADER_INCLUDES ${SHADER_OUT}/light_types.glsl)
# specialization.glsl (every specialisation constant's declaration) and
# material_maps.glsl (the map slots, their samplers and constants) are written
# from the C++ tables kSpecConstants and kMapSlots (renderer/shading/specialization.h).
add_executable(shader_tables_glsl renderer/shading/shader_tables_glsl.cpp)
vkphong_build_tool(shader_tables_glsl)
target_include_directories(shader_tables_glsl PRIVATE ${CMAKE_SOURCE_DIR}/renderer)
add_custom_command(
  OUTPUT ${SHADER_OUT}/specialization.glsl ${SHADER_OUT}/material_maps.glsl
  COMMAND shader_tables_glsl ${SHADER_OUT}/specialization.glsl ${SHADER_OUT}/material_maps.glsl
  DEPENDS shader_tables_glsl
  COMMENT "specialization.glsl and material_maps.glsl from kSpecConstants and kMapSlots"
  VERBATIM)
list(APPEND SHADER_INCLUDES ${SHADER_OUT}/specialization.glsl ${SHADER_OUT}/material_maps.glsl)
# Which shaders do not read a permutation's macro (their SPIR-V is the same
# across it): those are compiled once and the permutations share the array,
# 99 compiled instead of 141. tests/shader_permutations_test.sh compiles
# one shared permutation of each and checks it is the same SPIR-V.
set(SHADER_READS_NEITHER shaders/phong.vert shaders/phong_flat.vert shaders/phong_lean.vert shaders/flat_lean.frag
                         shaders/gouraud_lean.frag shaders/environment_resample.comp shaders/environment_prefilter.comp
                         shaders/environment_sh.comp)
set(SHADER_READS_AOV_ONLY shaders/flat.frag shaders/gouraud.frag)
set(SHADER_READS_PRECISION_ONLY shaders/reduced_normals_gbuffer.frag)
set(SPIRV_FILES)
set(SPIRV_MANIFEST "")
set(SPIRV_DECLARATIONS "")
set(SPIRV_BLOBS "")
set(SPIRV_ENTRIES "")
set(SHARED_PERMUTATIONS "")
foreach(src IN LISTS SHADER_SOURCES)
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" stem ${name})
  foreach(precision 16 32 64)
    foreach(aov 0 1)
      # The lean pairs (*_lean.*) declare only what a scene without maps, COLOR_0
      # or AOVs reads: the host never picks them with AOVs, so no AOV build.
      if(aov AND name MATCHES "_lean\\.")
        continue()
      endif()
      set(compiled_precision ${precision})
      set(compiled_aov ${aov})
      if(src IN_LIST SHADER_READS_NEITHER OR src IN_LIST SHADER_READS_AOV_ONLY)
        set(compiled_precision 32)
      endif()
      if(src IN_LIST SHADER_READS_NEITHER OR src IN_LIST SHADER_READS_PRECISION_ONLY)
        set(compiled_aov 0)
      endif()
      set(var ${stem}_p${compiled_precision}_a${compiled_aov})
      string(APPEND SPIRV_ENTRIES "    {\"${name}\", ${precision}, ${aov}, vkphong_spv_${var}, vkphong_spv_${var}_end},\n")
      if(NOT precision EQUAL compiled_precision OR NOT aov EQUAL compiled_aov)
        string(APPEND SHARED_PERMUTATIONS "${src} ${var} ${precision} ${aov}\n")
        continue()
      endif()
      set(out ${SHADER_OUT}/${var}.spv)
      list(APPEND SPIRV_FILES ${out})
      string(APPEND SPIRV_MANIFEST "${out} ${precision} ${aov} ${CMAKE_SOURCE_DIR}/${src}\n")
      string(APPEND SPIRV_DECLARATIONS "extern \"C\" const uint32_t vkphong_spv_${var}[], vkphong_spv_${var}_end[];\n")
      string(APPEND SPIRV_BLOBS ".balign 4\n.globl vkphong_spv_${var}\nvkphong_spv_${var}:\n.incbin \"${out}\"\n"
                                ".globl vkphong_spv_${var}_end\nvkphong_spv_${var}_end:\n")
    endforeach()
  endforeach()
endforeach()
# Each generated file written through configure_file, which leaves it (and what
# depends on it) untouched when its text is the same.
function(vkphong_generated file text)
  file(WRITE ${SHADER_OUT}/${file}.in "${text}")
  configure_file(${SHADER_OUT}/${file}.in ${SHADER_OUT}/${file} COPYONLY)
endfunction()
vkphong_generated(shared_permutations.txt "${SHARED_PERMUTATIONS}")
vkphong_generated(spirv_manifest.txt "${SPIRV_MANIFEST}")
string(CONCAT SPIRV_TABLE
  "// Generated by CMakeLists.txt: every embedded SPIR-V permutation (spirv_blobs.cpp holds the words).\n"
  "#pragma once\n#include <cstdint>\n${SPIRV_DECLARATIONS}namespace vkphong {\nstruct SpirvEntry {\n"
  "  const char* file;\n  int precision;\n  int aov;\n  const uint32_t* code;\n  const uint32_t* end;\n};\n"
  "inline constexpr SpirvEntry kSpirv[] = {\n${SPIRV_ENTRIES}};\n}  // namespace vkphong\n")
vkphong_generated(spirv_table.h "${SPIRV_TABLE}")
# The .spv files' bytes as read-only data: the assembler reads them (.incbin),
# so no compiler parses megabytes of array text.
string(CONCAT SPIRV_BLOBS_CPP
  "// Generated by CMakeLists.txt: every compiled SPIR-V permutation's words (spirv_table.h).\n"
  "__asm__(R\"(\n.section .rodata\n${SPIRV_BLOBS}.previous\n)\");\n")
vkphong_generated(spirv_blobs.cpp "${SPIRV_BLOBS_CPP}")

add_executable(spirv_batch tools/spirv_batch.cpp)
target_link_libraries(spirv_batch PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
vkphong_build_tool(spirv_batch)  # its time is glslang's
# glslang's libraries are built without RTTI, which UBSan's vptr check (tools/sanitize.sh) needs.
target_compile_options(spirv_batch PRIVATE -fno-sanitize=vptr)
add_custom_command(
  OUTPUT ${SPIRV_FILES}
  COMMAND spirv_batch ${SHADER_OUT}/spirv_manifest.txt ${SHADER_OUT}
  DEPENDS spirv_batch ${SHADER_OUT}/spirv_manifest.txt ${SHADER_SOURCES} ${SHADER_INCLUDES}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "spirv_batch: ${CMAKE_SOURCE_DIR}/shaders, every permutation"
  VERBATIM)
set_source_files_properties(${SHADER_OUT}/spirv_blobs.cpp PROPERTIES OBJECT_DEPENDS "${SPIRV_FILES}"
                            SKIP_UNITY_BUILD_INCLUSION ON)
add_custom_target(vkphong_shaders DEPENDS ${SPIRV_FILES})

# --- The libraries, one per layer of renderer/ (renderer/sources.cmake: the
# sources and the layer order). Each links only the layers below it, and
# vkphong_layers fails the build on an #include of a higher layer.
include(renderer/sources.cmake)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/layers.stamp
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DSTAMP=${CMAKE_BINARY_DIR}/layers.stamp
          -P ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake ${CMAKE_SOURCE_DIR}/renderer/sources.cmake
          ${VKPHONG_UTIL_SOURCES} ${VKPHONG_VK_SOURCES} ${VKPHONG_IMAGE_SOURCES} ${VKPHONG_SCENE_SOURCES}
          ${VKPHONG_REFERENCE_SOURCES} ${VKPHONG_SHADING_SOURCES} ${VKPHONG_REQUIREMENTS_SOURCES}
          ${VKPHONG_FRAME_SOURCES} ${VKPHONG_BENCH_SOURCES} ${VKPHONG_REGRESS_SOURCES} ${VKPHONG_CLI_SOURCES}
  COMMENT "vkphong: no #include of a higher layer (renderer/sources.cmake)"
  VERBATIM)
add_custom_target(vkphong_layers DEPENDS ${CMAKE_BINARY_DIR}/layers.stamp)

# The core and the command line compiled as unity batches (CMake's UNITY_BUILD),
# one batch per layer (UNITY_BUILD_BATCH_SIZE 0: all of a layer's sources in one
# translation unit), so the heavy headers, tinygltf's and nlohmann's JSON among
# them, are parsed, and their templates instantiated and compiled, once a layer:
# a third less CPU than batches of 8 (docs/performance.md, "The first build").
# On for the scripts' builds (tools/build.sh, tools/sanitize.sh: what CI and a
# new user build); off by default, so a developer's edit recompiles one file,
# not its layer. A name in an anonymous namespace is shared by the whole layer.
option(VKPHONG_UNITY_BUILD "compile the libraries and vkphong as unity batches" OFF)
function(vkphong_unity target)
  if(VKPHONG_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
endfunction()
# Cold layers (the command line's parsing and reports, regress's files and
# reports, requirements' analysis of a scene's lights and materials) at -O1 in
# Release: 15-30 % less compile time, and no loop of a render runs in them (the
# pixels go through image/, frame/, scene/ at -O2; scene/ and bench/ at -O1 cost
# a 2M-triangle bench 6 % more user time; shading/ has --shading auto's
# per-triangle analysis).
function(vkphong_cold target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()

# vkphong_layer(NAME SOURCES... LINKS targets...): the static library of one layer.
function(vkphong_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINKS")
  add_library(vkphong_${name} STATIC ${arg_SOURCES})
  target_link_libraries(vkphong_${name} PUBLIC ${arg_LINKS})
  add_dependencies(vkphong_${name} vkphong_layers)
  vkphong_unity(vkphong_${name})
endfunction()

vkphong_layer(util SOURCES ${VKPHONG_UTIL_SOURCES} LINKS glm::glm)
# Users include "image/exr.h", "util/error.h": the include root is renderer/
# (and the source root, for shaders/gpu_types.h).
target_include_directories(vkphong_util PUBLIC renderer ${CMAKE_SOURCE_DIR})
target_compile_features(vkphong_util PUBLIC cxx_std_17)
target_compile_definitions(vkphong_util PUBLIC VKPHONG_VERSION="${PROJECT_VERSION}")
vkphong_layer(vk SOURCES ${VKPHONG_VK_SOURCES} LINKS vkphong_util Vulkan::Vulkan)
vkphong_layer(image SOURCES ${VKPHONG_IMAGE_SOURCES} LINKS vkphong_util OpenEXR::OpenEXR OpenEXR::OpenEXRCore Imath::Imath)
target_link_libraries(vkphong_image PRIVATE ZLIB::ZLIB)
target_include_directories(vkphong_image SYSTEM PUBLIC /usr/include/stb)
vkphong_layer(scene SOURCES ${VKPHONG_SCENE_SOURCES} LINKS vkphong_image)
target_compile_definitions(vkphong_scene PUBLIC ${VKPHONG_LOADER_DEFINITIONS})
target_link_libraries(vkphong_scene PRIVATE ${VKPHONG_LOADER_LIBRARIES})
vkphong_layer(reference SOURCES ${VKPHONG_REFERENCE_SOURCES} LINKS vkphong_scene)
vkphong_layer(shading SOURCES ${VKPHONG_SHADING_SOURCES} LINKS vkphong_scene vkphong_vk)
add_dependencies(vkphong_shading vkphong_shaders)
target_include_directories(vkphong_shading PUBLIC ${SHADER_OUT})
target_sources(vkphong_shading PRIVATE ${SHADER_OUT}/spirv_blobs.cpp)
target_link_libraries(vkphong_shading PRIVATE ZLIB::ZLIB)
vkphong_layer(requirements SOURCES ${VKPHONG_REQUIREMENTS_SOURCES} LINKS vkphong_shading)
vkphong_cold(vkphong_requirements)
vkphong_layer(frame SOURCES ${VKPHONG_FRAME_SOURCES} LINKS vkphong_requirements)
vkphong_layer(bench SOURCES ${VKPHONG_BENCH_SOURCES} LINKS vkphong_frame vkphong_reference)
if(meshoptimizer_FOUND)  # the bench's --vertex-cache
  target_link_libraries(vkphong_bench PRIVATE meshoptimizer::meshoptimizer)
  target_compile_definitions(vkphong_bench PRIVATE VKPHONG_HAVE_MESHOPTIMIZER)
endif()
vkphong_layer(regress SOURCES ${VKPHONG_REGRESS_SOURCES} LINKS vkphong_scene)
vkphong_cold(vkphong_regress)
# Everything but the command line: what the tests link.
add_library(vkphong_core INTERFACE)
target_link_libraries(vkphong_core INTERFACE vkphong_bench vkphong_regress)

add_executable(vkphong ${VKPHONG_CLI_SOURCES})
target_link_libraries(vkphong PRIVATE vkphong_core)
add_dependencies(vkphong vkphong_layers)
vkphong_unity(vkphong)
vkphong_cold(vkphong)

# The git commit vkphong --version names (cmake/build_info.cmake).
include(cmake/build_info.cmake)

# Tests: AUTO builds them when GoogleTest is installed (a render-only machine has
# no test packages); ON requires it (tools/build.sh test, so CI cannot skip them).
set(VKPHONG_BUILD_TESTS AUTO CACHE STRING "build the tests: ON, OFF or AUTO (when GoogleTest is found)")
if(VKPHONG_BUILD_TESTS STREQUAL "AUTO")
  find_package(GTest QUIET)
  set(vkphong_tests ${GTest_FOUND})
elseif(VKPHONG_BUILD_TESTS)
  find_package(GTest REQUIRED)
  set(vkphong_tests ON)
endif()
enable_testing()
if(vkphong_tests)
  add_subdirectory(tests)
else()
  message(STATUS "vkphong: tests not configured (VKPHONG_BUILD_TESTS=${VKPHONG_BUILD_TESTS}; GoogleTest: tools/setup.sh test)")
endif()

# cmake --install, the man page, bash completion and cpack -G DEB (cmake/packaging.cmake).
include(cmake/packaging.cmake)
