// The hooks of the README's call-overhead benchmark (bench/python_overhead.py): the library's
// evaluate timed in a C++ loop, evaluate() without its result, and evaluate()'s own work
// around the library call, each apart, so that what a call from Python costs can be parted.
#include "call_arguments.h"
#include "python_support.h"
#include "result_dicts.h"
#include "sets_python.h"

#include <api/requests.h>

#include <pybind11/pybind11.h>

#include <algorithm>
#include <ctime>
#include <vector>

namespace holdfast::python {
namespace py = pybind11;

namespace {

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
      });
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

void define_overhead(py::module_& module) {
  module.def("_library_evaluate_seconds", &library_evaluate_seconds, py::arg("model"), py::arg("elements"),
             py::arg("repeat"), py::arg("as_json") = true,
             "CPU seconds per call of the library's evaluate (no Python in the loop): the overhead benchmark's baseline");
  module.def("_library_call", &library_call, py::arg("model"), py::arg("elements"), py::arg("as_json") = true,
             "evaluate() without its result, returning Q1 (the overhead benchmark)");
  module.def("_binding_seconds", &binding_seconds, py::arg("model"), py::arg("elements"), py::arg("repeat"),
             "seconds per call of evaluate()'s own work around the library call (the overhead benchmark)");
}

}  // namespace holdfast::python
