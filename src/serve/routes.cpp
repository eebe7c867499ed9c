#include "serve/routes.h"

#include "serve/content_types.h"
#include "serve/element_maps.h"
#include "serve/http_error.h"
#include "serve/model_view.h"
#include "serve/request_json.h"
#include "serve/result_picture.h"

#include <api/search.h>

#include <holdfast/element_graph.h>
#include <holdfast/errors.h>
#include <holdfast/model.h>
#include <holdfast/parallel.h>

#include <fmt/format.h>
#include <httplib.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <new>
#include <optional>
#include <sstream>

namespace holdfast::serve {
namespace {

using nlohmann::json;

std::string dumped(const json& value) {
  // Texts from requests may not be UTF-8; replaced rather than thrown on.
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

void send(httplib::Response& response, const json& body, int status = 200) {
  response.status = status;
  response.set_header("Cache-Control", "no-store");
  response.set_content(dumped(body), kJsonType);
}

void send_error(httplib::Response& response, int status, const std::string& message) {
  send(response, json{{"error", message}}, status);
}

using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;
// A route that takes a body: the body read by the route itself (read_body).
using BodyHandler = std::function<void(const httplib::Request&, const std::string& body, httplib::Response&)>;

// What a route's exception means as an answer: its status and message; none when `handle`
// returned. The one place that turns exceptions into answers.
struct Refusal {
  int status;
  std::string message;
};
std::optional<Refusal> refusal_of(const std::function<void()>& handle) {
  try {
    handle();
    return std::nullopt;
  } catch (const HttpError& error) {
    return Refusal{error.status(), error.what()};
  } catch (const InputError& error) {
    return Refusal{400, error.what()};
  } catch (const std::invalid_argument& error) {
    return Refusal{400, error.what()};
  } catch (const json::exception& error) {
    // A member of the wrong type read from a body.
    return Refusal{400, "bad request: " + plain_message(error)};
  } catch (const std::bad_alloc&) {
    return Refusal{500, "out of memory"};
  } catch (const std::exception& error) {
    return Refusal{500, std::string("internal error: ") + error.what()};
  } catch (...) {
    return Refusal{500, "internal error"};
  }
}

// `handle` run, its refusal (if any) sent as the JSON error answer.
void answer_errors(httplib::Response& response, const std::function<void()>& handle) {
  if (const auto refusal = refusal_of(handle)) send_error(response, refusal->status, refusal->message);
}

Handler guarded(Handler handler) {
  return [handler = std::move(handler)](const httplib::Request& request, httplib::Response& response) {
    answer_errors(response, [&] { handler(request, response); });
  };
}

// The body, read here rather than by httplib, whose own reading parses a body sent as
// application/x-www-form-urlencoded (what curl -d and --data-binary send by default) and refuses
// it past a compiled-in 8 KB. The whole body is read (the connection stays usable); past
// `max_body` it is refused, with `past_limit` (what to do instead) after the sizes.
std::string read_body(const httplib::Request& request, const httplib::ContentReader& reader, std::size_t max_body,
                      const std::string& past_limit) {
  if (request.is_multipart_form_data()) {
    throw std::invalid_argument("a multipart form (curl -F) is not taken: send the file's bytes as the body "
                                "(curl --data-binary @FILE)");
  }
  std::string body;
  std::size_t size = 0;
  const bool read = reader([&](const char* data, std::size_t length) {
    size += length;
    if (size <= max_body) body.append(data, length);
    return true;
  });
  // httplib refuses a declared length past its own cap (the largest of our limits) unread.
  const auto declared = request.get_header_value<std::uint64_t>("Content-Length");
  if (size > max_body || declared > max_body) {
    throw HttpError(413, fmt::format("a request body is at most {} bytes here, got {}{}", max_body,
                                     std::max<std::uint64_t>(size, declared), past_limit));
  }
  if (!read) throw std::invalid_argument("the request body could not be read");
  return body;
}

httplib::Server::HandlerWithContentReader guarded(BodyHandler handler, std::size_t max_body,
                                                  std::string past_limit = "") {
  return [handler = std::move(handler), max_body, past_limit](const httplib::Request& request,
                                                              httplib::Response& response,
                                                              const httplib::ContentReader& reader) {
    answer_errors(response, [&] { handler(request, read_body(request, reader, max_body, past_limit), response); });
  };
}

// A whole number >= 0 from the query, or `fallback` when absent.
int query_int(const httplib::Request& request, const std::string& key, int fallback) {
  if (!request.has_param(key.c_str())) return fallback;
  const std::string text = request.get_param_value(key.c_str());
  const json value = json::parse(text, nullptr, false);
  if (value.is_discarded() || !value.is_number_integer() || value.get<long long>() < 0 ||
      value.get<long long>() > 1'000'000'000) {
    throw std::invalid_argument("--" + key + ": '" + text + "' is not a whole number >= 0");
  }
  return value.get<int>();
}

std::optional<int> optional_query_int(const httplib::Request& request, const std::string& key) {
  if (!request.has_param(key.c_str())) return std::nullopt;
  return query_int(request, key, 0);
}

int required_query_int(const httplib::Request& request, const std::string& key) {
  if (!request.has_param(key.c_str())) throw std::invalid_argument("the request names no " + key + " (?" + key + "=E, an element id)");
  return query_int(request, key, 0);
}

std::string query_text(const httplib::Request& request, const std::string& key, const std::string& fallback) {
  return request.has_param(key.c_str()) ? request.get_param_value(key.c_str()) : fallback;
}

// "refine" of a body: a whole number (or its text), 0 when absent.
int body_refine(const json& body) {
  const auto it = body.find("refine");
  if (it == body.end() || it->is_null()) return 0;
  const std::string text = setting_text(*it, "refine");
  const json value = json::parse(text, nullptr, false);
  if (value.is_discarded() || !value.is_number_integer()) {
    throw std::invalid_argument("--refine: '" + text + "' is not a whole number");
  }
  const auto level = value.get<long long>();
  if (level < 0 || level > 12) throw std::invalid_argument("--refine must be from 0 to 12, got " + text);
  return static_cast<int>(level);
}

// Q1 and the ids as the command line's text prints them (ten significant digits, ids
// space-separated), so that the page shows exactly what `holdfast search` shows.
void add_texts(json& result) {
  if (result.contains("q1") && result["q1"].is_number()) result["q1_text"] = fmt::format("{:.10g}", result["q1"].get<double>());
  if (result.contains("elements") && result["elements"].is_array()) {
    std::string ids;
    for (const auto& id : result["elements"]) ids += (ids.empty() ? "" : " ") + id.dump();
    result["elements_text"] = ids;
  }
}

std::vector<Contact> body_contacts(const json& value, int dimension) {
  if (!value.is_array()) throw std::invalid_argument("--contacts: expected a list of contacts");
  std::vector<Contact> contacts;
  for (const auto& item : value) {
    std::vector<double> numbers;
    if (item.is_object() && item.contains("point") && item.contains("normal")) {
      for (const auto& x : item.at("point")) numbers.push_back(x.get<double>());
      for (const auto& x : item.at("normal")) numbers.push_back(x.get<double>());
    } else if (item.is_array()) {
      for (const auto& x : item) numbers.push_back(x.get<double>());
    }
    if (numbers.size() != static_cast<std::size_t>(2 * dimension)) {
      throw std::invalid_argument(fmt::format("contacts[{}]: a contact of a {}D model is {} numbers (point, inward "
                                              "normal) or {{point, normal}}, got {}",
                                              contacts.size(), dimension, 2 * dimension, dumped(item)));
    }
    Contact contact;
    contact.point = Eigen::Vector3d::Zero();
    contact.normal = Eigen::Vector3d::Zero();
    // A result's contacts name their host element ({element, point, normal}): kept for pictures.
    if (item.is_object() && item.contains("element") && item["element"].is_number_integer()) {
      contact.element = item["element"].get<int>();
    }
    for (int i = 0; i < dimension; ++i) {
      contact.point[i] = numbers[i];
      contact.normal[i] = numbers[dimension + i];
    }
    contacts.push_back(contact);
  }
  return contacts;
}

// A search's model and settings, checked now by the same declarations the search uses: a refusal
// is the request's 400 (404 for an unknown model), not a job that failed.
struct SearchBody {
  api::ModelSource source;
  api::Request settings;
  api::SearchRequest parsed;
};

SearchBody checked_search(Services& services, const json& body, bool needs_points = true) {
  SearchBody search{services.models.get(required_text(body, "model"), body_refine(body)), to_request(body, {"model", "refine"}), {}};
  if (needs_points && !search.settings.count("points")) throw std::invalid_argument("--points is required");
  search.parsed = api::parse_search_request(search.settings);
  // Callers share the server's cores: a search takes at most one thread per core it may run on.
  if (const int cores = thread_count(0); search.parsed.run.threads > cores) {
    throw std::invalid_argument(fmt::format("--threads: at most {} on this server (its cores), got {}", cores,
                                            search.parsed.run.threads));
  }
  return search;
}

void serve_file(const StaticFiles& files, const httplib::Request& request, httplib::Response& response) {
  const auto file = files.find(request.path);
  if (!file) throw not_found("no page " + request.path);
  std::ifstream in(file->path, std::ios::binary);
  if (!in) {
    throw not_found(file->path.string() + " is missing" +
                    (file->package == "holdfast" ? std::string() : " (install " + file->package + ")"));
  }
  std::ostringstream content;
  content << in.rdbuf();
  response.set_header("Cache-Control", "no-cache");
  response.set_content(content.str(), file->content_type.c_str());
}

}  // namespace

void add_routes(httplib::Server& server, Services& services) {
  const std::size_t limit = services.max_body_bytes;
  const std::size_t upload_limit = services.models.limits().max_upload_bytes;
  Services* s = &services;

  server.Get("/api/models", guarded([s](const httplib::Request&, httplib::Response& response) {
               json list = s->models.list();
               for (auto& model : list) {
                 if (model["name"] != s->first_model) continue;
                 model["first"] = true;
                 model["first_settings"] = s->first_settings;
               }
               send(response, list);
             }));
  // An upload: the file's bytes as the body, its name in ?name=.
  server.Post("/api/models", guarded([s](const httplib::Request& request, const std::string& content, httplib::Response& response) {
                send(response, s->models.upload(query_text(request, "name", ""), content));
              }, upload_limit, ": a larger model (a scan) is served from its folder, holdfast serve --models DIR"));
  server.Get(R"(/api/models/(.+))", guarded([s](const httplib::Request& request, httplib::Response& response) {
               send(response, model_view(s->models.get(request.matches[1], query_int(request, "refine", 0))));
             }));
  server.Get("/api/distances", guarded([s](const httplib::Request& request, httplib::Response& response) {
               const auto source = s->models.get(query_text(request, "model", ""), query_int(request, "refine", 0));
               send(response, distance_map(*source.model, required_query_int(request, "from"),
                                           query_text(request, "neighborhood", to_string(Neighborhood::extended)),
                                           query_text(request, "distance", to_string(DistanceKind::euclidean))));
             }));
  server.Get("/api/sampling", guarded([s](const httplib::Request& request, httplib::Response& response) {
               const auto source = s->models.get(query_text(request, "model", ""), query_int(request, "refine", 0));
               send(response, sampling_order(*source.model, optional_query_int(request, "start"),
                                             query_text(request, "neighborhood", to_string(Neighborhood::extended)),
                                             query_text(request, "distance", to_string(DistanceKind::euclidean))));
             }));
  server.Post("/api/contribution", guarded([s](const httplib::Request&, const std::string& text, httplib::Response& response) {
                const json body = parse_body(text);
                const auto source = s->models.get(required_text(body, "model"), body_refine(body));
                const auto elements = element_ids(body.value("elements", json::array()), "elements");
                const auto settings = to_request(body, {"model", "refine", "elements"});
                send(response, contribution_map(source, elements, settings, s->stopping));
              }, limit));
  server.Post("/api/evaluate", guarded([s](const httplib::Request&, const std::string& text, httplib::Response& response) {
                const json body = parse_body(text);
                const auto source = s->models.get(required_text(body, "model"), body_refine(body));
                const auto settings = to_request(body, {"model", "refine", "elements", "contacts"});
                json result;
                if (body.contains("contacts") && !body["contacts"].is_null()) {
                  if (body.contains("elements")) throw std::invalid_argument("give --elements or --contacts, not both");
                  result = api::evaluate_contacts(source, body_contacts(body["contacts"], source.model->dimension()),
                                                  settings);
                } else {
                  if (!body.contains("elements")) throw std::invalid_argument("--elements or --contacts is required");
                  result = api::evaluate(source, element_ids(body["elements"], "elements"), settings);
                }
                add_texts(result);
                send(response, result);
              }, limit));
  server.Post("/api/picture", guarded([s](const httplib::Request&, const std::string& text, httplib::Response& response) {
                const json body = parse_body(text);
                const auto source = s->models.get(required_text(body, "model"), body_refine(body));
                if (!body.contains("contacts")) throw std::invalid_argument("--contacts is required");
                const auto contacts = body_contacts(body["contacts"], source.model->dimension());
                const PictureFile picture =
                    result_picture(source, contacts, to_request(body, {"model", "refine", "contacts"}));
                response.set_header("Cache-Control", "no-store");
                response.set_header("Content-Disposition", "attachment; filename=\"picture." + picture.extension + "\"");
                response.set_content(picture.text, picture.content_type.c_str());
              }, limit));
  // A search's body checked as /api/search checks it, with the model, and nothing run: the page
  // checks the settings its URL gives before it takes them. A URL may show a model without
  // naming points: its settings are then checked as for one point. The verdict is the answer
  // (200), a refusal with the status /api/search would give: a browser logs no failed request.
  server.Post("/api/search/check", guarded([s](const httplib::Request&, const std::string& text, httplib::Response& response) {
                const json body = parse_body(text);
                const auto refusal = refusal_of([&] {
                  SearchBody search = checked_search(*s, body, /*needs_points=*/false);
                  search.parsed.case_settings.points = std::max(search.parsed.case_settings.points, 1);
                  (void)search.parsed.case_settings.problem(search.source.model, search.source.refine);
                });
                if (!refusal) {
                  send(response, json{{"accepted", true}});
                } else {
                  send(response, json{{"accepted", false}, {"status", refusal->status}, {"error", refusal->message}});
                }
              }, limit));
  server.Post("/api/search", guarded([s](const httplib::Request&, const std::string& text, httplib::Response& response) {
                const SearchBody search = checked_search(*s, parse_body(text));
                const std::string id = s->jobs.start([source = search.source, settings = search.settings](const api::RunCallbacks& callbacks) {
                  json result = api::search(source, settings, callbacks);
                  add_texts(result);
                  return result;
                });
                // What depends on the model (points, candidates) is checked as the search begins:
                // a refusal there comes back as this request's 400 too.
                s->jobs.wait_started(id, 1.0);
                if (const auto refusal = s->jobs.input_failure(id)) {
                  s->jobs.forget(id);
                  throw std::invalid_argument(*refusal);
                }
                send(response, json{{"job", id}});
              }, limit));
  server.Get(R"(/api/jobs/([^/]+))", guarded([s](const httplib::Request& request, httplib::Response& response) {
               const auto status = s->jobs.status(request.matches[1]);
               if (!status) throw not_found("no job " + std::string(request.matches[1]));
               send(response, *status);
             }));
  server.Delete(R"(/api/jobs/([^/]+))", guarded([s](const httplib::Request& request, httplib::Response& response) {
                  if (!s->jobs.cancel(request.matches[1])) throw not_found("no job " + std::string(request.matches[1]));
                  send(response, *s->jobs.status(request.matches[1]));
                }));
  server.Get("/api/solvers", guarded([](const httplib::Request&, httplib::Response& response) {
               json catalogue = api::solvers();
               // Which of the case's settings POST /api/evaluate takes (the contact's; a search's
               // points, measure... are refused there): the page sends only these with a set.
               json names = json::array();
               for (const auto& setting : CaseSettings::contact_declaration().settings()) names.push_back(setting.name);
               catalogue["evaluate_settings"] = names;
               send(response, catalogue);
             }));
  server.Get("/api/runs", guarded([s](const httplib::Request&, httplib::Response& response) {
               send(response, s->runs.list());
             }));
  server.Get(R"(/api/runs/(.+))", guarded([s](const httplib::Request& request, httplib::Response& response) {
               send(response, s->runs.get(request.matches[1]));
             }));

  // The page, by a fixed table (static_files.h).
  server.Get(R"(/|/index\.html|/[a-z]+\.js|/style\.css|/static/[A-Za-z.]+)",
             guarded([s](const httplib::Request& request, httplib::Response& response) {
               serve_file(s->files, request, response);
             }));

  // What no route matched, and what httplib refused itself (a body over its limit): JSON too.
  server.set_error_handler([](const httplib::Request& request, httplib::Response& response) {
    if (!response.body.empty()) return;
    const std::string message = response.status == 404   ? "no route " + request.method + " " + request.path
                                : response.status == 413 ? "the request body is too large"
                                : response.status == 405 ? "method not allowed"
                                                         : "bad request";
    send(response, json{{"error", message}}, response.status);
  });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& response, std::exception_ptr) {
    send_error(response, 500, "internal error");
  });
}

}  // namespace holdfast::serve
