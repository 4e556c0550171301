// libFuzzer target: gridded seabeds in MoorDyn's SeafloorFile layout (parse_seabed_grid), then the
// bilinear height, gradient and normal at the nodes, between them and outside the grid.
#include "fuzz_support.hpp"
#include "moorsim/io.hpp"
#include "moorsim/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moorsim::fuzz::run([&] {
    const auto grid =
        moorsim::parse_seabed_grid(moorsim::fuzz::as_text(data, size), moorsim::fuzz::kName);
    moorsim::Environment env;
    env.depth = 100.0;
    env.seabed_grid = grid;
    env.validate();
    const auto probe = [&](double x, double y) {
      (void)env.seabed_height(x, y);
      (void)env.seabed_normal_at(x, y);
      (void)grid->gradient(x, y);
    };
    const std::size_t nx = grid->x.size(), ny = grid->y.size();
    probe(grid->x.front() - 1.0, grid->y.front() - 1.0);
    probe(grid->x.back() + 1.0, grid->y.back() + 1.0);
    for (std::size_t i = 0; i < nx && i < 16; ++i) {
      for (std::size_t j = 0; j < ny && j < 16; ++j) {
        probe(grid->x[i], grid->y[j]);
        if (i + 1 < nx && j + 1 < ny)
          probe(0.5 * (grid->x[i] + grid->x[i + 1]), 0.5 * (grid->y[j] + grid->y[j + 1]));
      }
    }
  });
  return 0;
}
