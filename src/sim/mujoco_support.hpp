// MuJoCo plumbing shared by every room that loads models: error/warning handlers and loading
// an MJCF document from memory.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace armswing::sim {

// A MuJoCo error (mju_error) or a model MuJoCo rejected; the message is MuJoCo's.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs handlers: mju_error throws MujocoError (MuJoCo 2.2.2's default waits for Enter and
// exits), mju_warning is recorded. Idempotent; call once at start-up.
void installMujocoHandlers();

// Warnings MuJoCo reported since the last call, oldest first; clears the list.
std::vector<std::string> takeMujocoWarnings();

// Owning pointers to MuJoCo's model and data.
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles an MJCF document held in memory; throws MujocoError with MuJoCo's message.
ModelPtr loadModelFromString(const std::string& mjcf);

}  // namespace armswing::sim
