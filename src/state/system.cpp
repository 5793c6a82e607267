#include "state/system.h"

#include "core/communicator.h"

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

void System::decompose() {
  const Communicator& comm = world();
  decomposition.setup(Decomposition::chooseGrid(processors, box.length(), dimension, comm.size()),
                      comm.rank());
}

void System::keepOwnedParticles() {
  const Communicator& comm = world();
  if (!comm.parallel()) return;
  particles.clearGhosts();
  std::vector<bool> elsewhere(particles.owned(), false);
  for (size_t i = 0; i < particles.owned(); ++i)
    elsewhere[i] = decomposition.rankOf(particles.x[i], box) != comm.rank();
  particles.removeOwned(elsewhere);
}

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
