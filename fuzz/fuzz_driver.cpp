// libFuzzer target: MoorDyn driver files (parse_md_driver) and the output path they name.
#include "fuzz_support.hpp"
#include "moorsim/driver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moorsim::fuzz::run([&] {
    const moorsim::DriverFile driver = moorsim::parse_md_driver(
        moorsim::fuzz::as_text(data, size), "/nonexistent-moorsim-fuzz/md_driver.inp");
    (void)driver.output_path();
  });
  return 0;
}
