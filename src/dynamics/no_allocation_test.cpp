// A time step of the lumped-mass model allocates no heap memory: this program counts every operator
// new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "moorsim/dynamics.hpp"
#include "support/systems.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace moorsim {
namespace {

TEST(LumpedMassAllocation, StepAllocatesNothing) {
  System s = testing::oc3_two_segment(20000.0, 0.0);  // lines, free points and coupled points
  for (LineType& t : s.line_types) {
    t.drag_normal = 1.6;
    t.added_mass_normal = 1.0;
    t.internal_damping = -0.8;
  }
  for (const TimeScheme scheme : {TimeScheme::RK2, TimeScheme::RK4, TimeScheme::GenAlpha}) {
    DynamicsOptions o;
    o.time_step = 2e-3;
    o.scheme = scheme;
    const DynamicModel model(s, o);
    DynamicState st = model.make_state(model.vessel_kinematics(Pose{}));
    Pose p;
    p.translation.x() = 0.1;
    const CoupledKinematics next = model.vessel_kinematics(p);
    model.step(st, next, 0.01);  // first step: nothing left to size
    const long before = g_allocations.load();
    for (int k = 0; k < 20; ++k)
      model.step(st, next, 0.01);
    EXPECT_EQ(g_allocations.load() - before, 0) << "heap allocations in 20 coupling steps";
  }
}

}  // namespace
}  // namespace moorsim
