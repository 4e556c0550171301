// Builds a one-line mooring in code (moorsim/builder.hpp), sweeps its length, shows an error
// message and writes the system as a MoorDyn deck that reads back (docs/user-guide.md, "Building a
// system in code"). Run in a scratch folder: it writes one_line.dat.
#include <moorsim/moorsim.hpp>

#include <cstdio>

int main() {
  moorsim::SystemBuilder b;
  b.set_depth(320.0);
  const auto chain = b.add_line_type("chain", 0.09, 77.7066, 384.243e6);
  b.line_type(chain).drag_normal = 1.6;  // the other fields, for the dynamic model
  const auto anchor = b.add_point(moorsim::PointKind::Fixed, {853.87, 0.0, -320.0});
  const auto fairlead = b.add_point(moorsim::PointKind::Vessel, {5.2, 0.0, -70.0});
  const auto line = b.add_line(chain, anchor, fairlead, 902.2);

  // A length sweep: edit, build (validates), re-solve.
  for (const double length : {902.2, 895.0, 885.0}) {
    b.set_line_length(line, length);
    const moorsim::System system = b.build();
    moorsim::StaticsState state = moorsim::make_statics_state(system);
    moorsim::solve_statics(system, moorsim::Pose{}, state);
    std::printf("L = %.1f m: fairlead tension %.1f kN\n", length,
                state.results().lines[0].catenary.tension_b() / 1e3);
  }

  // Errors name the item and the setting.
  try {
    b.set_line_length(line, -5.0);
  } catch (const moorsim::InputError& e) {
    std::printf("%s\n", e.what());
  }

  // The system as a MoorDyn deck that read_deck() reads back to the same model.
  moorsim::write_moordyn_deck(b.build(), moorsim::DynamicsOptions{}, "one_line.dat");
  const moorsim::Deck back = moorsim::read_deck("one_line.dat");
  std::printf("read back: %zu line of %.1f m\n", back.system.lines.size(),
              back.system.lines[0].unstretched_length);
}
