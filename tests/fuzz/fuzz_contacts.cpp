// The contacts file (--contacts FILE.csv): read_contacts() as a 2D and as a 3D file.
#include "fuzz_support.h"

#include <holdfast/contact.h>

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = holdfast::fuzz::write_input(data, size, "csv");
  for (int dimension : {2, 3}) {
    holdfast::fuzz::expect_only_input_errors([&] {
      for (const auto& contact : holdfast::read_contacts(path, dimension)) {
        // What is returned is usable: finite points and unit normals.
        if (!contact.point.allFinite() || !(std::abs(contact.normal.norm() - 1.0) < 1e-9)) std::abort();
      }
    });
  }
  return 0;
}
