#include "model_python.h"

#include "json_python.h"
#include "python_support.h"

#include <holdfast/errors.h>
#include <holdfast/model.h>

#include <pybind11/stl.h>  // py::cast of a shape (std::vector) in the messages

#include <Eigen/Core>

#include <array>
#include <climits>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::python {
namespace py = pybind11;

namespace {

// Raises the InputError of building a model from arrays: it is about the data, never a file.
template <typename Build>
Model built(Build build) {
  try {
    return build();
  } catch (const InputError& error) {
    throw py::value_error(error.what());
  }
}

PyModel model_from_arrays(py::object vertices, py::object faces, py::object contour, py::object name,
                          py::kwargs others) {
  // Named here, not in pybind11's list of signatures (which repeats the arrays given, in full).
  for (const auto& item : others) {
    throw py::type_error("Model() takes vertices=, faces=, contour= and name=, not " +
                         py::str(item.first).cast<std::string>() +
                         "=: settings go to the calls (evaluate, search, ...), e.g. search(model, allow_open=True)");
  }
  const std::string label = name.is_none() ? std::string("<arrays>") : py::str(name).cast<std::string>();
  if (!contour.is_none()) {
    if (!vertices.is_none() || !faces.is_none()) {
      throw py::value_error("Model: give contour= (a 2D contour) or vertices= and faces= (a 3D mesh), not both");
    }
    const auto points = rows_of_numbers(contour, "contour", 2);
    std::vector<Eigen::Vector2d> polygon(points.shape(0));
    for (py::ssize_t i = 0; i < points.shape(0); ++i) polygon[i] = {points.at(i, 0), points.at(i, 1)};
    return {api::model_source(built([&] { return Model::polygon(std::move(polygon), label); }), label)};
  }
  if (vertices.is_none() || faces.is_none()) {
    throw py::value_error("Model: give vertices= and faces= (a 3D mesh), or contour= (a 2D contour)");
  }
  const auto points = rows_of_numbers(vertices, "vertices", 3);
  const auto triangles = integer_array(faces, "faces");
  if (triangles.ndim() != 2 || triangles.shape(1) != 3) {
    throw py::value_error("faces: expected an m x 3 array of vertex ids");
  }
  std::vector<Eigen::Vector3d> mesh_vertices(points.shape(0));
  for (py::ssize_t i = 0; i < points.shape(0); ++i) mesh_vertices[i] = {points.at(i, 0), points.at(i, 1), points.at(i, 2)};
  std::vector<std::array<int, 3>> mesh_triangles(triangles.shape(0));
  for (py::ssize_t t = 0; t < triangles.shape(0); ++t) {
    mesh_triangles[t] = {triangles.at(t, 0), triangles.at(t, 1), triangles.at(t, 2)};
  }
  return {api::model_source(
      built([&] { return Model::mesh(std::move(mesh_vertices), std::move(mesh_triangles), label); }), label)};
}

std::string fspath(py::handle path) {
  if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  // pathlib.Path and other os.PathLike objects (bytes paths decoded as the file system does).
  py::object text = py::module_::import("os").attr("fsdecode")(py::module_::import("os").attr("fspath")(path));
  return text.cast<std::string>();
}

PyModel load(py::handle path, int refine) {
  const std::string text = fspath(path);
  PyModel model;
  with_input_errors([&] { model.source = api::load_model_source(text, refine); });
  return model;
}

// Read-only copies of the model's geometry, so that no caller edits a model in place.
py::array_t<double> read_only(py::array_t<double> array) {
  array.attr("flags").attr("writeable") = false;
  return array;
}

py::array_t<double> points_array(const std::vector<Eigen::Vector3d>& points, int dimension) {
  py::array_t<double> array({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(dimension)});
  auto out = array.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < out.shape(0); ++i) {
    for (int k = 0; k < dimension; ++k) out(i, k) = points[i][k];
  }
  return read_only(array);
}

py::array_t<double> element_array(const Model& model, bool normals) {
  std::vector<Eigen::Vector3d> rows(model.element_count());
  for (int e = 0; e < model.element_count(); ++e) rows[e] = normals ? model.inward_normal(e) : model.centre(e);
  return points_array(rows, model.dimension());
}

py::object faces_array(const Model& model) {
  if (model.dimension() != 3) return py::none();
  py::array_t<std::int64_t> array({static_cast<py::ssize_t>(model.triangles().size()), py::ssize_t{3}});
  auto out = array.mutable_unchecked<2>();
  for (py::ssize_t t = 0; t < out.shape(0); ++t) {
    for (int k = 0; k < 3; ++k) out(t, k) = model.triangles()[t][k];
  }
  array.attr("flags").attr("writeable") = false;
  return std::move(array);
}

std::string model_repr(const PyModel& model) {
  const Model& m = *model.source.model;
  return "holdfast.Model(" + py::repr(py::str(model.source.name)).cast<std::string>() + ", " +
         std::to_string(m.dimension()) + "D, " + std::to_string(m.element_count()) +
         (m.dimension() == 2 ? " segments" : " triangles") +
         (model.source.refine > 0 ? ", refined " + std::to_string(model.source.refine) + " times" : "") + ")";
}

}  // namespace

void refuse_complex(py::handle object, const char* what) {
  // A conversion to double would drop an imaginary part with only numpy's ComplexWarning.
  const py::array array = py::array::ensure(object);
  if (!array) {
    PyErr_Clear();  // not array-like: the conversion that follows says so
    return;
  }
  if (array.dtype().kind() == 'c') {
    throw py::value_error(std::string(what) + ": expected real numbers, got an array of " +
                          py::str(array.dtype()).cast<std::string>());
  }
}

py::array_t<double, py::array::c_style | py::array::forcecast> rows_of_numbers(py::handle object, const char* what,
                                                                               int columns) {
  refuse_complex(object, what);
  auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!array) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected an n x " + std::to_string(columns) +
                          " array of numbers, got " + py::str(py::type::handle_of(object).attr("__name__")).cast<std::string>());
  }
  if (array.ndim() != 2 || array.shape(1) != columns) {
    throw py::value_error(std::string(what) + ": expected an n x " + std::to_string(columns) + " array, got shape " +
                          py::str(py::tuple(py::cast(std::vector<py::ssize_t>(array.shape(), array.shape() + array.ndim()))))
                              .cast<std::string>());
  }
  return array;
}

namespace {
// holdfast.Model's class object, kept from define_model() for the interpreter's life.
PyTypeObject* model_type = nullptr;
}  // namespace

const PyModel* as_model(py::handle object) {
  // An instance of the class itself is read without pybind11's look-up of the type (a hash of
  // its C++ name, twice): this is on every call of every function.
  const bool exact = Py_TYPE(object.ptr()) == model_type;
  if (!exact && !py::isinstance<PyModel>(object)) return nullptr;
  auto* instance = reinterpret_cast<py::detail::instance*>(object.ptr());
  const auto held = exact ? instance->get_value_and_holder()
                          : instance->get_value_and_holder(py::detail::get_type_info(typeid(PyModel)));
  // Model.__new__(Model) is an instance that no __init__ filled: its value is no model (the
  // library read it as one and crashed).
  if (!held.holder_constructed()) {
    throw py::type_error("model: this holdfast.Model was never initialised (Model(...) or load_model(path) make one)");
  }
  return held.value_ptr<PyModel>();
}

py::array_t<int, py::array::c_style | py::array::forcecast> integer_array(py::handle object, const char* what) {
  py::array array = py::array::ensure(object);
  if (!array) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected an array of integers");
  }
  const char kind = array.dtype().kind();
  if (array.size() > 0 && kind != 'i' && kind != 'u') {
    throw py::value_error(std::string(what) + ": expected integers, got an array of " +
                          py::str(array.dtype()).cast<std::string>());
  }
  if (array.size() > 0 && (kind == 'i' || kind == 'u') && array.dtype().itemsize() > 4 - (kind == 'u' ? 1 : 0)) {
    // Wider than int: each value must fit before the cast narrows it.
    // A C-order copy where needed: data() is then the values in order, whatever the view's strides.
    auto wide = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(array);
    if (!wide) {  // uint64 beyond int64
      PyErr_Clear();
      throw py::value_error(std::string(what) + ": an id is too large");
    }
    const long long* data = wide.data();
    for (py::ssize_t i = 0; i < wide.size(); ++i) {
      if (data[i] < INT_MIN || data[i] > INT_MAX) {
        throw py::value_error(std::string(what) + ": " + std::to_string(data[i]) + " is too large for an id");
      }
    }
  }
  return py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(array);
}

std::shared_ptr<const PyModel> model_of(py::handle model, py::dict& settings) {
  // dict.pop("refine", None) without looking the method up: on every call of every function.
  static PyObject* const refine_key = PyUnicode_InternFromString("refine");
  py::object refine = py::none();
  if (PyObject* found = PyDict_GetItemWithError(settings.ptr(), refine_key)) {
    refine = py::reinterpret_borrow<py::object>(found);
    if (PyDict_DelItem(settings.ptr(), refine_key) != 0) throw py::error_already_set();
  } else if (PyErr_Occurred()) {
    throw py::error_already_set();
  }
  if (const PyModel* given = as_model(model)) {
    if (!refine.is_none()) {
      throw py::value_error("refine applies to a model path: this Model is read already (load_model(path, refine=K))");
    }
    // Not copied, not owned: the caller's argument keeps the Model alive for the call.
    return std::shared_ptr<const PyModel>(std::shared_ptr<const PyModel>(), given);
  }
  if (!py::isinstance<py::str>(model) && !py::hasattr(model, "__fspath__")) {
    throw py::type_error("model: expected a holdfast.Model or a path, got " +
                         py::str(py::type::handle_of(model).attr("__name__")).cast<std::string>());
  }
  return std::make_shared<const PyModel>(load(model, refine.is_none() ? 0 : refine.cast<int>()));
}

// A method of Model through as_model, which refuses an instance that no __init__ filled
// (Model.__new__(Model)): its attributes would read no model. Called unbound on another object
// (Model.info(None)), it refuses that too.
template <typename Method>
auto checked(Method method) {
  return [method](py::handle self) {
    const PyModel* model = as_model(self);
    if (!model) {
      throw py::type_error("expected a holdfast.Model, got " +
                           py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>());
    }
    return method(*model);
  };
}

void define_model(py::module_& module, const Docs& docs) {
  py::class_<PyModel> model_class(module, "Model", docs.model.c_str());
  model_type = reinterpret_cast<PyTypeObject*>(model_class.inc_ref().ptr());
  model_class
      .def(py::init(&model_from_arrays), py::kw_only(), py::arg("vertices") = py::none(), py::arg("faces") = py::none(),
           py::arg("contour") = py::none(), py::arg("name") = py::none(), docs.model_init.c_str())
      .def_property_readonly("name", checked([](const PyModel& m) { return m.source.name; }), "what results call the model")
      .def_property_readonly("refine", checked([](const PyModel& m) { return m.source.refine; }),
                             "levels of refinement applied to the file's model")
      .def_property_readonly("dimension", checked([](const PyModel& m) { return m.source.model->dimension(); }), "2 or 3")
      .def_property_readonly("element_count", checked([](const PyModel& m) { return m.source.model->element_count(); }),
                             "segments (2D) or triangles (3D)")
      .def_property_readonly("centres", checked([](const PyModel& m) { return element_array(*m.source.model, false); }),
                             "each element's centre (segment midpoint, triangle centroid), element_count x dimension")
      .def_property_readonly("normals", checked([](const PyModel& m) { return element_array(*m.source.model, true); }),
                             "each element's inward unit normal, element_count x dimension")
      .def_property_readonly("centroid",
                             checked([](const PyModel& m) {
                               const Eigen::Vector3d& c = m.source.model->centroid();
                               py::array_t<double> array(m.source.model->dimension());
                               for (int k = 0; k < m.source.model->dimension(); ++k) array.mutable_at(k) = c[k];
                               return read_only(array);
                             }),
                             "the area (2D) or volume (3D) centroid")
      .def_property_readonly("rho",
                             checked([](const PyModel& m) { return m.source.model->radius_about(m.source.model->centroid()); }),
                             "the largest distance from the centroid to a vertex (the torque scale is 1/rho)")
      .def_property_readonly("vertices",
                             checked([](const PyModel& m) {
                               return points_array(m.source.model->vertices(), m.source.model->dimension());
                             }),
                             "the vertices, n x dimension")
      .def_property_readonly("faces", checked([](const PyModel& m) { return faces_array(*m.source.model); }),
                             "3D: the triangles as vertex ids, m x 3 (int64); None for a contour")
      .def_property_readonly("contour",
                             checked([](const PyModel& m) -> py::object {
                               if (m.source.model->dimension() != 2) return py::none();
                               return points_array(m.source.model->vertices(), 2);
                             }),
                             "2D: the contour's vertices in order, n x 2; None for a mesh")
      .def("info", checked([](const PyModel& m) { return to_python(api::info(m.source)); }), docs.info.c_str())
      .def("__repr__", checked(&model_repr));

  module.def("load_model", &load, py::arg("path"), py::arg("refine") = 0, docs.load_model.c_str());
  module.def(
      "info",
      [](py::handle model, py::kwargs kwargs) {
        py::dict settings = kwargs;
        const auto source = model_of(model, settings);
        if (py::len(settings) != 0) throw py::value_error("info takes only refine=");
        return to_python(api::info(source->source));
      },
      py::arg("model"), docs.info.c_str());
}

}  // namespace holdfast::python
