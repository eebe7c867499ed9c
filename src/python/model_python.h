// Models in Python: holdfast.Model (from arrays or a file) and its numpy views, and the model
// argument every function takes (a Model or a path).
#pragma once

#include <api/requests.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>

namespace holdfast::python {

struct Docs;

// A model as Python holds it: the library's model and the name results give it.
struct PyModel {
  api::ModelSource source;
};

// The Model behind `object`, or nullptr when it is none.
const PyModel* as_model(pybind11::handle object);

// A float64 copy (or view) of `object` with `columns` columns, C order: numpy subclasses
// (trimesh's TrackedArray), other dtypes, F order and nested lists are accepted as numpy
// converts them.
// Throws ValueError naming `what` for an array (or array-like) of complex numbers.
void refuse_complex(pybind11::handle object, const char* what);

pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast> rows_of_numbers(
    pybind11::handle object, const char* what, int columns);

// Integer ids as an int32 C array: refuses floats (numpy would truncate 1.5 to 1 silently) and
// ids beyond int, keeping the shape.
pybind11::array_t<int, pybind11::array::c_style | pybind11::array::forcecast> integer_array(pybind11::handle object,
                                                                                             const char* what);

// The model of a call: a Model as it is (not copied nor owned: valid while `model` is), or a
// path read now (with `refine` from the keywords, as the CLI's --refine). Removes "refine" from
// `settings`.
std::shared_ptr<const PyModel> model_of(pybind11::handle model, pybind11::dict& settings);

// holdfast.Model, load_model and info.
void define_model(pybind11::module_& module, const Docs& docs);

}  // namespace holdfast::python
