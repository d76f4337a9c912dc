#include "regress/masks.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "image/flip.h"
#include "scene/gltf_file_access.h"
#include "scene/image_decode.h"
#include "util/error.h"

namespace vkphong::regress {

namespace {

size_t count_compared(const std::vector<unsigned char>& ignored) {
  return size_t(std::count(ignored.begin(), ignored.end(), 0));
}

void paint_rect(const std::array<int, 4>& r, int width, int height, std::vector<unsigned char>& ignored) {
  const long long x0 = std::max(0, r[0]), y0 = std::max(0, r[1]);
  const long long x1 = std::min<long long>(width, (long long)r[0] + r[2]);
  const long long y1 = std::min<long long>(height, (long long)r[1] + r[3]);
  for (long long y = y0; y < y1; ++y)
    for (long long x = x0; x < x1; ++x) ignored[size_t(y) * width + size_t(x)] = 1;
}

void paint_image(const std::string& path, int width, int height, std::vector<unsigned char>& ignored) {
  const uint64_t size = regular_file_size(path, "mask " + path);
  if (size > (uint64_t(1) << 28)) fail(ErrorKind::Input, "mask " + path + ": too large for a mask PNG");
  const std::vector<unsigned char> bytes = read_file_prefix(path, size, "mask " + path);
  DecodedImage d;
  try {
    d = decode_image_bytes(bytes.data(), bytes.size(), uint64_t(1) << 28);
  } catch (const Error& e) {
    throw Error(ErrorKind::Input, "mask " + path + ": " + e.what());
  }
  if (d.width != width || d.height != height)
    fail(ErrorKind::Input, "mask " + path + ": " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                               ", the case renders " + std::to_string(width) + "x" + std::to_string(height));
  for (size_t p = 0; p < ignored.size(); ++p)
    if (d.rgba[p * 4] || d.rgba[p * 4 + 1] || d.rgba[p * 4 + 2]) ignored[p] = 1;
}

}  // namespace

MaskSpec read_mask(const nlohmann::json& obj, const std::string& file, const std::string& where,
                   const std::string& dir) {
  const std::string at = file + ": " + where;
  if (!obj.is_object()) fail(ErrorKind::Input, at + ": expected an object {\"rects\": [[x, y, w, h], ...], \"image\": \"m.png\"}");
  static const std::set<std::string> kKeys = {"rects", "image"};
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!kKeys.count(it.key())) fail(ErrorKind::Input, at + "." + it.key() + ": unknown key (rects, image)");
  MaskSpec m;
  if (obj.contains("rects")) {
    const auto& rects = obj["rects"];
    if (!rects.is_array()) fail(ErrorKind::Input, at + ".rects: expected an array of [x, y, w, h]");
    for (size_t i = 0; i < rects.size(); ++i) {
      const std::string ri = at + ".rects[" + std::to_string(i) + "]";
      const auto& r = rects[i];
      if (!r.is_array() || r.size() != 4) fail(ErrorKind::Input, ri + ": expected [x, y, w, h]");
      std::array<int, 4> v{};
      for (size_t k = 0; k < 4; ++k) {
        if (!r[k].is_number_integer() || r[k].get<long long>() < 0 || r[k].get<long long>() > 65536)
          fail(ErrorKind::Input, ri + ": expected 4 integers from 0 to 65536");
        v[k] = int(r[k].get<long long>());
      }
      m.rects.push_back(v);
    }
  }
  if (obj.contains("image")) {
    if (!obj["image"].is_string() || obj["image"].get<std::string>().empty())
      fail(ErrorKind::Input, at + ".image: expected the path of a PNG");
    m.image_as_written = obj["image"].get<std::string>();
    const std::filesystem::path p(m.image_as_written);
    m.image = (p.is_absolute() ? p : std::filesystem::path(dir) / p).lexically_normal().string();
  }
  if (m.empty()) fail(ErrorKind::Input, at + ": names neither rects nor an image");
  return m;
}

std::vector<unsigned char> mask_pixels(const MaskSpec& spec, int width, int height) {
  std::vector<unsigned char> ignored(size_t(width) * size_t(height), 0);
  for (const auto& r : spec.rects) paint_rect(r, width, height, ignored);
  if (!spec.image.empty()) paint_image(spec.image, width, height, ignored);
  return ignored;
}

void hide_masked(const std::vector<unsigned char>& ignored, const Image& golden, Image& fresh) {
  if (golden.width != fresh.width || golden.height != fresh.height || golden.channels != fresh.channels) return;
  if (ignored.size() != size_t(fresh.width) * fresh.height) return;
  const size_t n = fresh.channels.size();
  for (size_t p = 0; p < ignored.size(); ++p)
    if (ignored[p]) std::copy_n(golden.pixels.begin() + p * n, n, fresh.pixels.begin() + p * n);
}

void discount_masked(const std::vector<unsigned char>& ignored, const CompareThresholds& t, CompareResult& r) {
  const size_t compared = count_compared(ignored);
  const double share = compared ? 100.0 / double(compared) : 0.0;
  r.pixels = compared;  // the verdict's and the verdict line's denominator
  r.fail_pixel_percent = double(r.fail_pixels) * share;
  r.warn_pixel_percent = double(r.warn_pixels) * share;
  r.verdict = decide_verdict(r, t);
}

void discount_masked(const std::vector<unsigned char>& ignored, const FlipThresholds& t, FlipComparison& f) {
  if (f.error.size() != ignored.size()) return;
  std::vector<float> compared;
  compared.reserve(count_compared(ignored));
  for (size_t p = 0; p < ignored.size(); ++p) {
    if (ignored[p]) f.error[p] = 0;
    else compared.push_back(f.error[p]);
  }
  f.stats = compared.empty() ? flip::Statistics{} : flip::statistics(compared);
  f.value = statistic_value(f.stats, t.statistic);
  f.verdict = flip_verdict(f.value, t);
}

}  // namespace vkphong::regress
