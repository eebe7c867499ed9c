// A model reader on arbitrary bytes: load_model() of a file with the extension of the target
// (HOLDFAST_FUZZ_EXTENSION), so the format's parser, the OpenMesh paths and the model checks
// (closed, oriented, finite, not degenerate) all run.
#include "fuzz_support.h"

#include <holdfast/model_io.h>

#include <cmath>
#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
#ifdef HOLDFAST_FUZZ_STL_COUNT_FROM_SIZE
  // Binary STL: an 80-byte header, the triangle count, 50 bytes per triangle. A file whose count
  // does not match its size is refused before OpenMesh sees it (the stl_text target covers
  // that), so here the count is set from the size and every input reaches the binary reader.
  std::vector<std::uint8_t> bytes(data, data + size);
  if (bytes.size() < 84) bytes.resize(84, 0);
  bytes.resize(84 + (bytes.size() - 84) / 50 * 50);
  const std::uint32_t count = static_cast<std::uint32_t>((bytes.size() - 84) / 50);
  std::memcpy(bytes.data() + 80, &count, 4);  // little-endian, as on every machine holdfast targets
  // "solid" at the start would make it text when the sizes happen to disagree; they never do here.
  const std::string path = holdfast::fuzz::write_input(bytes.data(), bytes.size(), HOLDFAST_FUZZ_EXTENSION);
#else
  const std::string path = holdfast::fuzz::write_input(data, size, HOLDFAST_FUZZ_EXTENSION);
#endif
  holdfast::fuzz::expect_only_input_errors([&] {
    const holdfast::Model model = holdfast::load_model(path);
    // A model that loads is whole: every element has a centre, a unit normal and a size.
    for (int e = 0; e < model.element_count(); ++e) {
      if (!(model.element_size(e) > 0.0) || !model.centre(e).allFinite() ||
          !(std::abs(model.inward_normal(e).norm() - 1.0) < 1e-9)) {
        std::abort();
      }
    }
  });
  return 0;
}
