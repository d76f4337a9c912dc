// regress/device_goldens and results.json: the device key's spelling, the
// golden lookup's fallback order on a made-up file set, and a results.json
// written and read back keeping what --merge needs (the golden choice, the
// device, FLIP figures and the case's checks) and giving the same reports.
#include "regress/device_goldens.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "regress/html.h"
#include "regress/junit.h"
#include "regress/results_file.h"
#include "util/error.h"

namespace vkphong::regress {
namespace {

TEST(DeviceGoldens, SlugsAndKeys) {
  EXPECT_EQ(device_slug("Mesa 22.3.6 (LLVM 15.0.6)"), "mesa-22.3.6-llvm-15.0.6");
  EXPECT_EQ(device_slug("Intel open-source Mesa driver"), "intel-open-source-mesa-driver");
  EXPECT_EQ(device_slug("  NVIDIA  "), "nvidia");
  EXPECT_EQ(device_slug(std::string(100, 'a')).size(), 64u);
  const DeviceKey k = parse_device_key("radv@mesa-23.1", "X");
  EXPECT_EQ(k.driver, "radv");
  EXPECT_EQ(k.version, "mesa-23.1");
  EXPECT_EQ(k.text(), "radv@mesa-23.1");
  EXPECT_EQ(parse_device_key("radv", "X").text(), "radv");
  for (const char* bad : {"", "Radv", "radv@", "@1", "a b", "radv@1@2"}) EXPECT_THROW(parse_device_key(bad, "X"), Error) << bad;
}

TEST(DeviceGoldens, PathsBesideThePlainGolden) {
  EXPECT_EQ(device_golden_path("g/scenes/x.exr", "radv"), "g/scenes/x@radv.exr");
  EXPECT_EQ(device_golden_path("x.exr", "radv@mesa-23.1"), "x@radv@mesa-23.1.exr");
  EXPECT_EQ(device_golden_path("g/x", "radv"), "g/x@radv");
  EXPECT_TRUE(is_device_golden_of("g/x@radv.exr", "g/x.exr"));
  EXPECT_TRUE(is_device_golden_of("g/./x@radv@1.exr", "g/x.exr"));
  EXPECT_FALSE(is_device_golden_of("g/x.exr", "g/x.exr"));
  EXPECT_FALSE(is_device_golden_of("h/x@radv.exr", "g/x.exr"));
  EXPECT_FALSE(is_device_golden_of("g/xy@radv.exr", "g/x.exr"));
  EXPECT_FALSE(is_device_golden_of("g/x@.exr", "g/x.exr"));
}

std::set<std::string> g_files;
bool in_files(const std::string& p) { return g_files.count(p) > 0; }

TEST(DeviceGoldens, FallbackOrder) {
  DeviceKey radv = parse_device_key("radv@mesa-23.1", "X");
  auto choose = [&](const std::string& golden_device) {
    return choose_golden("d/x.exr", "x.exr", radv, golden_device, &in_files);
  };
  g_files = {"d/x.exr"};
  EXPECT_EQ(choose("radv").choice.level, GoldenLevel::Plain);
  EXPECT_EQ(choose("").choice.level, GoldenLevel::Plain);
  EXPECT_NE(choose("").choice.why.find("declares no golden_device"), std::string::npos);
  const ChosenGolden other = choose("llvmpipe");  // another renderer's plain golden: never compared
  EXPECT_EQ(other.choice.level, GoldenLevel::None);
  EXPECT_EQ(other.path, "d/x@radv.exr");
  EXPECT_EQ(other.as_written, "x@radv.exr");
  EXPECT_NE(other.choice.why.find("llvmpipe's"), std::string::npos);
  g_files.insert("d/x@radv.exr");
  EXPECT_EQ(choose("llvmpipe").choice.level, GoldenLevel::Driver);
  EXPECT_EQ(choose("llvmpipe").path, "d/x@radv.exr");
  g_files.insert("d/x@radv@mesa-23.1.exr");
  EXPECT_EQ(choose("llvmpipe").choice.level, GoldenLevel::Version);
  EXPECT_EQ(choose("llvmpipe").as_written, "x@radv@mesa-23.1.exr");
  EXPECT_EQ(choose("llvmpipe").choice.plain, "d/x.exr");
  radv.version.clear();  // a key without a version never reads a version golden
  EXPECT_EQ(choose("llvmpipe").choice.level, GoldenLevel::Driver);
  const ChosenGolden unknown = choose_golden("d/x.exr", "x.exr", DeviceKey{}, "llvmpipe", &in_files);
  EXPECT_EQ(unknown.choice.level, GoldenLevel::Plain);
  EXPECT_EQ(unknown.path, "d/x.exr");
}

TEST(ResultsFile, ReadBackKeepsWhatTheReportsShow) {
  Case c;
  c.name = "shiny";
  c.scene_as_written = "s.gltf";
  c.size = "16x8";
  c.golden = "d/shiny@radv.exr";
  c.golden_as_written = "shiny@radv.exr";
  c.golden_choice = {GoldenLevel::Driver, "radv@mesa-23.1", "d/shiny.exr", "shiny.exr", "this driver's golden (radv)"};
  c.flip = FlipCheck{};
  c.flip->thresholds.fail = 0.125;
  c.percentile = PercentileCheck{99.5, 0.01, 0.002};
  c.mask.rects = {{1, 2, 3, 4}};
  CaseResult r;
  r.c = &c;
  r.outcome = Outcome::Warn;
  r.message = "WARNING: FLIP mean 0.03 over 0.02";
  r.flip = FlipComparison{};
  r.flip->stats = {0.03, 0.01, 0.5, 0.25};
  r.flip->value = 0.03;
  r.flip->verdict = Verdict::Warn;
  r.flip->exposures = {-2.5f, 1.5f, 4, true};
  RunInfo info;
  info.manifest = "m.json";
  info.manifest_cases = 1;
  info.suite = "vkphong.regress.m";
  info.device = parse_device_key("radv@mesa-23.1", "X");
  info.device.source = "probed";
  info.device.driver_id = 3;
  const std::vector<CaseResult> results = {r};
  const LoadedRun back = read_results(results_document(info, results), "results.json");
  ASSERT_EQ(back.results.size(), 1u);
  const Case& b = back.cases[0];
  EXPECT_EQ(b.golden_choice.level, GoldenLevel::Driver);
  EXPECT_EQ(b.golden_choice.why, c.golden_choice.why);
  EXPECT_EQ(b.golden_choice.plain_as_written, "shiny.exr");
  ASSERT_TRUE(b.flip && b.percentile);
  EXPECT_EQ(b.flip->thresholds.fail, 0.125);
  EXPECT_EQ(b.percentile->p, 99.5);
  EXPECT_EQ(b.percentile->warn, 0.002);
  EXPECT_EQ(b.mask.rects, c.mask.rects);
  const CaseResult& rb = back.results[0];
  ASSERT_TRUE(rb.flip);
  EXPECT_EQ(rb.flip->stats.p99, 0.25);
  EXPECT_EQ(rb.flip->verdict, Verdict::Warn);
  EXPECT_EQ(rb.flip->exposures.count, 4);
  EXPECT_TRUE(rb.flip->exposures.median_of_nonblack);
  EXPECT_EQ(back.info.device.text(), "radv@mesa-23.1");
  EXPECT_EQ(back.info.device.driver_id, 3);
  // The reports of the document read back are the reports of the run.
  EXPECT_EQ(html_report("t", back.results, std::string("n")), html_report("t", results, std::string("n")));
  EXPECT_EQ(junit_xml("s", back.results, 1.0), junit_xml("s", results, 1.0));
}

}  // namespace
}  // namespace vkphong::regress
