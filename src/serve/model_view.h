// What the page needs to draw a model: its vertices and triangles (3D) or its contour (2D), every
// element's centre and inward normal, the centroid and rho (the scale of the cones), with the
// fields of `info --json`. Coordinates go out in single precision: a drawing needs no more, and
// a 20,000-triangle mesh stays a few megabytes. "inapplicable_settings" names the contact
// settings the model refuses even at their defaults (cone-edges in 2D): the page hides them.
#pragma once

#include <api/requests.h>

#include <nlohmann/json.hpp>

namespace holdfast::serve {

nlohmann::json model_view(const api::ModelSource& source);

}  // namespace holdfast::serve
