#include "image/exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>
#include <Imath/half.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "image/atomic_file.h"
#include "image/exr_core_read.h"
#include "util/error.h"
#include "util/input_file.h"
#include "util/huge_pages.h"

namespace vkphong {
namespace {

constexpr float kHalfMax = 65504.0f;

// OpenEXR writes the scanline offset table in ~OutputFile and swallows any
// error there, so writing straight to the file could leave a broken image
// without an exception. Encoding into memory and writing the bytes ourselves
// makes every I/O error visible.
class MemoryOStream : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const size_t end = pos_ + static_cast<size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + pos_, c, static_cast<size_t>(n));
    pos_ = end;
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = static_cast<size_t>(pos); }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
  size_t pos_ = 0;
};

void validate(const Image& image) {
  if (image.width <= 0 || image.height <= 0)
    fail(ErrorKind::Input, "image has no pixels (" + std::to_string(image.width) + "x" +
                               std::to_string(image.height) + ")");
  if (image.channels.empty()) fail(ErrorKind::Input, "image has no channels");
  std::set<std::string> seen;
  for (const std::string& name : image.channels) {
    if (name.empty()) fail(ErrorKind::Input, "image has a channel without a name");
    if (!seen.insert(name).second) fail(ErrorKind::Input, "image has channel " + name + " twice");
  }
  const size_t expected =
      static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * image.channels.size();
  if (image.pixels.size() != expected)
    fail(ErrorKind::Input, "image holds " + std::to_string(image.pixels.size()) +
                               " samples, expected " + std::to_string(expected));
}

std::string describe(const std::exception& e) { return e.what(); }

// ZIP (de)compresses independent 16-row blocks: let OpenEXR spread them over
// the cores (measured: writing 56 -> 33 ms for a 1024x768 RGBA float image on
// 2 cores; reading is most of `diff --metric flip`'s time after FLIP itself).
void spread_exr_blocks_over_cores() {
  if (Imf::globalThreadCount() == 0) Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency())));
}

}  // namespace

std::vector<unsigned char> encode_exr(const std::string& path, const Image& image, const ExrWriteOptions& options,
                                      ExrWriteReport& report) {
  validate(image);

  report = {};
  for (float v : image.pixels)
    if (!std::isfinite(v)) ++report.non_finite;
  if (report.non_finite > 0)
    fail(ErrorKind::Input, "image holds " + std::to_string(report.non_finite) +
                               " non-finite values, not writing " + path);

  spread_exr_blocks_over_cores();
  Imf::Header header(image.width, image.height, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y,
                     Imf::ZIP_COMPRESSION);
  for (const auto& [name, value] : options.attributes) {
    if (name.empty()) fail(ErrorKind::Input, "EXR attribute without a name");
    // Overwriting "compression" or "channels" with a string would corrupt the
    // header (OpenEXR throws a type mismatch at best).
    if (header.find(name) != header.end())
      fail(ErrorKind::Input, "EXR attribute " + name + " is reserved");
    header.insert(name, Imf::StringAttribute(value));
  }

  const size_t nc = image.channels.size();
  const Imf::PixelType type = options.half ? Imf::HALF : Imf::FLOAT;
  std::vector<Imath::half> halves;
  const char* base = reinterpret_cast<const char*>(image.pixels.data());
  size_t sample_size = sizeof(float);
  if (options.half) {
    halves.resize(image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      float v = image.pixels[i];
      if (v > kHalfMax || v < -kHalfMax) {
        v = std::copysign(kHalfMax, v);
        ++report.clamped_to_half_max;
      }
      halves[i] = Imath::half(v);
    }
    base = reinterpret_cast<const char*>(halves.data());
    sample_size = sizeof(Imath::half);
  }

  Imf::FrameBuffer frame;
  const size_t x_stride = nc * sample_size;
  const size_t y_stride = x_stride * static_cast<size_t>(image.width);
  for (size_t c = 0; c < nc; ++c) {
    header.channels().insert(image.channels[c], Imf::Channel(type));
    // Imf::Slice takes a non-const pointer even for writing.
    frame.insert(image.channels[c],
                 Imf::Slice(type, const_cast<char*>(base + c * sample_size), x_stride, y_stride));
  }

  MemoryOStream stream;
  try {
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    fail(ErrorKind::Io, "cannot write " + path + ": " + describe(e));
  }
  return stream.bytes();
}

ExrWriteReport write_exr(const std::string& path, const Image& image, const ExrWriteOptions& options) {
  ExrWriteReport report;
  write_bytes_atomically(path, encode_exr(path, image, options, report));
  return report;
}

namespace {

// Imf::InputFile cannot be moved, hence the unique_ptr.
std::unique_ptr<Imf::InputFile> open_input(const std::string& path) {
  // Probe with open() first so a missing or unreadable file is reported as
  // an I/O problem and everything OpenEXR rejects afterwards as bad input.
  // Opened without blocking and judged by fstat: a FIFO is refused, not waited on.
  close(open_regular_file(path, path));
  spread_exr_blocks_over_cores();  // before the file: InputFile takes its thread count when made
  try {
    return std::make_unique<Imf::InputFile>(path.c_str());
  } catch (const std::exception& e) {
    fail(ErrorKind::Input, "cannot read " + path + ": " + describe(e));
  }
}

int channel_rank(const std::string& name) {
  static const char* const kFirst[] = {"R", "G", "B", "A"};
  for (int i = 0; i < 4; ++i)
    if (name == kFirst[i]) return i;
  return 4;
}

}  // namespace

Image read_exr(const std::string& path) {
  // A render's layout decoded with OpenEXRCore (exr_core_read.h); anything
  // else, or anything wrong, the C++ way below, which says what is wrong.
  close(open_regular_file(path, path));  // as open_input: a FIFO is refused, not waited on
  if (std::optional<Image> plain = read_exr_float_scanlines(path)) return std::move(*plain);
  const std::unique_ptr<Imf::InputFile> file = open_input(path);
  try {
    const Imf::Header& header = file->header();
    const Imath::Box2i display = header.displayWindow();
    const Imath::Box2i data = header.dataWindow();
    const int64_t width = int64_t{display.max.x} - display.min.x + 1;
    const int64_t height = int64_t{display.max.y} - display.min.y + 1;
    const bool data_empty = data.max.x < data.min.x || data.max.y < data.min.y;
    if (!data_empty && (data.min.x < display.min.x || data.min.y < display.min.y ||
                        data.max.x > display.max.x || data.max.y > display.max.y))
      fail(ErrorKind::Input, "cannot read " + path + ": data window extends beyond the display window");

    Image image;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
      if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
        fail(ErrorKind::Input, "cannot read " + path + ": channel " + it.name() + " is subsampled");
      image.channels.push_back(it.name());
    }
    std::stable_sort(image.channels.begin(), image.channels.end(),
                     [](const std::string& a, const std::string& b) {
                       const int ra = channel_rank(a), rb = channel_rank(b);
                       return ra != rb ? ra < rb : a < b;
                     });
    const size_t nc = image.channels.size();
    // A corrupt header can claim any size; refuse rather than try to
    // allocate terabytes (2^32 samples is 16 GiB of floats).
    if (width <= 0 || height <= 0 || nc == 0 ||
        static_cast<uint64_t>(width) * static_cast<uint64_t>(height) * nc > (uint64_t{1} << 32))
      fail(ErrorKind::Input, "cannot read " + path + ": unsupported image size or no channels");
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    const size_t samples = static_cast<size_t>(width) * static_cast<size_t>(height) * nc;
    reserve_huge_pages(image.pixels, samples);
    image.pixels.assign(samples, 0.0f);
    if (data_empty) return image;

    const size_t x_stride = nc * sizeof(float);
    const size_t y_stride = x_stride * static_cast<size_t>(width);
    // The sample of the data window's first pixel, in display-window coordinates.
    const size_t origin = (static_cast<size_t>(data.min.y - display.min.y) * width +
                           static_cast<size_t>(data.min.x - display.min.x)) * nc;
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < nc; ++c)
      frame.insert(image.channels[c], Imf::Slice::Make(Imf::FLOAT, &image.pixels[origin + c], data,
                                                       x_stride, y_stride));
    file->setFrameBuffer(frame);
    file->readPixels(data.min.y, data.max.y);
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    fail(ErrorKind::Input, "cannot read " + path + ": " + describe(e));
  }
}

std::map<std::string, std::string> read_exr_string_attributes(const std::string& path) {
  const std::unique_ptr<Imf::InputFile> file = open_input(path);
  std::map<std::string, std::string> result;
  const Imf::Header& header = file->header();
  for (auto it = header.begin(); it != header.end(); ++it)
    if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
      result[it.name()] = s->value();
  return result;
}

}  // namespace vkphong
