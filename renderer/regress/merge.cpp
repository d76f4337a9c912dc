#include "regress/merge.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "image/atomic_file.h"
#include "regress/html.h"
#include "regress/runner.h"
#include "util/error.h"

namespace vkphong::regress {
namespace fs = std::filesystem;
namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) fail(ErrorKind::Usage, p.string() + ": cannot read it (not a vkphong regress output folder?)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string unescape(std::string s) {
  static const std::pair<const char*, const char*> kEntities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : kEntities)
    for (size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += std::string(to).size())
      s.replace(p, std::string(from).size(), to);
  return s;
}

int rank_of(const std::string& outcome) {
  for (Outcome o : {Outcome::Error, Outcome::Missing, Outcome::Fail, Outcome::Updated, Outcome::Warn, Outcome::Pass,
                    Outcome::Skipped})
    if (outcome == to_string(o)) return report_rank(o);
  return -1;
}

bool failed(const std::string& outcome) {
  for (Outcome o : {Outcome::Error, Outcome::Missing, Outcome::Fail})
    if (outcome == to_string(o)) return true;
  return false;
}

double attribute(const std::string& element, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(element, m, std::regex("\\s" + name + "=\"([^\"]*)\""))) return 0;
  return std::atof(m[1].str().c_str());
}

struct MergedCase {
  std::string name, outcome, message, section;
  int rank = 0;
  size_t shard = 0, order = 0;
};

// The elements that start with `open` (e.g. "<section ") and end with `close`,
// in order. Plain searching, not std::regex: libstdc++'s regex recurses per
// character and a long element would exhaust the stack.
std::vector<std::string> elements(const std::string& text, const std::string& open, const std::string& close) {
  std::vector<std::string> out;
  for (size_t p = text.find(open); p != std::string::npos; p = text.find(open, p)) {
    const size_t tag_end = text.find('>', p);
    if (tag_end == std::string::npos) break;
    size_t end = tag_end + 1;
    if (text[tag_end - 1] != '/') {  // not self-closing
      const size_t q = text.find(close, tag_end);
      if (q == std::string::npos) break;
      end = q + close.size();
    }
    out.push_back(text.substr(p, end - p));
    p = end;
  }
  return out;
}

// The report's case sections by (escaped) case name, as html_report writes them.
std::map<std::string, std::string> sections_by_case(const std::string& html) {
  std::map<std::string, std::string> out;
  for (const std::string& s : elements(html, "<section class=\"case ", "</section>")) {
    const std::string key = " data-case=\"";
    const size_t a = s.find(key), tag_end = s.find('>');
    if (a == std::string::npos || a > tag_end) continue;
    const size_t b = s.find('"', a + key.size());
    out[s.substr(a + key.size(), b - a - key.size())] = s + "\n";
  }
  return out;
}

// The section with its images' paths made relative to OUT; `copies` gets each
// image's (source in `dir`, target under OUT/`prefix`). Nothing is written yet.
std::string relocate_images(const std::string& section, const fs::path& dir, const fs::path& out,
                            const std::string& prefix, std::vector<std::pair<fs::path, fs::path>>& copies) {
  static const std::regex src("src=\"([^\"]+)\"");
  std::string result;
  auto last = section.cbegin();
  for (std::sregex_iterator it(section.begin(), section.end(), src), end; it != end; ++it) {
    const fs::path rel = unescape((*it)[1].str());
    // Only paths inside the shard's folder: a report cannot make us copy other files.
    if (rel.is_absolute() || std::find(rel.begin(), rel.end(), "..") != rel.end())
      fail(ErrorKind::Usage, (dir / "report.html").string() + ": image path " + rel.string() + " leaves the folder");
    if (!fs::is_regular_file(dir / rel)) fail(ErrorKind::Usage, (dir / rel).string() + ": the report's image is missing");
    copies.emplace_back(dir / rel, out / prefix / rel);
    result.append(last, (*it)[0].first);
    result += "src=\"" + html_escape((fs::path(prefix) / rel).generic_string()) + "\"";
    last = (*it)[0].second;
  }
  result.append(last, section.cend());
  return result;
}

}  // namespace

MergeSummary merge_shard_outputs(const std::string& out_arg, const std::vector<std::string>& dirs) {
  if (dirs.empty()) fail(ErrorKind::Usage, "--merge OUT DIR...: no shard folders given");
  const fs::path out = out_arg;
  std::vector<MergedCase> cases;
  std::map<std::string, std::string> seen_in;  // case name -> folder
  std::string suites;
  double tests = 0, failures = 0, errors = 0, skipped = 0, longest = 0;
  nlohmann::json results = nlohmann::json::array();

  std::vector<std::pair<fs::path, fs::path>> copies;
  // First read and check every folder; write only when all are sound.
  for (size_t k = 0; k < dirs.size(); ++k) {
    const fs::path dir = dirs[k];
    const std::string junit = read_text(dir / "junit.xml");
    const std::string html = read_text(dir / "report.html");
    nlohmann::json shard;
    try {
      shard = nlohmann::json::parse(read_text(dir / "results.json"));
    } catch (const nlohmann::json::exception& e) {
      fail(ErrorKind::Usage, (dir / "results.json").string() + ": " + e.what());
    }
    if (!shard.is_array()) fail(ErrorKind::Usage, (dir / "results.json").string() + ": expected an array of cases");

    // JUnit: the shard's <testsuite> elements as they are; the totals summed.
    for (const std::string& s : elements(junit, "<testsuite ", "</testsuite>")) {
      const std::string open = s.substr(0, s.find('>'));
      tests += attribute(open, "tests");
      failures += attribute(open, "failures");
      errors += attribute(open, "errors");
      skipped += attribute(open, "skipped");
      longest = std::max(longest, attribute(open, "time"));
      suites += "  " + s + "\n";
    }

    const auto sections = sections_by_case(html);
    const std::string prefix = "shard-" + std::to_string(k + 1);
    for (size_t i = 0; i < shard.size(); ++i) {
      const auto& r = shard[i];
      MergedCase c;
      c.name = r.value("name", "");
      c.outcome = r.value("outcome", "");
      c.message = r.value("message", "");
      c.rank = rank_of(c.outcome);
      if (c.name.empty() || c.rank < 0)
        fail(ErrorKind::Usage, (dir / "results.json").string() + ": case " + std::to_string(i) + " has no name or outcome");
      if (auto [at, fresh] = seen_in.emplace(c.name, dir.string()); !fresh)
        fail(ErrorKind::Usage, "case " + c.name + " is in both " + at->second + " and " + dir.string() +
                                   ": the shards overlap");
      const auto s = sections.find(html_escape(c.name));
      if (s == sections.end())
        fail(ErrorKind::Usage, (dir / "report.html").string() + ": no section for case " + c.name +
                                   " (not the same run as results.json?)");
      c.section = relocate_images(s->second, dir, out, prefix, copies);
      c.shard = k;
      c.order = i;
      cases.push_back(c);
      results.push_back(r);
    }
  }
  std::stable_sort(cases.begin(), cases.end(), [](const MergedCase& a, const MergedCase& b) { return a.rank < b.rank; });

  std::vector<std::string> outcomes, sections;
  MergeSummary summary;
  for (const auto& c : cases) {
    outcomes.push_back(c.outcome);
    sections.push_back(c.section);
    ++summary.cases;
    if (failed(c.outcome)) {
      ++summary.failures;
      std::printf("%s: %s: %s\n", c.outcome.c_str(), c.name.c_str(), c.message.c_str());
    }
  }
  char note[96];
  std::snprintf(note, sizeof note, "%zu shards, the longest %.1f s", dirs.size(), longest);
  auto count = [](double v) { return std::to_string(static_cast<long long>(v)); };
  const std::string totals = " tests=\"" + count(tests) + "\" failures=\"" + count(failures) + "\" errors=\"" +
                             count(errors) + "\" skipped=\"" + count(skipped) + "\"";
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out, ec))
    fail(ErrorKind::Io, "cannot create the output folder " + out.string() + ": " +
                            (ec ? ec.message() : std::string("not a directory")));
  // The three reports are committed together (docs/robustness.md, "Outputs").
  OutputSet reports;
  for (const char* name : {"results.json", "junit.xml", "report.html"}) reports.add((out / name).string(), "-o");
  for (const auto& [from, to] : copies) {
    fs::create_directories(to.parent_path(), ec);
    if (ec) fail(ErrorKind::Io, "cannot create " + to.parent_path().string() + ": " + ec.message());
    const std::string bytes = read_text(from);
    write_bytes_atomically(to.string(), std::vector<unsigned char>(bytes.begin(), bytes.end()));
  }
  // The report last: it is what a person opens, and it is complete when it exists.
  auto stage = [&](const char* name, const std::string& text) {
    reports.stage((out / name).string(), std::vector<unsigned char>(text.begin(), text.end()));
  };
  stage("results.json", results.dump(2) + "\n");
  stage("junit.xml", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"vkphong regress\"" + totals + ">\n" +
                         suites + "</testsuites>\n");
  stage("report.html", html_page("vkphong regress: " + std::to_string(dirs.size()) + " shards merged", outcomes, note,
                                 sections));
  reports.commit();
  std::printf("regress --merge: %zu cases from %zu shards, %zu failing; report %s, JUnit %s\n", summary.cases,
              dirs.size(), summary.failures, (out / "report.html").string().c_str(),
              (out / "junit.xml").string().c_str());
  return summary;
}

}  // namespace vkphong::regress
