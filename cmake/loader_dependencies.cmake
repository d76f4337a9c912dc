# The glTF loader's definitions and the decoders it links (Debian 12:
# libpng-dev, libjpeg62-turbo-dev, libwebp-dev, libdraco-dev; meshoptimizer
# optional, also the bench's --vertex-cache). Included by
# cmake/dependencies.cmake and by tests/fuzz/CMakeLists.txt (the loader alone).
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
