// Results written straight into Python objects by the library's writers over an output
// (holdfast/result_fields.h, api/evaluation_fields.h): the dict that to_python() of the JSON
// would give, key for key and in the JSON's (sorted) key order, without the JSON object made in
// between, which was most of what a call from Python added to the library's (README, "Python").
#pragma once

#include <holdfast/result_fields.h>

#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace holdfast::python {

// The keys as interned Python strings, made once; called at import, with the GIL.
void make_result_keys();

// An output of the writers making one dict. Needs the GIL. Numbers that are not finite become
// None, as the JSON prints them (null).
class PyFields {
 public:
  PyFields() = default;
  PyFields(const PyFields&) = delete;
  PyFields& operator=(const PyFields&) = delete;
  ~PyFields();

  void number(ResultKey key, double value);
  void integer(ResultKey key, long long value);
  void boolean(ResultKey key, bool value);
  void text(ResultKey key, std::string_view value);
  void null(ResultKey key);
  void point(ResultKey key, const Eigen::Vector3d& point, int dimension);
  void integers(ResultKey key, const std::vector<int>& values);
  template <class Fill>
  void object(ResultKey key, Fill&& fill) {
    PyFields inner;
    fill(inner);
    put(key, inner.release());
  }
  template <class Each>
  void objects(ResultKey key, std::size_t count, Each&& each) {
    PyObject* list = PyList_New(static_cast<Py_ssize_t>(count));
    for (std::size_t i = 0; list != nullptr && i < count; ++i) {
      PyFields inner;
      each(i, inner);
      PyObject* item = inner.release();
      if (item == nullptr) {
        Py_CLEAR(list);
        break;
      }
      PyList_SET_ITEM(list, static_cast<Py_ssize_t>(i), item);  // steals the reference
    }
    put(key, list);
  }

  // The dict (a new reference), keys in sorted order as nlohmann::json keeps them; nullptr with
  // a Python error set when an object could not be made.
  PyObject* release();
  // release() as a pybind11 dict, raising the error.
  pybind11::dict take();

 private:
  void put(ResultKey key, PyObject* value);  // steals `value`; nullptr marks a failure

  static_assert(kResultKeyCount <= 64, "one bit per key in present_");
  std::array<PyObject*, kResultKeyCount> values_;  // by the key's rank in sorted order
  std::uint64_t present_ = 0;
  bool failed_ = false;
};

}  // namespace holdfast::python
