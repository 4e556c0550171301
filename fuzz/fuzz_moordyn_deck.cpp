// libFuzzer target: MoorDyn decks of every layout (parse_moordyn_deck), then the lumped-mass model
// (validation of the system and the options), its catenary start state, one force evaluation, the
// output channels and the stable-step estimate.
#include "fuzz_support.hpp"
#include "moorsim/dynamics.hpp"
#include "moorsim/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moorsim::fuzz::run([&] {
    const moorsim::Deck deck =
        moorsim::parse_moordyn_deck(moorsim::fuzz::as_text(data, size), moorsim::fuzz::kName);
    const moorsim::DynamicModel model(deck.system, deck.dynamics);
    moorsim::DynamicState state = model.make_state(model.vessel_kinematics(moorsim::Pose{}));
    model.evaluate(state);
    for (const moorsim::OutputChannel& channel : deck.outputs)
      (void)model.channel_value(state, channel);
    (void)model.stable_step_estimate();
  });
  return 0;
}
