// The control tick (state in, torques out: the robot view taking the world's mj_step1 results +
// all priority levels) on the default human, in double and single support, with flat soles and
// with heel or toe line contacts (the general contact path: a toe line alone, heel and toe lines;
// and a mixed pair), beside one mj_step
// of the same model, the real-time factor of a whole walk and the time it takes to plan it. Run: build/armswing_bench
#include <benchmark/benchmark.h>

#include "experiment/config.hpp"
#include "experiment/walk_session.hpp"
#include "experiment/walk_tasks.hpp"
#include "sim/mujoco_support.hpp"

namespace {

using armswing::experiment::Config;
using armswing::experiment::SessionStatus;
using armswing::experiment::WalkSession;
namespace sim = armswing::sim;

Config presetConfig(const char* name, const char* foot_moment) {
  return armswing::experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/" + name + ".yaml",
                                          {std::string("control.foot_moment=") + foot_moment});
}

// A static walk advanced to time t (double support at 2.4 s, single support at 3.4 s).
std::unique_ptr<WalkSession> sessionAt(double t, const char* foot_moment = "free") {
  auto s = std::make_unique<WalkSession>(presetConfig("static", foot_moment));
  while (s->tick() == SessionStatus::Running && s->record().time < t) {
  }
  return s;
}

// Which contacts the benchmarked tick uses: the walk's own (flat soles), or, on the same state,
// the stance feet on heel or toe edges (Line5, the contact kinds of heel-to-toe walking).
enum class Feet { AsWalked, StanceToeLine, HeelLineAndFlat, HeelLineAndToeLine };

// One benchmarked tick, kept out of line so that callgrind can count it alone
// (--toggle-collect='*benchTick*').
[[gnu::noinline]] const double* benchTick(armswing::robot::RobotView& robot, const mjData* d,
                                          armswing::wbc::WholeBodyController& controller,
                                          const armswing::wbc::TaskReference& ref) {
  robot.updateFromStep(d);
  return controller.compute(ref).tau.data();
}

void controlTick(benchmark::State& state, double t, const char* foot_moment, Feet feet = Feet::AsWalked) {
  auto s = sessionAt(t, foot_moment);
  // The walk's tick reads the world's data between the step's halves: a copy after mj_step1.
  const mjModel* m = s->world().model();
  const sim::DataPtr step1{mj_copyData(nullptr, m, s->world().data())};
  mj_step1(m, step1.get());
  const mjData* d = step1.get();
  auto& robot = const_cast<armswing::robot::RobotView&>(s->robot());
  armswing::wbc::TaskReference ref = s->reference();
  const armswing::experiment::WalkFrames frames = armswing::experiment::walkFrames(s->world().model());
  using armswing::wbc::ContactType;
  for (int foot = 0; foot < 2; ++foot) {
    if (ref.contacts[foot].type == ContactType::None) continue;
    if (feet == Feet::StanceToeLine) ref.contacts[foot] = {ContactType::Line5, frames.toe_site[foot]};
    if (feet == Feet::HeelLineAndFlat && foot == 0) ref.contacts[foot] = {ContactType::Line5, frames.heel_site[foot]};
    if (feet == Feet::HeelLineAndToeLine) {
      ref.contacts[foot] = {ContactType::Line5, foot == 0 ? frames.heel_site[foot] : frames.toe_site[foot]};
    }
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(benchTick(robot, d, s->controller(), ref));
  }
}

void BM_ControlTick_DoubleSupport(benchmark::State& state) { controlTick(state, 2.4, "free"); }
void BM_ControlTick_SingleSupport(benchmark::State& state) { controlTick(state, 3.4, "free"); }
void BM_ControlTick_SingleSupportZeroMoment(benchmark::State& state) { controlTick(state, 3.4, "zero"); }
void BM_ControlTick_ToeLineSingleSupportZeroMoment(benchmark::State& state) {
  controlTick(state, 3.4, "zero", Feet::StanceToeLine);
}
void BM_ControlTick_HeelLineAndFlatDoubleSupport(benchmark::State& state) {
  controlTick(state, 2.4, "free", Feet::HeelLineAndFlat);
}

void BM_ControlTick_HeelLineAndToeLineDoubleSupport(benchmark::State& state) {
  controlTick(state, 2.4, "free", Feet::HeelLineAndToeLine);
}

void BM_MjStep(benchmark::State& state) {
  auto s = sessionAt(3.4);
  const mjModel* m = s->world().model();
  mjData* d = mj_copyData(nullptr, m, s->world().data());
  mjData* d0 = mj_copyData(nullptr, m, d);
  long n = 0;
  for (auto _ : state) {
    mj_step(m, d);
    if (++n % 100 == 0) {  // stay near the measured state
      state.PauseTiming();
      mj_copyData(d, m, d0);
      state.ResumeTiming();
    }
  }
  mj_deleteData(d);
  mj_deleteData(d0);
}

void BM_DynamicWalkRealTimeFactor(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    WalkSession s(presetConfig("dynamic", "free"));
    state.ResumeTiming();
    while (s.tick() == SessionStatus::Running) {
    }
    state.counters["sim_s"] = s.record().time;
  }
}

// Building the dynamic walk: model, standing pose and planning (the ZMP correction's dry runs).
void BM_DynamicWalkPlanning(benchmark::State& state) {
  for (auto _ : state) {
    WalkSession s(presetConfig("dynamic", "free"));
    benchmark::DoNotOptimize(s.planCheck().cop_error_max_m);
  }
}

BENCHMARK(BM_ControlTick_DoubleSupport)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlTick_SingleSupport)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlTick_SingleSupportZeroMoment)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlTick_ToeLineSingleSupportZeroMoment)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlTick_HeelLineAndFlatDoubleSupport)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlTick_HeelLineAndToeLineDoubleSupport)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MjStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DynamicWalkRealTimeFactor)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_DynamicWalkPlanning)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
