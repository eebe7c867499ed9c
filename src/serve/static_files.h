// The page and its scripts. A fixed table maps each URL to one file: the page's own files from
// its folder (the source folder configured at build time, else the installed copy) and three.js,
// OrbitControls and Chart.js from the Debian packages' folders. No part of a request's path is
// joined to a folder, so nothing else can be read through it.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace holdfast::serve {

struct StaticFile {
  std::filesystem::path path;
  std::string content_type;
  std::string package;  // the Debian package that provides it, for the message when it is missing
};

class StaticFiles {
 public:
  // `page_folder` empty: the configured folder.
  explicit StaticFiles(std::filesystem::path page_folder = {});

  // The file served at `url` ("/", "/app.js", "/static/three.min.js", ...), or empty.
  std::optional<StaticFile> find(const std::string& url) const;

  const std::map<std::string, StaticFile>& table() const { return table_; }
  const std::filesystem::path& page_folder() const { return page_folder_; }

 private:
  std::filesystem::path page_folder_;
  std::map<std::string, StaticFile> table_;
};

// The page's folder: HOLDFAST_SERVE_PAGE_DIR when it exists, else the installed one.
std::filesystem::path default_page_folder();

}  // namespace holdfast::serve
