// The models a server offers: every readable model file under its --models folders (names
// relative to their folder, the first folder winning a name given twice) and the files uploaded
// to it (named "uploads/FILE", kept in a temporary folder removed with the catalogue). Loaded
// models are cached, so that listing and drawing do not read a file twice; a file that changed
// (size or time) is read again.
#pragma once

#include "serve/http_error.h"

#include <api/requests.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace holdfast::serve {

struct CatalogLimits {
  std::size_t max_model_file_bytes = 64u << 20;  // larger files are not listed
  std::size_t max_upload_bytes = 8u << 20;
  std::size_t max_uploads = 32;                  // files kept at once; more are refused (413)
  long long max_elements = 2'000'000;            // after refinement
};

class ModelCatalog {
 public:
  ModelCatalog(std::vector<std::filesystem::path> folders, CatalogLimits limits = {});
  ~ModelCatalog();  // removes the uploads' folder
  ModelCatalog(const ModelCatalog&) = delete;
  ModelCatalog& operator=(const ModelCatalog&) = delete;

  // [{name, dimension, element_count}], by name, of every model file that loads.
  nlohmann::json list();

  // The model `name` refined `refine` times, named `name` in results. Throws HttpError 404
  // for a name that is not a served model file, InputError / std::invalid_argument (400) for
  // one that does not load or a refinement past the element limit.
  api::ModelSource get(const std::string& name, int refine = 0);

  // Stores `content` as "uploads/<file name>" (the name's last part, letters, digits, '.', '-'
  // and '_' only, with a model extension), loads it and returns its listing entry. A file that
  // does not load is removed again and refused (400); past the limits, 413.
  nlohmann::json upload(const std::string& file_name, const std::string& content);

  const std::filesystem::path& upload_folder() const { return upload_folder_; }
  const CatalogLimits& limits() const { return limits_; }

 private:
  struct Loaded {
    std::uintmax_t size = 0;
    std::filesystem::file_time_type time;
    std::shared_ptr<const Model> model;  // null when the file does not load
    std::string error;
    std::string name;  // as served
  };
  std::filesystem::path resolve(const std::string& name);  // throws unknown_model(name)
  HttpError unknown_model(const std::string& name);
  std::shared_ptr<const Model> load(const std::string& name, const std::filesystem::path& path);

  std::vector<std::filesystem::path> folders_;
  CatalogLimits limits_;
  std::filesystem::path upload_folder_;
  std::mutex mutex_;
  std::map<std::string, Loaded> loaded_;  // by resolved path
  struct Refined {
    std::shared_ptr<const Model> base, model;  // the model as loaded, and refined
  };
  std::map<std::pair<std::string, int>, Refined> refined_;  // by path and level
};

// True for the extensions the readers know (.xy .csv .off .obj .ply .stl .om).
bool is_model_file_name(const std::string& name);

}  // namespace holdfast::serve
