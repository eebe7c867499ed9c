// The Python module `holdfast`: the commands of the front ends' library (api/requests.h) as
// Python functions, models as numpy arrays, results as the dicts the CLI's --json prints.
//
// The module declares no setting, default or check of its own: keyword arguments become the
// request's keys (max_visited=300 -> "max-visited": "300") and the library's declarations parse
// and check them, with the command line's messages; the help of each function is written at
// import time from those declarations (api::solvers()). What the module checks itself is only
// what the command line's text readers check before the library sees a value (array shapes,
// integer ids), so that no input can crash the interpreter.
#include "json_python.h"
#include "model_python.h"
#include "python_support.h"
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

// ---------------------------------------------------------------- element ids and contacts

// The contacts of a result as one m x 2d array: each row the point, then the inward normal.
py::object contacts_array(const nlohmann::json& contacts, int dimension) {
  if (!contacts.is_array() || (dimension != 2 && dimension != 3)) return py::none();
  py::array_t<double> array({static_cast<py::ssize_t>(contacts.size()), static_cast<py::ssize_t>(2 * dimension)});
  auto out = array.mutable_unchecked<2>();
  py::ssize_t row = 0;
  for (const auto& contact : contacts) {
    const auto& point = contact.at("point");
    const auto& normal = contact.at("normal");
    for (int k = 0; k < dimension; ++k) {
      out(row, k) = point.at(k).get<double>();
      out(row, dimension + k) = normal.at(k).get<double>();
    }
    ++row;
  }
  return std::move(array);
}

// The same array from the contacts themselves, made by numpy's constructor directly: array_t's
// shape and strides vectors and dtype object were a tenth of evaluate()'s own work.
py::object contacts_array(const std::vector<Contact>& contacts, int dimension) {
  const auto& numpy = py::detail::npy_api::get();
  Py_intptr_t shape[2] = {static_cast<Py_intptr_t>(contacts.size()), static_cast<Py_intptr_t>(2 * dimension)};
  PyObject* descr = numpy.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);
  if (descr == nullptr) throw py::error_already_set();
  // Steals descr; C order, owning its data.
  auto array = py::reinterpret_steal<py::object>(
      numpy.PyArray_NewFromDescr_(numpy.PyArray_Type_, descr, 2, shape, nullptr, nullptr, 0, nullptr));
  if (!array) throw py::error_already_set();
  auto* out = reinterpret_cast<double*>(py::detail::array_proxy(array.ptr())->data);
  for (const Contact& contact : contacts) {
    for (int k = 0; k < dimension; ++k) *out++ = contact.point[k];
    for (int k = 0; k < dimension; ++k) *out++ = contact.normal[k];
  }
  return array;
}

// "contacts_array", interned once (at import).
PyObject* contacts_array_key() {
  static PyObject* key = PyUnicode_InternFromString("contacts_array");
  return key;
}

// The dict of an evaluation written straight from its set and quality by the writer that
// evaluation_json() uses (api/evaluation_fields.h), with contacts_array: the JSON's dict
// without the JSON.
py::dict evaluation_dict(const api::Evaluation& evaluation) {
  PyFields out;
  api::write_evaluation(out, evaluation.set, evaluation.quality);
  py::dict dict = out.take();
  const py::object array = contacts_array(evaluation.set.contacts, evaluation.set.model().dimension());
  if (PyDict_SetItem(dict.ptr(), contacts_array_key(), array.ptr()) != 0) throw py::error_already_set();
  return dict;
}

// The dict of a command's JSON, with contacts_array where it has contacts.
py::dict result_dict(const nlohmann::json& json) {
  py::dict dict = to_python(json);
  const auto contacts = json.find("contacts");
  const auto dimension = json.find("dimension");
  if (contacts != json.end() && contacts->is_array() && dimension != json.end() && dimension->is_number_integer()) {
    dict["contacts_array"] = contacts_array(*contacts, dimension->get<int>());
  }
  return dict;
}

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
      },
      source.from_file);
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
      },
      source.from_file);
  return evaluation_dict(*evaluation);
}

// evaluate and check: a command of the library on a set of element ids.
using SetCommand = nlohmann::json (*)(const api::ModelSource&, const std::vector<int>&, const api::Request&);

// A call's arguments read from Python, in the order their errors are reported: the model, the
// set (element ids or contact poses), the settings.
// The model and the request are shared, not copied (model_of, cached_request_of).
template <class Set>
struct SetArguments {
  std::shared_ptr<const PyModel> source;
  Set set;
  std::shared_ptr<const api::Request> request;
};

SetArguments<std::vector<int>> element_arguments(py::handle model, py::handle elements, py::dict settings) {
  auto source = model_of(model, settings);
  std::vector<int> ids = ids_of(elements, "--elements");
  return {std::move(source), std::move(ids), cached_request_of(settings)};
}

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

bool is_name(PyObject* key, const char* name) {
  return PyUnicode_Check(key) && PyUnicode_CompareWithASCIIString(key, name) == 0;
}

// The arguments of evaluate(model, elements, **settings) read from where CPython's vectorcall
// puts them, without the tuple and dict that pybind11's dispatch makes (a tenth of what a call
// added to the library's): two positional arguments, the first a Model, and keywords other
// than model, elements and refine; nullopt for any other call, which evaluate_generic takes.
std::optional<SetArguments<std::vector<int>>> fast_element_arguments(PyObject* const* args, Py_ssize_t count,
                                                                     PyObject* names) {
  if (count != 2) return std::nullopt;
  const PyModel* model = as_model(args[0]);
  if (model == nullptr) return std::nullopt;
  for (Py_ssize_t i = 0; names != nullptr && i < PyTuple_GET_SIZE(names); ++i) {
    PyObject* key = PyTuple_GET_ITEM(names, i);
    if (is_name(key, "refine") || is_name(key, "model") || is_name(key, "elements")) return std::nullopt;
  }
  // In element_arguments()'s order, for the same first error.
  std::vector<int> ids = ids_of(args[1], "--elements");
  return SetArguments<std::vector<int>>{std::shared_ptr<const PyModel>(std::shared_ptr<const PyModel>(), model),
                                        std::move(ids), cached_request_of(names, args + 2)};
}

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
  with_input_errors([&] { watch.run([&] { json = api::search(source->source, request, callbacks); }); },
                    source->from_file);
  py::dict dict = result_dict(json);
  watch.raise_pending(dict);  // Ctrl-C or a failing callback: raised now, the result attached
  return dict;
}

// The sets of evaluate_many: an N x m integer array, or a sequence of sequences (of any lengths).
// The library checks each set's range and repeats ("sets: element 99 is out of range ...");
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
        if (id < 0) throw py::value_error("sets: '" + std::to_string(id) + "' is not an element id (a whole number >= 0)");
      }
    }
  } else {
    for (py::handle set : py::iter(object)) sets.push_back(ids_of(set, "sets"));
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
      },
      source->from_file);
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

// The calling thread's CPU seconds: the benchmarks' clock, which other work on a busy machine
// does not advance.
double thread_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Seconds per call of api::evaluate itself (as_json: the JSON the CLI prints), or of
// api::evaluation_of_elements (the set and its quality, written out as nothing), `repeat` calls
// in a loop: the baselines of the README's call-overhead benchmark (bench/python_overhead.py).
double library_evaluate_seconds(const PyModel& model, py::handle elements, int repeat, bool as_json, py::kwargs kwargs) {
  py::dict settings = kwargs;
  const std::vector<int> ids = ids_of(elements, "--elements");
  const api::Request request = request_of(settings);
  py::gil_scoped_release release;
  const double start = thread_seconds();
  double sink = 0.0;
  for (int i = 0; i < repeat; ++i) {
    sink += as_json ? api::evaluate(model.source, ids, request).at("q1").get<double>()
                    : api::evaluation_of_elements(model.source, ids, request).quality.q1;
  }
  const double seconds = thread_seconds() - start;
  return sink >= 0.0 ? seconds / std::max(repeat, 1) : seconds;
}

// evaluate() without its result: the arguments, the request, the GIL released and the library's
// call (api::evaluate when as_json, else api::evaluation_of_elements, which evaluate() calls),
// returning only Q1. Called from a Python loop beside evaluate() (bench/python_overhead.py), it
// parts what a call from Python costs into the result's dict and the rest.
double library_call(py::handle model, py::handle elements, bool as_json, py::kwargs kwargs) {
  const auto call = element_arguments(model, elements, kwargs);
  double q1 = 0.0;
  with_input_errors(
      [&] {
        py::gil_scoped_release release;
        q1 = as_json ? api::evaluate(call.source->source, call.set, *call.request).at("q1").get<double>()
                     : api::evaluation_of_elements(call.source->source, call.set, *call.request).quality.q1;
      },
      call.source->from_file);
  return q1;
}

// Seconds per call of what evaluate() does around the library's call, `repeat` times in a loop
// on one result: the model argument, the keywords as a request, the ids, the GIL released and
// taken back, the result as a dict with contacts_array. With _noop (CPython's call of a builtin
// with the same arguments) it is the binding's overhead, measured apart from the library's
// call, whose own time varies more than that from one call to the next on a busy machine.
double binding_seconds(py::handle model, py::handle elements, int repeat, py::kwargs kwargs) {
  // The call as CPython's vectorcall hands it to evaluate_vectorcall(): the arguments, then the
  // keywords' values, their names in a tuple.
  std::vector<PyObject*> args{model.ptr(), elements.ptr()};
  py::list names;
  for (const auto& item : kwargs) {
    names.append(item.first);
    args.push_back(item.second.ptr());
  }
  const py::tuple name_tuple(names);
  const auto first = fast_element_arguments(args.data(), 2, name_tuple.ptr());
  if (!first) throw py::value_error("_binding_seconds: evaluate() would not read these arguments itself");
  const api::Evaluation evaluation = api::evaluation_of_elements(first->source->source, first->set, *first->request);
  const double start = thread_seconds();
  std::size_t sink = 0;
  for (int i = 0; i < repeat; ++i) {
    const auto call = *fast_element_arguments(args.data(), 2, name_tuple.ptr());
    {
      py::gil_scoped_release release;
      sink += call.set.size() + call.request->size() + call.source->source.name.size();
    }
    sink += py::len(evaluation_dict(evaluation));
  }
  const double seconds = thread_seconds() - start;
  return sink > 0 ? seconds / std::max(repeat, 1) : seconds;
}

}  // namespace

void define_sweep(pybind11::module_& module, const Docs& docs);  // sweep_python.cpp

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
  module.def("evaluate_contacts", &evaluate_contacts, py::arg("model"), py::arg("points"), py::arg("normals"),
             docs.evaluate_contacts.c_str());
  module.def("check", &check, py::arg("model"), py::arg("elements"), docs.check.c_str());
  module.def("search", &search, py::arg("model"), py::arg("points") = py::none(), py::kw_only(),
             py::arg("progress") = py::none(), docs.search.c_str());
  module.def("evaluate_many", &evaluate_many, py::arg("model"), py::arg("sets"), py::kw_only(), py::arg("q2") = false,
             py::arg("threads") = 0, docs.evaluate_many.c_str());
  module.def("solvers", [] { return to_python(api::solvers()); }, docs.solvers.c_str());
  module.def("_library_evaluate_seconds", &library_evaluate_seconds, py::arg("model"), py::arg("elements"),
             py::arg("repeat"), py::arg("as_json") = true,
             "CPU seconds per call of the library's evaluate (no Python in the loop): the overhead benchmark's baseline");
  module.def("_library_call", &library_call, py::arg("model"), py::arg("elements"), py::arg("as_json") = true,
             "evaluate() without its result, returning Q1 (the overhead benchmark)");
  module.def("_evaluate_through_json", &evaluate_through_json, py::arg("model"), py::arg("elements"),
             "evaluate() as the library's JSON converted to a dict: the tests' reference for evaluate()");
  module.def("_evaluate_contacts_through_json", &evaluate_contacts_through_json, py::arg("model"), py::arg("points"),
             py::arg("normals"), "evaluate_contacts() through the JSON: the tests' reference for evaluate_contacts()");
  module.def("_binding_seconds", &binding_seconds, py::arg("model"), py::arg("elements"), py::arg("repeat"),
             "seconds per call of evaluate()'s own work around the library call (the overhead benchmark)");
  define_sweep(module, docs);
}
