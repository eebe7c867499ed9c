// Element ids and contacts given from Python (lists, tuples, numpy arrays), read with the
// checks and messages of the command line's readers.
#pragma once

#include <holdfast/contact.h>

#include <pybind11/pybind11.h>

#include <vector>

namespace holdfast::python {

// The element ids of `object` (a sequence of ints or a 1-D integer array); `flag` names them in
// the messages ("--elements"). ValueError for a negative, fractional or missing id, TypeError
// for a str.
std::vector<int> ids_of(pybind11::handle object, const char* flag);

// Contacts from an n x d points array and an n x d normals array, through the library's
// contacts reader (its normalisation and checks, to the last bit); `normals` None: `points` is
// n x 2d, each row the point then the normal (a result's contacts_array).
std::vector<Contact> contacts_of(pybind11::handle points, pybind11::handle normals, int dimension);

}  // namespace holdfast::python
