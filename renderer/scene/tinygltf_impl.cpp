// The one translation unit that compiles tinygltf. It only turns JSON into its
// structs: images are decoded by image_decode.cpp (libpng, libjpeg-turbo,
// libwebp), never by the stb_image tinygltf bundles (TINYGLTF_NO_STB_IMAGE,
// set for every user of the header in CMakeLists.txt), and files are read by
// gltf_file_access.cpp.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
