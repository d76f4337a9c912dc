#include "regress/report_views.h"

#include "regress/junit.h"

namespace vkphong::regress {

const char* report_views_style() {
  return ".views{margin:.5em 0;max-width:660px}.views [role=tablist] button{margin-right:.3em;padding:.2em .6em;"
         "border:1px solid #888;background:#eee;border-radius:3px;cursor:pointer}"
         ".views [role=tablist] button[aria-selected=true]{background:#1565c0;color:#fff;border-color:#1565c0}"
         ".views button:focus,.views input:focus{outline:3px solid #f9a825;outline-offset:1px}"
         ".stage{position:relative;display:inline-block;margin-top:.4em;line-height:0}"
         ".stage img{width:640px;border:0}.stage .top{position:absolute;left:0;top:0}"
         ".stage .divider{position:absolute;top:0;bottom:0;width:2px;background:#f9a825;pointer-events:none}"
         ".views .hint{font-size:.8em;color:#555}.views[data-view=error] .stage,.views:not([data-view=error]) .errormap{display:none}"
         ".errormap img{width:640px}";
}

const char* report_views_script() {
  return R"JS(
(function () {
  function setup(v) {
    var top = v.querySelector('.top'), bottom = v.querySelector('.bottom'), range = v.querySelector('input[type=range]');
    var divider = v.querySelector('.divider'), label = v.querySelector('.showing'), shown = 'new';
    function draw() {
      var view = v.dataset.view, x = range.value;
      top.style.clipPath = view === 'slide' ? 'inset(0 0 0 ' + x + '%)' : 'none';
      top.style.opacity = view === 'blend' ? x / 100 : (view === 'toggle' ? (shown === 'new' ? 1 : 0) : 1);
      divider.style.display = view === 'slide' ? 'block' : 'none';
      divider.style.left = x + '%';
      range.disabled = view === 'toggle' || view === 'error';
      label.textContent = view === 'slide' ? 'left: golden, right: new (' + x + '%)'
                        : view === 'blend' ? 'new at ' + x + '% over golden'
                        : view === 'toggle' ? 'showing: ' + shown + ' (Space or T flips)' : 'error map';
      v.querySelectorAll('[role=tab]').forEach(function (b) {
        var on = b.dataset.view === view;
        b.setAttribute('aria-selected', on ? 'true' : 'false');
        b.tabIndex = on ? 0 : -1;
      });
    }
    function choose(view) { v.dataset.view = view; draw(); }
    v.querySelectorAll('[role=tab]').forEach(function (b) {
      b.addEventListener('click', function () { choose(b.dataset.view); b.focus(); });
    });
    range.addEventListener('input', draw);
    v.addEventListener('keydown', function (e) {
      var views = ['slide', 'blend', 'toggle', 'error'], k = e.key;
      if (k >= '1' && k <= '4') { choose(views[k - 1]); e.preventDefault(); return; }
      if ((k === ' ' || k === 't' || k === 'T') && v.dataset.view === 'toggle') {
        shown = shown === 'new' ? 'golden' : 'new'; draw(); e.preventDefault(); return;
      }
      if ((k === 'ArrowLeft' || k === 'ArrowRight') && e.target.type !== 'range') {
        var i = views.indexOf(v.dataset.view);
        if (e.target.getAttribute('role') === 'tab') {
          choose(views[(i + (k === 'ArrowRight' ? 1 : 3)) % 4]);
          v.querySelector('[role=tab][data-view=' + v.dataset.view + ']').focus();
        } else if (!range.disabled) {
          range.value = Math.max(0, Math.min(100, +range.value + (k === 'ArrowRight' ? 5 : -5))); draw();
        }
        e.preventDefault();
      }
    });
    draw();
  }
  document.querySelectorAll('.views').forEach(setup);
})();
)JS";
}

std::string report_views(const std::string& name, const std::string& golden, const std::string& fresh,
                         const std::string& heatmap) {
  const std::string n = xml_escape(name);
  auto tab = [&](const char* view, const char* label, bool on) {
    return std::string("<button type=\"button\" role=\"tab\" data-view=\"") + view + "\" aria-selected=\"" +
           (on ? "true" : "false") + "\" tabindex=\"" + (on ? "0" : "-1") + "\">" + label + "</button>";
  };
  return "<div class=\"views\" data-view=\"slide\" tabindex=\"0\" aria-label=\"compare views of " + n + "\">"
         "<div role=\"tablist\" aria-label=\"view\">" + tab("slide", "1 slide", true) + tab("blend", "2 blend", false) +
         tab("toggle", "3 toggle", false) + tab("error", "4 error map", false) + "</div>"
         "<label class=\"hint\">position <input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"divider or blend of " +
         n + "\"></label> <span class=\"hint showing\"></span>"
         "<div><div class=\"stage\"><img class=\"bottom\" src=\"" + xml_escape(golden) + "\" alt=\"golden\">"
         "<img class=\"top\" src=\"" + xml_escape(fresh) + "\" alt=\"new\"><div class=\"divider\"></div></div>"
         "<div class=\"errormap\">" + (heatmap.empty() ? std::string("(no error map)") : "<img class=\"map\" src=\"" + xml_escape(heatmap) + "\" alt=\"error map\">") +
         "</div></div><div class=\"hint\">keys: 1-4 view, Left/Right divider or blend, Space/T toggle</div></div>\n";
}

}  // namespace vkphong::regress
