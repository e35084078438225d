#include "sim/mujoco/mujoco_model.h"

#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

#include "sim/physics_failure.h"

namespace snakebot::sim::mujoco {
namespace {

[[noreturn]] void on_error(const char* message) { throw PhysicsFailure(std::string("MuJoCo error: ") + message); }
void on_warning(const char*) {}

struct ModelDeleter {
  void operator()(const mjModel* m) const { mj_deleteModel(const_cast<mjModel*>(m)); }
};

std::shared_ptr<const mjModel> compile(const std::string& mjcf) {
  // mjVFS holds the names of up to mjMAXVFS files inline (megabytes): on the heap, never on a thread's stack.
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "snakebot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0)
    throw std::logic_error("MuJoCo: cannot make the in-memory model file");
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::logic_error(std::string("MuJoCo cannot compile the generated model: ") + error);
  return std::shared_ptr<const mjModel>(m, ModelDeleter{});
}

}  // namespace

void ensure_mujoco_ready() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = on_error;
    mju_user_warning = on_warning;
  });
}

std::shared_ptr<const mjModel> compiled_model(const std::string& mjcf) {
  ensure_mujoco_ready();
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const mjModel>> models;
  // Held while compiling: a second thread asking for the same model waits for the first one's.
  std::lock_guard lock(mutex);
  auto it = models.find(mjcf);
  if (it == models.end()) it = models.emplace(mjcf, compile(mjcf)).first;
  return it->second;
}

}  // namespace snakebot::sim::mujoco
