// The Python module `holdfast`: the commands of the front ends' library (api/requests.h) as
// Python functions, models as numpy arrays, results as the dicts the CLI's --json prints.
//
// The module declares no setting, default or check of its own: keyword arguments become the
// request's keys (max_visited=300 -> "max-visited": "300") and the library's declarations parse
// and check them, with the command line's messages; the help of each function is written at
// import time from those declarations (api::solvers()). What the module checks itself is only
// what the command line's text readers check before the library sees a value (array shapes,
// integer ids), so that no input can crash the interpreter.
#include "call_arguments.h"
#include "json_python.h"
#include "model_python.h"
#include "python_support.h"
#include "result_dicts.h"
#include "result_python.h"
#include "sets_python.h"

#include <api/evaluation_fields.h>
#include <api/requests.h>
#include <holdfast/errors.h>
#include <holdfast/model.h>
#include <holdfast/progress.h>
#include <holdfast/result_json.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace holdfast::python {
namespace py = pybind11;

namespace {

// ---------------------------------------------------------------- progress

py::object progress_object(const Progress& progress) { return py::cast(progress); }

// The progress callback for the library, calling `callable` with the GIL; a callable that
// raises stops the run (its exception is raised when the run returns).
// The callable is held by the caller for the run's length: the closure keeps a bare pointer,
// since the library may copy it on threads that do not hold the GIL (a py::object copy would
// touch its reference count there).
std::function<void(const Progress&)> progress_callback(py::handle callable, Watch& watch) {
  if (callable.is_none()) return {};
  PyObject* function = callable.ptr();
  return [function, &watch](const Progress& progress) {
    if (watch.failed()) return;
    py::gil_scoped_acquire gil;
    try {
      // Not `py::handle(function)(...)`: C++ reads that as declaring a variable named function.
      py::handle callable_again{function};
      callable_again(progress_object(progress));
    } catch (py::error_already_set& error) {
      error.restore();
      watch.fail_with_current_error();
    }
  };
}

// ---------------------------------------------------------------- commands

// A short library call without the GIL (other Python threads run meanwhile), its input errors
// raised as Python's, its JSON as the result's dict.
template <typename Call>
py::dict released_result(Call call, const PyModel& source) {
  nlohmann::json json;
  with_input_errors(
      [&] {
        py::gil_scoped_release release;
        json = call();
      });
  return result_dict(json);
}

// A library evaluation without the GIL, its input errors raised as Python's, as a dict.
template <typename Call>
py::dict released_evaluation(Call call, const PyModel& source) {
  std::optional<api::Evaluation> evaluation;
  with_input_errors(
      [&] {
        py::gil_scoped_release release;
        evaluation.emplace(call());
      });
  return evaluation_dict(*evaluation);
}

// evaluate and check: a command of the library on a set of element ids.
using SetCommand = nlohmann::json (*)(const api::ModelSource&, const std::vector<int>&, const api::Request&);

SetArguments<std::vector<Contact>> contact_arguments(py::handle model, py::handle points, py::handle normals,
                                                     py::dict settings) {
  auto source = model_of(model, settings);
  std::vector<Contact> contacts = contacts_of(points, normals, source->source.model->dimension());
  return {std::move(source), std::move(contacts), cached_request_of(settings)};
}

py::dict on_element_set(SetCommand command, py::handle model, py::handle elements, py::kwargs kwargs) {
  const auto call = element_arguments(model, elements, kwargs);
  return released_result([&] { return command(call.source->source, call.set, *call.request); }, *call.source);
}

py::dict evaluated(const SetArguments<std::vector<int>>& call) {
  return released_evaluation([&] { return api::evaluation_of_elements(call.source->source, call.set, *call.request); },
                             *call.source);
}

py::dict evaluate(py::handle model, py::handle elements, py::kwargs kwargs) {
  return evaluated(element_arguments(model, elements, kwargs));
}

// ---------------------------------------------------------------- evaluate, called as a builtin

// evaluate() as pybind11 dispatches it, for the calls that evaluate_vectorcall() does not read
// itself; kept for the interpreter's life.
PyObject* evaluate_generic = nullptr;


// A C++ exception raised as Python's, by pybind11's translators, as its dispatcher does.
PyObject* raise_current_exception() {
  if (py::detail::apply_exception_translators(py::detail::get_local_internals().registered_exception_translators) ||
      py::detail::apply_exception_translators(py::detail::get_internals().registered_exception_translators)) {
    return nullptr;
  }
  PyErr_SetString(PyExc_SystemError, "holdfast: an exception escaped the exception translators");
  return nullptr;
}

PyObject* evaluate_vectorcall(PyObject*, PyObject* const* args, Py_ssize_t count, PyObject* names) {
  try {
    if (auto call = fast_element_arguments(args, count, names)) return evaluated(*call).release().ptr();
  } catch (...) {
    return raise_current_exception();
  }
  return PyObject_Vectorcall(evaluate_generic, args, static_cast<std::size_t>(count), names);
}

// What evaluate_vectorcall() costs doing nothing: CPython's call of a builtin (_noop).
PyObject* noop_vectorcall(PyObject*, PyObject* const*, Py_ssize_t, PyObject*) { Py_RETURN_NONE; }

PyMethodDef evaluate_method{"evaluate", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&evaluate_vectorcall)),
                            METH_FASTCALL | METH_KEYWORDS, nullptr};
PyMethodDef noop_method{"_noop", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&noop_vectorcall)),
                        METH_FASTCALL | METH_KEYWORDS,
                        "evaluate()'s call doing nothing: CPython's call of a builtin (the overhead benchmark)"};

py::dict evaluate_contacts(py::handle model, py::handle points, py::handle normals, py::kwargs kwargs) {
  const auto call = contact_arguments(model, points, normals, kwargs);
  return released_evaluation(
      [&] { return api::evaluation_of_contacts(call.source->source, call.set, *call.request); }, *call.source);
}

// evaluate and evaluate_contacts as they were made before: the library's JSON converted to a
// dict (the tests' reference for the dicts written straight away).
py::dict evaluate_through_json(py::handle model, py::handle elements, py::kwargs kwargs) {
  return on_element_set(api::evaluate, model, elements, std::move(kwargs));
}

py::dict evaluate_contacts_through_json(py::handle model, py::handle points, py::handle normals, py::kwargs kwargs) {
  const auto call = contact_arguments(model, points, normals, kwargs);
  return released_result([&] { return api::evaluate_contacts(call.source->source, call.set, *call.request); },
                         *call.source);
}

py::dict check(py::handle model, py::handle elements, py::kwargs kwargs) {
  return on_element_set(api::check, model, elements, std::move(kwargs));
}

py::dict search(py::handle model, py::object points, py::object progress, py::kwargs kwargs) {
  py::dict settings = kwargs;
  const auto source = model_of(model, settings);
  if (!points.is_none()) settings["points"] = points;
  const api::Request request = request_of(settings);
  Watch watch;
  api::RunCallbacks callbacks;
  callbacks.progress = progress_callback(progress, watch);
  callbacks.cancel = watch.cancel_flag();
  nlohmann::json json;
  with_input_errors([&] { watch.run([&] { json = api::search(source->source, request, callbacks); }); });
  py::dict dict = result_dict(json);
  watch.raise_pending(dict);  // Ctrl-C or a failing callback: raised now, the result attached
  return dict;
}

// The sets of evaluate_many: an N x m integer array, or a sequence of sequences (of any lengths).
// The library checks each set's range and repeats ("sets[0]: element 99 is out of range ...");
// what the CLI's text reader refuses before (a negative id, an empty set) is refused here with
// its words.
std::vector<std::vector<int>> sets_of(py::handle object) {
  std::vector<std::vector<int>> sets;
  if (py::isinstance<py::array>(object)) {
    const auto array = integer_array(object, "sets");
    if (array.ndim() != 2) throw py::value_error("sets: expected an N x m array of element ids");
    if (array.shape(1) == 0) throw py::value_error("sets: no element ids given");
    const int* data = array.data();
    const py::ssize_t m = array.shape(1);
    sets.resize(array.shape(0));
    for (py::ssize_t i = 0; i < array.shape(0); ++i) {
      sets[i].assign(data + i * m, data + (i + 1) * m);
      for (int id : sets[i]) {
        if (id < 0) {
          throw py::value_error("sets[" + std::to_string(i) + "]: '" + std::to_string(id) +
                                "' is not an element id (a whole number >= 0)");
        }
      }
    }
  } else {
    for (py::handle set : py::iter(object)) sets.push_back(ids_of(set, ("sets[" + std::to_string(sets.size()) + "]").c_str()));
  }
  return sets;
}

py::dict evaluate_many(py::handle model, py::handle sets_object, bool q2, int threads, py::kwargs kwargs) {
  py::dict settings = kwargs;
  const auto source = model_of(model, settings);
  const std::vector<std::vector<int>> sets = sets_of(sets_object);
  const api::Request request = request_of(settings);
  std::vector<Quality> qualities;
  Watch watch;
  with_input_errors(
      [&] {
        watch.run([&] {
          const api::EvaluationCase evaluation = api::evaluation_case(source->source, request);
          qualities = api::evaluate_many(evaluation, sets, q2 ? QualityParts::all : QualityParts::ball_only, threads,
                                         watch.cancel_flag());
        });
      });
  const auto n = static_cast<py::ssize_t>(qualities.size());
  py::array_t<double> q1(n), signed_q1(n);
  py::array_t<bool> force_closure(n);
  py::array_t<double> q2_column(q2 ? n : 0), q3_column(q2 ? n : 0);
  for (py::ssize_t i = 0; i < n; ++i) {
    q1.mutable_at(i) = qualities[i].q1;
    signed_q1.mutable_at(i) = qualities[i].signed_q1;
    force_closure.mutable_at(i) = qualities[i].force_closure;
    if (q2) {
      // NaN where not computed (the L-infinity norm on a large set).
      q2_column.mutable_at(i) = qualities[i].volume_computed ? qualities[i].q2 : std::nan("");
      q3_column.mutable_at(i) = qualities[i].volume_computed ? qualities[i].q3 : std::nan("");
    }
  }
  py::dict columns;
  columns["q1"] = q1;
  columns["signed_q1"] = signed_q1;
  columns["force_closure"] = force_closure;
  if (q2) {
    columns["q2"] = q2_column;
    columns["q3"] = q3_column;
  }
  if (n > 0 && qualities[0].task_factor) {  // with a task every set has one
    py::array_t<double> factor(n);
    py::array_t<int> limiting(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      factor.mutable_at(i) = qualities[i].task_factor.value_or(0.0);
      limiting.mutable_at(i) = qualities[i].task_wrench;
    }
    columns["task_factor"] = factor;
    columns["task_wrench"] = limiting;
  }
  watch.raise_pending(columns);
  return columns;
}

}  // namespace

void define_sweep(pybind11::module_& module, const Docs& docs);  // sweep_python.cpp
void define_overhead(pybind11::module_& module);                 // overhead_python.cpp

}  // namespace holdfast::python

PYBIND11_MODULE(holdfast, module) {
  using namespace holdfast;
  using namespace holdfast::python;
  namespace py = pybind11;
  // The docstrings are written from the declarations, once, here: help(holdfast.search) lists
  // every setting the library takes with its help and default.
  static const Docs docs = make_docs(api::solvers());
  make_result_keys();
  contacts_array_key();
  // A setting naming a file that cannot be read (--task FILE): OSError, as for a model file.
  py::register_exception_translator([](std::exception_ptr raised) {
    try {
      if (raised) std::rethrow_exception(raised);
    } catch (const UnreadableSettingFile& error) {
      PyErr_SetString(unreadable_file_error(error.file()), error.what());
    }
  });

  module.doc() = docs.module.c_str();
  module.attr("__version__") = HOLDFAST_VERSION;

  py::class_<Progress>(module, "Progress", docs.progress.c_str())
      .def_readonly("solver", &Progress::solver)
      .def_readonly("done", &Progress::done)
      .def_readonly("total", &Progress::total)
      .def_readonly("unit", &Progress::unit)
      .def_readonly("best", &Progress::best)
      .def_readonly("best_force_closure", &Progress::best_force_closure)
      .def_readonly("evaluations", &Progress::evaluations)
      .def_readonly("seconds", &Progress::seconds)
      .def_readonly("detail", &Progress::detail)
      .def_property_readonly("fraction", &Progress::fraction, "done / total in 0..1; negative when the total is not known")
      .def("__str__", [](const Progress& progress) { return progress_line(progress); })
      .def("__repr__", [](const Progress& progress) { return "<holdfast.Progress " + progress_line(progress) + ">"; });

  define_model(module, docs);
  evaluate_generic = py::cpp_function(&evaluate, py::name("evaluate"), py::arg("model"), py::arg("elements"),
                                      docs.evaluate.c_str())
                         .release()
                         .ptr();
  evaluate_method.ml_doc = docs.evaluate.c_str();
  for (PyMethodDef* method : {&evaluate_method, &noop_method}) {
    PyObject* function = PyCFunction_NewEx(method, nullptr, module.attr("__name__").ptr());
    if (function == nullptr || PyModule_AddObject(module.ptr(), method->ml_name, function) != 0) {
      throw py::error_already_set();
    }
  }
  module.def("evaluate_contacts", &evaluate_contacts, py::arg("model"), py::arg("points"), py::arg("normals") = py::none(),
             docs.evaluate_contacts.c_str());
  module.def("check", &check, py::arg("model"), py::arg("elements"), docs.check.c_str());
  module.def("search", &search, py::arg("model"), py::arg("points") = py::none(), py::kw_only(),
             py::arg("progress") = py::none(), docs.search.c_str());
  module.def("evaluate_many", &evaluate_many, py::arg("model"), py::arg("sets"), py::kw_only(), py::arg("q2") = false,
             py::arg("threads") = 0, docs.evaluate_many.c_str());
  module.def("solvers", [] { return to_python(api::solvers()); }, docs.solvers.c_str());
  module.def("_evaluate_through_json", &evaluate_through_json, py::arg("model"), py::arg("elements"),
             "evaluate() as the library's JSON converted to a dict: the tests' reference for evaluate()");
  module.def("_evaluate_contacts_through_json", &evaluate_contacts_through_json, py::arg("model"), py::arg("points"),
             py::arg("normals") = py::none(), "evaluate_contacts() through the JSON: the tests' reference for evaluate_contacts()");
  define_overhead(module);
  define_sweep(module, docs);
}
