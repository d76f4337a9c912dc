# Every package vkphong's libraries use, looked up once (CMakeLists.txt).
# Debian 12: libvulkan-dev, libglm-dev, libopenexr-dev, zlib1g-dev, libstb-dev,
# and the loader's decoders (cmake/loader_dependencies.cmake).
find_package(Vulkan REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
include(${CMAKE_CURRENT_LIST_DIR}/loader_dependencies.cmake)
