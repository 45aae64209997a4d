// Instruction counts of one control tick per support, for callgrind: the six states of
// bench/control_tick_bench.cpp (static preset; double support at 2.4 s, single support at 3.4 s
// with the moment free and zero, the stance toe line alone, heel line + flat sole, heel line + toe line), N ticks each
// (robot view from a copy of the world's data after mj_step1, then compute()), each case in its
// own callgrind dump; the single-support-free case also runs N mj_step of the same state. The
// walks up to each state run uninstrumented (--instr-atstart=no) and keep their plans in
// /tmp/cg/plans. Built as build/armswing_tick_callgrind where valgrind's callgrind.h is installed
// (its own folder, so the Google Benchmark binary's glob of bench/*.cpp leaves it out). Run:
//   mkdir -p /tmp/cg/plans
//   valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=/tmp/cg/tick.out build/armswing_tick_callgrind 20
//   callgrind_annotate --inclusive=yes /tmp/cg/tick.out.N   (N = 1..6; divide by 20)
#include <valgrind/callgrind.h>

#include <cstdio>
#include <memory>
#include <string>

#include "experiment/config.hpp"
#include "experiment/walk_session.hpp"
#include "experiment/walk_tasks.hpp"
#include "sim/mujoco_support.hpp"

namespace {

using namespace armswing;
using experiment::SessionStatus;
using experiment::WalkSession;

// Which contacts the counted tick uses (as in bench/control_tick_bench.cpp).
enum class Feet { AsWalked, StanceToeLine, HeelLineAndFlat, HeelLineAndToeLine };

// One counted state: dump name, walk time (s), control.foot_moment, contacts.
struct Case {
  const char* name;
  double t;
  const char* foot_moment;
  Feet feet;
};

// One tick, out of line so that callgrind_annotate shows it alone.
[[gnu::noinline]] const double* benchTick(robot::RobotView& robot, const mjData* d, wbc::WholeBodyController& c,
                                          const wbc::TaskReference& ref) {
  robot.updateFromStep(d);
  return c.compute(ref).tau.data();
}

// One physics step, out of line for the same reason.
[[gnu::noinline]] void physicsStep(const mjModel* m, mjData* d) { mj_step(m, d); }

}  // namespace

int main(int argc, char** argv) {
  const int N = argc > 1 ? std::atoi(argv[1]) : 20;
  const Case cases[] = {{"double", 2.4, "free", Feet::AsWalked},
                        {"single_free", 3.4, "free", Feet::AsWalked},
                        {"single_zero", 3.4, "zero", Feet::AsWalked},
                        {"toe_line", 3.4, "zero", Feet::StanceToeLine},
                        {"heel_flat", 2.4, "free", Feet::HeelLineAndFlat},
                        {"heel_toe", 2.4, "free", Feet::HeelLineAndToeLine}};
  double sink = 0;
  for (const Case& c : cases) {
    const auto config = experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/static.yaml",
                                               {std::string("control.foot_moment=") + c.foot_moment});
    auto s = std::make_unique<WalkSession>(config, "/tmp/cg/plans");
    while (s->tick() == SessionStatus::Running && s->record().time < c.t) {
    }
    const mjModel* m = s->world().model();
    mjData* d = mj_copyData(nullptr, m, s->world().data());
    mjData* d_step = mj_copyData(nullptr, m, d);
    mj_step1(m, d);
    auto& robot = const_cast<robot::RobotView&>(s->robot());
    wbc::TaskReference ref = s->reference();
    const auto frames = experiment::walkFrames(m);
    for (int foot = 0; foot < 2; ++foot) {
      if (ref.contacts[foot].type == wbc::ContactType::None) continue;
      if (c.feet == Feet::StanceToeLine) ref.contacts[foot] = {wbc::ContactType::Line5, frames.toe_site[foot]};
      if (c.feet == Feet::HeelLineAndFlat && foot == 0) {
        ref.contacts[foot] = {wbc::ContactType::Line5, frames.heel_site[foot]};
      }
      if (c.feet == Feet::HeelLineAndToeLine) {
        ref.contacts[foot] = {wbc::ContactType::Line5, foot == 0 ? frames.heel_site[foot] : frames.toe_site[foot]};
      }
    }
    sink += benchTick(robot, d, s->controller(), ref)[0];  // first use of this contact set
    CALLGRIND_START_INSTRUMENTATION;
    CALLGRIND_ZERO_STATS;
    for (int i = 0; i < N; ++i) sink += benchTick(robot, d, s->controller(), ref)[0];
    if (std::string(c.name) == "single_free") {
      for (int i = 0; i < N; ++i) physicsStep(m, d_step);
    }
    CALLGRIND_DUMP_STATS_AT(c.name);
    CALLGRIND_STOP_INSTRUMENTATION;
    const double* tau = s->controller().compute(ref).tau.data();
    std::printf("%s tau0 %.17g tau5 %.17g\n", c.name, tau[0], tau[5]);
    mj_deleteData(d);
    mj_deleteData(d_step);
  }
  std::printf("sink %g\n", sink);
}
