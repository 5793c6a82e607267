#pragma once
// One factory per command or style file in commands/; command_list.cpp registers them all.
#include "app/registry.h"

namespace sph {
struct OutputField;
struct DumpVtuParams;
struct DumpCustomParams;
}  // namespace sph

namespace sph::commands {

Entry clearEntry();
Entry echoEntry();
Entry exitEntry();
Entry helpEntry();
Entry ifEntry();
Entry includeEntry();
Entry infoEntry();
Entry jumpEntry();
Entry labelEntry();
Entry logEntry();
Entry nextEntry();
Entry pairStyleEntry();
Entry printEntry();
Entry quitEntry();
Entry shellEntry();
Entry variableEntry();
Entry fixEntry();
Entry unfixEntry();
Entry timestepEntry();
Entry neighborEntry();
Entry neighModifyEntry();
Entry runEntry();
Entry writeRestartEntry();
Entry readRestartEntry();
Entry restartEntry();

Entry pairSphEntry();
Entry pairSphHeatConductionEntry();
Entry pairSphRhosumEntry();
Entry pairSphIdealGasEntry();
Entry pairSphLjEntry();
Entry pairSphTaitWaterEntry();
Entry pairSphTaitWaterMorrisEntry();
Entry pairHybridOverlayEntry();
Entry pairHybridEntry();

// scene set-up
Entry unitsEntry();
Entry dimensionEntry();
Entry processorsEntry();
// LAMMPS and LIGGGHTS settings that mean nothing here: accepted with a NOTE
Entry newtonEntry();
Entry atomModifyEntry();
Entry communicateEntry();
Entry commModifyEntry();
Entry balanceEntry();
Entry fixBalanceEntry();
Entry boundaryEntry();
Entry atomStyleEntry();
Entry latticeEntry();
Entry regionEntry();
Entry createBoxEntry();
Entry createAtomsEntry();
Entry deleteAtomsEntry();
Entry massEntry();
Entry setEntry();
Entry groupEntry();
Entry velocityEntry();
Entry readDataEntry();
Entry writeDataEntry();
Entry pairCoeffEntry();

// region styles
Entry regionBlockEntry();
Entry regionSphereEntry();
Entry regionCylinderEntry();
Entry regionPrismEntry();
Entry regionUnionEntry();
Entry regionIntersectEntry();

Entry fixNveSphEntry();
Entry fixNveEntry();
Entry fixNveSphStationaryEntry();
Entry fixSphEntry();
Entry fixSphStationaryEntry();
Entry fixSphPressureEntry();
Entry fixSphDensityContinuityEntry();
Entry fixSphDensitySummationEntry();
Entry fixSphDensityCorrEntry();
Entry fixSphDensityDiffusionEntry();
Entry fixSphShiftEntry();
Entry fixGravityEntry();
Entry fixWallSphEntry();
Entry fixWallRegionSphEntry();
Entry fixSetforceEntry();
Entry fixAddforceEntry();
Entry fixEnforce2dEntry();
Entry fixDtSphEntry();
Entry fixDtResetEntry();
Entry fixCheckTimestepSphEntry();
Entry fixPrintEntry();

// output: thermo, dumps, computes
Entry thermoEntry();
Entry thermoStyleEntry();
Entry thermoModifyEntry();
Entry computeModifyEntry();
Entry dumpEntry();
Entry dumpModifyEntry();
Entry undumpEntry();
Entry writeDumpEntry();
Entry computeEntry();
Entry uncomputeEntry();
Entry dumpVtuEntry();
Entry dumpCustomEntry();
Entry computeReduceEntry();
Entry computeSphRhoAtomEntry();
Entry computeSphPAtomEntry();
Entry computeSphEAtomEntry();
Entry computeSphTAtomEntry();
Entry computeKeEntry();
Entry computeKeAtomEntry();
Entry computeSphIntegrityAtomEntry();
Entry computeSphProbeEntry();

// Shared by `dump`, its styles, `write_dump` and `compute reduce` (dump.cpp, dump_vtu.cpp,
// dump_custom.cpp): N (word i) as a positive int; one per-particle field or c_ID of a
// per-particle compute (word i; 3-vectors only with `vectors`); the words from FILE on.
int dumpEvery(const Args& args, size_t i);
OutputField parseDumpField(const Session& session, const Args& args, size_t i, bool vectors);
DumpVtuParams parseDumpVtu(const Session& session, const Args& args, size_t fileWord, bool series);
DumpCustomParams parseDumpCustom(const Session& session, const Args& args, size_t fileWord);

}  // namespace sph::commands
