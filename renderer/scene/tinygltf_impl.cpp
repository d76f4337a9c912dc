// The one translation unit that compiles tinygltf (and the stb image decoder
// it uses for embedded textures). The loader only includes the header.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#include <tiny_gltf.h>
