#include "mujoco_model.hpp"

#include "dmptk/core/error.hpp"

#include <cstring>
#include <mutex>

namespace dmptk::mujoco {

// MuJoCo prints its warnings on standard output (and into MUJOCO_LOG.TXT), where
// they would corrupt the tables; the world reads mjData's warning counters instead.
void silence_warnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = [](const char*) {}; });
}

ModelPtr load(const std::string& xml, const std::string& name, const std::string& source) {
  silence_warnings();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  struct Guard {
    mjVFS* v;
    ~Guard() { mj_deleteVFS(v); }
  } guard{vfs.get()};
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0)
    throw_data(source, "MuJoCo cannot hold the model in memory");
  const int file = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  ModelPtr m(mj_loadXML(name.c_str(), vfs.get(), error, sizeof error));
  if (!m) throw_data(source, std::string("MuJoCo rejects the model: ") + error);
  return m;
}

int id(const mjModel* m, int type, const std::string& name) {
  const int i = mj_name2id(m, type, name.c_str());
  if (i < 0) throw_data("", "internal: MuJoCo model without '" + name + "'");
  return i;
}

}  // namespace dmptk::mujoco
