// OC3-Hywind under a prescribed surge, through the C++ module interface (moorsim/module.hpp).
//
// Reads the MoorDyn deck given on the command line (default examples/oc3/lines.txt, the bundled
// deck, relative to the repository root), finds the initial state by dynamic relaxation (the deck's
// TmaxIC, CdScaleIC, threshIC), steps 10 s with coupling step 0.01 s while every vessel point
// surges as x(t) = 5 sin(2 pi t / 20) m, and prints each line's fairlead tension at t = 10 s with
// 17 significant digits. examples/c, examples/fortran (and examples/python) do the same through
// their interfaces and print the same numbers.
//
//   build/user/examples/moorsim_example_cpp [MOORDYN_DECK]
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <vector>

#include "moorsim/io.hpp"
#include "moorsim/module.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAmplitude = 5.0;  // m
constexpr double kPeriod = 20.0;    // s
constexpr double kDt = 0.01;        // coupling step, s
constexpr int kSteps = 1000;        // 10 s
constexpr const char* kDefaultDeck = "examples/oc3/lines.txt";

// The coupled points' kinematics at time t: the deck positions r0 moved by the surge.
moorsim::module::Inputs surge(const std::vector<Eigen::Vector3d>& r0, double t) {
  const double w = 2.0 * kPi / kPeriod;
  const double x = kAmplitude * std::sin(w * t), v = kAmplitude * w * std::cos(w * t);
  moorsim::module::Inputs u;
  for (const Eigen::Vector3d& r : r0) {
    Eigen::Vector3d p = r;
    p.x() += x;
    u.coupled.positions.push_back(p);
    u.coupled.velocities.emplace_back(v, 0.0, 0.0);
  }
  return u;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: %s [MOORDYN_DECK]\n", argv[0]);
    return 2;
  }
  namespace mm = moorsim::module;
  try {
    const moorsim::Deck deck = moorsim::read_deck(argc == 2 ? argv[1] : kDefaultDeck);
    auto model = std::make_shared<const moorsim::DynamicModel>(deck.system, deck.dynamics);
    std::vector<Eigen::Vector3d> r0;
    for (const int i : model->coupled_points())
      r0.push_back(deck.system.points[static_cast<std::size_t>(i)].position);

    // Init: the fairlead tension of every line as the output channels.
    mm::InitInput in;
    in.model = model;
    in.coupled = surge(r0, 0.0).coupled;
    in.options.coupling_step = kDt;
    for (const moorsim::Line& l : deck.system.lines) {
      moorsim::OutputChannel c;
      c.name = "FAIRTEN" + std::to_string(l.id);
      c.object = moorsim::ChannelObject::LineNode;
      c.id = l.id;
      c.node = -1;  // end B, the fairlead
      c.quantity = moorsim::ChannelQuantity::Tension;
      in.channels.push_back(c);
    }
    mm::Parameters p;
    mm::Inputs u;
    mm::ContinuousStates x;
    mm::ConstraintStates z;
    mm::OtherStates other;
    mm::Outputs y;
    mm::InitOutput info;
    mm::init(in, p, u, x, z, other, y, info);

    // The loose-coupling loop: inputs at t_n and t_{n+1}, UpdateStates, CalcOutput at t_{n+1}.
    for (int k = 1; k <= kSteps; ++k) {
      const double t = (k - 1) * kDt;
      const mm::Inputs next = surge(r0, k * kDt);
      const mm::Inputs inputs[2] = {u, next};
      const double times[2] = {t, t + kDt};
      mm::update_states(t, k - 1, inputs, times, p, x, z, other);
      mm::calc_output(t + kDt, next, p, x, z, other, y);
      u = next;
    }
    for (std::size_t c = 0; c < p.channels.size(); ++c)
      std::printf("%s %.17g\n", p.channels[c].name.c_str(), y.channels[c]);
    mm::end(p, u, x, z, other, y);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
