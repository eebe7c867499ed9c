// The candidates of a search (--candidates 1,2,3 or --candidates FILE), checked against a model
// of 1024 elements (the square refined 8 times): the input as a file, and as the inline list
// when it reads as one.
#include "fuzz_support.h"

#include "commands.h"

#include <holdfast/element_ids.h>
#include <holdfast/model.h>

#include <algorithm>

namespace {

const holdfast::Model& model() {
  static const holdfast::Model square = holdfast::refine(
      holdfast::Model::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, "square"), 8);
  return square;
}

void check(const std::vector<int>& ids) {
  std::vector<bool> seen(model().element_count(), false);
  for (int id : ids) {
    if (id < 0 || id >= model().element_count() || seen[id]) std::abort();  // out of range or repeated
    seen[id] = true;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = holdfast::fuzz::write_input(data, size, "txt");
  holdfast::fuzz::expect_only_input_errors([&] { check(holdfast::read_element_ids(path, model(), 8, "--candidates")); });
  // Only text of digits, commas and spaces is taken as a list; anything else would be opened as
  // a path, and the fuzzer must not open arbitrary files.
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) || c == ',' || c == ' '; })) {
    holdfast::fuzz::expect_only_input_errors([&] { check(holdfast::read_element_ids(text, model(), 8, "--candidates")); });
  }
  return 0;
}
