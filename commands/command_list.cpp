// The one list of sph's commands and styles. Dispatch, `help`, `sph -h` and TAB completion
// all read the registry built here; tests check it against the files in commands/.
#include "commands/commands.h"

namespace sph {

const Registry& commandRegistry() {
  static const Registry registry = [] {
    Registry r;
    for (auto make : {
             // commands
             commands::clearEntry,
             commands::echoEntry,
             commands::exitEntry,
             commands::helpEntry,
             commands::ifEntry,
             commands::includeEntry,
             commands::infoEntry,
             commands::jumpEntry,
             commands::labelEntry,
             commands::logEntry,
             commands::nextEntry,
             commands::pairStyleEntry,
             commands::printEntry,
             commands::quitEntry,
             commands::shellEntry,
             commands::variableEntry,
             commands::fixEntry,
             commands::unfixEntry,
             commands::timestepEntry,
             commands::neighborEntry,
             commands::neighModifyEntry,
             commands::runEntry,
             commands::writeRestartEntry,
             commands::readRestartEntry,
             commands::restartEntry,
             // scene set-up
             commands::unitsEntry,
             commands::dimensionEntry,
             commands::processorsEntry,
             commands::newtonEntry,
             commands::atomModifyEntry,
             commands::communicateEntry,
             commands::commModifyEntry,
             commands::balanceEntry,
             commands::boundaryEntry,
             commands::atomStyleEntry,
             commands::latticeEntry,
             commands::regionEntry,
             commands::createBoxEntry,
             commands::createAtomsEntry,
             commands::deleteAtomsEntry,
             commands::massEntry,
             commands::setEntry,
             commands::groupEntry,
             commands::velocityEntry,
             commands::readDataEntry,
             commands::writeDataEntry,
             commands::pairCoeffEntry,
             // pair styles
             commands::pairSphEntry,
             commands::pairSphHeatConductionEntry,
             commands::pairSphRhosumEntry,
             commands::pairSphIdealGasEntry,
             commands::pairSphTaitWaterEntry,
             commands::pairSphTaitWaterMorrisEntry,
             commands::pairHybridOverlayEntry,
             commands::pairHybridEntry,
             // fix styles
             commands::fixNveSphEntry,
             commands::fixNveEntry,
             commands::fixNveSphStationaryEntry,
             commands::fixSphEntry,
             commands::fixSphStationaryEntry,
             commands::fixSphPressureEntry,
             commands::fixSphDensityContinuityEntry,
             commands::fixSphDensitySummationEntry,
             commands::fixSphDensityCorrEntry,
             commands::fixSphDensityDiffusionEntry,
             commands::fixSphShiftEntry,
             commands::fixGravityEntry,
             commands::fixBalanceEntry,
             commands::fixWallSphEntry,
             commands::fixWallRegionSphEntry,
             commands::fixSetforceEntry,
             commands::fixAddforceEntry,
             commands::fixEnforce2dEntry,
             commands::fixDtSphEntry,
             commands::fixDtResetEntry,
             commands::fixCheckTimestepSphEntry,
             commands::fixPrintEntry,
             // region styles
             commands::regionBlockEntry,
             commands::regionSphereEntry,
             commands::regionCylinderEntry,
             commands::regionPrismEntry,
             commands::regionUnionEntry,
             commands::regionIntersectEntry,
             // output: thermo, dumps, computes
             commands::thermoEntry,
             commands::thermoStyleEntry,
             commands::thermoModifyEntry,
             commands::computeModifyEntry,
             commands::dumpEntry,
             commands::dumpModifyEntry,
             commands::undumpEntry,
             commands::writeDumpEntry,
             commands::computeEntry,
             commands::uncomputeEntry,
             commands::dumpVtuEntry,
             commands::dumpCustomEntry,
             commands::computeReduceEntry,
             commands::computeSphRhoAtomEntry,
             commands::computeSphPAtomEntry,
             commands::computeSphEAtomEntry,
             commands::computeKeEntry,
             commands::computeKeAtomEntry,
             commands::computeSphIntegrityAtomEntry,
             commands::computeSphProbeEntry,
         }) {
      r.add(make());
    }
    return r;
  }();
  return registry;
}

}  // namespace sph
