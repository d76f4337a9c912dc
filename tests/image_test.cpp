// Tests of renderer/image: EXR round trips, half clamping, refusal of
// non-finite data, atomic replacement, row order, and the PNG preview.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "image/atomic_file.h"
#include "image/exr.h"
#include "image/exr_core_read.h"
#include "image/png.h"
#include "image/tonemap.h"
#include "util/error.h"

#define STB_IMAGE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace vkphong {
namespace {

// A fresh directory per test, removed afterwards, so "no file was left"
// can be checked by listing it.
class ImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "vkphong_image_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << std::strerror(errno);
    dir_ = pattern;
  }
  void TearDown() override {
    for (const std::string& name : list()) std::remove((dir_ + "/" + name).c_str());
    rmdir(dir_.c_str());
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  // Written with the raw API: display window 4x3, a G channel whose data
  // window is only (1,1)-(2,1), holding 5 and 6.
  static void write_data_window_exr(const std::string& file) {
    Imf::Header header(Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(3, 2)),
                       Imath::Box2i(Imath::V2i(1, 1), Imath::V2i(2, 1)));
    header.channels().insert("G", Imf::Channel(Imf::FLOAT));
    float values[2] = {5.0f, 6.0f};
    Imf::OutputFile out(file.c_str(), header);
    Imf::FrameBuffer frame;
    frame.insert("G", Imf::Slice::Make(Imf::FLOAT, values, header.dataWindow(), sizeof(float), 0));
    out.setFrameBuffer(frame);
    out.writePixels(1);
  }
  std::vector<std::string> list() const {
    std::vector<std::string> names;
    if (DIR* d = opendir(dir_.c_str())) {
      while (dirent* e = readdir(d))
        if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0)
          names.push_back(e->d_name);
      closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string dir_;
};

Image make_image(int w, int h, std::vector<std::string> channels) {
  Image image;
  image.width = w;
  image.height = h;
  image.channels = std::move(channels);
  image.pixels.assign(static_cast<size_t>(w) * h * image.channels.size(), 0.0f);
  return image;
}

float& sample(Image& image, int x, int y, int c) {
  return image.pixels[(static_cast<size_t>(y) * image.width + x) * image.channels.size() + c];
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void spit(const std::string& path, const std::string& contents) {
  std::ofstream(path, std::ios::binary) << contents;
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

ErrorKind kind_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no vkphong::Error thrown";
  return ErrorKind::Usage;
}

TEST_F(ImageTest, FloatRoundTripIsBitExactWithAttributes) {
  const std::vector<std::string> names = {"R", "G", "B", "A", "normal.X", "normal.Y", "depth"};
  Image image = make_image(5, 3, names);
  const float specials[] = {0.0f, -0.0f, 1e-40f /* denormal */, -3.25f, 1e30f, 0.1f, 65504.5f};
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = specials[i % 7] + static_cast<float>(i) * 0.013f * (i % 7 == 2 ? 0 : 1);
  ExrWriteOptions options;
  options.attributes = {{"vkphong:shading", "phong"}, {"vkphong:scene", "a b/c \"d\""}};
  const ExrWriteReport report = write_exr(path("f.exr"), image, options);
  EXPECT_EQ(report.clamped_to_half_max, 0u);
  EXPECT_EQ(report.non_finite, 0u);

  const Image back = read_exr(path("f.exr"));
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  const std::vector<std::string> order = {"R", "G", "B", "A", "depth", "normal.X", "normal.Y"};
  EXPECT_EQ(back.channels, order);
  for (size_t c = 0; c < names.size(); ++c) {
    const int bc = back.channel_index(names[c]);
    ASSERT_GE(bc, 0) << names[c];
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x)
        EXPECT_EQ(bits(back.at(x, y, bc)), bits(image.at(x, y, static_cast<int>(c))))
            << names[c] << " " << x << "," << y;
  }
  const auto attrs = read_exr_string_attributes(path("f.exr"));
  EXPECT_EQ(attrs.at("vkphong:shading"), "phong");
  EXPECT_EQ(attrs.at("vkphong:scene"), "a b/c \"d\"");

  Imf::InputFile file(path("f.exr").c_str());
  EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
  EXPECT_EQ(file.header().pixelAspectRatio(), 1.0f);
  EXPECT_EQ(file.header().displayWindow(), Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(4, 2)));
  EXPECT_EQ(file.header().channels().findChannel("R")->type, Imf::FLOAT);
  EXPECT_EQ(list(), std::vector<std::string>{"f.exr"});
}

// A render's layout (one part, float scanlines, data window = display
// window) is decoded by OpenEXRCore (image/exr_core_read.h), block by block
// on every core: several ZIP blocks of 16 rows (the last one short), extra
// channels, read_exr's channel order, every bit. Half channels and a data
// window inside the display window are left to the C++ path (nullopt).
TEST_F(ImageTest, RenderLayoutIsDecodedByOpenExrCoreBitExact) {
  const std::vector<std::string> names = {"A", "B", "G", "R", "depth"};
  Image image = make_image(37, 70, names);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::sin(float(i) * 0.37f) * float(i % 97);
  write_exr(path("r.exr"), image, {});
  const std::optional<Image> fast = read_exr_float_scanlines(path("r.exr"));
  ASSERT_TRUE(fast.has_value());
  ASSERT_EQ(fast->width, 37);
  ASSERT_EQ(fast->height, 70);
  EXPECT_EQ(fast->channels, (std::vector<std::string>{"R", "G", "B", "A", "depth"}));
  for (size_t c = 0; c < names.size(); ++c)
    for (int y = 0; y < 70; ++y)
      for (int x = 0; x < 37; ++x)
        ASSERT_EQ(bits(fast->at(x, y, fast->channel_index(names[c]))), bits(image.at(x, y, int(c))))
            << names[c] << " " << x << "," << y;
  ExrWriteOptions half;
  half.half = true;
  write_exr(path("h.exr"), image, half);
  EXPECT_FALSE(read_exr_float_scanlines(path("h.exr")).has_value());
  write_data_window_exr(path("dw.exr"));
  EXPECT_FALSE(read_exr_float_scanlines(path("dw.exr")).has_value());
  EXPECT_FALSE(read_exr_float_scanlines(path("missing.exr")).has_value());
}

TEST_F(ImageTest, HalfRoundTripWithinPrecisionAndClampCount) {
  Image image = make_image(4, 4, {"Y"});
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = (i % 2 ? -1.0f : 1.0f) * std::pow(1.7f, static_cast<float>(i) - 8.0f);
  // Three beyond the half range, one just at it (not counted).
  image.pixels[3] = 1e6f;
  image.pixels[5] = -1e6f;
  image.pixels[7] = 70000.0f;
  image.pixels[9] = 65504.0f;
  ExrWriteOptions options;
  options.half = true;
  const ExrWriteReport report = write_exr(path("h.exr"), image, options);
  EXPECT_EQ(report.clamped_to_half_max, 3u);

  const Image back = read_exr(path("h.exr"));
  ASSERT_EQ(back.channels, std::vector<std::string>{"Y"});
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  EXPECT_EQ(back.pixels[3], 65504.0f);
  EXPECT_EQ(back.pixels[5], -65504.0f);
  EXPECT_EQ(back.pixels[7], 65504.0f);
  EXPECT_EQ(back.pixels[9], 65504.0f);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    if (i == 3 || i == 5 || i == 7) continue;
    const float v = image.pixels[i];
    EXPECT_NEAR(back.pixels[i], v, std::fabs(v) * std::ldexp(1.0f, -11)) << i;
  }
  Imf::InputFile file(path("h.exr").c_str());
  EXPECT_EQ(file.header().channels().findChannel("Y")->type, Imf::HALF);
}

TEST_F(ImageTest, NonFiniteInputThrowsAndLeavesNoFile) {
  for (bool half : {false, true}) {
    for (float bad : {NAN, INFINITY, -INFINITY}) {
      Image image = make_image(2, 2, {"R", "G", "B"});
      image.pixels[4] = bad;
      image.pixels[7] = bad;
      ExrWriteOptions options;
      options.half = half;
      try {
        write_exr(path("nan.exr"), image, options);
        ADD_FAILURE() << "no throw";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_NE(std::string(e.what()).find("2 non-finite"), std::string::npos) << e.what();
      }
      EXPECT_TRUE(list().empty());
    }
  }
  Image image = make_image(1, 1, {"R", "G", "B"});
  image.pixels[1] = NAN;
  EXPECT_EQ(kind_of([&] { write_png_preview(path("nan.png"), image, 0.0, ToneCurve::Clamp); }), ErrorKind::Input);
  EXPECT_TRUE(list().empty());
}

TEST_F(ImageTest, UnwritablePathThrowsIoErrorAndLeavesNothing) {
  const Image image = make_image(1, 1, {"R", "G", "B"});
  // A regular file as the "directory": fails even for root.
  spit(path("plain"), "x");
  const std::string targets[] = {path("plain") + "/out.exr", path("missing") + "/out.exr"};
  for (const std::string& target : targets) {
    try {
      write_exr(target, image, {});
      ADD_FAILURE() << "no throw for " << target;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Io);
      EXPECT_EQ(std::string(e.what()).rfind("cannot write " + target + ": ", 0), 0u) << e.what();
    }
    EXPECT_EQ(kind_of([&] { write_png_preview(target + ".png", image, 0.0, ToneCurve::Clamp); }), ErrorKind::Io);
  }
  EXPECT_EQ(list(), std::vector<std::string>{"plain"});

  // A read-only directory; root ignores the permission bits, so skip then.
  if (geteuid() != 0) {
    const std::string ro = path("ro");
    ASSERT_EQ(mkdir(ro.c_str(), 0555), 0);
    EXPECT_EQ(kind_of([&] { write_exr(ro + "/out.exr", image, {}); }), ErrorKind::Io);
    DIR* d = opendir(ro.c_str());
    int entries = 0;
    while (dirent* e = readdir(d)) entries += e->d_name[0] != '.' || std::strlen(e->d_name) > 2;
    closedir(d);
    EXPECT_EQ(entries, 0);
    rmdir(ro.c_str());
  }
}

std::vector<unsigned char> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

TEST_F(ImageTest, OutputSetCommitsAllOrNothing) {
  const std::string a = path("a.txt"), b = path("b.txt");
  spit(a, "old a");
  {
    OutputSet set;
    set.add(a, "-o");
    set.add(b, "--png");
    set.stage(a, bytes_of("new a"));
    // The temporary lives beside its file, hidden, named after it.
    const std::string temp = ".a.txt.tmp." + std::to_string(getpid()) + ".0";
    EXPECT_EQ(list(), (std::vector<std::string>{temp, "a.txt"}));
    // Not committed (b's encoder failed, say): the old file stays, nothing is left.
  }
  EXPECT_EQ(slurp(a), "old a");
  EXPECT_EQ(list(), std::vector<std::string>{"a.txt"});

  OutputSet set;
  set.add(a, "-o");
  set.add(b, "--png");
  set.stage(a, bytes_of("new a"));
  set.stage(b, bytes_of("new b"));
  EXPECT_EQ(slurp(a), "old a");  // nothing replaced before commit
  set.commit();
  EXPECT_EQ(slurp(a), "new a");
  EXPECT_EQ(slurp(b), "new b");
  EXPECT_EQ(list(), (std::vector<std::string>{"a.txt", "b.txt"}));

  // Replacing an existing EXR with a failed write keeps the old image.
  Image image = make_image(1, 1, {"R", "G", "B"});
  write_exr(path("a.exr"), image, {});
  const std::string before = slurp(path("a.exr"));
  image.pixels[0] = NAN;
  EXPECT_THROW(write_exr(path("a.exr"), image, {}), Error);
  EXPECT_EQ(slurp(path("a.exr")), before);
}

TEST_F(ImageTest, OutputSetRefusesCollisionsInputsAndEmptyNames) {
  const std::string a = path("a.exr");
  OutputSet set;
  EXPECT_EQ(kind_of([&] { set.add("", "-o"); }), ErrorKind::Usage);
  set.add(a, "-o");
  EXPECT_EQ(kind_of([&] { set.add(a, "--png"); }), ErrorKind::Usage);
  EXPECT_EQ(kind_of([&] { set.add(dir_ + "/./a.exr", "--png"); }), ErrorKind::Usage);  // same resolved path
  // Two names of one existing file (a hard link) are one output.
  spit(path("x"), "x");
  ASSERT_EQ(link(path("x").c_str(), path("y").c_str()), 0);
  OutputSet links;
  links.add(path("x"), "--json");
  try {
    links.add(path("y"), "--csv");
    ADD_FAILURE() << "a hard link was not seen as the same file";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find("the same file as --json"), std::string::npos) << e.what();
  }
  // An input, by identity (through a symlink) and by name.
  ASSERT_EQ(symlink("x", path("to-x").c_str()), 0);
  InputSet inputs;
  inputs.add(path("x"));
  OutputSet over_input;
  over_input.add(path("to-x"), "-o");
  EXPECT_EQ(kind_of([&] { over_input.refuse_inputs(inputs); }), ErrorKind::Usage);
  EXPECT_EQ(slurp(path("x")), "x");
}

TEST_F(ImageTest, SymlinkIsWrittenThroughAndKept) {
  spit(path("target.exr"), "old");
  ASSERT_EQ(chmod(path("target.exr").c_str(), 0640), 0);
  ASSERT_EQ(symlink("target.exr", path("link.exr").c_str()), 0);
  write_bytes_atomically(path("link.exr"), bytes_of("new"));
  struct stat st {};
  ASSERT_EQ(lstat(path("link.exr").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link was replaced by a file";
  EXPECT_EQ(slurp(path("target.exr")), "new");
  ASSERT_EQ(stat(path("target.exr").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u) << "the replaced file's mode is kept";
  // A symlink to nothing is refused, not written through, and stays.
  ASSERT_EQ(symlink("missing.exr", path("dangling.exr").c_str()), 0);
  EXPECT_EQ(kind_of([&] { write_bytes_atomically(path("dangling.exr"), bytes_of("x")); }), ErrorKind::Io);
  ASSERT_EQ(lstat(path("dangling.exr").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(list(), (std::vector<std::string>{"dangling.exr", "link.exr", "target.exr"}));
}

TEST_F(ImageTest, DevicesAndFifosAreWrittenToNeverReplaced) {
  // A FIFO without a reader: refused at commit, still a FIFO.
  ASSERT_EQ(mkfifo(path("fifo").c_str(), 0600), 0);
  EXPECT_EQ(kind_of([&] { write_bytes_atomically(path("fifo"), bytes_of("x")); }), ErrorKind::Io);
  struct stat st {};
  ASSERT_EQ(lstat(path("fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  // Device nodes of our own (as /dev/null and /dev/full), never the system's.
  if (mknod(path("null").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 ||
      mknod(path("full").c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) {
    GTEST_SKIP() << "mknod not permitted here: " << std::strerror(errno);
  }
  write_bytes_atomically(path("null"), bytes_of("streamed"));
  try {
    write_bytes_atomically(path("full"), bytes_of("streamed"));
    ADD_FAILURE() << "writing to a full device succeeded";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOSPC)), std::string::npos) << e.what();
  }
  for (const char* name : {"null", "full"}) {
    ASSERT_EQ(lstat(path(name).c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << name << " was replaced";
  }
  // A block device is refused outright.
  if (mknod(path("block").c_str(), S_IFBLK | 0600, makedev(7, 0)) == 0) {
    EXPECT_EQ(kind_of([&] { write_bytes_atomically(path("block"), bytes_of("x")); }), ErrorKind::Io);
    ASSERT_EQ(lstat(path("block").c_str(), &st), 0);
    EXPECT_TRUE(S_ISBLK(st.st_mode));
  }
  EXPECT_EQ(list(), (std::vector<std::string>{"block", "fifo", "full", "null"}));
}

TEST_F(ImageTest, RowZeroIsTheTop) {
  Image image = make_image(3, 4, {"R", "G", "B"});
  for (int x = 0; x < 3; ++x)
    for (int c = 0; c < 3; ++c) sample(image, x, 0, c) = 1.0f;
  write_exr(path("top.exr"), image, {});

  const Image back = read_exr(path("top.exr"));
  for (int x = 0; x < 3; ++x) {
    EXPECT_EQ(back.at(x, 0, 0), 1.0f);
    EXPECT_EQ(back.at(x, 3, 0), 0.0f);
  }

  // Independently of read_exr: the file's first scanline (data window min y,
  // which OpenEXR defines as the top) holds the 1s.
  Imf::InputFile file(path("top.exr").c_str());
  const Imath::Box2i dw = file.header().dataWindow();
  EXPECT_EQ(file.header().lineOrder(), Imf::INCREASING_Y);
  const size_t w = static_cast<size_t>(dw.max.x - dw.min.x + 1);
  const size_t h = static_cast<size_t>(dw.max.y - dw.min.y + 1);
  std::vector<float> red(w * h, -1.0f);
  Imf::FrameBuffer frame;
  frame.insert("R", Imf::Slice::Make(Imf::FLOAT, red.data(), dw, sizeof(float), w * sizeof(float)));
  file.setFrameBuffer(frame);
  file.readPixels(dw.min.y, dw.max.y);
  for (size_t x = 0; x < w; ++x) {
    EXPECT_EQ(red[x], 1.0f);                // scanline dw.min.y
    EXPECT_EQ(red[(h - 1) * w + x], 0.0f);  // scanline dw.max.y
  }
}

TEST_F(ImageTest, DataWindowInsideDisplayWindowIsPlacedAndPadded) {
  write_data_window_exr(path("dw.exr"));
  const Image image = read_exr(path("dw.exr"));
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      const float expected = y == 1 && x == 1 ? 5.0f : y == 1 && x == 2 ? 6.0f : 0.0f;
      EXPECT_EQ(image.at(x, y, 0), expected) << x << "," << y;
    }
}

TEST_F(ImageTest, ReadErrorsNameThePath) {
  try {
    read_exr(path("missing.exr"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find(path("missing.exr")), std::string::npos);
  }
  spit(path("junk.exr"), "\x76\x2f\x31\x01 truncated: magic number, then junk");
  try {
    read_exr(path("junk.exr"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find(path("junk.exr")), std::string::npos);
  }
  EXPECT_EQ(kind_of([&] { read_exr_string_attributes(path("junk.exr")); }), ErrorKind::Input);
}

TEST_F(ImageTest, MalformedImagesAndReservedAttributesAreRejected) {
  Image image = make_image(2, 2, {"R", "G", "B"});
  image.pixels.pop_back();
  EXPECT_EQ(kind_of([&] { write_exr(path("x.exr"), image, {}); }), ErrorKind::Input);
  image = make_image(2, 2, {"R", "R"});
  EXPECT_EQ(kind_of([&] { write_exr(path("x.exr"), image, {}); }), ErrorKind::Input);
  image = make_image(2, 2, {"R", "G", "B"});
  ExrWriteOptions options;
  options.attributes = {{"compression", "none"}};
  EXPECT_EQ(kind_of([&] { write_exr(path("x.exr"), image, options); }), ErrorKind::Input);
  EXPECT_TRUE(list().empty());
}

struct Decoded {
  int w = 0, h = 0, comp = 0;
  std::vector<unsigned char> data;
};

Decoded decode_png(const std::string& file) {
  Decoded d;
  unsigned char* p = stbi_load(file.c_str(), &d.w, &d.h, &d.comp, 0);
  if (!p) throw std::runtime_error("stbi_load failed: " + file);
  d.data.assign(p, p + static_cast<size_t>(d.w) * d.h * d.comp);
  stbi_image_free(p);
  return d;
}

TEST_F(ImageTest, PngPreviewIsSrgbWithExposure) {
  Image image = make_image(4, 2, {"R", "G", "B"});
  // Top row: 0.5 grey, 0, 1, 2. Bottom row: tiny (linear segment), negative, 0.25 in G only.
  const float top[4] = {0.5f, 0.0f, 1.0f, 2.0f};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 3; ++c) sample(image, x, 0, c) = top[x];
  for (int c = 0; c < 3; ++c) sample(image, 0, 1, c) = 0.002f;
  for (int c = 0; c < 3; ++c) sample(image, 1, 1, c) = -1.0f;
  sample(image, 2, 1, 1) = 0.25f;

  write_png_preview(path("ev0.png"), image, 0.0, ToneCurve::Clamp);
  Decoded d = decode_png(path("ev0.png"));
  ASSERT_EQ(d.w, 4);
  ASSERT_EQ(d.h, 2);
  ASSERT_EQ(d.comp, 3);
  auto px = [&](int x, int y, int c) { return static_cast<int>(d.data[(y * d.w + x) * d.comp + c]); };
  EXPECT_EQ(px(0, 0, 0), 188);
  EXPECT_EQ(px(0, 0, 2), 188);
  EXPECT_EQ(px(1, 0, 0), 0);
  EXPECT_EQ(px(2, 0, 1), 255);
  EXPECT_EQ(px(3, 0, 1), 255);
  EXPECT_EQ(px(0, 1, 0), 7);  // 12.92 * 0.002 * 255 = 6.59
  EXPECT_EQ(px(1, 1, 0), 0);
  EXPECT_EQ(px(2, 1, 0), 0);
  EXPECT_EQ(px(2, 1, 1), 137);  // 1.055 * 0.25^(1/2.4) - 0.055 = 0.5371

  write_png_preview(path("ev1.png"), image, 1.0, ToneCurve::Clamp);
  d = decode_png(path("ev1.png"));
  EXPECT_EQ(px(0, 0, 0), 255);
  EXPECT_EQ(px(2, 1, 1), 188);

  write_png_preview(path("evm1.png"), image, -1.0, ToneCurve::Clamp);
  d = decode_png(path("evm1.png"));
  EXPECT_EQ(px(0, 0, 0), 137);
  EXPECT_EQ(px(2, 0, 0), 188);
  EXPECT_EQ(list(), (std::vector<std::string>{"ev0.png", "ev1.png", "evm1.png"}));
}

// Khronos PBR Neutral against values worked out by hand from its published
// specification (tonemap.h): F90 = 0.04, Ks = 0.76, Kd = 0.15.
TEST(ToneCurve, PbrNeutralMatchesThePublishedFormula) {
  auto near = [](const LinearRgb& got, const LinearRgb& want) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-12) << "channel " << c;
  };
  // Grey 0.5: x > 2 F90, so f = F90 = 0.04; p = 0.46 <= Ks: out = 0.46.
  near(pbr_neutral({0.5, 0.5, 0.5}), {0.46, 0.46, 0.46});
  // Grey 0.05: f = 0.05 - 0.05^2 / 0.16 = 0.034375; out = 0.015625.
  near(pbr_neutral({0.05, 0.05, 0.05}), {0.015625, 0.015625, 0.015625});
  // Black stays black (f = 0).
  near(pbr_neutral({0.0, 0.0, 0.0}), {0.0, 0.0, 0.0});
  // White 1: f = 0.04, p = 0.96 > Ks: pn = 1 - 0.24^2 / (0.96 + 1 - 1.52) = 1 - 0.0576 / 0.44
  // = 239/275; a grey stays grey: out = pn (c - f) / p g + pn (1 - g) = pn.
  near(pbr_neutral({1.0, 1.0, 1.0}), {239.0 / 275.0, 239.0 / 275.0, 239.0 / 275.0});
  // Pure red 2: f = 0, p = 2, pn = 1 - 0.0576 / 1.48 = 0.9610810810810811,
  // g = 1 / (0.15 (2 - pn) + 1) = 0.8651732684843100: R = pn, G = B = pn (1 - g) = 0.1295794208837280.
  near(pbr_neutral({2.0, 0.0, 0.0}), {0.9610810810810811, 0.1295794208837280, 0.1295794208837280});
  // Compressed, never above 1, monotonic in the peak.
  double last = 0.0;
  for (double v = 0.0; v < 1e4; v = v * 1.5 + 0.01) {
    const double out = pbr_neutral({v, v, v})[0];
    EXPECT_LE(out, 1.0);
    EXPECT_GE(out, last);
    last = out;
  }
  // Negative channels count as 0; clamp clamps each channel.
  near(pbr_neutral({-1.0, 0.5, 0.5}), pbr_neutral({0.0, 0.5, 0.5}));
  near(apply_tone_curve(ToneCurve::Clamp, {-1.0, 0.5, 3.0}), {0.0, 0.5, 1.0});
  EXPECT_EQ(parse_tone_curve("neutral"), ToneCurve::Neutral);
  EXPECT_EQ(parse_tone_curve("clamp"), ToneCurve::Clamp);
  EXPECT_FALSE(parse_tone_curve("aces").has_value());
}

// The preview with the neutral curve: exposure first, then the curve, then sRGB.
TEST_F(ImageTest, PngPreviewNeutralAfterExposure) {
  Image image = make_image(3, 1, {"R", "G", "B"});
  for (int c = 0; c < 3; ++c) sample(image, 0, 0, c) = 0.5f;   // -> 0.46 -> sRGB 181
  for (int c = 0; c < 3; ++c) sample(image, 1, 0, c) = 0.25f;  // x 2 (EV 1) = 0.5 -> 181 too
  for (int c = 0; c < 3; ++c) sample(image, 2, 0, c) = 0.5f;   // x 2 = 1 -> 239/275 -> sRGB 240, not 255
  write_png_preview(path("n0.png"), image, 0.0, ToneCurve::Neutral);
  Decoded d = decode_png(path("n0.png"));
  EXPECT_EQ(d.data[0], 181);  // 1.055 * 0.46^(1/2.4) - 0.055 = 0.70837 -> x 255 = 180.6
  write_png_preview(path("n1.png"), image, 1.0, ToneCurve::Neutral);
  d = decode_png(path("n1.png"));
  EXPECT_EQ(d.data[3], 181);
  EXPECT_EQ(d.data[6], 240);  // 1.055 * (239/275)^(1/2.4) - 0.055 = 0.9398 -> 239.7
}

TEST_F(ImageTest, PngPreviewAlphaAndGrey) {
  Image rgba = make_image(2, 1, {"R", "G", "B", "A"});
  sample(rgba, 0, 0, 0) = 0.5f;
  sample(rgba, 0, 0, 3) = 0.5f;  // alpha is linear and ignores the exposure
  sample(rgba, 1, 0, 3) = 3.0f;
  write_png_preview(path("a.png"), rgba, 1.0, ToneCurve::Clamp);
  Decoded d = decode_png(path("a.png"));
  ASSERT_EQ(d.comp, 4);
  EXPECT_EQ(d.data[0], 255);
  EXPECT_EQ(d.data[3], 128);
  EXPECT_EQ(d.data[7], 255);

  Image grey = make_image(1, 1, {"Y"});
  grey.pixels[0] = 0.5f;
  write_png_preview(path("y.png"), grey, 0.0, ToneCurve::Clamp);
  d = decode_png(path("y.png"));
  ASSERT_EQ(d.comp, 3);
  EXPECT_EQ(d.data, (std::vector<unsigned char>{188, 188, 188}));

  Image none = make_image(1, 1, {"Z"});
  EXPECT_EQ(kind_of([&] { write_png_preview(path("z.png"), none, 0.0, ToneCurve::Clamp); }), ErrorKind::Input);
}

}  // namespace
}  // namespace vkphong
