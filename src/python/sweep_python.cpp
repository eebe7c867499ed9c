// holdfast.sweep and holdfast.read_runs: the harness's sweeps and run logs (src/harness) from
// Python, with the rows as the dicts of runs.jsonl.
#include "json_python.h"
#include "python_support.h"

#include <harness/config_file.h>
#include <harness/run_log.h>
#include <harness/run_plan.h>
#include <harness/run_row.h>
#include <harness/sweep.h>
#include <holdfast/errors.h>
#include <registry.h>

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace holdfast::python {
namespace py = pybind11;

namespace {

namespace fs = std::filesystem;

std::string path_text(py::handle path) {
  py::module_ os = py::module_::import("os");
  return os.attr("fsdecode")(os.attr("fspath")(path)).cast<std::string>();
}

// ------------------------------------------------------------- a dict config as TOML

toml::array toml_array(py::handle list, const std::string& where);

toml::table toml_table(py::handle dict, const std::string& where) {
  toml::table table;
  for (const auto& item : py::reinterpret_borrow<py::dict>(dict)) {
    const std::string key = py::str(item.first).cast<std::string>();
    const std::string at = where.empty() ? key : where + "." + key;
    py::handle value = item.second;
    if (value.is_none()) continue;  // not given
    if (PyBool_Check(value.ptr())) {
      table.insert_or_assign(key, value.ptr() == Py_True);
    } else if (PyLong_Check(value.ptr())) {
      table.insert_or_assign(key, value.cast<std::int64_t>());
    } else if (PyFloat_Check(value.ptr())) {
      table.insert_or_assign(key, value.cast<double>());
    } else if (PyUnicode_Check(value.ptr())) {
      table.insert_or_assign(key, value.cast<std::string>());
    } else if (PyDict_Check(value.ptr())) {
      table.insert_or_assign(key, toml_table(value, at));
    } else if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
      table.insert_or_assign(key, toml_array(value, at));
    } else if (py::hasattr(value, "__fspath__")) {
      table.insert_or_assign(key, path_text(value));
    } else if (py::hasattr(value, "item")) {  // a numpy scalar
      py::dict one;
      one[py::str(key)] = value.attr("item")();
      for (auto&& [k, v] : toml_table(one, where)) table.insert_or_assign(k, v);
    } else {
      throw py::type_error("sweep config: " + at + ": a " + py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>() +
                           " has no TOML form");
    }
  }
  return table;
}

toml::array toml_array(py::handle list, const std::string& where) {
  toml::array array;
  int index = 0;
  for (py::handle value : list) {
    const std::string at = where + "[" + std::to_string(index++) + "]";
    py::dict one;
    one["v"] = value;
    toml::table wrapped = toml_table(one, at);
    if (auto* node = wrapped.get("v")) array.push_back(*node);
  }
  return array;
}

// A temporary file, removed when it goes.
struct TemporaryFile {
  std::string path;
  ~TemporaryFile() {
    if (!path.empty()) {
      std::error_code ignored;
      fs::remove(path, ignored);
    }
  }
};

// --------------------------------------------------------------------- rows

py::object rows_object(const std::vector<harness::RunRow>& rows, bool as_dicts) {
  py::list list;
  for (const auto& row : rows) list.append(to_python(harness::row_json(row)));
  if (as_dicts) return std::move(list);
  // A DataFrame when pandas is there: the columns in the run log's order.
  try {
    py::module_ pandas = py::module_::import("pandas");
    return pandas.attr("DataFrame")(list);
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_ImportError)) throw;
    return std::move(list);
  }
}

py::object read_runs(py::handle run_dir, bool as_dicts) {
  const std::string dir = path_text(run_dir);
  harness::RunLog log;
  with_input_errors(
      [&] {
        std::error_code failed;
        if (!fs::is_directory(dir, failed)) throw InputError::cannot_open(dir, "is not a run-log folder");
        if (!harness::holds_run_log(dir)) throw InputError(dir, 0, "holds no run log (runs.jsonl)");
        log = harness::read_run_log(dir);
      });
  return rows_object(log.rows, as_dicts);
}

py::dict sweep_progress_dict(const harness::SweepProgress& progress) {
  py::dict dict;
  dict["done"] = progress.done;
  dict["total"] = progress.total;
  dict["ran"] = progress.ran;
  dict["failed"] = progress.failed;
  dict["elapsed"] = progress.elapsed;
  dict["text"] = harness::progress_text(progress);
  return dict;
}

// A dict's errors name the temporary file: "sweep config" instead, keeping the line.
std::string renamed(std::string message, const std::string& temporary) {
  if (const auto at = message.find(temporary); at != std::string::npos) message.replace(at, temporary.size(), "sweep config");
  return message;
}

py::object sweep(py::handle config, py::handle output, int jobs, bool resume, bool skip_unreadable, py::handle progress,
                 bool as_dicts) {
  if (jobs < 0 || jobs > 1024) throw py::value_error("--jobs must be from 0 to 1024");
  if (output.is_none()) throw py::value_error("--output DIR is required: the folder of the run log");
  harness::SweepOptions options;
  options.output = path_text(output);
  options.jobs = jobs;
  options.resume = resume;

  // A dict is written as the TOML file it stands for: the config reader checks it as it checks
  // files. Its paths are relative to the current folder unless it says "root".
  TemporaryFile temporary;
  std::string config_path;
  const bool from_dict = PyDict_Check(config.ptr());
  if (from_dict) {
    toml::table table = toml_table(config, "");
    if (!table.contains("root")) table.insert_or_assign("root", fs::current_path().string());
    std::ostringstream text;
    text << table << '\n';
    char name[] = "/tmp/holdfast-sweep-XXXXXX.toml";
    const int fd = mkstemps(name, 5);
    if (fd < 0) {
      PyErr_SetFromErrno(PyExc_OSError);
      throw py::error_already_set();
    }
    ::close(fd);
    temporary.path = config_path = name;
    std::ofstream(config_path) << text.str();
    options.config_text = text.str();
  } else {
    config_path = path_text(config);
  }

  harness::SweepOutcome outcome;
  Watch watch;
  options.cancel = watch.cancel_flag();
  PyObject* callback = progress.is_none() ? nullptr : progress.ptr();  // held by the caller meanwhile
  if (callback != nullptr) {
    options.on_progress = [callback, &watch](const harness::SweepProgress& state) {
      if (watch.failed()) return;
      py::gil_scoped_acquire gil;
      try {
        py::handle call{callback};  // not py::handle(callback)(...): that declares a variable
        call(sweep_progress_dict(state));
      } catch (py::error_already_set& error) {
        error.restore();
        watch.fail_with_current_error();
      }
    };
  }
  options.invocation = {{"python", "holdfast.sweep"}, {"folder", fs::current_path().string()},
                        {"config", from_dict ? nlohmann::json("(a dict)") : nlohmann::json(config_path)}};
  try {
    // The config and the models it names are files: one that cannot be read is an OSError.
    // The output folder's troubles (a run log there already) are ValueErrors.
    harness::SweepSpec spec;
    harness::Plan plan;
    with_input_errors(
        [&] {
          watch.run([&] {
            spec = harness::read_sweep_config(config_path, solver_registry());
            if (!from_dict) {
              std::ifstream in(config_path, std::ios::binary);
              std::ostringstream text;
              text << in.rdbuf();
              options.config_text = text.str();
            }
            harness::validate(spec, solver_registry());
            plan = harness::plan_runs(spec, solver_registry(), skip_unreadable ? harness::UnreadableModels::skip
                                                                                : harness::UnreadableModels::refuse);
          });
        });
    // What the command line says on standard error, as warnings.
    for (const auto& skipped : plan.skipped) {
      if (PyErr_WarnEx(PyExc_UserWarning, ("sweep: skipped, too few elements: " + skipped).c_str(), 1) < 0) {
        throw py::error_already_set();
      }
    }
    for (const auto& unreadable : plan.unreadable) {
      if (PyErr_WarnEx(PyExc_UserWarning, ("sweep: skipped, cannot be read: " + unreadable.error).c_str(), 1) < 0) {
        throw py::error_already_set();
      }
    }
    with_input_errors([&] { watch.run([&] { outcome = harness::run_sweep(spec, plan, options); }); });
  } catch (py::error_already_set& error) {
    // The same error (ValueError, or OSError for a file the config names), naming the dict.
    if (from_dict && (error.matches(PyExc_ValueError) || error.matches(PyExc_OSError))) {
      PyErr_SetString(error.type().ptr(), renamed(py::str(error.value()), config_path).c_str());
      throw py::error_already_set();
    }
    throw;
  } catch (const std::invalid_argument& error) {
    if (from_dict) throw py::value_error(renamed(error.what(), config_path));
    throw;
  }
  py::object rows = rows_object(outcome.rows, as_dicts);
  watch.raise_pending(rows);
  return rows;
}

}  // namespace

void define_sweep(py::module_& module, const Docs& docs) {
  module.def("sweep", &sweep, py::arg("config"), py::arg("output") = py::none(), py::kw_only(), py::arg("jobs") = 0,
             py::arg("resume") = false, py::arg("skip_unreadable") = false, py::arg("progress") = py::none(),
             py::arg("as_dicts") = false,
             docs.sweep.c_str());
  module.def("read_runs", &read_runs, py::arg("run_dir"), py::kw_only(), py::arg("as_dicts") = false,
             docs.read_runs.c_str());
}

}  // namespace holdfast::python
