// JSON values (what the library's commands return) as Python objects: dict, list, str, int,
// float, bool, None.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace holdfast::python {

// Objects keep the JSON's key order (sorted for nlohmann::json, as written for ordered_json);
// integers keep their sign, so that a seed of 2^64 - 1 reads back as the CLI printed it.
// Needs the GIL.
pybind11::object to_python(const nlohmann::json& json);
pybind11::object to_python(const nlohmann::ordered_json& json);

}  // namespace holdfast::python
