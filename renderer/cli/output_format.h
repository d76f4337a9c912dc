// Which file format `render` writes to a name: never one format under another's
// extension (a .png holding OpenEXR bytes, say).
#pragma once

#include <string>

namespace vkphong::cli {

enum class OutputFormat { Exr, PngPreview };

// -o FILE: ".png" (any case) is the PNG preview; any other name, ".exr" or none
// (a FIFO, /dev/stdout, ...), is OpenEXR, except an extension of another image
// format (.jpg, .tif, .hdr, ...), which is refused (Error(Usage), one line).
OutputFormat output_format(const std::string& path);
// --png FILE: refused when FILE ends in .exr or another image format's extension.
void check_png_name(const std::string& path);

}  // namespace vkphong::cli
