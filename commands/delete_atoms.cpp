// delete_atoms region REGION | group G [compress yes|no]
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <numeric>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "core/communicator.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
// Gives the particles ids 1..N in the order of their old ids (LAMMPS's compress yes).
void compressIds(Particles& P) {
  const Communicator& comm = world();
  if (comm.parallel()) {
    // Every rank's ids, sorted, on every rank: a particle's new id is its old one's place.
    std::vector<char> local(P.owned() * sizeof(std::int64_t));
    std::memcpy(local.data(), P.id.data(), local.size());
    const std::vector<char> gathered = comm.gather(local);
    std::string all = comm.broadcast(std::string(gathered.begin(), gathered.end()));
    std::vector<std::int64_t> ids(all.size() / sizeof(std::int64_t));
    std::memcpy(ids.data(), all.data(), all.size());
    std::sort(ids.begin(), ids.end());
    for (size_t i = 0; i < P.owned(); ++i) {
      P.id[i] = std::lower_bound(ids.begin(), ids.end(), P.id[i]) - ids.begin() + 1;
    }
    return;
  }
  std::vector<size_t> order(P.owned());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return P.id[a] < P.id[b]; });
  for (size_t k = 0; k < order.size(); ++k) P.id[order[k]] = static_cast<std::int64_t>(k + 1);
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 2, 4, "region REGION | group G [compress yes|no]");
  requireBox(session, args);
  const size_t style = args.choice(1, {"region", "group"}, "region or group");
  RegionPtr region;
  std::uint32_t bit = 0;
  if (style == 0) {
    region = findRegion(session, args, 2);
  } else {
    bit = findGroup(session, args, 2);
  }
  bool compress = true;
  if (args.size() > 3) {
    args.choice(3, {"compress"}, "compress");
    compress = args.choice(4, {"yes", "no"}, "yes or no after compress") == 0;
  }
  Particles& P = session.system().particles;
  std::vector<bool> remove(P.owned(), false);
  size_t count = 0;
  for (size_t i = 0; i < P.owned(); ++i) {
    remove[i] = region ? region->contains(P.x[i]) : (P.groupMask[i] & bit) != 0;
    count += remove[i];
  }
  P.removeOwned(remove);
  if (compress) compressIds(P);
  const Communicator& comm = world();
  session.log().message(fmt::format("Deleted {} atoms, new total = {}",
                                    comm.sum(static_cast<std::int64_t>(count)),
                                    comm.sum(static_cast<std::int64_t>(P.owned()))));
}
}  // namespace

Entry deleteAtomsEntry() {
  return {EntryKind::Command,
          "delete_atoms",
          "remove particles",
          "delete_atoms region REGION | group G [compress yes|no]",
          R"help(Removes the particles inside REGION, or the members of group G.

Keyword:
  compress yes|no  yes (the default, as in LAMMPS): renumber the remaining particles 1..N,
                   keeping the order of their ids; no: keep the ids

Examples:
  delete_atoms region hole
  delete_atoms group spare compress no)help",
          run};
}

}  // namespace sph::commands
