#include "serve/safe_path.h"

#include <system_error>

namespace holdfast::serve {
namespace fs = std::filesystem;

namespace {

std::optional<fs::path> resolved(const fs::path& path) {
  std::error_code error;
  fs::path result = fs::weakly_canonical(path, error);
  if (error) return std::nullopt;
  return result;
}

}  // namespace

bool is_inside(const fs::path& root, const fs::path& path) {
  const auto base = resolved(root);
  const auto full = resolved(path);
  if (!base || !full) return false;
  // Component by component: /data/models-extra is not inside /data/models, as a text prefix
  // comparison would say.
  auto b = base->begin();
  auto p = full->begin();
  for (; b != base->end(); ++b, ++p) {
    if (b->empty() && std::next(b) == base->end()) break;  // a trailing separator
    if (p == full->end() || *b != *p) return false;
  }
  return true;
}

std::optional<fs::path> resolve_inside(const fs::path& root, const std::string& name) {
  // Refused before touching the file system: nothing that names a parent or starts elsewhere
  // is a name of a served file, whatever the links say.
  if (name.empty() || name.size() > 4096 || name.find('\0') != std::string::npos) return std::nullopt;
  const fs::path relative(name);
  if (relative.is_absolute() || relative.has_root_name() || relative.has_root_directory()) return std::nullopt;
  for (const auto& part : relative) {
    if (part == "..") return std::nullopt;
  }
  const auto full = resolved(root / relative);
  if (!full || !is_inside(root, *full)) return std::nullopt;
  return full;
}

void for_each_below(const fs::path& folder, int max_depth, const std::function<void(const fs::directory_entry&)>& visit) {
  std::error_code error;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, error), end;
  for (; !error && it != end; it.increment(error)) {
    if (it.depth() > max_depth) {
      it.disable_recursion_pending();
      continue;
    }
    visit(*it);
  }
}

}  // namespace holdfast::serve
