#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "domain/box.h"
#include "domain/lattice.h"
#include "domain/region.h"
#include "neighbor/neighbor_build_record.h"
#include "neighbor/neighbor_settings.h"
#include "parallel/decomposition.h"
#include "particles/groups.h"
#include "particles/particles.h"
#include "sph/pair_sph_params.h"
#include "state/compute.h"
#include "state/config_journal.h"
#include "state/dump.h"
#include "state/fix.h"
#include "state/memory_report.h"
#include "state/restart_settings.h"
#include "state/thermo_settings.h"

namespace sph {

// The engine state a script builds up: what `clear` throws away. Variables are not part of
// it (as in LAMMPS, `clear` keeps them). Commands validate their words completely and only
// then change it.
struct System {
  std::string units = "si";
  int dimension = 3;
  bool atomStyleSet = false;  // atom_style sph given
  Box box;
  ProcessorRequest processors;  // processors Px Py Pz
  Decomposition decomposition;  // the box cut into one subdomain per rank (decompose())
  std::optional<Lattice> lattice;
  std::map<std::string, RegionPtr> regions;

  int ntypes = 0;                // set by create_box
  std::vector<double> typeMass;  // index 1..ntypes; 0 = not set
  Particles particles;
  Groups groups;

  std::optional<PairSphParams> pair;
  std::string pairStyle;  // the style pair_style named, whose pair_coeff reads its coefficients
  // LAMMPS's SPH styles in the pair style (one, or those of hybrid/overlay), each with whether a
  // pair_coeff has given its coefficients yet.
  struct PairStylePart {
    std::string name;
    bool coefficients = false;
  };
  std::vector<PairStylePart> pairParts;
  // pair_coeff: interacts[I * (ntypes + 1) + J] for types I, J (1-based); empty = none given.
  std::vector<bool> interacts;

  std::vector<std::unique_ptr<Fix>> fixes;  // in the order given
  std::vector<std::unique_ptr<Compute>> computes;
  std::vector<std::unique_ptr<Dump>> dumps;
  NeighborSettings neighbor;
  NeighborBuildRecord lastBuild;  // how the last run left its neighbour structures
  RunMemory lastRunMemory;        // what the last run kept besides the store (info memory)
  ThermoSettings thermo;
  RestartSettings restart;  // restart N FILE...
  ConfigJournal journal;    // the configuration commands, for restart files

  std::int64_t step = 0;
  double time = 0.0;
  double dt = 1e-8;                // LAMMPS's default for units si; scenes set their own
  std::int64_t lostParticles = 0;  // dropped under thermo_modify lost ignore
  // The pair forces' virial Σ_pairs x_ab·f_ab (all ranks) of the forces of step `step`, for
  // thermo press: a run computes it where its thermo output asks for it.
  struct PairVirial {
    std::int64_t step = -1;
    double value = 0.0;
  };
  PairVirial pairVirial;

  // The scene's dimension, for the particle store too (which then holds no z in 2D).
  void setDimension(int d) {
    dimension = d;
    particles.setDimension(d);
  }

  // Cuts the box into the processor grid for the ranks of this run (one subdomain without
  // MPI): at create_box and read_data, once the box is known.
  void decompose();
  // A decomposed run: each rank drops the particles of the others' subdomains (after a
  // command that gave every rank all of them, such as read_data).
  void keepOwnedParticles();

  Fix* findFix(const std::string& id) const;
  Compute* findCompute(const std::string& id) const;
  Dump* findDump(const std::string& id) const;
  // Whether types i and j interact through the pair style (pair_coeff).
  bool pairInteracts(int i, int j) const {
    return interacts[static_cast<size_t>(i * (ntypes + 1) + j)];
  }
  // Whether every pair of types interacts (otherwise the pair loop needs the index list).
  bool allPairsInteract() const {
    for (int i = 1; i <= ntypes; ++i) {
      for (int j = 1; j <= ntypes; ++j) {
        if (!pairInteracts(i, j)) return false;
      }
    }
    return true;
  }
};

}  // namespace sph
