// libFuzzer target over the image decoders alone (renderer/scene/image_decode):
// any byte string is handed to decode_image_bytes, which must decode it or
// throw a vkphong::Error; a crash, a sanitizer report, a hang or a blow-up past
// -rss_limit_mb is a finding. The pixel limit (4 Mpixel) keeps an honest
// large image far below the memory limit. Seeds: tools/fuzz.sh runs make_seeds.
#include <cstdint>

#include "scene/image_decode.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    vkphong::decode_image_bytes(data, size, uint64_t(1) << 22);
  } catch (const vkphong::Error&) {
  }
  return 0;
}
