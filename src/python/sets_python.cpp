// Element ids and contacts given from Python, read as the command line's readers read them.
#include "sets_python.h"

#include "model_python.h"

#include <holdfast/errors.h>

#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace holdfast::python {
namespace py = pybind11;

// A list or tuple of ints, read without an iterator or operator.index; false (ids left empty)
// when an item is anything else or does not fit an int, for the general reader to take (and
// report) from the start: it may run Python code, which may change the list.
namespace {

bool exact_ints(PyObject* object, std::vector<int>& ids) {
  if (!PyList_CheckExact(object) && !PyTuple_CheckExact(object)) return false;
  const Py_ssize_t size = PySequence_Fast_GET_SIZE(object);
  PyObject** items = PySequence_Fast_ITEMS(object);
  ids.reserve(static_cast<std::size_t>(size));
  for (Py_ssize_t i = 0; i < size; ++i) {
    int overflow = 0;
    const long id = PyLong_CheckExact(items[i]) ? PyLong_AsLongAndOverflow(items[i], &overflow) : -1;
    if (!PyLong_CheckExact(items[i]) || overflow != 0 || id < INT_MIN || id > INT_MAX) {
      ids.clear();
      return false;
    }
    ids.push_back(static_cast<int>(id));
  }
  return true;
}

}  // namespace

std::vector<int> ids_of(py::handle object, const char* flag) {
  std::vector<int> ids;
  if (exact_ints(object.ptr(), ids)) {
    // read
  } else if (py::isinstance<py::str>(object)) {
    throw py::type_error(std::string(flag) + ": expected a sequence of element ids, got a str");
  } else if (py::isinstance<py::array>(object)) {
    const auto array = integer_array(object, flag);
    if (array.ndim() != 1) throw py::value_error(std::string(flag) + ": expected a 1-D sequence of element ids");
    ids.assign(array.data(), array.data() + array.size());
  } else {
    for (py::handle item : py::iter(object)) {
      // operator.index: ints and numpy integers, not floats (1.5 is no id).
      PyObject* index = PyNumber_Index(item.ptr());
      if (index == nullptr) {
        PyErr_Clear();
        throw py::value_error(std::string(flag) + ": '" + py::str(item).cast<std::string>() +
                              "' is not an element id (a whole number >= 0)");
      }
      const long long id = PyLong_AsLongLong(index);
      Py_DECREF(index);
      if (PyErr_Occurred() || id < INT_MIN || id > INT_MAX) {
        PyErr_Clear();
        throw py::value_error(std::string(flag) + ": '" + py::str(item).cast<std::string>() +
                              "' is not an element id (a whole number >= 0)");
      }
      ids.push_back(static_cast<int>(id));
    }
  }
  // The CLI's reader of "3,17,42" refuses a negative id before the library sees it, with this
  // line; the library checks the range and repeats.
  for (int id : ids) {
    if (id < 0) {
      throw py::value_error(std::string(flag) + ": '" + std::to_string(id) + "' is not an element id (a whole number >= 0)");
    }
  }
  if (ids.empty()) throw py::value_error(std::string(flag) + ": no element ids given");
  return ids;
}

// Contacts from a points array and a normals array (n x d each), read by the library's contacts
// reader from a temporary CSV of every digit (%.17g reads back exactly): the normals are then
// normalised by the very code the CLI's --contacts runs, to the last bit (the same normalisation
// compiled into this module gave other last bits), with its checks. Its messages name the
// contacts by their row, from 0: "contacts[ROW]: ...".
std::vector<Contact> contacts_of(py::handle points, py::handle normals, int dimension) {
  if (normals.is_none()) {
    // One n x 2d array, each row the point, then the inward normal: a result's contacts_array.
    refuse_complex(points, "contacts");
    const py::object rows = py::module_::import("numpy").attr("asarray")(points, "float64");
    const py::object shape = rows.attr("shape");
    if (py::len(shape) != 2 || py::int_(shape[py::int_(1)]).cast<long>() != 2 * dimension) {
      throw py::value_error("contacts: without normals, an n x " + std::to_string(2 * dimension) +
                            " array (each row a point, then its inward normal, as a result's contacts_array), got "
                            "shape " + py::repr(shape).cast<std::string>());
    }
    const py::object columns = rows.attr("T");
    return contacts_of(columns[py::slice(0, dimension, 1)].attr("T"),
                       columns[py::slice(dimension, 2 * dimension, 1)].attr("T"), dimension);
  }
  const auto p = rows_of_numbers(points, "points", dimension);
  const auto n = rows_of_numbers(normals, "normals", dimension);
  if (p.shape(0) != n.shape(0)) {
    throw py::value_error("points and normals: " + std::to_string(p.shape(0)) + " points but " +
                          std::to_string(n.shape(0)) + " normals");
  }
  if (p.shape(0) == 0) throw py::value_error("points: no contacts given");
  std::string text;
  char number[32];
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    for (int k = 0; k < 2 * dimension; ++k) {
      const double value = k < dimension ? p.at(i, k) : n.at(i, k - dimension);
      if (!std::isfinite(value)) {
        throw py::value_error("contacts[" + std::to_string(i) + "]: coordinates must be finite numbers");
      }
      std::snprintf(number, sizeof number, "%.17g", value);
      text += (k > 0 ? "," : "") + std::string(number);
    }
    text += '\n';
  }
  char path[] = "/tmp/holdfast-contacts-XXXXXX.csv";
  const int fd = mkstemps(path, 4);
  if (fd < 0) {
    PyErr_SetFromErrno(PyExc_OSError);
    throw py::error_already_set();
  }
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  struct Remove {
    const char* path;
    ~Remove() { std::remove(path); }
  } remove{path};
  if (!written) throw py::value_error("contacts: cannot write the temporary file " + std::string(path));
  try {
    return read_contacts(path, dimension);
  } catch (const InputError& error) {
    // The file's line is the array's row, from 0 as numpy counts: "contacts[3]: ...".
    if (error.line() > 0) throw py::value_error("contacts[" + std::to_string(error.line() - 1) + "]: " + error.problem());
    std::string message = error.what();
    if (const auto at = message.find(path); at != std::string::npos) message.replace(at, std::strlen(path), "contacts");
    throw py::value_error(message);
  }
}

}  // namespace holdfast::python
