// The HTTP routes of `holdfast serve` (SPEC section 5, README "Browser"): the JSON API under
// /api/ and the page. Every handler answers, whatever the request: bad input is 400 with the
// command line's one-line message as {"error": ...}, an unknown name 404, a body over its limit
// 413, too many jobs 429, anything else 500 with the error; no exception leaves a handler.
#pragma once

#include "serve/job_table.h"
#include "serve/model_catalog.h"
#include "serve/run_catalog.h"
#include "serve/static_files.h"

#include <atomic>
#include <cstddef>

namespace httplib {
class Server;
}

namespace holdfast::serve {

struct Services {
  ModelCatalog& models;
  RunCatalog& runs;
  JobTable& jobs;
  const StaticFiles& files;
  std::size_t max_body_bytes = 1u << 20;   // every body but an upload's
  const std::atomic<bool>* stopping = nullptr;  // set while the server stops: long requests end
  std::string first_model;                      // marked "first" in the model list (ServeOptions)
  std::string first_settings;                   // the page's settings for it, as a URL query
};

void add_routes(httplib::Server& server, Services& services);

}  // namespace holdfast::serve
