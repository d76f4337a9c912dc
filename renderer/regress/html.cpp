#include "regress/html.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "regress/figures.h"
#include "regress/junit.h"
#include "regress/report_views.h"

namespace vkphong::regress {

std::string html_escape(const std::string& s) { return xml_escape(s); }

namespace {

const char* const kStyle =
    "body{font-family:sans-serif;margin:1em;background:#fafafa;color:#222}"
    "h1{font-size:1.4em}.summary span{margin-right:1em}"
    ".case{background:#fff;border:1px solid #ccc;border-left:8px solid #999;margin:0 0 1em 0;padding:.5em 1em}"
    ".case.fail,.case.missing,.case.error{border-left-color:#c62828}.case.warn{border-left-color:#f9a825}"
    ".case.pass{border-left-color:#2e7d32}.case.updated{border-left-color:#1565c0}.case.skipped{border-left-color:#9e9e9e}"
    ".case h2{font-size:1.1em;margin:.3em 0}.badge{display:inline-block;padding:0 .4em;border-radius:3px;color:#fff;"
    "background:#757575;text-transform:uppercase;font-size:.8em;margin-right:.5em}"
    ".fail .badge,.missing .badge,.error .badge{background:#c62828}.warn .badge{background:#f9a825}"
    ".pass .badge{background:#2e7d32}.updated .badge{background:#1565c0}"
    ".images{display:flex;flex-wrap:wrap;gap:1em}figure{margin:0}figcaption{font-size:.85em;color:#555}"
    "img{image-rendering:pixelated;width:320px;border:1px solid #ddd;background:#000}"
    "table{border-collapse:collapse;font-size:.9em;margin:.5em 0}td,th{padding:1px 8px;text-align:left}"
    "th{color:#555;font-weight:normal}.message{font-family:monospace}summary{cursor:pointer;color:#555}";

std::string figure(const std::string& src, const std::string& caption) {
  if (src.empty())
    return "<figure><div style=\"width:320px;height:60px;color:#777\">(no image)</div><figcaption>" +
           html_escape(caption) + "</figcaption></figure>";
  return "<figure><img src=\"" + html_escape(src) + "\" alt=\"" + html_escape(caption) + "\"><figcaption>" +
         html_escape(caption) + "</figcaption></figure>";
}

std::string row(const std::string& k, const std::string& v) {
  return "<tr><th>" + html_escape(k) + "</th><td>" + html_escape(v) + "</td></tr>";
}

// The case's settings and figures as a table.
std::string case_table(const CaseResult& r) {
  const Case& c = *r.c;
  std::string h = "<table>" + row("scene", c.scene_as_written) +
       row("render", (c.shading.empty() ? "per-material shading" : c.shading + " shading") + ", " +
                         (c.specular.empty() ? "per-material specular" : c.specular + " specular") + ", " + c.size +
                         ", precision " + (c.precision.empty() ? "default" : c.precision) + (c.half ? ", half EXR" : ", float EXR"));
  if (!c.options.empty()) {
    std::string opts;
    for (const auto& o : c.options) opts += (opts.empty() ? "" : " ") + o;
    h += row("options", opts);
  }
  h += row("golden", c.golden_as_written + (c.golden_choice.why.empty() ? "" : ": " + c.golden_choice.why));
  const auto& t = c.thresholds;
  h += row("thresholds", "fail " + fmt(t.fail) + " (relative " + fmt(t.fail_relative) + "), fail_percent " +
                             fmt(t.fail_percent) + "%, hard_fail " + fmt(t.hard_fail));
  if (r.compare) {
    const auto& k = *r.compare;
    h += row("mean error", fmt(k.mean_error)) + row("RMS error", fmt(k.rms_error)) + row("PSNR", fmt(k.psnr) + " dB") +
         row("max error", fmt(k.max_error) + " at (" + std::to_string(k.max_x) + ", " + std::to_string(k.max_y) +
                              ", " + k.max_channel + ")") +
         row("relative error", "mean " + fmt(k.mean_relative_error) + ", max " + fmt(k.max_relative_error)) +
         row("pixels over fail", std::to_string(k.fail_pixels) + " (" + fmt(k.fail_pixel_percent) + "%)") +
         row("pixels over warn", std::to_string(k.warn_pixels) + " (" + fmt(k.warn_pixel_percent) + "%)");
  }
  if (r.flip)  // the case's FLIP check
    h += row("FLIP", "mean " + fmt(r.flip->stats.mean) + ", median " + fmt(r.flip->stats.median) + ", p99 " +
                         fmt(r.flip->stats.p99) + ", max " + fmt(r.flip->stats.max));
  if (c.percentile) h += row("percentile", "p" + fmt(c.percentile->p) + " <= " + fmt(c.percentile->max));
  if (!c.mask.empty()) h += row("mask", std::to_string(c.mask.rects.size()) + " rectangles" +
                                            (c.mask.image.empty() ? "" : ", image " + c.mask.image_as_written) +
                                            " (not compared; hatched blue in the heatmap)");
  h += "</table>\n";
  return h;
}

}  // namespace

std::string html_page(const std::string& title, const std::vector<std::string>& outcomes, const std::string& note,
                      const std::vector<std::string>& sections) {
  std::map<std::string, int> counts;
  for (const auto& o : outcomes) counts[o]++;
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
                  "</title><style>" + kStyle + report_views_style() + "</style></head><body>\n";
  h += "<h1>" + html_escape(title) + "</h1>\n<p class=\"summary\" id=\"summary\"><span>" +
       std::to_string(outcomes.size()) + " cases</span>";
  for (const char* k : {"error", "missing", "fail", "updated", "warn", "pass", "skipped"})
    if (counts.count(k)) h += "<span class=\"count-" + std::string(k) + "\">" + std::to_string(counts[k]) + " " + k + "</span>";
  h += "<span>" + html_escape(note) + "</span></p>\n";
  for (const auto& section : sections) h += section;
  h += std::string("<script>") + report_views_script() + "</script>\n</body></html>\n";
  return h;
}

std::string html_report(const std::string& title, const std::vector<CaseResult>& results, double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  return html_report(title, results, std::string(buf));
}

std::string html_report(const std::string& title, const std::vector<CaseResult>& results, const std::string& note) {
  std::vector<const CaseResult*> order;
  for (const auto& r : results) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const CaseResult* a, const CaseResult* b) {
    return report_rank(a->outcome) < report_rank(b->outcome);
  });
  std::vector<std::string> outcomes, sections;
  for (const auto& r : results) outcomes.push_back(to_string(r.outcome));
  for (const CaseResult* r : order) {
    const Case& c = *r->c;
    const std::string outcome = to_string(r->outcome);
    std::string h = "<section class=\"case " + outcome + "\" id=\"case-" + html_escape(c.name) + "\" data-case=\"" +
                    html_escape(c.name) + "\" data-outcome=\"" + outcome + "\">\n";
    h += "<h2><span class=\"badge\">" + outcome + "</span>" + html_escape(c.name) + "</h2>\n";
    // A pass needs no look: its details are one click away, so failures stand out.
    if (r->outcome == Outcome::Pass) h += "<details><summary>figures and images</summary>\n";
    h += "<p class=\"message\">" + html_escape(r->message) + "</p>\n";
    if (!r->was.empty()) h += "<p class=\"message\">was: " + html_escape(r->was) + "</p>\n";
    h += case_table(*r);
    if (is_failure(r->outcome) && !r->golden_png.empty() && !r->new_png.empty())  // slide, blend, toggle, error map
      h += report_views(c.name, r->golden_png, r->new_png, r->heatmap_png);
    if (r->outcome != Outcome::Skipped) {
      h += "<div class=\"images\">" + figure(r->golden_png, "golden") + figure(r->new_png, "new") +
           figure(r->heatmap_png, r->heatmap_png.empty() ? "heatmap"
                                                         : "heatmap: max |golden - new| per pixel, 0 to " +
                                                               fmt(r->heatmap_scale) + " (tick: fail threshold)") +
           "</div>\n";
    }
    if (r->outcome == Outcome::Pass) h += "</details>\n";
    h += "</section>\n";
    sections.push_back(h);
  }
  return html_page(title, outcomes, note, sections);
}

}  // namespace vkphong::regress
