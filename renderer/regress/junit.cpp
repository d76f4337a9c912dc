#include "regress/junit.h"

#include <cstdio>

#include "regress/figures.h"

namespace vkphong::regress {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (unsigned char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows no control characters other than tab, newline and carriage return.
        if (ch < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') out += '?';
        else out += char(ch);
    }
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

}  // namespace

std::string junit_xml(const std::string& suite, const std::vector<CaseResult>& results, double seconds) {
  size_t failures = 0, errors = 0, skipped = 0;
  for (const auto& r : results) {
    if (r.outcome == Outcome::Fail || r.outcome == Outcome::Missing) ++failures;
    if (r.outcome == Outcome::Error) ++errors;
    if (r.outcome == Outcome::Skipped) ++skipped;
  }
  const std::string counts = " tests=\"" + std::to_string(results.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\" skipped=\"" +
                             std::to_string(skipped) + "\" time=\"" + seconds_attr(seconds) + "\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"vkphong regress\"" + counts + ">\n";
  x += "  <testsuite name=\"" + xml_escape(suite) + "\"" + counts + ">\n";
  for (const auto& r : results) {
    x += "    <testcase classname=\"" + xml_escape(suite) + "\" name=\"" + xml_escape(r.c->name) + "\" time=\"" +
         seconds_attr(r.seconds) + "\"";
    const std::string detail = xml_escape(r.c->scene_as_written + " (" + (r.c->shading.empty() ? "per material" : r.c->shading) +
                                          ", " + (r.c->specular.empty() ? "per material" : r.c->specular) + ", " +
                                          r.c->size + ", precision " + (r.c->precision.empty() ? "default" : r.c->precision) + (r.c->half ? ", half" : ", float") + ")\n" + figures(r));
    switch (r.outcome) {
      case Outcome::Pass:
      case Outcome::Warn:
      case Outcome::Updated:
        x += ">\n      <system-out>" + xml_escape(r.message) + "\n" + detail + "</system-out>\n    </testcase>\n";
        break;
      case Outcome::Skipped:
        x += ">\n      <skipped message=\"" + xml_escape(r.message) + "\"/>\n    </testcase>\n";
        break;
      case Outcome::Fail:
      case Outcome::Missing:
        x += ">\n      <failure type=\"" + std::string(to_string(r.outcome)) + "\" message=\"" + xml_escape(r.message) +
             "\">" + detail + "</failure>\n    </testcase>\n";
        break;
      case Outcome::Error:
        x += ">\n      <error type=\"error\" message=\"" + xml_escape(r.message) + "\">" + detail +
             "\nrender log: " + xml_escape(r.render_log) + "</error>\n    </testcase>\n";
        break;
    }
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace vkphong::regress
