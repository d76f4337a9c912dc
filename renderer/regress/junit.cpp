#include "regress/junit.h"

#include <algorithm>
#include <cstdio>

#include "regress/figures.h"
#include "util/utf8.h"

namespace vkphong::regress {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const size_t n = utf8_sequence_length(s, i);
    if (n == 0) {  // not UTF-8: the byte as text, "\xE9" (the file says encoding="UTF-8")
      out += utf8_or_escaped(s.substr(i, 1));
      ++i;
      continue;
    }
    const unsigned cp = utf8_code_point(s, i, n);
    const unsigned char ch = static_cast<unsigned char>(s[i]);
    switch (n == 1 ? ch : 0) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 has no control characters but tab, newline and carriage
        // return, and no U+FFFE or U+FFFF (nor their kin in other planes).
        if ((cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || (cp & 0xFFFE) == 0xFFFE) out += '?';
        else out.append(s, i, n);
    }
    i += n;
  }
  return out;
}

namespace {

std::string seconds_attr(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

std::string figures(const CaseResult& r) {
  if (!r.compare) return "";
  const auto& c = *r.compare;
  return "mean " + fmt(c.mean_error) + ", rms " + fmt(c.rms_error) + ", psnr " + fmt(c.psnr) + ", max " +
         fmt(c.max_error) + " at (" + std::to_string(c.max_x) + ", " + std::to_string(c.max_y) + ", " +
         c.max_channel + "), " + std::to_string(c.fail_pixels) + " pixels (" + fmt(c.fail_pixel_percent) +
         "%) over " + fmt(r.c->thresholds.fail) + "; thresholds: fail " + fmt(r.c->thresholds.fail) +
         ", fail_percent " + fmt(r.c->thresholds.fail_percent) + ", hard_fail " + fmt(r.c->thresholds.hard_fail);
}

// "golden: scenes/x@llvmpipe.exr (this driver's golden (llvmpipe))", when it was chosen for a device.
std::string golden_line(const Case& c) {
  if (c.golden_choice.why.empty()) return "";
  return "golden: " + c.golden_as_written + " (" + c.golden_choice.why + ")\n";
}

struct Counts {
  size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double seconds = 0;
  std::string attributes() const {
    return " tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
           std::to_string(errors) + "\" skipped=\"" + std::to_string(skipped) + "\" time=\"" + seconds_attr(seconds) +
           "\"";
  }
};

Counts count(const std::vector<CaseResult>& results, double seconds) {
  Counts c;
  c.tests = results.size();
  c.seconds = seconds;
  for (const auto& r : results) {
    if (r.outcome == Outcome::Fail || r.outcome == Outcome::Missing) ++c.failures;
    if (r.outcome == Outcome::Error) ++c.errors;
    if (r.outcome == Outcome::Skipped) ++c.skipped;
  }
  return c;
}

std::string testcase(const std::string& suite, const CaseResult& r) {
  std::string x = "    <testcase classname=\"" + xml_escape(suite) + "\" name=\"" + xml_escape(r.c->name) + "\" time=\"" +
                  seconds_attr(r.seconds) + "\"";
  const std::string detail = xml_escape(r.c->scene_as_written + " (" + (r.c->shading.empty() ? "per material" : r.c->shading) +
                                        ", " + (r.c->specular.empty() ? "per material" : r.c->specular) + ", " +
                                        r.c->size + ", precision " + (r.c->precision.empty() ? "default" : r.c->precision) + (r.c->half ? ", half" : ", float") + ")\n" + golden_line(*r.c) + figures(r));
  switch (r.outcome) {
    case Outcome::Pass:
    case Outcome::Warn:
    case Outcome::Updated:
      return x + ">\n      <system-out>" + xml_escape(r.message) + "\n" + detail + "</system-out>\n    </testcase>\n";
    case Outcome::Skipped:
      return x + ">\n      <skipped message=\"" + xml_escape(r.message) + "\"/>\n    </testcase>\n";
    case Outcome::Fail:
    case Outcome::Missing:
      return x + ">\n      <failure type=\"" + std::string(to_string(r.outcome)) + "\" message=\"" + xml_escape(r.message) +
             "\">" + detail + "</failure>\n    </testcase>\n";
    case Outcome::Error:
      return x + ">\n      <error type=\"error\" message=\"" + xml_escape(r.message) + "\">" + detail +
             "\nrender log: " + xml_escape(r.render_log) + "</error>\n    </testcase>\n";
  }
  return x + "/>\n";
}

}  // namespace

std::string junit_xml(const std::vector<JunitSuite>& suites) {
  Counts total;
  std::string body;
  for (const JunitSuite& s : suites) {
    const Counts c = count(*s.results, s.seconds);
    total.tests += c.tests;
    total.failures += c.failures;
    total.errors += c.errors;
    total.skipped += c.skipped;
    total.seconds = std::max(total.seconds, c.seconds);  // shards run side by side
    body += "  <testsuite name=\"" + xml_escape(s.name) + "\"" + c.attributes() + ">\n";
    for (const auto& r : *s.results) body += testcase(s.name, r);
    body += "  </testsuite>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"vkphong regress\"" + total.attributes() + ">\n" +
         body + "</testsuites>\n";
}

std::string junit_xml(const std::string& suite, const std::vector<CaseResult>& results, double seconds) {
  return junit_xml({JunitSuite{suite, &results, seconds}});
}

}  // namespace vkphong::regress
