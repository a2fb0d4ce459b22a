#include "coder/sim/mujoco_model.h"

#include <array>
#include <fstream>

namespace coder {
namespace sim {

namespace {

[[noreturn]] void throwOnMujocoError(const char* message) {
  throw SimError(std::string("MuJoCo error: ") + message);
}

std::string compileError(const std::string& what, const char* error) {
  return what + ": " + (error[0] != '\0' ? std::string(error) : std::string("unknown error"));
}

}  // namespace

void installMujocoErrorHandler() { mju_user_error = throwOnMujocoError; }

MujocoModel::MujocoModel(mjModel* model) : model_(model), data_(mj_makeData(model)) {
  if (!data_) {
    throw SimError("MuJoCo could not allocate mjData");
  }
}

MujocoModel MujocoModel::fromXmlString(const std::string& xml, const std::string& name) {
  installMujocoErrorHandler();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw SimError(name + ": cannot create MuJoCo virtual file");
  }
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[index]));
  std::array<char, 1024> error{};
  mjModel* model = mj_loadXML(name.c_str(), vfs.get(), error.data(), error.size());
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    throw SimError(compileError(name, error.data()));
  }
  return MujocoModel(model);
}

MujocoModel MujocoModel::fromFile(const std::string& path) {
  installMujocoErrorHandler();
  if (!std::ifstream(path)) {
    throw SimError(path + ": model file not found or not readable");
  }
  std::array<char, 1024> error{};
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error.data(), error.size());
  if (model == nullptr) {
    throw SimError(compileError(path, error.data()));
  }
  return MujocoModel(model);
}

void MujocoModel::reset() { mj_resetData(model_.get(), data_.get()); }

void MujocoModel::step(int steps) {
  for (int i = 0; i < steps; ++i) {
    mj_step(model_.get(), data_.get());
  }
  if (data_->warning[mjWARN_BADQACC].number > 0 || data_->warning[mjWARN_BADQPOS].number > 0 ||
      data_->warning[mjWARN_BADQVEL].number > 0) {
    throw SimError("MuJoCo simulation became unstable (non-finite state) at time " +
                   std::to_string(data_->time) + " s");
  }
}

int MujocoModel::bodyId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
  if (id < 0) {
    throw SimError("MuJoCo model has no body named '" + name + "'");
  }
  return id;
}

}  // namespace sim
}  // namespace coder
