#include "cli/output_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "util/error.h"

namespace vkphong::cli {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Image formats vkphong does not write: a name ending so promises a format it would not hold.
bool other_image_format(const std::string& ext) {
  static const std::set<std::string> kOthers = {".jpg", ".jpeg", ".tif", ".tiff", ".hdr", ".pfm", ".bmp", ".tga",
                                                ".gif", ".webp", ".ppm", ".pgm", ".pnm", ".avif", ".jxl", ".dpx"};
  return kOthers.count(ext) > 0;
}

}  // namespace

OutputFormat output_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return OutputFormat::PngPreview;
  if (other_image_format(ext))
    fail(ErrorKind::Usage, "-o " + path + ": vkphong writes OpenEXR (.exr) or the PNG preview (.png), not " + ext);
  return OutputFormat::Exr;
}

void check_png_name(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".exr" || other_image_format(ext))
    fail(ErrorKind::Usage, "--png " + path + ": the preview is a PNG, the name ends in " + ext +
                               " (-o names the OpenEXR image)");
}

}  // namespace vkphong::cli
