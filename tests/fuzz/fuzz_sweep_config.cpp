// The sweep config reader (holdfast sweep CONFIG): any bytes as a TOML file, read against the
// registry's solvers and validated as holdfast sweep does before any run. Only InputError and
// std::invalid_argument (exit 2) may come out.
#include "fuzz_support.h"

#include <harness/config_file.h>
#include <harness/sweep_spec.h>
#include <registry.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = holdfast::fuzz::write_input(data, size, "toml");
  holdfast::fuzz::expect_only_input_errors([&] {
    const holdfast::harness::SweepSpec spec = holdfast::harness::read_sweep_config(path, holdfast::solver_registry());
    holdfast::harness::validate(spec, holdfast::solver_registry());
  });
  return 0;
}
