#include "serve/static_files.h"

#include "serve/content_types.h"

#include <system_error>

namespace holdfast::serve {
namespace fs = std::filesystem;

namespace {

bool is_file(const fs::path& path) {
  std::error_code error;
  return !path.empty() && fs::is_regular_file(path, error);
}

// The path configured at build time, else the Debian package's usual place (a build made before
// the package was installed), else the configured one (reported missing when asked for).
fs::path script(const char* configured, const fs::path& debian) {
  if (is_file(configured)) return configured;
  if (is_file(debian)) return debian;
  return configured;
}

}  // namespace

fs::path default_page_folder() {
  if (is_file(fs::path(HOLDFAST_SERVE_PAGE_DIR) / "index.html")) return HOLDFAST_SERVE_PAGE_DIR;
  return HOLDFAST_SERVE_INSTALLED_PAGE_DIR;
}

StaticFiles::StaticFiles(fs::path page_folder)
    : page_folder_(page_folder.empty() ? default_page_folder() : std::move(page_folder)) {
  const std::string js = kJavaScriptType;
  table_["/"] = {page_folder_ / "index.html", "text/html; charset=utf-8", "holdfast"};
  table_["/index.html"] = table_["/"];
  for (const char* script : {"app.js", "form.js", "view.js", "logs.js"}) {  // the page's, in index.html's order
    table_[std::string("/") + script] = {page_folder_ / script, js, "holdfast"};
  }
  table_["/style.css"] = {page_folder_ / "style.css", "text/css; charset=utf-8", "holdfast"};
  table_["/static/three.min.js"] = {
      script(HOLDFAST_SERVE_THREE_JS, "/usr/share/javascript/three/build/three.min.js"), js, "libjs-three"};
  table_["/static/OrbitControls.js"] = {
      script(HOLDFAST_SERVE_ORBIT_CONTROLS_JS, "/usr/share/javascript/three/examples/js/controls/OrbitControls.js"),
      js, "libjs-three"};
  table_["/static/chart.min.js"] = {script(HOLDFAST_SERVE_CHART_JS, "/usr/share/javascript/chart.js/chart.min.js"),
                                    js, "libjs-chart.js"};
}

std::optional<StaticFile> StaticFiles::find(const std::string& url) const {
  const auto it = table_.find(url);
  if (it == table_.end()) return std::nullopt;
  return it->second;
}

}  // namespace holdfast::serve
