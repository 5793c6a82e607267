#include "app/system.h"

namespace sph {

namespace {
template <typename T>
T* findById(const std::vector<std::unique_ptr<T>>& list, const std::string& id) {
  for (const auto& item : list) {
    if (item->id() == id) return item.get();
  }
  return nullptr;
}
}  // namespace

Fix* System::findFix(const std::string& id) const {
  return findById(fixes, id);
}
Compute* System::findCompute(const std::string& id) const {
  return findById(computes, id);
}
Dump* System::findDump(const std::string& id) const {
  return findById(dumps, id);
}

}  // namespace sph
