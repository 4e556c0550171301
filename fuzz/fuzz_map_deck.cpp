// libFuzzer target: MAP decks (parse_map_deck), then the network statics with capped iterations
// and the vessel stiffness of a converged solve.
#include <cmath>

#include "fuzz_support.hpp"
#include "moorsim/io.hpp"
#include "moorsim/statics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moorsim::fuzz::run([&] {
    moorsim::ReadOptions read;
    read.depth = 320.0;  // MAP decks carry no depth
    const moorsim::Deck deck =
        moorsim::parse_map_deck(moorsim::fuzz::as_text(data, size), moorsim::fuzz::kName, read);
    moorsim::StaticsOptions options = deck.statics;
    options.max_iterations = std::min(options.max_iterations, 20);
    options.line.max_iterations = std::min(options.line.max_iterations, 50);
    moorsim::StaticsState state = moorsim::make_statics_state(deck.system);
    const moorsim::StaticsSummary summary =
        moorsim::solve_statics(deck.system, moorsim::Pose{}, state, options);
    if (summary.converged()) {
      const moorsim::Matrix6d k = moorsim::vessel_stiffness(deck.system, state, options.line);
      (void)k;
    }
  });
  return 0;
}
