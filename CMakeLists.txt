cmake_minimum_required(VERSION 3.22)
project(vkphong VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -Wno-missing-field-initializers: Vulkan structs are initialised as {sType} and zero the rest.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

find_package(Vulkan REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# --- Shaders: GLSL -> SPIR-V at build time, one custom command per shader,
# embedded as a C array header in the build tree. Each depends on the shared includes.
set(SHADER_INCLUDES shaders/gpu_types.h shaders/bindings.glsl shaders/lighting.glsl)
set(SHADER_SOURCES shaders/flat.vert shaders/flat.frag shaders/gouraud.vert shaders/gouraud.frag
                   shaders/phong.vert shaders/phong.frag)
set(SHADER_OUT ${CMAKE_BINARY_DIR}/shaders)
file(MAKE_DIRECTORY ${SHADER_OUT})
set(SHADER_HEADERS)
foreach(src IN LISTS SHADER_SOURCES)
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" var ${name})
  set(out ${SHADER_OUT}/${var}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 --quiet --vn spv_${var} -o ${out}
            ${CMAKE_SOURCE_DIR}/${src}
    DEPENDS ${src} ${SHADER_INCLUDES}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    COMMENT "glslang ${src}"
    VERBATIM)
  list(APPEND SHADER_HEADERS ${out})
endforeach()
add_custom_target(vkphong_shaders DEPENDS ${SHADER_HEADERS})

add_subdirectory(renderer/image)

# --- The renderer library: everything but the command line.
add_library(vkphong_core STATIC
  renderer/scene/scene.cpp
  renderer/scene/camera.cpp
  renderer/scene/normals.cpp
  renderer/scene/gltf_loader.cpp
  renderer/scene/gltf_accessors.cpp
  renderer/scene/gltf_materials.cpp
  renderer/scene/tinygltf_impl.cpp
  renderer/reference/lighting.cpp
  renderer/vk/check.cpp
  renderer/vk/context.cpp
  renderer/vk/buffer.cpp
  renderer/vk/image.cpp
  renderer/shading/pipelines.cpp
  renderer/frame/gpu_scene.cpp
  renderer/frame/frame_renderer.cpp
)
add_dependencies(vkphong_core vkphong_shaders)
target_include_directories(vkphong_core PUBLIC renderer ${CMAKE_SOURCE_DIR} ${SHADER_OUT})
target_include_directories(vkphong_core SYSTEM PUBLIC /usr/include/stb)
target_compile_definitions(vkphong_core PUBLIC VKPHONG_VERSION="${PROJECT_VERSION}"
                                               TINYGLTF_NO_STB_IMAGE_WRITE)
target_link_libraries(vkphong_core PUBLIC Vulkan::Vulkan glm::glm vkphong_image)

add_executable(vkphong
  renderer/cli/main.cpp
  renderer/cli/args.cpp
  renderer/cli/render_command.cpp
)
target_link_libraries(vkphong PRIVATE vkphong_core)

enable_testing()
add_subdirectory(tests)
