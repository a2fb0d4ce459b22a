#pragma once

#include <mujoco/mujoco.h>

#include <cstddef>
#include <memory>
#include <string>

#include "coder/core/error.h"

namespace coder {
namespace sim {

/// MuJoCo reported an error (bad model, simulation instability, ...).
class SimError : public Error {
 public:
  explicit SimError(const std::string& message) : Error(message) {}
};

/// Where entity `id`'s 3-vector starts in MuJoCo's flat xyz arrays (body_pos,
/// xpos, xipos, site_xpos, mocap_pos), computed without int overflow.
inline std::ptrdiff_t xyzOffset(int id) { return 3 * static_cast<std::ptrdiff_t>(id); }

/// Makes MuJoCo's fatal errors throw SimError instead of printing and
/// exiting the process. Idempotent; every MujocoModel calls it.
void installMujocoErrorHandler();

/// An owned mjModel and its mjData.
class MujocoModel {
 public:
  /// Compiles MJCF (or URDF) text. `name` is the virtual file name that
  /// errors mention. @throws SimError with MuJoCo's message.
  static MujocoModel fromXmlString(const std::string& xml, const std::string& name = "model.xml");

  /// Compiles a model file. @throws SimError naming the file when it is
  /// missing or does not compile.
  static MujocoModel fromFile(const std::string& path);

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  /// Back to the model's initial state.
  void reset();

  /// Advances `steps` physics steps. @throws SimError when the state becomes
  /// non-finite (MuJoCo's warnings for bad accelerations are checked).
  void step(int steps = 1);

  /// Id of a named body. @throws SimError naming the body.
  int bodyId(const std::string& name) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  explicit MujocoModel(mjModel* model);

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
};

}  // namespace sim
}  // namespace coder
