#include <gtest/gtest.h>

#include "coder/sim/mujoco_model.h"

namespace coder {
namespace sim {
namespace {

const char* const kFallingBox = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="box" pos="0 0 0.5">
      <freejoint/>
      <geom type="box" size="0.02 0.02 0.02" mass="0.1"/>
    </body>
  </worldbody>
</mujoco>)";

TEST(MujocoModel, CompilesInlineXmlAndSimulates) {
  MujocoModel m = MujocoModel::fromXmlString(kFallingBox);
  const int box = m.bodyId("box");
  EXPECT_DOUBLE_EQ(m.data()->qpos[2], 0.5);
  m.step(100);  // 0.2 s of free fall: about 0.2 m
  EXPECT_LT(m.data()->xpos[3 * box + 2], 0.35);
  m.reset();
  EXPECT_DOUBLE_EQ(m.data()->qpos[2], 0.5);
}

TEST(MujocoModel, CompileErrorCarriesMujocosMessage) {
  try {
    MujocoModel::fromXmlString(
        "<mujoco><worldbody><body><geom type='nosuchtype'/></body>"
        "</worldbody></mujoco>",
        "broken.xml");
    FAIL() << "expected SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nosuchtype"), std::string::npos) << e.what();
  }
}

TEST(MujocoModel, MissingFileIsNamed) {
  try {
    MujocoModel::fromFile("/nonexistent/xarm.xml");
    FAIL() << "expected SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/xarm.xml"), std::string::npos);
  }
}

TEST(MujocoModel, UnknownBodyIsNamed) {
  MujocoModel m = MujocoModel::fromXmlString(kFallingBox);
  EXPECT_THROW(m.bodyId("gripper"), SimError);
}

TEST(MujocoModel, MujocoFatalErrorsThrowInsteadOfExiting) {
  installMujocoErrorHandler();
  EXPECT_THROW(mju_error("deliberate test error"), SimError);
}

}  // namespace
}  // namespace sim
}  // namespace coder
