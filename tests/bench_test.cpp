// vkphong bench on the device: the JSON's fields, the exact pipeline-statistics
// counts in closed form (as lavapipe reports them), the error against
// the fp64 Phong mesh reference, and Gouraud's error against the exact sphere falling with
// tessellation. No timing assertions: timings are measured, not tested.
#include <cstring>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bench/flops.h"
#include "bench/procedural.h"
#include "bench/report.h"
#include "bench/runner.h"
#include "bench/vertex_order.h"
#include "frame/prepared_frame.h"
#include "device_fixture.h"

namespace vkphong::bench {
namespace {

class BenchTest : public test::DeviceTest {
 protected:
  BenchOptions small(std::vector<std::string> scenes) {
    BenchOptions o;
    o.scenes = std::move(scenes);
    o.width = 64;
    o.height = 48;
    o.frames = 3;
    o.warmup = 1;
    o.progress = false;
    return o;
  }
  const RunResult& find(const BenchReport& r, const std::string& scene, const std::string& shading) {
    for (const auto& run : r.runs)
      if (run.scene == scene && run.shading == shading) return run;
    ADD_FAILURE() << "no run " << scene << " " << shading;
    return r.runs.front();
  }
};

TEST_F(BenchTest, JsonHasEveryDocumentedFieldWithSaneValues) {
  BenchOptions o = small({"sphere:500"});
  BenchReport report = run_bench(*ctx_, o);
  auto j = nlohmann::json::parse(to_json(report));
  for (const char* k : {"device", "driver", "vkphong_version", "runs", "fits"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_FALSE(j["device"].get<std::string>().empty());
  ASSERT_EQ(j["runs"].size(), size_t(kShadingModelCount));  // every model by default
  for (const auto& r : j["runs"]) {
    for (const char* k : {"scene", "shading", "specular", "precision", "width", "height", "vertices", "triangles",
                          "lights", "covered_pixels", "frames", "gpu_ms", "cpu_ms", "vs_invocations",
                          "gs_invocations", "gs_primitives", "fs_invocations", "cs_invocations", "primitives", "render_area",
                          "error"})
      EXPECT_TRUE(r.contains(k)) << k;
    EXPECT_EQ(r["width"], 64);
    EXPECT_EQ(r["height"], 48);
    EXPECT_EQ(r["frames"], 3);
    EXPECT_EQ(r["lights"], 4);
    EXPECT_EQ(r["precision"], "fp32");
    EXPECT_GT(r["covered_pixels"].get<int>(), 64 * 48 / 5);
    EXPECT_LT(r["covered_pixels"].get<int>(), 64 * 48);
    for (const char* t : {"gpu_ms", "cpu_ms"}) {
      EXPECT_GT(r[t]["min"].get<double>(), 0);
      EXPECT_LE(r[t]["min"].get<double>(), r[t]["median"].get<double>());
      EXPECT_LE(r[t]["median"].get<double>(), r[t]["max"].get<double>());
    }
    EXPECT_EQ(r["gpu_ms_frames"].size(), 3u);
    const auto& e = r["error"];
    for (const char* k : {"reference", "rmse", "max_rel", "p99_rel", "flip_mean"}) EXPECT_TRUE(e.contains(k)) << k;
    EXPECT_EQ(e["reference"], "exact-sphere");
    // A faceted or interpolated sphere differs visibly from the exact one, but is far from black against white.
    EXPECT_GT(e["flip_mean"].get<double>(), 0);
    EXPECT_LT(e["flip_mean"].get<double>(), 0.5);
    EXPECT_GE(e["rmse"].get<double>(), 0);
    EXPECT_LE(e["p99_rel"].get<double>(), e["max_rel"].get<double>());
    EXPECT_EQ(r["errors"].size(), 2u);
    EXPECT_EQ(r["errors"][1]["reference"], "phong-fp64-mesh");
  }
  EXPECT_FALSE(to_csv(report).empty());
}

// What lavapipe (Mesa 22.3) reports, checked here so the bench's counts can be read exactly:
// input assembly counts every index (3T) and every triangle (T), clipping sees T, the
// vertex shader runs 3T times for flat (non-indexed) and once per unique vertex for
// indexed draws of small meshes; the fragment count is in units of llvmpipe's 4x4 blocks.
TEST_F(BenchTest, PipelineStatisticsAreExact) {
  BenchOptions o = small({"sphere:200", "torus:200"});
  o.error = false;
  BenchReport report = run_bench(*ctx_, o);
  for (const auto& r : report.runs) {
    SCOPED_TRACE(r.scene + " " + r.shading);
    ASSERT_TRUE(r.has_statistics);
    const uint64_t t = r.triangles;
    EXPECT_EQ(r.input_primitives, t);
    EXPECT_EQ(r.input_vertices, 3 * t);
    // A geometry stage runs once per triangle (hybrid, fast-phong) and what it
    // emits is clipped: fast-phong drops the back faces it need not light.
    const bool geometry = r.shading == "hybrid" || r.shading == "fast-phong";
    EXPECT_EQ(r.gs_invocations, geometry ? t : 0u);
    if (r.shading == "hybrid") {
      EXPECT_EQ(r.gs_primitives, t);
    }
    if (r.shading == "fast-phong") {
      EXPECT_LT(r.gs_primitives, t);      // a closed mesh: about half its triangles face away
      EXPECT_GT(r.gs_primitives, t / 4);
    }
    const uint64_t clipped = geometry ? r.gs_primitives : t;
    EXPECT_EQ(r.clipping_invocations, clipped);
    EXPECT_EQ(r.clipping_primitives, clipped);
    EXPECT_EQ(r.cs_invocations > 0, r.shading == "reduced-normals");
    // Every model shares the indexed vertices. Flat's provoking-vertex layout
    // (scene/provoking_layout.h) has one vertex per triangle on these closed
    // meshes (T = 2V - 4 and 2V): each vertex lit once, for the one triangle it
    // provokes; none copied in vain, none lit twice (issue 15).
    EXPECT_EQ(r.vs_invocations, r.shading == "flat" ? t : r.vertices);
    EXPECT_EQ(r.fs_invocations % 16, 0u);
    EXPECT_GE(r.fs_invocations, r.covered_pixels);
  }
  // The sphere's closed form: stacks s, slices 2s... for 200: 196 triangles, 100 vertices.
  EXPECT_EQ(find(report, "sphere:200", "phong").triangles, 196u);
  EXPECT_EQ(find(report, "sphere:200", "phong").vertices, 100u);
  // The same mesh, the same rasterisation: every model covers the same pixels with the same fragment count.
  for (const char* scene : {"sphere:200", "torus:200"}) {
    EXPECT_EQ(find(report, scene, "flat").fs_invocations, find(report, scene, "phong").fs_invocations);
    EXPECT_EQ(find(report, scene, "gouraud").covered_pixels, find(report, scene, "phong").covered_pixels);
  }
}

// Flat lights each triangle once on dense closed meshes too, where the draw
// module re-shades a vertex whose index has left its cache: the layout's
// non-provoking references go to a copy still in the cache (measured 1.02 and
// 1.015 per triangle here; 1.5 when each copy is made at its own triangle).
TEST_F(BenchTest, FlatShadesAboutOneVertexPerTriangle) {
  BenchOptions o = small({"sphere:20000", "torus:20000"});
  o.error = false;
  o.models = {ShadingModel::Flat};
  o.frames = 1;
  BenchReport report = run_bench(*ctx_, o);
  ASSERT_EQ(report.runs.size(), 2u);
  for (const auto& r : report.runs) {
    SCOPED_TRACE(r.scene);
    ASSERT_TRUE(r.has_statistics);
    EXPECT_EQ(r.gs_invocations, 0u);
    EXPECT_GE(r.vs_invocations, r.triangles);
    EXPECT_LE(double(r.vs_invocations), 1.05 * double(r.triangles));
  }
}

// A screen-filling rectangle of two triangles (orthographic): llvmpipe counts
// 16 fragment-shader invocations per 4x4 block a triangle touches, so the count
// is 16 x (blocks touched by the first + by the second), counted here on the CPU
// from the pixel centres (none lies on the diagonal at 64x48), not the pixel count.
TEST_F(BenchTest, FragmentCountIsSixteenPerTouchedBlockPerTriangle) {
  const int w = 64, h = 48;
  const double xm = 1.6, ym = 1.2;
  Scene scene = make_procedural_scene({Shape::Sphere, 20, 1, 0});
  Primitive p;
  p.name = "rect";
  p.positions = {{-xm, -ym, 0}, {xm, -ym, 0}, {xm, ym, 0}, {-xm, ym, 0}};
  p.normals.assign(4, {0, 0, 1});
  p.indices = {0, 1, 2, 0, 2, 3};
  scene.primitives = {p};
  scene.cameras[0].projection = Camera::Projection::Orthographic;
  scene.cameras[0].xmag = xm;
  scene.cameras[0].ymag = ym;
  scene.cameras[0].zfar = 100;
  auto inside = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 q) {
    auto edge = [](glm::dvec2 u, glm::dvec2 v, glm::dvec2 r) { return (v.x - u.x) * (r.y - u.y) - (v.y - u.y) * (r.x - u.x); };
    return edge(a, b, q) > 0 && edge(b, c, q) > 0 && edge(c, a, q) > 0;
  };
  uint64_t blocks = 0;
  for (int t = 0; t < 2; ++t) {
    glm::dvec2 v[3];
    for (int k = 0; k < 3; ++k) v[k] = glm::dvec2(p.positions[p.indices[3 * t + k]]);
    for (int by = 0; by < h / 4; ++by)
      for (int bx = 0; bx < w / 4; ++bx) {
        bool touched = false;
        for (int y = 4 * by; y < 4 * by + 4; ++y)
          for (int x = 4 * bx; x < 4 * bx + 4; ++x)
            touched |= inside(v[0], v[1], v[2], {-xm + 2 * xm * (x + 0.5) / w, ym - 2 * ym * (y + 0.5) / h});
        blocks += touched;
      }
  }
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.shading = ShadingModel::Phong;
  auto frame = renderer_->prepare(scene, s);
  FrameStats st = frame->draw();
  EXPECT_EQ(st.input_primitives, 2u);
  EXPECT_EQ(st.vs_invocations, 4u);
  EXPECT_EQ(st.fs_invocations, 16 * blocks);
  EXPECT_GT(st.fs_invocations, uint64_t(w) * h);  // the diagonal's blocks count twice
}

// The error column against the mesh reference (Phong in fp64): zero for the
// same model and precision, small but not zero for Phong in fp32 (another
// rounding of the same equation), larger for Gouraud (another model). A
// reference drawn at the benched precision, or an error that ignores the
// images, would give fp32 zero.
// --environment: the prefilter is timed once, the runs and the fp64 Phong
// reference are lit by it (Phong fp64 against it: 0 exactly; Gouraud's error
// includes the reflection it interpolates: > 0), and the exact sphere, which
// knows no environment, is not a reference.
TEST_F(BenchTest, EnvironmentIsInEveryRunAndItsReferenceAndTimedOnce) {
  BenchOptions o = small({"sphere:2000"});
  o.models = {ShadingModel::Phong, ShadingModel::Gouraud};
  o.precision = Precision::Fp64;
  o.environment = std::make_shared<const EnvironmentMap>(neutral_environment(64));
  const BenchReport report = run_bench(*ctx_, o);
  EXPECT_GT(report.environment_prefilter_ms, 0.0);
  auto j = nlohmann::json::parse(to_json(report));
  EXPECT_GT(j["environment_prefilter_ms"].get<double>(), 0.0);
  ASSERT_EQ(report.runs.size(), 2u);
  for (const RunResult& r : report.runs) {
    ASSERT_EQ(r.errors.size(), 1u) << r.shading;
    EXPECT_EQ(r.errors[0].reference, "phong-fp64-mesh");
  }
  EXPECT_EQ(find(report, "sphere:2000", "phong").errors[0].rmse, 0);
  EXPECT_GT(find(report, "sphere:2000", "gouraud").errors[0].rmse, 0);
  o.environment = nullptr;
  o.models = {ShadingModel::Phong};
  EXPECT_LT(run_bench(*ctx_, o).environment_prefilter_ms, 0.0);  // none without one
}

TEST_F(BenchTest, MeshReferenceErrorIsZeroOnlyForPhongFp64) {
  BenchOptions o = small({"sphere:2000"});
  o.models = {ShadingModel::Phong, ShadingModel::Gouraud};
  o.precision = Precision::Fp64;
  const BenchReport fp64 = run_bench(*ctx_, o);
  o.models = {ShadingModel::Phong};
  o.precision = Precision::Fp32;
  const BenchReport fp32 = run_bench(*ctx_, o);
  ASSERT_EQ(fp64.runs.size(), 2u);
  ASSERT_EQ(fp32.runs.size(), 1u);
  const RunResult& phong64 = find(fp64, "sphere:2000", "phong");
  const RunResult& gouraud64 = find(fp64, "sphere:2000", "gouraud");
  const RunResult& phong32 = fp32.runs[0];
  for (const RunResult* r : {&phong64, &gouraud64, &phong32}) {
    ASSERT_EQ(r->errors.size(), 2u);
    EXPECT_EQ(r->errors[1].reference, "phong-fp64-mesh");
    EXPECT_EQ(r->errors[1].coverage_mismatch, 0u) << r->shading;
  }
  EXPECT_EQ(phong64.errors[1].rmse, 0);
  EXPECT_EQ(phong64.errors[1].max_rel, 0);
  EXPECT_GT(phong64.errors[0].rmse, 0);  // the exact sphere is another surface
  // fp32 rounding: relative errors of order 1e-7..1e-5 (docs/bench.md), never percents.
  EXPECT_GT(phong32.errors[1].max_rel, 0);
  EXPECT_LT(phong32.errors[1].max_rel, 1e-3);
  EXPECT_GT(gouraud64.errors[1].rmse, 10 * phong32.errors[1].rmse);
}

TEST_F(BenchTest, GouraudErrorAgainstTheExactSphereFallsWithTessellation) {
  BenchOptions o = small({"sphere"});
  o.width = 128;
  o.height = 96;
  o.models = {ShadingModel::Gouraud};
  o.sweep = {"tessellation", {"80", "800", "8000", "80000"}};
  BenchReport report = run_bench(*ctx_, o);
  ASSERT_EQ(report.runs.size(), 4u);
  for (size_t i = 1; i < report.runs.size(); ++i) {
    EXPECT_EQ(report.runs[i].errors[0].reference, "exact-sphere");
    EXPECT_LT(report.runs[i].errors[0].rmse, report.runs[i - 1].errors[0].rmse) << i;
    EXPECT_GT(report.runs[i].triangles, report.runs[i - 1].triangles);
  }
}

// fast-phong's estimate: six evaluations per lit triangle (the geometry
// shader's emitted primitives), each as dear as one Gouraud vertex, plus a
// per-fragment polynomial that does not depend on the lights.
// The vertex-cache order (bench/vertex_order.h) changes no pixel of a mesh
// without depth ties and shades each vertex about once: a torus (which hides
// parts of itself) with its triangles shuffled (a fixed permutation, as a file
// might store them) against the same torus reordered, byte for byte, Gouraud
// (lit per vertex) and Phong. The shuffled order re-shades nearly every corner
// (~3 vertex invocations per vertex); reordered, lavapipe's 256-entry cache
// emptied every 1023 indices bounds it below by the patches' boundaries (~1.2
// on glmark2's models): 1.5 leaves room and still fails any order that is not
// local.
TEST_F(BenchTest, VertexCacheOrderChangesNoPixelAndShadesAVertexAboutOnce) {
  if (!vertex_cache_order_available()) GTEST_SKIP() << "built without meshoptimizer";
  ProceduralSpec spec;
  spec.shape = Shape::Torus;
  spec.triangles = 6000;
  Scene shuffled = make_procedural_scene(spec);
  ASSERT_EQ(shuffled.primitives.size(), 1u);
  std::vector<uint32_t>& idx = shuffled.primitives[0].indices;
  const size_t triangles = idx.size() / 3;
  std::vector<uint32_t> permuted(idx.size());
  for (size_t t = 0; t < triangles; ++t) {
    const size_t from = (t * 7919) % triangles;  // 7919 is prime: a permutation unless it divides the count
    std::copy_n(idx.begin() + long(from * 3), 3, permuted.begin() + long(t * 3));
  }
  ASSERT_NE(triangles % 7919, 0u);
  idx = permuted;
  Scene reordered = shuffled;
  reorder_for_vertex_cache(reordered);
  const size_t vertices = reordered.primitives[0].positions.size();
  for (ShadingModel model : {ShadingModel::Gouraud, ShadingModel::Phong}) {
    SCOPED_TRACE(to_string(model));
    RenderSettings s;
    s.width = 96;
    s.height = 64;
    s.shading = model;
    auto a = renderer_->prepare(shuffled, s);
    auto b = renderer_->prepare(reordered, s);
    const FrameStats sa = a->draw(), sb = b->draw();
    const Image ia = a->read_image(), ib = b->read_image();
    ASSERT_EQ(ia.pixels.size(), ib.pixels.size());
    EXPECT_EQ(0, std::memcmp(ia.pixels.data(), ib.pixels.data(), ia.pixels.size() * sizeof(float)));
    EXPECT_GT(std::count_if(ia.pixels.begin(), ia.pixels.end(), [](float v) { return v > 0.0f; }), 1000)
        << "the torus should cover much of the image";
    if (!sa.has_statistics) continue;
    EXPECT_EQ(sa.fs_invocations, sb.fs_invocations);
    EXPECT_GT(sa.vs_invocations, 2 * vertices) << "the shuffled order should defeat the cache";
    EXPECT_LT(sb.vs_invocations, vertices * 3 / 2);
  }
}

TEST(BenchFlops, FastPhongIsSixEvaluationsPerLitTriangleAndAQuadraticPerFragment) {
  for (size_t lights : {1u, 4u, 64u})
    EXPECT_DOUBLE_EQ(estimate_flops(ShadingModel::FastPhong, 0, 0, lights, 1000),
                     6.0 * estimate_flops(ShadingModel::Gouraud, 1000, 0, lights));
  const double per_fragment = estimate_flops(ShadingModel::FastPhong, 0, 1000, 1, 0);
  EXPECT_GT(per_fragment, 0.0);
  EXPECT_DOUBLE_EQ(estimate_flops(ShadingModel::FastPhong, 0, 1000, 64, 0), per_fragment);
  EXPECT_DOUBLE_EQ(estimate_flops(ShadingModel::FastPhong, 5000, 1000, 4, 10),
                   estimate_flops(ShadingModel::FastPhong, 0, 0, 4, 10) + estimate_flops(ShadingModel::FastPhong, 0, 1000, 4, 0));
}

}  // namespace
}  // namespace vkphong::bench
