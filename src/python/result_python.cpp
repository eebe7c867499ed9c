#include "result_python.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>

namespace holdfast::python {
namespace py = pybind11;

namespace {

// Indexed by the key's rank among the keys sorted as std::string compares them (the order of
// nlohmann::json's objects); made once at import and kept for the interpreter's life.
std::array<PyObject*, kResultKeyCount> key_objects{};
std::array<int, kResultKeyCount> key_rank{};

// The last text written under each key and its str: most texts repeat from one result to the
// next (the command, the version, the model's name, the settings' names), and a str is
// immutable, so the same object is shared rather than decoded and freed again on every call.
struct LastText {
  std::string text;
  PyObject* object = nullptr;  // a reference kept for the interpreter's life, as the keys
};
std::array<LastText, kResultKeyCount> last_texts;

}  // namespace

void make_result_keys() {
  std::array<int, kResultKeyCount> by_rank{};
  std::iota(by_rank.begin(), by_rank.end(), 0);
  std::sort(by_rank.begin(), by_rank.end(),
            [](int a, int b) { return std::strcmp(kResultKeyNames[a], kResultKeyNames[b]) < 0; });
  for (int rank = 0; rank < kResultKeyCount; ++rank) {
    key_rank[by_rank[rank]] = rank;
    PyObject* key = PyUnicode_InternFromString(kResultKeyNames[by_rank[rank]]);
    if (key == nullptr) throw py::error_already_set();
    key_objects[rank] = key;
  }
}

PyFields::~PyFields() {
  for (std::uint64_t bits = present_; bits != 0; bits &= bits - 1) Py_DECREF(values_[__builtin_ctzll(bits)]);
}

void PyFields::put(ResultKey key, PyObject* value) {
  if (value == nullptr) {
    failed_ = true;
    return;
  }
  const int rank = key_rank[static_cast<int>(key)];
  const std::uint64_t bit = std::uint64_t{1} << rank;
  if ((present_ & bit) != 0) Py_DECREF(values_[rank]);  // written again: replaced, as in JSON
  values_[rank] = value;
  present_ |= bit;
}

void PyFields::number(ResultKey key, double value) {
  if (!std::isfinite(value)) return null(key);
  put(key, PyFloat_FromDouble(value));
}

void PyFields::integer(ResultKey key, long long value) { put(key, PyLong_FromLongLong(value)); }

void PyFields::boolean(ResultKey key, bool value) { put(key, PyBool_FromLong(value ? 1 : 0)); }

void PyFields::text(ResultKey key, std::string_view value) {
  LastText& last = last_texts[static_cast<int>(key)];
  if (last.object == nullptr || last.text != value) {
    // "replace", as json_text() does when the CLI prints: a file name that is not UTF-8 must not
    // make a result unreadable.
    PyObject* object = PyUnicode_DecodeUTF8(value.data(), static_cast<Py_ssize_t>(value.size()), "replace");
    if (object == nullptr) return put(key, nullptr);
    Py_XDECREF(last.object);
    last.object = object;
    last.text.assign(value);
  }
  Py_INCREF(last.object);
  put(key, last.object);
}

void PyFields::null(ResultKey key) {
  Py_INCREF(Py_None);
  put(key, Py_None);
}

void PyFields::point(ResultKey key, const Eigen::Vector3d& point, int dimension) {
  PyObject* list = PyList_New(dimension);
  for (int k = 0; list != nullptr && k < dimension; ++k) {
    PyObject* coordinate = PyFloat_FromDouble(point[k]);
    if (coordinate == nullptr) {
      Py_CLEAR(list);
      break;
    }
    PyList_SET_ITEM(list, k, coordinate);
  }
  put(key, list);
}

void PyFields::integers(ResultKey key, const std::vector<int>& values) {
  PyObject* list = PyList_New(static_cast<Py_ssize_t>(values.size()));
  for (std::size_t i = 0; list != nullptr && i < values.size(); ++i) {
    PyObject* value = PyLong_FromLong(values[i]);
    if (value == nullptr) {
      Py_CLEAR(list);
      break;
    }
    PyList_SET_ITEM(list, static_cast<Py_ssize_t>(i), value);
  }
  put(key, list);
}

PyObject* PyFields::release() {
  if (failed_) return nullptr;
  // Sized for its keys at once: a result's 30-odd keys would otherwise grow the table 3 times.
  PyObject* dict = _PyDict_NewPresized(__builtin_popcountll(present_));
  if (dict == nullptr) return nullptr;
  for (std::uint64_t bits = present_; bits != 0; bits &= bits - 1) {
    const int rank = __builtin_ctzll(bits);
    if (PyDict_SetItem(dict, key_objects[rank], values_[rank]) != 0) {
      Py_DECREF(dict);
      return nullptr;
    }
  }
  return dict;
}

py::dict PyFields::take() {
  PyObject* dict = release();
  if (dict == nullptr) {
    if (!PyErr_Occurred()) PyErr_NoMemory();
    throw py::error_already_set();
  }
  return py::reinterpret_steal<py::dict>(dict);
}

}  // namespace holdfast::python
