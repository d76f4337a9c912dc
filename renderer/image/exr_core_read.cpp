#include "image/exr_core_read.h"

#include <openexr.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include "util/huge_pages.h"
#include "util/parallel.h"

namespace vkphong {
namespace {

// OpenEXRCore prints its errors by default; read_exr reports them itself.
void quiet_exr_errors(exr_const_context_t, exr_result_t, const char*) {}

// The file's context, finished when done with.
struct CoreFile {
  exr_context_t ctx = nullptr;
  ~CoreFile() {
    if (ctx) exr_finish(&ctx);
  }
};

int core_channel_rank(const char* name) {
  static const char* const kFirst[] = {"R", "G", "B", "A"};
  for (int i = 0; i < 4; ++i)
    if (std::strcmp(name, kFirst[i]) == 0) return i;
  return 4;
}

// The layout read_exr_float_scanlines handles, or false.
bool plain_float_scanlines(exr_const_context_t ctx, Image& image) {
  int parts = 0;
  exr_storage_t storage;
  exr_attr_box2i_t data, display;
  const exr_attr_chlist_t* list = nullptr;
  if (exr_get_count(ctx, &parts) || parts != 1 || exr_get_storage(ctx, 0, &storage) ||
      storage != EXR_STORAGE_SCANLINE || exr_get_data_window(ctx, 0, &data) ||
      exr_get_display_window(ctx, 0, &display) || std::memcmp(&data, &display, sizeof data) != 0 ||
      exr_get_channels(ctx, 0, &list) || !list || list->num_channels <= 0)
    return false;
  const int64_t w = int64_t{data.max.x} - data.min.x + 1, h = int64_t{data.max.y} - data.min.y + 1;
  if (w <= 0 || h <= 0 || uint64_t(w) * uint64_t(h) * uint64_t(list->num_channels) > (uint64_t{1} << 32)) return false;
  for (int c = 0; c < list->num_channels; ++c) {
    const exr_attr_chlist_entry_t& e = list->entries[c];
    if (e.pixel_type != EXR_PIXEL_FLOAT || e.x_sampling != 1 || e.y_sampling != 1) return false;
    image.channels.emplace_back(e.name.str, size_t(e.name.length));
  }
  std::stable_sort(image.channels.begin(), image.channels.end(), [](const std::string& a, const std::string& b) {
    const int ra = core_channel_rank(a.c_str()), rb = core_channel_rank(b.c_str());
    return ra != rb ? ra < rb : a < b;
  });
  image.width = int(w);
  image.height = int(h);
  return true;
}

// Decodes chunks (taken from `next`) into `image` until none is left; false on any error.
bool decode_chunks(exr_const_context_t ctx, Image& image, int first_y, int chunk_count, int rows_per_chunk,
                   std::atomic<int>& next) {
  exr_decode_pipeline_t decoder = EXR_DECODE_PIPELINE_INITIALIZER;
  bool started = false, ok = true;
  const size_t nc = image.channels.size(), line = size_t(image.width) * nc;
  for (int i = next++; ok && i < chunk_count; i = next++) {
    exr_chunk_info_t chunk;
    ok = exr_read_scanline_chunk_info(ctx, 0, first_y + i * rows_per_chunk, &chunk) == EXR_ERR_SUCCESS &&
         (started ? exr_decoding_update(ctx, 0, &chunk, &decoder) : exr_decoding_initialize(ctx, 0, &chunk, &decoder)) ==
             EXR_ERR_SUCCESS;
    started = started || ok;
    for (int c = 0; ok && c < decoder.channel_count; ++c) {
      exr_coding_channel_info_t& ch = decoder.channels[c];
      const auto at = std::find(image.channels.begin(), image.channels.end(), ch.channel_name);
      float* row = image.pixels.data() + size_t(chunk.start_y - first_y) * line + size_t(at - image.channels.begin());
      ch.decode_to_ptr = reinterpret_cast<uint8_t*>(row);
      ch.user_pixel_stride = int32_t(nc * sizeof(float));
      ch.user_line_stride = int32_t(line * sizeof(float));
      ch.user_bytes_per_element = sizeof(float);
      ch.user_data_type = EXR_PIXEL_FLOAT;
    }
    ok = ok && exr_decoding_choose_default_routines(ctx, 0, &decoder) == EXR_ERR_SUCCESS &&
         exr_decoding_run(ctx, 0, &decoder) == EXR_ERR_SUCCESS;
  }
  if (started) exr_decoding_destroy(ctx, &decoder);
  return ok;
}

}  // namespace

std::optional<Image> read_exr_float_scanlines(const std::string& path) {
  CoreFile file;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = quiet_exr_errors;
  Image image;
  int32_t rows_per_chunk = 0, chunk_count = 0;
  exr_attr_box2i_t data;
  if (exr_start_read(&file.ctx, path.c_str(), &init) != EXR_ERR_SUCCESS || !plain_float_scanlines(file.ctx, image) ||
      exr_get_scanlines_per_chunk(file.ctx, 0, &rows_per_chunk) || rows_per_chunk <= 0 ||
      exr_get_chunk_count(file.ctx, 0, &chunk_count) || exr_get_data_window(file.ctx, 0, &data))
    return std::nullopt;
  if (int64_t{chunk_count} * rows_per_chunk < image.height) return std::nullopt;
  const size_t samples = size_t(image.width) * size_t(image.height) * image.channels.size();
  reserve_huge_pages(image.pixels, samples);
  image.pixels.assign(samples, 0.0f);
  // A worker per core, each with its own decoder, taking chunks in turn.
  std::atomic<int> next{0};
  std::atomic<bool> ok{true};
  const size_t workers = std::max(1u, std::thread::hardware_concurrency());
  const auto errors = parallel_for(workers, [&](size_t) {
    if (!decode_chunks(file.ctx, image, data.min.y, chunk_count, rows_per_chunk, next)) ok = false;
  });
  for (const auto& e : errors)
    if (e) return std::nullopt;
  if (!ok) return std::nullopt;
  return image;
}

}  // namespace vkphong
