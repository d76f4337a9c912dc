# The glTF loader: its sources, definitions and the decoders it links (Debian
# 12: libpng-dev, libjpeg62-turbo-dev, libwebp-dev, libdraco-dev; meshoptimizer
# optional). Included by CMakeLists.txt (vkphong_core) and by
# tests/fuzz/CMakeLists.txt (the loader alone, under the fuzzer).
set(_loader ${CMAKE_CURRENT_LIST_DIR})
set(VKPHONG_LOADER_SOURCES
  ${_loader}/gltf_loader.cpp
  ${_loader}/gltf_document.cpp
  ${_loader}/gltf_file_access.cpp
  ${_loader}/gltf_glb.cpp
  ${_loader}/gltf_buffers.cpp
  ${_loader}/gltf_images.cpp
  ${_loader}/gltf_meshes.cpp
  ${_loader}/gltf_instancing.cpp
  ${_loader}/gltf_cameras.cpp
  ${_loader}/gltf_lights.cpp
  ${_loader}/gltf_image_based_light.cpp
  ${_loader}/gltf_messages.cpp
  ${_loader}/gltf_draco.cpp
  ${_loader}/gltf_meshopt.cpp
  ${_loader}/gltf_accessors.cpp
  ${_loader}/gltf_animations.cpp
  ${_loader}/gltf_pose.cpp
  ${_loader}/gltf_deform.cpp
  ${_loader}/animation.cpp
  ${_loader}/pose.cpp
  ${_loader}/gltf_materials.cpp
  ${_loader}/pbr_mapping.cpp
  ${_loader}/data_uri.cpp
  ${_loader}/image_decode.cpp
  ${_loader}/tinygltf_impl.cpp)
# tinygltf parses JSON only: no stb_image, no file access of its own.
set(VKPHONG_LOADER_DEFINITIONS TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE
                               VKPHONG_HAVE_DRACO)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
find_package(draco CONFIG REQUIRED)
set(VKPHONG_LOADER_LIBRARIES PNG::PNG JPEG::JPEG PkgConfig::WEBP draco::draco)
find_package(meshoptimizer CONFIG QUIET)
if(meshoptimizer_FOUND)
  list(APPEND VKPHONG_LOADER_DEFINITIONS VKPHONG_HAVE_MESHOPTIMIZER)
  list(APPEND VKPHONG_LOADER_LIBRARIES meshoptimizer::meshoptimizer)
endif()
