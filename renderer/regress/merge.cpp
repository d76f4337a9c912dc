#include "regress/merge.h"

#include <sys/stat.h>

#include <algorithm>
#include <deque>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "image/atomic_file.h"
#include "regress/case_folder.h"
#include "regress/ci_annotations.h"
#include "regress/run_reports.h"
#include "util/error.h"
#include "util/input_file.h"
#include "util/utf8.h"

namespace vkphong::regress {
namespace fs = std::filesystem;
namespace {

constexpr uint64_t kMaxCopiedBytes = 256ull << 20;  // one image or log of a shard

struct ShardFolder {
  std::string dir;
  LoadedRun run;
};

// A shard's file as its results.json names it: exactly cases/NAME/FILE, each
// part a real folder or file (a symlink anywhere in it is refused: a shard
// cannot make the merge publish what a link points to).
fs::path shard_file(const ShardFolder& s, const std::string& rel, const std::string& name) {
  const std::string label = (fs::path(s.dir) / "results.json").string();
  bool known = false;
  for (const char* f : {"new.png", "golden.png", "heatmap.png", "render.log"})
    known = known || rel == "cases/" + name + "/" + f;
  if (!known) fail(ErrorKind::Usage, label + ": case " + name + ": file \"" + rel + "\" is not one a case writes");
  fs::path p = s.dir;
  for (const std::string& part : {std::string("cases"), name, fs::path(rel).filename().string()}) {
    p /= part;
    struct stat st {};
    if (lstat(p.c_str(), &st) != 0) fail(ErrorKind::Usage, p.string() + ": missing (named by " + label + ")");
    if (S_ISLNK(st.st_mode)) fail(ErrorKind::Usage, p.string() + ": a symlink in a shard folder (not followed)");
  }
  return p;
}

// A deque: a ShardFolder never moves once read (its results point into its cases).
using ShardFolders = std::deque<ShardFolder>;

ShardFolders read_shards(const std::vector<std::string>& dirs) {
  ShardFolders shards;
  for (const std::string& dir : dirs) {
    struct stat st {};
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      fail(ErrorKind::Usage, dir + ": not a folder (a vkphong regress output folder: junit.xml, report.html, results.json)");
    shards.emplace_back();
    shards.back().dir = dir;
    shards.back().run = load_results((fs::path(dir) / "results.json").string());
  }
  return shards;
}

// One manifest, one shard count, every shard once, each with the cases its
// shard holds: otherwise the merged report would look complete and is not.
void check_consistent(const ShardFolders& shards) {
  const RunInfo& first = shards[0].run.info;
  std::set<int> indices;
  std::map<std::string, std::string> seen_in;  // case name -> folder
  for (const ShardFolder& s : shards) {
    const RunInfo& i = s.run.info;
    const std::string where = (fs::path(s.dir) / "results.json").string();
    if (fs::path(i.manifest).filename() != fs::path(first.manifest).filename() || i.manifest_cases != first.manifest_cases)
      fail(ErrorKind::Usage, where + ": a run of " + i.manifest + " (" + std::to_string(i.manifest_cases) + " cases), " +
                                 shards[0].dir + " of " + first.manifest + " (" + std::to_string(first.manifest_cases) +
                                 "): not shards of one manifest");
    if (i.shard_count != first.shard_count)
      fail(ErrorKind::Usage, where + ": shard " + std::to_string(i.shard_index) + " of " + std::to_string(i.shard_count) +
                                 ", but " + shards[0].dir + " is one of " + std::to_string(first.shard_count));
    for (const auto& r : s.run.results)
      if (auto [at, fresh] = seen_in.emplace(r.c->name, s.dir); !fresh)
        fail(ErrorKind::Usage, "case " + r.c->name + " is in both " + at->second + " and " + s.dir + ": the shards overlap");
    if (!indices.insert(i.shard_index).second)
      fail(ErrorKind::Usage, where + ": shard " + std::to_string(i.shard_index) + " is given twice: the shards overlap");
    const size_t expected = shard_cases(i.manifest_cases, i.shard_index, i.shard_count).size();
    if (!i.filtered && s.run.results.size() != expected)
      fail(ErrorKind::Usage, where + ": " + std::to_string(s.run.results.size()) + " cases, but shard " +
                                 std::to_string(i.shard_index) + " of " + std::to_string(i.shard_count) + " has " +
                                 std::to_string(expected));
  }
  std::string missing;
  for (int k = 0; k < first.shard_count; ++k)
    if (!indices.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  if (!missing.empty())
    fail(ErrorKind::Usage, "shard(s) " + missing + " of " + std::to_string(first.shard_count) + " missing from the merge");
}

// OUT may not be, hold or lie inside a shard folder: the merge would replace what it reads.
void check_out_apart(const fs::path& out, const ShardFolders& shards) {
  std::error_code ec;
  const fs::path o = fs::weakly_canonical(fs::absolute(out), ec);
  auto inside = [](const fs::path& a, const fs::path& b) {  // a is b or below it
    auto [x, y] = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
    return x == b.end();
  };
  for (const ShardFolder& s : shards) {
    const fs::path d = fs::weakly_canonical(fs::absolute(s.dir), ec);
    if (inside(o, d) || inside(d, o))
      fail(ErrorKind::Usage, "--merge " + out.string() + ": the shard folder " + s.dir +
                                 (inside(o, d) ? " holds it" : " lies inside it") + "; merge into a folder of its own");
  }
}

// The shard's files copied under OUT/shard-K/ (folders made ours, links
// replaced), and the result's paths pointed at the copies.
void copy_files(const ShardFolder& s, const fs::path& out, const std::string& prefix, CaseResult& r) {
  const std::string name = r.c->name;
  for (std::string* rel : {&r.new_png, &r.golden_png, &r.heatmap_png, &r.render_log}) {
    if (rel->empty()) continue;
    const fs::path from = shard_file(s, *rel, name);
    const std::string bytes = read_regular_file(from.string(), from.string(), kMaxCopiedBytes, ErrorKind::Usage);
    for (const fs::path& d : {out / prefix, out / prefix / "cases", out / prefix / "cases" / name}) own_folder(d.string());
    write_bytes_atomically((out / prefix / *rel).string(), std::vector<unsigned char>(bytes.begin(), bytes.end()),
                           Place::Owned);
    *rel = prefix + "/" + *rel;
  }
  r.new_exr.clear();  // not copied: the report shows the PNGs
}

}  // namespace

namespace {

// Every file a shard's results name exists as a case wrote it: checked before anything is written.
void check_shard_files(const ShardFolders& shards) {
  for (const ShardFolder& s : shards)
    for (const auto& r : s.run.results)
      for (const std::string* rel : {&r.new_png, &r.golden_png, &r.heatmap_png, &r.render_log})
        if (!rel->empty()) shard_file(s, *rel, r.c->name);
}

void make_out_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out, ec))
    fail(ErrorKind::Io, "cannot create the output folder " + out.string() + ": " +
                            (ec ? ec.message() : std::string("not a directory")));
}

// The merged run: every shard's cases (their files copied under OUT/shard-K/),
// each in its shard's JUnit suite.
RunInfo merged_run(ShardFolders& shards, const fs::path& out, std::vector<CaseResult>& all) {
  RunInfo info = shards[0].run.info;
  info.shard_index = 0;
  info.shard_count = 1;
  info.suite = "vkphong.regress.merged";
  info.merged_shards = shards.size();
  info.suites.clear();
  info.seconds = 0;
  for (size_t k = 0; k < shards.size(); ++k) {
    ShardFolder& s = shards[k];
    for (auto& r : s.run.results) {
      copy_files(s, out, "shard-" + std::to_string(k + 1), r);
      r.suite = k;
    }
    all.insert(all.end(), s.run.results.begin(), s.run.results.end());
    info.suites.push_back({s.run.info.suite, s.run.info.seconds});
    info.seconds = std::max(info.seconds, s.run.info.seconds);  // shards run side by side
  }
  info.filtered = info.filtered || all.size() != info.manifest_cases;
  std::set<std::string> devices;  // each case's golden_choice says its own
  for (const ShardFolder& s : shards) devices.insert(s.run.info.device.text());
  if (devices.size() > 1) {
    info.device = {};
    info.device.source = "merge";
    for (const std::string& d : devices) info.device.note += (info.device.note.empty() ? "shards on " : ", ") + d;
  }
  return info;
}

}  // namespace

MergeSummary merge_shard_outputs(const std::string& out_arg, const std::vector<std::string>& dirs) {
  if (dirs.empty()) fail(ErrorKind::Usage, "--merge OUT DIR...: no shard folders given");
  const fs::path out = out_arg;
  // First read and check every folder; write only when all are sound.
  ShardFolders shards = read_shards(dirs);
  check_consistent(shards);
  check_out_apart(out, shards);
  check_shard_files(shards);
  make_out_folder(out);
  const ReportPaths paths{(out / "junit.xml").string(), (out / "report.html").string(), (out / "results.json").string()};
  OutputSet reports;  // committed together (docs/robustness.md, "Outputs")
  for (const std::string* p : {&paths.results, &paths.junit, &paths.html}) reports.add(*p, "-o", Place::Owned);

  std::vector<CaseResult> all;
  const RunInfo info = merged_run(shards, out, all);
  MergeSummary summary;
  for (const auto& r : all) {
    ++summary.cases;
    if (!is_failure(r.outcome)) continue;
    ++summary.failures;
    std::printf("%s: %s: %s\n", to_string(r.outcome), r.c->name.c_str(), terminal_text(r.message).c_str());
  }
  stage_reports(reports, paths, info, all);
  reports.commit();
  report_to_ci(report_title(info), all, info.manifest);  // GitHub Actions
  std::printf("regress --merge: %zu cases from %zu shards, %zu failing; report %s, JUnit %s\n", summary.cases,
              shards.size(), summary.failures, paths.html.c_str(), paths.junit.c_str());
  return summary;
}

}  // namespace vkphong::regress
