// MuJoCo plumbing: a model MuJoCo rejects is reported with MuJoCo's own message, and MuJoCo's
// errors and warnings reach armswing instead of ending the process.
#include <gtest/gtest.h>

#include <string>

#include "sim/mujoco_support.hpp"

namespace armswing::sim {
namespace {

// Expects loadModelFromString(mjcf) to throw MujocoError whose text holds every part.
void expectRejected(const std::string& mjcf, const std::vector<std::string>& parts) {
  try {
    loadModelFromString(mjcf);
    ADD_FAILURE() << "model accepted: " << mjcf;
  } catch (const MujocoError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("MuJoCo rejected the model: ", 0), 0u) << what;
    for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

TEST(MujocoSupport, RejectedModelCarriesMujocosMessage) {
  // Malformed XML: MuJoCo's parser names the problem.
  expectRejected("<mujoco><worldbody></mujoco>", {"XML"});
  // An unknown attribute: MuJoCo names it and the element.
  expectRejected("<mujoco><worldbody><geom type='sphere' size='0.1' colour='red'/></worldbody></mujoco>",
                 {"colour"});
  // A good model loads.
  EXPECT_NE(loadModelFromString("<mujoco><worldbody><geom type='sphere' size='0.1'/></worldbody></mujoco>"), nullptr);
}

TEST(MujocoSupport, ErrorsThrowAndWarningsAreRecorded) {
  installMujocoHandlers();
  takeMujocoWarnings();
  EXPECT_THROW(mju_error("armswing test error"), MujocoError);
  mju_warning("armswing test warning");
  const std::vector<std::string> warnings = takeMujocoWarnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("armswing test warning"), std::string::npos);
  EXPECT_TRUE(takeMujocoWarnings().empty());
}

}  // namespace
}  // namespace armswing::sim
