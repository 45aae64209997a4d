#include "sim/mujoco_support.hpp"

#include <cstring>
#include <mutex>

namespace armswing::sim {

namespace {

std::mutex g_warning_mutex;
std::vector<std::string> g_warnings;

// mju_error handler: MuJoCo must not continue, so unwind to the caller.
void onMujocoError(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }

// mju_warning handler: keep the message for the run summary.
void onMujocoWarning(const char* msg) {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  if (g_warnings.size() < 1000) g_warnings.emplace_back(msg);
}

}  // namespace

void installMujocoHandlers() {
  mju_user_error = onMujocoError;
  mju_user_warning = onMujocoWarning;
}

std::vector<std::string> takeMujocoWarnings() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  std::vector<std::string> out;
  out.swap(g_warnings);
  return out;
}

ModelPtr loadModelFromString(const std::string& mjcf) {
  installMujocoHandlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "armswing_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw MujocoError("could not create the in-memory model file");
  }
  const int idx = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[idx], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteFileVFS(vfs.get(), name);
  if (!m) throw MujocoError(std::string("MuJoCo rejected the model: ") + error);
  return ModelPtr(m);
}

}  // namespace armswing::sim
