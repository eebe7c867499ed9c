#include "serve/model_catalog.h"

#include "serve/http_error.h"
#include "serve/safe_path.h"

#include <holdfast/errors.h>
#include <holdfast/model_io.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace holdfast::serve {
namespace fs = std::filesystem;

namespace {

const std::string kUploads = "uploads/";

// A private folder for uploads (mode 0700, from mkdtemp), so that no other user reads or
// replaces what was sent.
fs::path make_upload_folder() {
  std::error_code error;
  fs::path base = fs::temp_directory_path(error);
  if (error) base = "/tmp";
  std::string pattern = (base / "holdfast-serve-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary folder for uploads under " + base.string());
  }
  return pattern;
}

// The message of a file that does not load, naming the model as the request did rather than
// the server's folders.
InputError renamed(const InputError& error, const std::string& name) {
  return InputError(name, error.line(), error.problem());
}

}  // namespace

bool is_model_file_name(const std::string& name) {
  static const std::set<std::string> known{"xy", "csv", "off", "obj", "ply", "stl", "om"};
  return known.count(file_extension(name)) > 0;
}

ModelCatalog::ModelCatalog(std::vector<fs::path> folders, CatalogLimits limits)
    : folders_(std::move(folders)), limits_(limits), upload_folder_(make_upload_folder()) {}

ModelCatalog::~ModelCatalog() {
  std::error_code error;
  fs::remove_all(upload_folder_, error);
}

fs::path ModelCatalog::resolve(const std::string& name) {
  const auto is_file = [](const fs::path& path) {
    std::error_code error;
    return fs::is_regular_file(path, error);
  };
  if (name.compare(0, kUploads.size(), kUploads) == 0) {
    const auto path = resolve_inside(upload_folder_, name.substr(kUploads.size()));
    if (path && is_file(*path)) return *path;
    throw not_found("no uploaded model '" + name + "'");
  }
  if (is_model_file_name(name)) {
    for (const auto& folder : folders_) {
      const auto path = resolve_inside(folder, name);
      if (path && is_file(*path)) return *path;
    }
  }
  throw unknown_model(name);
}

// Named as the command line names a file it cannot find, with what there is instead (the first
// few names: a server may hold hundreds).
HttpError ModelCatalog::unknown_model(const std::string& name) {
  constexpr std::size_t kNamesShown = 12;
  std::string names;
  const nlohmann::json served = list();
  for (std::size_t i = 0; i < served.size() && i < kNamesShown; ++i) {
    names += (i == 0 ? "" : ", ") + served[i]["name"].get<std::string>();
  }
  if (served.size() > kNamesShown) names += fmt::format(" and {} more", served.size() - kNamesShown);
  return not_found("unknown model '" + name + "' (the server has: " + (names.empty() ? "none" : names) + ")");
}

std::shared_ptr<const Model> ModelCatalog::load(const std::string& name, const fs::path& path) {
  std::error_code error;
  const auto size = fs::file_size(path, error);
  const auto time = fs::last_write_time(path, error);
  if (error) throw not_found("no model '" + name + "'");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = loaded_.find(path.string());
    if (it != loaded_.end() && it->second.size == size && it->second.time == time) {
      if (!it->second.model) throw InputError(it->second.error);
      return it->second.model;
    }
  }
  Loaded loaded{size, time, nullptr, "", name};
  if (size > limits_.max_model_file_bytes) {
    loaded.error = fmt::format("{}: {} bytes, more than the server reads ({})", name, size, limits_.max_model_file_bytes);
  } else {
    // Read outside the lock: a large mesh must not hold up the other requests.
    try {
      Model model = load_model(path.string());
      model.rename(name);  // its messages name it as served, never by the server's path
      loaded.model = std::make_shared<const Model>(std::move(model));
    } catch (const InputError& bad) {
      loaded.error = renamed(bad, name).what();
    } catch (const std::invalid_argument& bad) {
      loaded.error = bad.what();
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  loaded_[path.string()] = loaded;
  if (!loaded.model) throw InputError(loaded.error);
  return loaded.model;
}

nlohmann::json ModelCatalog::list() {
  std::map<std::string, fs::path> files;  // name -> path; the first folder wins
  const auto add_folder = [&files](const fs::path& folder, const std::string& prefix) {
    for_each_below(folder, 8, [&](const fs::directory_entry& entry) {
      std::error_code kind_error;
      if (!entry.is_regular_file(kind_error)) return;
      const std::string name = prefix + entry.path().lexically_relative(folder).generic_string();
      if (!is_model_file_name(name) || files.count(name)) return;
      // Listed only when a request for the name would find it: a link out of the folder is not.
      if (is_inside(folder, entry.path())) files.emplace(name, entry.path());
    });
  };
  for (const auto& folder : folders_) add_folder(folder, "");
  add_folder(upload_folder_, kUploads);

  nlohmann::json list = nlohmann::json::array();
  for (const auto& [name, path] : files) {
    try {
      const auto model = load(name, path);
      list.push_back({{"name", name}, {"dimension", model->dimension()}, {"element_count", model->element_count()}});
    } catch (const std::exception&) {
      // Not a readable model (a contacts file with a model's extension, an open mesh): not listed.
    }
  }
  return list;
}

api::ModelSource ModelCatalog::get(const std::string& name, int refine) {
  const fs::path path = resolve(name);
  const auto model = load(name, path);
  if (refine < 0 || refine > 12) throw std::invalid_argument("--refine must be from 0 to 12, got " + std::to_string(refine));
  api::ModelSource source{model, name, 0};
  if (refine == 0) return source;
  const double factor = std::pow(model->dimension() == 2 ? 2.0 : 4.0, refine);
  if (model->element_count() * factor > static_cast<double>(limits_.max_elements)) {
    throw std::invalid_argument(fmt::format("{}: --refine {} would make {:.3g} elements (the server takes at most {})",
                                            name, refine, model->element_count() * factor, limits_.max_elements));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = refined_.find({path.string(), refine});
    // A refinement belongs to the model as loaded now: a file changed since is refined again.
    if (it != refined_.end() && it->second.base == model) source.model = it->second.model;
  }
  if (source.model == model) {
    auto refined = std::make_shared<const Model>(holdfast::refine(*model, refine));  // outside the lock
    std::lock_guard<std::mutex> lock(mutex_);
    if (refined_.size() >= 16) refined_.clear();  // bounded: refined meshes are large
    refined_[{path.string(), refine}] = Refined{model, refined};
    source.model = refined;
  }
  source.refine = refine;
  return source;
}

nlohmann::json ModelCatalog::upload(const std::string& file_name, const std::string& content) {
  // The name as sent, not its last part: a name with a folder in it is refused, not reinterpreted.
  const std::string base = file_name;
  const bool plain = !base.empty() && base.size() <= 128 && base[0] != '.' &&
                     std::all_of(base.begin(), base.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
                     });
  if (!plain) {
    throw std::invalid_argument("an uploaded file's name has letters, digits, '.', '-' and '_' only, got '" +
                                file_name + "'");
  }
  if (!is_model_file_name(base)) {
    throw std::invalid_argument("'" + base + "' is not a model file (.xy .csv .off .obj .ply .stl .om)");
  }
  if (content.size() > limits_.max_upload_bytes) {
    throw HttpError(413, fmt::format("an upload is at most {} bytes, got {}", limits_.max_upload_bytes, content.size()));
  }
  const fs::path path = upload_folder_ / base;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t count = 0;
    std::error_code error;
    for (fs::directory_iterator it(upload_folder_, error), end; !error && it != end; it.increment(error)) ++count;
    if (count >= limits_.max_uploads && !fs::exists(path)) {
      throw HttpError(413, fmt::format("the server keeps at most {} uploads", limits_.max_uploads));
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (!out) throw std::runtime_error("cannot write the upload");
    loaded_.erase(path.string());
    for (auto it = refined_.begin(); it != refined_.end();) {
      it = it->first.first == path.string() ? refined_.erase(it) : std::next(it);
    }
  }
  const std::string name = kUploads + base;
  try {
    const auto model = load(name, path);
    return {{"name", name}, {"dimension", model->dimension()}, {"element_count", model->element_count()}};
  } catch (...) {
    std::error_code error;
    fs::remove(path, error);
    std::lock_guard<std::mutex> lock(mutex_);
    loaded_.erase(path.string());
    throw;
  }
}

}  // namespace holdfast::serve
