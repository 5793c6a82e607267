// The cluster pairs give every particle each pair within the cutoff exactly once, and the pair
// loop over them gives the forces of the loop over the index list, on any thread count.
#include <omp.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>

#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "neighbor/random_patch.h"
#include "parallel/domain_exchange.h"
#include "sph/force_loop.h"

using namespace sph;
using sph::test::randomPatch;

namespace {
// Images of the lowest rows above the top, as a periodic y boundary makes them.
void addGhosts(Particles& P, int perSide, double dx) {
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.x[i][1] < 3.0 * dx) P.addGhost(i, Vec3(0.0, perSide * dx, 0.0));
  }
  refreshGhosts(P);
}

// |x_p - x_q|^2 from the coordinate arrays: the brute-force checks below visit every pair, and
// in plain doubles they take seconds, not minutes, in the sanitizer build's -O0 test code.
double distance2(const std::array<const double*, 3>& x, int dimension, size_t p, size_t q) {
  double r2 = 0.0;
  for (int d = 0; d < dimension; ++d) {
    const double t = x[d][p] - x[d][q];
    r2 += t * t;
  }
  return r2;
}

// shares[p * n + q]: how often particle p receives the share of its pair with q from the
// tiles (Newton's third law: both shares of a pair from one lane). `pairLoop`: as the pair loop
// takes the tiles of two chunks (Chunk::exportSlot: from the earlier chunk with Newton's third
// law, its reactions through an export slot), instead of each side's own share.
std::vector<std::uint8_t> shareCounts(const NeighborRanges& ranges, size_t n, bool pairLoop) {
  const ClusterPairs& clusters = ranges.clusters();
  std::vector<std::uint8_t> shares(n * n, 0);
  const auto& order = ranges.order();
  for (const ClusterPairs::Chunk& chunk : clusters.chunks()) {
    for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
      for (std::uint32_t t = clusters.tileBegin(c); t < clusters.tileEnd(c); ++t) {
        const std::uint32_t j = chunk.tiles[t];
        bool newton = t < clusters.newtonEnd(c);
        if (pairLoop && !newton) {
          const std::uint32_t how = chunk.exportSlot[t];
          if (how == ClusterPairs::kFromOtherSide) continue;
          newton = how != ClusterPairs::kOwnShare;
          if (newton &&
              clusters.slotCluster(chunk.firstSlot + (how & ~ClusterPairs::kFirstOfSlot)) != j)
            FAIL("tile " << t << " of cluster " << c << " exports to another cluster's slot");
        }
        for (std::uint32_t a = clusters.clusterStart(c); a < clusters.clusterStart(c + 1); ++a) {
          if (!(chunk.reach[t] >> (a - clusters.clusterStart(c)) & 1u)) continue;
          for (std::uint32_t b = clusters.clusterStart(j); b < clusters.clusterStart(j + 1); ++b) {
            if (newton && b <= a) continue;
            ++shares[order[a] * n + order[b]];
            if (newton) ++shares[order[b] * n + order[a]];
          }
        }
      }
    }
  }
  return shares;
}
}  // namespace

TEST_CASE("cluster pairs give every owned particle each neighbour's share exactly once",
          "[neighbor]") {
  // h = 1.3 dx and 2 dx: the columns are a cutoff across in 2D, and narrower than the cutoff in
  // 3D (a cutoff / 1.5 and / 2.25; NeighborRanges::cellSize).
  for (int dimension : {2, 3}) {
    for (const double cutoffInDx : {2.86, 4.4}) {
      for (bool ghosts : {false, true}) {
        INFO(dimension << "D, cutoff " << cutoffInDx << " dx" << (ghosts ? ", ghosts" : ""));
        const double dx = 0.001, cutoff = cutoffInDx * dx;
        const int perSide = dimension == 2 ? 60 : 16;
        Particles P = randomPatch(dimension, perSide, dx, 11);
        if (ghosts) addGhosts(P, perSide, dx);
        NeighborRanges ranges;
        ranges.build(P, dimension, cutoff);
        const ClusterPairs& clusters = ranges.clusters();
        REQUIRE(clusters.chunks().size() > 2);  // pairs across chunks are met
        const size_t n = P.size();
        // The pairs within the cutoff, once for both ways of taking the tiles.
        std::vector<std::uint8_t> within(P.owned() * n, 0);
        const auto x = std::as_const(P.x).pointers();
        for (size_t p = 0; p < P.owned(); ++p) {
          for (size_t q = 0; q < n; ++q) {
            within[p * n + q] = q != p && distance2(x, dimension, p, q) < cutoff * cutoff;
          }
        }
        for (bool pairLoop : {false, true}) {
          INFO((pairLoop ? "as the pair loop takes the tiles" : "each side's own share"));
          const std::vector<std::uint8_t> shares = shareCounts(ranges, n, pairLoop);
          size_t pairs = 0;
          for (size_t p = 0; p < P.owned(); ++p) {
            for (size_t q = 0; q < n; ++q) {
              const std::uint8_t count = shares[p * n + q];
              if (count > 1)
                FAIL("particle " << p << " gets its pair with " << q << " " << +count << " times");
              if (!within[p * n + q]) continue;
              ++pairs;
              if (count != 1) FAIL("particle " << p << " misses its pair with " << q);
            }
          }
          CHECK(pairs > 10 * P.owned());
          if (!pairLoop) continue;
          // Every export slot: its chunk's, set by exactly one tile (the first), and added by the
          // chunk that holds its cluster, once.
          std::vector<int> firsts(clusters.exportSlots(), 0), imported(clusters.exportSlots(), 0);
          const auto& chunks = clusters.chunks();
          for (size_t k = 0; k < chunks.size(); ++k) {
            const ClusterPairs::Chunk& chunk = chunks[k];
            // The chunk's slots end where the next chunk's begin.
            const size_t endSlot =
                k + 1 < chunks.size() ? chunks[k + 1].firstSlot : clusters.exportSlots();
            for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
              for (std::uint32_t t = clusters.newtonEnd(c); t < clusters.tileEnd(c); ++t) {
                const std::uint32_t how = chunk.exportSlot[t];
                if (how == ClusterPairs::kOwnShare || how == ClusterPairs::kFromOtherSide) continue;
                const std::uint32_t slot = chunk.firstSlot + (how & ~ClusterPairs::kFirstOfSlot);
                CHECK(slot < endSlot);
                if (how & ClusterPairs::kFirstOfSlot) ++firsts[slot];
              }
            }
            for (std::uint32_t slot : chunk.imports) {
              const std::uint32_t j = clusters.slotCluster(slot);
              CHECK(j >= chunk.firstCluster);
              CHECK(j < chunk.endCluster);
              ++imported[slot];
            }
          }
          CHECK(clusters.exportSlots() > 0);
          CHECK(std::count(firsts.begin(), firsts.end(), 1) == static_cast<long>(firsts.size()));
          CHECK(std::count(imported.begin(), imported.end(), 1) ==
                static_cast<long>(imported.size()));
          // Not a brute-force search: the pair loop's lanes, masked ones included, per pair within
          // the cutoff, each pair counted from both sides. Measured at 2.86 dx: 1.35 in 2D, 1.36 in
          // 3D (1.46 and 1.74 while a pair of two chunks was met from both); 1.38 and 1.52 with
          // ghosts; at 4.4 dx 0.99 and 0.88. A box of 3 x 3 cells of the cutoff would give 2.9
          // and 6.4.
          const double lanesPerPair = static_cast<double>(clusters.tilePairs()) / pairs;
          INFO("tile lanes per pair within the cutoff " << lanesPerPair);
          CHECK(lanesPerPair < 1.45 + (ghosts ? 0.2 : 0.0));
        }
      }
    }
  }
}

TEST_CASE("cluster pairs leave out the pairs of types that do not interact, and only those",
          "[neighbor]") {
  // Three types: 1 and 2 in bands (long runs along a column), 3 scattered among them (one in
  // five, so clusters are cut often); pair_coeff 1 3 none and 2 2 none.
  for (int dimension : {2, 3}) {
    INFO(dimension << "D");
    const double dx = 0.001, cutoff = 2.86 * dx;
    const int perSide = dimension == 2 ? 60 : 16;
    Particles P = randomPatch(dimension, perSide, dx, 7);
    for (size_t i = 0; i < P.owned(); ++i) {
      P.type[i] = i % 5 == 0 ? 3 : (P.x[i][1] < 0.5 * perSide * dx ? 1 : 2);
    }
    addGhosts(P, perSide, dx);
    const int ntypes = 3;
    std::vector<bool> interacts(16, true);
    const auto none = [&](int a, int b) { interacts[a * 4 + b] = interacts[b * 4 + a] = false; };
    none(1, 3), none(2, 2);
    NeighborRanges ranges;
    ranges.build(P, dimension, cutoff, &interacts, ntypes);
    const ClusterPairs& clusters = ranges.clusters();
    // Every cluster holds one type.
    for (size_t c = 0; c < clusters.clusters(); ++c) {
      for (std::uint32_t a = clusters.clusterStart(c); a < clusters.clusterStart(c + 1); ++a) {
        REQUIRE(P.type[ranges.order()[a]] == P.type[ranges.order()[clusters.clusterStart(c)]]);
      }
    }
    const size_t n = P.size();
    // As the pair loop takes the tiles of two chunks (the passes' own shares are checked above).
    const std::vector<std::uint8_t> shares = shareCounts(ranges, n, true);
    size_t kept = 0, left = 0;
    const auto x = std::as_const(P.x).pointers();
    for (size_t p = 0; p < P.owned(); ++p) {
      for (size_t q = 0; q < n; ++q) {
        const std::uint8_t count = shares[p * n + q];
        // A tile's lanes beyond the cutoff are masked by the loop: those may be met (once).
        const bool within = q != p && distance2(x, dimension, p, q) < cutoff * cutoff;
        const bool typesInteract = interacts[P.type[p] * 4 + P.type[q]];
        const bool wanted = within && typesInteract;
        if (count > 1 || (wanted && count != 1) || (!typesInteract && count != 0)) {
          FAIL("particle " << p << " (type " << P.type[p] << ") gets its pair with " << q
                           << " (type " << P.type[q] << ") " << +count << " times");
        }
        kept += wanted, left += within && !typesInteract;
      }
    }
    CHECK(kept > 4 * P.owned());
    CHECK(left > 4 * P.owned());
  }
}

TEST_CASE("the pair loop over cluster pairs equals the loop over the index list",
          "[neighbor][pair]") {
  for (int dimension : {2, 3}) {
    for (KernelKind kernel : {KernelKind::Wendland, KernelKind::CubicSpline, KernelKind::Lucy}) {
      // Every term (the generic loop) and the dam break's terms (a compiled loop).
      for (const bool everyTerm : {true, false}) {
        for (bool ghosts : {false, true}) {
          // typed: three types, pair_coeff 1 3 none (types 1 and 2 in bands, 3 scattered).
          const bool typed = ghosts != everyTerm;
          INFO(dimension << "D, kernel " << static_cast<int>(kernel) << (ghosts ? ", ghosts" : "")
                         << (everyTerm ? ", every term" : ", artVisc + continuity")
                         << (typed ? ", types 1 and 3 apart" : ""));
          const double dx = 0.001;
          const int perSide = dimension == 2 ? 60 : 16;
          Particles byList = randomPatch(dimension, perSide, dx, 5);
          std::vector<bool> interacts;
          if (typed) {
            for (size_t i = 0; i < byList.owned(); ++i) {
              byList.type[i] = i % 5 == 0 ? 3 : (byList.x[i][1] < 0.5 * perSide * dx ? 1 : 2);
            }
            interacts.assign(16, true);
            interacts[1 * 4 + 3] = interacts[3 * 4 + 1] = false;
          }
          if (ghosts) {
            addGhosts(byList, perSide, dx);
            REQUIRE(byList.ghosts() > 0);
          }
          PairSphParams pair;
          pair.kernel = kernel;
          pair.h = 1.3 * dx;
          pair.artVisc = ArtificialViscosity{0.1, 0.2, 25.0, 0.01 * pair.h * pair.h};
          PhysicsConfig config;
          config.continuity = true;
          if (everyTerm) {
            pair.tensCorr = TensileCorrection{0.2, std::nullopt};
            pair.laminarVisc = LaminarViscosity{1e-6};
            config.energy = true;
            config.diffusionDelta = 0.1;
          }
          Particles byClusters = byList;
          const double cutoff = 2.2 * pair.h;
          NeighborList list;
          list.build(byList, dimension, cutoff, interacts, typed ? 3 : 0);
          computePairForces(byList, list, pair, config, dimension, dx);
          NeighborRanges ranges;
          ranges.build(byClusters, dimension, cutoff, typed ? &interacts : nullptr, 3);
          PairArrays arrays;
          computePairForces(byClusters, ranges, pair, config, dimension, dx, arrays);
          double fScale = 0.0, rhoScale = 0.0, eScale = 0.0;
          for (size_t i = 0; i < byList.owned(); ++i) {
            fScale = std::max(fScale, byList.f[i].norm());
            rhoScale = std::max(rhoScale, std::abs(byList.drho[i]));
            eScale = std::max(eScale, std::abs(byList.de[i]));
          }
          REQUIRE(fScale > 0.0);
          REQUIRE(rhoScale > 0.0);
          if (everyTerm) REQUIRE(eScale > 0.0);
          eScale = std::max(eScale, 1.0);
          double worst = 0.0;
          for (size_t i = 0; i < byList.owned(); ++i) {
            worst = std::max({worst, (byList.f[i] - byClusters.f[i]).norm() / fScale,
                              std::abs(byList.drho[i] - byClusters.drho[i]) / rhoScale,
                              std::abs(byList.de[i] - byClusters.de[i]) / eScale});
          }
          CHECK(worst < 1e-12);  // the same sums in another order
          REQUIRE(ranges.clusters().chunks().size() > 2);
          if (!ghosts) {
            // Newton's third law within chunks, both sides across them: the pair forces still
            // sum to zero.
            Vec3 total = Vec3::Zero();
            for (size_t i = 0; i < byClusters.owned(); ++i) total += byClusters.f[i].vec();
            INFO("net pair force / largest force " << total.norm() / fScale);
            CHECK(total.norm() < 1e-12 * fScale);
          }
          // Chunks belong to the scene, not to threads: two threads give the same bits.
          const int threads = omp_get_max_threads();
          omp_set_num_threads(2);
          Particles twoThreads = byClusters;
          computePairForces(twoThreads, ranges, pair, config, dimension, dx, arrays);
          omp_set_num_threads(threads);
          bool identical = true;
          for (size_t i = 0; i < byClusters.owned(); ++i) {
            identical = identical && twoThreads.f[i] == byClusters.f[i] &&
                        twoThreads.drho[i] == byClusters.drho[i] &&
                        twoThreads.de[i] == byClusters.de[i];
          }
          CHECK(identical);
        }
      }
    }
  }
}
