#include "python_support.h"

#include <holdfast/case_settings.h>
#include <holdfast/result_json.h>
#include <holdfast/text_parsing.h>

#include <pybind11/numpy.h>

#include <unistd.h>

#include <algorithm>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

namespace holdfast::python {
namespace py = pybind11;

namespace {

// numpy.generic (numpy scalars), looked up once and kept for the interpreter's life: a static
// py::object would be released after the interpreter is gone.
PyObject* numpy_generic() {
  static PyObject* generic = py::object(py::module_::import("numpy").attr("generic")).release().ptr();
  return generic;
}

std::string value_text(py::handle value, const std::string& key, bool in_list) {
  if (PyBool_Check(value.ptr())) return value.ptr() == Py_True ? "true" : "false";
  if (PyLong_CheckExact(value.ptr())) {
    int overflow = 0;
    const long long number = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow == 0 && !(number == -1 && PyErr_Occurred())) return std::to_string(number);
    PyErr_Clear();
  }
  if (PyLong_Check(value.ptr())) return py::str(value).cast<std::string>();
  // repr, not str: the shortest text that reads back as the same double. A float's repr is
  // PyOS_double_to_string(x, 'r', 0, Py_DTSF_ADD_DOT_0), called here without the str object.
  if (PyFloat_CheckExact(value.ptr())) {
    char* text = PyOS_double_to_string(PyFloat_AS_DOUBLE(value.ptr()), 'r', 0, Py_DTSF_ADD_DOT_0, nullptr);
    if (text == nullptr) throw py::error_already_set();
    std::string result(text);
    PyMem_Free(text);
    return result;
  }
  if (PyFloat_Check(value.ptr())) return py::repr(value).cast<std::string>();
  if (PyUnicode_Check(value.ptr())) return value.cast<std::string>();
  if (PyObject_IsInstance(value.ptr(), numpy_generic()) == 1) return value_text(value.attr("item")(), key, in_list);
  if (py::isinstance<py::array>(value)) {
    const auto dimensions = py::array::ensure(value).ndim();
    if (dimensions > 2 || (dimensions == 2 && in_list)) {
      throw py::type_error(key + ": expected a value, a list of values or a list of rows, got a " +
                           std::to_string(dimensions) + "-D array" + (in_list ? " in a list" : ""));
    }
    return value_text(value.attr("tolist")(), key, in_list);
  }
  auto is_sequence = [](py::handle item) {
    return PyList_Check(item.ptr()) || PyTuple_Check(item.ptr()) || py::isinstance<py::array>(item);
  };
  if (!in_list && is_sequence(value)) {
    // A list of rows (task=[[0, 0, -1], [1, 0, 0]], a 2-D array): the rows' text (join_rows), as
    // the inline form of the settings that take rows reads it.
    bool rows = py::len(value) > 0;
    for (py::handle item : value) rows = rows && is_sequence(item);
    for (py::handle item : value) {
      if (!rows) break;
      for (py::handle inner : py::iterable(py::reinterpret_borrow<py::object>(item))) {
        if (is_sequence(inner)) throw py::type_error(key + ": expected a list of rows of values, got deeper lists");
      }
    }
    std::vector<std::string> items;
    for (py::handle item : value) items.push_back(value_text(item, key, /*in_list=*/!rows));
    if (rows) return join_rows(items);
    std::string text;
    for (std::size_t i = 0; i < items.size(); ++i) text += (i ? "," : "") + items[i];
    return text;
  }
  if (py::hasattr(value, "__fspath__")) {
    return py::module_::import("os").attr("fsdecode")(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
  }
  throw py::type_error(key + ": expected a number, text, True/False or a list of them, got " +
                       py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>());
}

}  // namespace

namespace {

// A value whose text cannot change while the object lives, so that the same object is the same
// text: the immutable exact types (a list can be changed between two calls).
bool immutable(PyObject* value) {
  return value == Py_None || PyFloat_CheckExact(value) || PyLong_CheckExact(value) || PyBool_Check(value) ||
         PyUnicode_CheckExact(value);
}

// A request made before, with the keyword objects and values it was made of (references kept
// while it is cached, so that no other object can take their addresses).
struct CachedRequest {
  std::vector<PyObject*> items;  // key, value, key, value, ... in the keywords' order
  std::shared_ptr<const api::Request> request;
};

// The last requests made of immutable values, newest last; read and written with the GIL. A
// loop that calls evaluate(model, ids, mu=0.5) passes the same keyword and value objects each
// time (the code's constants), and gets the request without its texts made again. No
// destructor releases the references: the interpreter is gone when statics are destroyed.
constexpr std::size_t kCachedRequests = 16;
std::vector<CachedRequest>* cached_requests = new std::vector<CachedRequest>();

bool same_items(const py::dict& settings, const std::vector<PyObject*>& items) {
  if (items.size() != 2 * static_cast<std::size_t>(PyDict_GET_SIZE(settings.ptr()))) return false;
  Py_ssize_t position = 0;
  PyObject* key = nullptr;
  PyObject* value = nullptr;
  for (std::size_t i = 0; PyDict_Next(settings.ptr(), &position, &key, &value); i += 2) {
    if (items[i] != key || items[i + 1] != value) return false;
  }
  return true;
}

bool same_items(PyObject* names, PyObject* const* values, const std::vector<PyObject*>& items) {
  const Py_ssize_t count = names == nullptr ? 0 : PyTuple_GET_SIZE(names);
  if (items.size() != 2 * static_cast<std::size_t>(count)) return false;
  for (Py_ssize_t i = 0; i < count; ++i) {
    if (items[2 * i] != PyTuple_GET_ITEM(names, i) || items[2 * i + 1] != values[i]) return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<const api::Request> cached_request_of(PyObject* names, PyObject* const* values) {
  for (const CachedRequest& cached : *cached_requests) {
    if (same_items(names, values, cached.items)) return cached.request;
  }
  py::dict settings;
  for (Py_ssize_t i = 0; names != nullptr && i < PyTuple_GET_SIZE(names); ++i) {
    if (PyDict_SetItem(settings.ptr(), PyTuple_GET_ITEM(names, i), values[i]) != 0) throw py::error_already_set();
  }
  return cached_request_of(settings);
}

std::shared_ptr<const api::Request> cached_request_of(const py::dict& settings) {
  for (const CachedRequest& cached : *cached_requests) {
    if (same_items(settings, cached.items)) return cached.request;
  }
  auto request = std::make_shared<const api::Request>(request_of(settings));
  CachedRequest entry{{}, request};
  Py_ssize_t position = 0;
  PyObject* key = nullptr;
  PyObject* value = nullptr;
  while (PyDict_Next(settings.ptr(), &position, &key, &value)) {
    if (!PyUnicode_CheckExact(key) || !immutable(value)) return request;  // not cached
    entry.items.push_back(key);
    entry.items.push_back(value);
  }
  for (PyObject* item : entry.items) Py_INCREF(item);
  if (cached_requests->size() == kCachedRequests) {
    for (PyObject* item : cached_requests->front().items) Py_DECREF(item);
    cached_requests->erase(cached_requests->begin());
  }
  cached_requests->push_back(std::move(entry));
  return request;
}

api::Request request_of(const py::dict& settings) {
  api::Request request;
  for (const auto& item : settings) {
    if (item.second.is_none()) continue;
    std::string key;
    if (PyUnicode_Check(item.first.ptr())) {  // keyword names are: without a str object made again
      Py_ssize_t size = 0;
      const char* name = PyUnicode_AsUTF8AndSize(item.first.ptr(), &size);
      if (name == nullptr) throw py::error_already_set();
      key.assign(name, static_cast<std::size_t>(size));
    } else {
      key = py::str(item.first).cast<std::string>();
    }
    // lambda_=2.5: PEP 8's trailing underscore for a name that is a Python keyword.
    if (key.size() > 1 && key.back() == '_') key.pop_back();
    std::replace(key.begin(), key.end(), '_', '-');
    request[key] = value_text(item.second, key, false);
  }
  return request;
}

PyObject* unreadable_file_error(const std::string& file) {
  std::error_code failed;
  const auto status = std::filesystem::status(file, failed);
  if (!std::filesystem::exists(status)) return PyExc_FileNotFoundError;
  if (std::filesystem::is_directory(status)) return PyExc_IsADirectoryError;
  if (::access(file.c_str(), R_OK) != 0) return PyExc_PermissionError;
  return PyExc_OSError;
}

void raise_input_error(const InputError& error) {
  // A file that cannot be opened is an OSError; one that is read but holds bad data (with or
  // without a line) a ValueError.
  const std::string& file = error.unopened_file();
  PyObject* type = file.empty() ? PyExc_ValueError : unreadable_file_error(file);
  if (type == PyExc_OSError) type = PyExc_ValueError;  // readable after all: the data is wrong
  PyErr_SetString(type, error.what());
  throw py::error_already_set();
}

Watch::~Watch() {
  if (type_ == nullptr && value_ == nullptr && traceback_ == nullptr) return;
  py::gil_scoped_acquire gil;
  Py_XDECREF(type_);
  Py_XDECREF(value_);
  Py_XDECREF(traceback_);
}

void Watch::fail_with_current_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (failed_) {
    PyErr_Clear();  // the first error is the one raised
  } else {
    PyErr_Fetch(&type_, &value_, &traceback_);
    failed_ = true;
  }
  cancel_ = true;
}

void Watch::run(const std::function<void()>& work) {
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) {
      lock.unlock();
      if (!failed_) {
        py::gil_scoped_acquire gil;
        // Runs the Python handlers of the signals that came (SIGINT's raises KeyboardInterrupt).
        if (PyErr_CheckSignals() != 0) fail_with_current_error();
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (failure) std::rethrow_exception(failure);
}

void Watch::raise_pending(py::handle result) {
  if (!failed_) return;
  PyErr_NormalizeException(&type_, &value_, &traceback_);
  if (value_ != nullptr && result && !result.is_none()) {
    // The best result so far, as the CLI prints it when interrupted: `except KeyboardInterrupt
    // as e: e.result`.
    if (PyObject_SetAttrString(value_, "result", result.ptr()) != 0) PyErr_Clear();
  }
  if (traceback_ != nullptr) PyException_SetTraceback(value_, traceback_);
  PyErr_Restore(type_, value_, traceback_);
  type_ = value_ = traceback_ = nullptr;
  throw py::error_already_set();
}

// ---------------------------------------------------------------- docstrings

namespace {

std::string wrapped(const std::string& text, int indent, int width = 92) {
  std::istringstream words(text);
  std::string word, line, out;
  const std::string pad(indent, ' ');
  while (words >> word) {
    if (!line.empty() && static_cast<int>(pad.size() + line.size() + 1 + word.size()) > width) {
      out += pad + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += pad + line + "\n";
  return out;
}

// The Python keyword of a setting: '_' for '-', and PEP 8's trailing '_' for a name Python
// reserves (lambda_), which request_of() takes off again.
std::string keyword(const std::string& name) {
  std::string key = name;
  std::replace(key.begin(), key.end(), '-', '_');
  if (py::module_::import("keyword").attr("iskeyword")(key).cast<bool>()) key += "_";
  return key;
}

std::string value_shown(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>().empty() ? "\"\"" : value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "True" : "False";
  if (value.is_null()) return "not set";
  return json_text(value);
}

// One setting: "  max_visited (--max-visited, integer >= 1; default: all)" and its help.
std::string setting_doc(const nlohmann::json& setting) {
  const std::string name = setting.value("name", "");
  std::string line = "  " + keyword(name) + "  (--" + name;
  const std::string kind = setting.value("shape", setting.value("kind", ""));
  if (!kind.empty()) line += ", " + kind;
  if (setting.contains("choices") && setting["choices"].is_array() && !setting["choices"].empty()) {
    std::string choices;
    for (const auto& choice : setting["choices"]) choices += (choices.empty() ? "" : "|") + value_shown(choice);
    line += ": " + choices;
  }
  if (setting.contains("minimum") && !setting["minimum"].is_null()) line += ", min " + value_shown(setting["minimum"]);
  if (setting.contains("maximum") && !setting["maximum"].is_null()) line += ", max " + value_shown(setting["maximum"]);
  if (setting.contains("default")) line += "; default " + value_shown(setting["default"]);
  line += ")\n";
  std::string help = setting.value("help", "");
  if (setting.contains("only_with") && !setting["only_with"].is_null()) {
    const auto& only = setting["only_with"];
    if (only.is_object() && only.contains("setting")) {
      std::string values;
      if (only.contains("values")) {
        for (const auto& v : only["values"]) values += (values.empty() ? "" : " or ") + value_shown(v);
      }
      help += " [only with " + keyword(only.value("setting", "")) + "=" + values + "]";
    }
  }
  return line + wrapped(help, 6);
}

bool is_setting_list(const nlohmann::json& value) {
  if (!value.is_array() || value.empty()) return false;
  for (const auto& item : value) {
    if (!item.is_object() || !item.contains("name") || !item.contains("help")) return false;
  }
  return true;
}

std::string title_of(const std::string& key) {
  std::string title = key;
  std::replace(title.begin(), title.end(), '_', ' ');
  return title;
}

struct Sections {
  std::vector<std::pair<std::string, nlohmann::json>> lists;  // title, settings
};

// Every list of declared settings in api::solvers() but the solvers' own, in its order; the
// case's from its declaration when the listing has none.
Sections sections_of(const nlohmann::json& solvers) {
  Sections sections;
  bool has_case = false;
  for (auto it = solvers.begin(); it != solvers.end(); ++it) {
    if (it.key() == "solvers" || !is_setting_list(it.value())) continue;
    for (const auto& setting : it.value()) has_case = has_case || setting.value("name", "") == "mu";
    sections.lists.emplace_back(title_of(it.key()), it.value());
  }
  if (!has_case) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& setting : CaseSettings::settings()) list.push_back(setting_json(setting));
    sections.lists.insert(sections.lists.begin(), {"case settings", list});
  }
  return sections;
}

// The settings of `sections` whose names are in `only` (all when `only` is empty).
std::string sections_doc(const Sections& sections, const std::set<std::string>& only, const std::set<std::string>& skip = {}) {
  std::string doc;
  for (const auto& [title, list] : sections.lists) {
    std::string body;
    for (const auto& setting : list) {
      const std::string name = setting.value("name", "");
      if ((!only.empty() && !only.count(name)) || skip.count(name)) continue;
      body += setting_doc(setting);
    }
    if (!body.empty()) doc += "\n" + title + ":\n" + body;
  }
  return doc;
}

std::string solvers_doc(const nlohmann::json& solvers) {
  std::string doc;
  if (!solvers.contains("solvers")) return doc;
  for (const auto& solver : solvers["solvers"]) {
    doc += "\nsolver=\"" + solver.value("id", "") + "\": " + solver.value("summary", "") + "\n";
    if (solver.contains("limits") && solver["limits"].is_array() && !solver["limits"].empty()) {
      std::string limits;
      for (const auto& limit : solver["limits"]) limits += (limits.empty() ? "" : ", ") + keyword(limit.get<std::string>());
      doc += wrapped("limits it honours: " + limits, 2);
    }
    if (solver.contains("settings")) {
      for (const auto& setting : solver["settings"]) doc += setting_doc(setting);
    }
  }
  return doc;
}

std::set<std::string> names_of(const std::vector<Setting>& settings) {
  std::set<std::string> names;
  for (const auto& setting : settings) names.insert(setting.name);
  return names;
}

const char* kKeywords =
    "Settings are keyword arguments named as the command line's flags with '_' for '-'\n"
    "(max_visited=300 is --max-visited 300; lambda_ for lambda); values are numbers, text,\n"
    "True/False or lists "
    "([1, 2, 3] is 1,2,3). The library checks them: a bad one raises ValueError with the\n"
    "command line's message. `model` is a holdfast.Model or a path (with refine=K, as --refine).\n";

}  // namespace

Docs make_docs(const nlohmann::json& solvers) {
  const Sections sections = sections_of(solvers);
  const std::set<std::string> contact = names_of(CaseSettings::contact_declaration().settings());
  const std::string contact_doc = sections_doc(sections, contact);
  Docs docs;
  docs.module =
      "holdfast: fixturing (grasping) points on 2D contours and 3D meshes, and the Q1 quality of contact sets.\n\n"
      "Every function returns the dict the command line's --json prints for the same arguments\n"
      "(plus contacts_array, the contacts as an m x 2d numpy array: points, then inward normals):\n"
      "load_model, Model, evaluate, evaluate_contacts, evaluate_many, check, search, solvers,\n"
      "sweep and read_runs. See help(holdfast.search) for every setting.\n";
  docs.progress =
      "A search's progress, given to search(progress=callable): solver, done and total (in unit:\n"
      "visits, subsets or evaluations; total 0 when not known), fraction, best (the best score so far,\n"
      "or None), best_force_closure, evaluations, seconds, detail. str() is the CLI's progress line.\n";
  docs.model =
      "A closed 2D contour or 3D triangle mesh (an open surface too, which evaluating takes with\n"
      "allow_open=True): holdfast.load_model(path) or\n"
      "Model(vertices=V, faces=F) / Model(contour=P). Its geometry reads as read-only numpy arrays.\n";
  docs.model_init =
      "Model(vertices=V, faces=F, name=None): a closed, consistently oriented triangle mesh (V: n x 3\n"
      "numbers, F: m x 3 vertex ids; trimesh's mesh.vertices and mesh.faces as they are).\n"
      "Model(contour=P, name=None): a closed polygon (P: n x 2, either orientation).\n"
      "The checks and messages are those of model files (ValueError); `name` is what results\n"
      "call the model (default \"<arrays>\").\n";
  docs.info = "What `holdfast info MODEL --json` prints: dimension, elements, vertices, centroid, closed, rho, ...\n";
  docs.load_model =
      "load_model(path, refine=0): the model of a file (.xy/.csv contour, .off/.obj/.ply/.stl/.om mesh),\n"
      "refined `refine` times (element ids then refer to the refined model). OSError when the file\n"
      "cannot be read, ValueError when it holds no valid model, with the command line's message.\n";
  docs.evaluate =
      "evaluate(model, elements, **settings) -> dict: `holdfast evaluate MODEL --elements IDS --json`:\n"
      "q1, q2, q3, signed_q1, force_closure, contacts, the settings used, ... (contact at each\n"
      "element's centre).\n\n" +
      std::string(kKeywords) + contact_doc;
  docs.evaluate_contacts =
      "evaluate_contacts(model, points, normals=None, **settings) -> dict: `holdfast evaluate MODEL\n"
      "--contacts FILE --json` for contacts given as arrays (n x dimension each; inward normals,\n"
      "normalised here as the contacts reader normalises them), or as one n x 2 dimension array\n"
      "without normals, each row the point then the normal: a result's contacts_array, so that\n"
      "evaluate_contacts(model, result[\"contacts_array\"]) evaluates a result's contacts again.\n\n" +
      std::string(kKeywords) + contact_doc;
  docs.check =
      "check(model, elements, **settings) -> dict: `holdfast check MODEL --elements IDS --json`: Q1\n"
      "checked by linear programs (Ipopt), independently of the kernel; q1=X checks a Q1 computed\n"
      "elsewhere.\n\n" +
      std::string(kKeywords) + contact_doc;
  docs.evaluate_many =
      "evaluate_many(model, sets, *, q2=False, threads=0, **settings) -> dict of numpy columns:\n"
      "q1, signed_q1, force_closure (and q2, q3 when q2=True), one row per set of `sets` (an N x m\n"
      "integer array, or a list of id lists), on `threads` threads (0 = one per core), without the\n"
      "GIL, as `holdfast evaluate --sets` does. Ctrl-C raises KeyboardInterrupt, with the columns as\n"
      "its `result` attribute (the sets not reached then read 0 and False).\n\n" +
      std::string(kKeywords) + contact_doc;
  docs.search =
      "search(model, points=None, *, progress=None, **settings) -> dict: `holdfast search MODEL\n"
      "--points M --json`: solver, q1, q2, q3, elements (sorted), contacts, evaluations, visited,\n"
      "seconds, status, start, seed and every setting in effect. Runs without the GIL.\n"
      "progress=callable receives holdfast.Progress events from the solver's threads (serialised);\n"
      "an exception it raises stops the search and is raised. Ctrl-C stops the search and raises\n"
      "KeyboardInterrupt, with the best result so far as its `result` attribute.\n\n" +
      std::string(kKeywords) + sections_doc(sections, {}) + solvers_doc(solvers);
  docs.solvers =
      "solvers() -> dict: `holdfast solvers --json`: every solver with its settings and the limits it\n"
      "honours, and the declarations of the case, run and limit settings.\n";
  docs.sweep =
      "sweep(config, output, *, jobs=0, resume=False, skip_unreadable=False, progress=None) -> rows:\n"
      "`holdfast sweep CONFIG --output DIR --jobs N [--resume] [--skip-unreadable]`. `config` is a TOML\n"
      "file (bench/configs/README.md) or a dict of the same fields (model paths relative to its \"root\",\n"
      "by default the current folder). Returns the rows of the run log (read_runs(output)).\n"
      "progress=callable receives dicts (done, total, ran, failed, elapsed, text). Ctrl-C stops the\n"
      "runs and raises KeyboardInterrupt; the finished rows are kept (resume=True continues).\n"
      "skip_unreadable=True runs without the models whose file cannot be read, a UserWarning naming\n"
      "each (as m values a model is too small for are); otherwise such a file raises OSError or\n"
      "ValueError before any run.\n";
  docs.read_runs =
      "read_runs(run_dir) -> the rows of a sweep's run log (runs.jsonl), in run order, one dict per run\n"
      "with the columns of runs.csv (and starts): a pandas.DataFrame when pandas is installed, else a\n"
      "list of dicts. as_dicts=True always gives the list.\n";
  return docs;
}

}  // namespace holdfast::python
