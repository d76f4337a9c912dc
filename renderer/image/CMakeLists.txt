# Image files: OpenEXR output/input, PNG previews, atomic file replacement.
# Included by the top-level CMakeLists via add_subdirectory(renderer/image);
# tests are defined there, not here.
find_package(OpenEXR CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(ZLIB REQUIRED)

add_library(vkphong_image STATIC
  atomic_file.cpp
  exr.cpp
  luminance.cpp
  png.cpp
  tonemap.cpp
  compare.cpp
  heatmap.cpp
  flip.cpp
  flip_filters.cpp
  flip_convolve.cpp
  flip_ldr.cpp
  flip_hdr.cpp
  flip_heatmap.cpp
  flip_compare.cpp
  # The interrupt registries: the lowest library that needs them (atomic_file.cpp).
  ../util/interrupts.cpp
  # Reading files that may be planted (FIFOs, devices): exr.cpp, the regress inputs.
  ../util/input_file.cpp
  ../util/utf8.cpp
)
# Users include "image/exr.h", "util/error.h": the include root is renderer/.
target_include_directories(vkphong_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(vkphong_image PUBLIC cxx_std_17)
target_link_libraries(vkphong_image PUBLIC OpenEXR::OpenEXR Imath::Imath PRIVATE ZLIB::ZLIB)
