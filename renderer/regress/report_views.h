// The report's compare views for a failing case: golden against the new
// image as "slide" (a divider between them), "blend" (the new image's
// opacity), "toggle" (one or the other) and the error map (the heatmap).
// Keyboard: Tab reaches each view's controls; 1-4 choose the view, Left and
// Right (or the slider) move the divider or the blend, Space or T flips the
// toggle. Plain HTML with a small script and style, no external files.
#pragma once

#include <string>

namespace vkphong::regress {

// The <style> and <script> the views need, once per page.
const char* report_views_style();
const char* report_views_script();

// The views of one case: `golden`, `fresh` and `heatmap` are PNG paths
// relative to the report (HTML-escaped here); `name` labels the controls.
std::string report_views(const std::string& name, const std::string& golden, const std::string& fresh,
                         const std::string& heatmap);

}  // namespace vkphong::regress
