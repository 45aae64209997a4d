// GaitPlan::sample does not allocate: counts global operator new calls while sampling.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "gait/gait_plan.hpp"

namespace {

// Allocations seen while counting is on (this thread's sampling only).
std::atomic<long> g_allocations{0};
// Counting switch.
std::atomic<bool> g_counting{false};

}  // namespace

// Replacement global allocation functions that count while g_counting is set.
void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC flags free() of operator-new memory once these are inlined; here new is malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace armswing::gait {
namespace {

// Samples the whole plan (and beyond) with counting on; returns the allocations.
long allocationsWhileSampling(const GaitPlan& plan) {
  GaitSample sample;
  g_allocations = 0;
  g_counting = true;
  for (double t = -1.0; t < plan.duration() + 1.0; t += 0.001) plan.sample(t, sample);
  g_counting = false;
  return g_allocations.load();
}

TEST(GaitPlanAllocation, SampleDoesNotAllocate) {
  GaitParams p;
  // Sanity check of the counter itself.
  g_allocations = 0;
  g_counting = true;
  auto* probe = new GaitPlan(p);
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
  EXPECT_EQ(allocationsWhileSampling(*probe), 0);
  delete probe;

  p.half_period = 0.5;
  p.double_support_ratio = 0.1;
  p.steps = 16;
  p.stand_time = 2.0;
  const GaitPlan dynamic(p);
  EXPECT_EQ(allocationsWhileSampling(dynamic), 0);
}

}  // namespace
}  // namespace armswing::gait
