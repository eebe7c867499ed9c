// The picture of a set of contacts that the page offers for download: what the command line's
// `evaluate --svg` (2D) or `--ply` (3D) writes for the same contacts and settings, byte for byte.
#pragma once

#include <api/requests.h>

#include <string>
#include <vector>

namespace holdfast::serve {

struct PictureFile {
  std::string extension;     // "svg" or "ply"
  std::string content_type;  // kSvgType or "application/octet-stream"
  std::string text;
};

// `contacts` checked to lie on the model as --contacts are, their host elements kept for the
// colours of a PLY; `settings` are the case's contact settings (the request's other keys are
// refused, naming the first).
PictureFile result_picture(const api::ModelSource& source, const std::vector<Contact>& contacts,
                           const api::Request& settings);

}  // namespace holdfast::serve
