#include "json_python.h"

#include <string>
#include <unordered_map>

namespace holdfast::python {
namespace py = pybind11;

namespace {

// The keys of result objects are a few hundred field names, converted again for every result:
// kept as interned Python strings (their hash cached), made once each. Bounded, in case some
// object has keys without end; only touched with the GIL held.
PyObject* key_object(const std::string& key) {
  static std::unordered_map<std::string, PyObject*>* keys = new std::unordered_map<std::string, PyObject*>();
  if (const auto found = keys->find(key); found != keys->end()) {
    Py_INCREF(found->second);
    return found->second;
  }
  PyObject* object = PyUnicode_DecodeUTF8(key.data(), static_cast<Py_ssize_t>(key.size()), "replace");
  if (object == nullptr || keys->size() >= 4096) return object;
  PyUnicode_InternInPlace(&object);
  Py_INCREF(object);  // the cache's reference, never released
  keys->emplace(key, object);
  return object;
}

// Raw CPython calls rather than pybind11's wrappers: a result is built once per call, and its
// conversion is most of what a Python call adds to the library's (README, "Python").
template <class Json>
PyObject* convert(const Json& json) {
  switch (json.type()) {
    case Json::value_t::null:
      Py_RETURN_NONE;
    case Json::value_t::boolean:
      if (json.template get<bool>()) Py_RETURN_TRUE;
      Py_RETURN_FALSE;
    case Json::value_t::number_integer:
      return PyLong_FromLongLong(json.template get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return PyLong_FromUnsignedLongLong(json.template get<std::uint64_t>());
    case Json::value_t::number_float:
      return PyFloat_FromDouble(json.template get<double>());
    case Json::value_t::string: {
      const auto& text = json.template get_ref<const std::string&>();
      // "replace", as json_text() does when the CLI prints: a file name that is not UTF-8
      // must not make a result unreadable.
      return PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
    }
    case Json::value_t::array: {
      PyObject* list = PyList_New(static_cast<Py_ssize_t>(json.size()));
      if (list == nullptr) return nullptr;
      Py_ssize_t i = 0;
      for (const auto& item : json) {
        PyObject* value = convert(item);
        if (value == nullptr) {
          Py_DECREF(list);
          return nullptr;
        }
        PyList_SET_ITEM(list, i++, value);  // steals the reference
      }
      return list;
    }
    case Json::value_t::object: {
      PyObject* dict = PyDict_New();
      if (dict == nullptr) return nullptr;
      for (auto it = json.begin(); it != json.end(); ++it) {
        PyObject* value = convert(it.value());
        PyObject* key = value == nullptr ? nullptr : key_object(it.key());
        const int failed = key == nullptr ? -1 : PyDict_SetItem(dict, key, value);
        Py_XDECREF(key);
        Py_XDECREF(value);
        if (failed != 0) {
          Py_DECREF(dict);
          return nullptr;
        }
      }
      return dict;
    }
    case Json::value_t::binary:
    case Json::value_t::discarded:
      break;
  }
  Py_RETURN_NONE;
}

template <class Json>
py::object checked(const Json& json) {
  PyObject* object = convert(json);
  if (object == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(object);
}

}  // namespace

py::object to_python(const nlohmann::json& json) { return checked(json); }
py::object to_python(const nlohmann::ordered_json& json) { return checked(json); }

}  // namespace holdfast::python
