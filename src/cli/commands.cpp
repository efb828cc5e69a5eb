#include "cli.hpp"

namespace silo::cli {

// The one table from command word to implementation. Adding a command means
// one row here and its run_* function; its --help is built from the row.
const std::vector<Command>& commands() {
  constexpr unsigned model = kSeed | kAllowInvalid;
  static const std::vector<Command> table{
      {"janssen", "--config FILE [options]", "analytic references (Janssen, EN 1991-4)", run_janssen, 0,
       "silo material reference output.plot",
       "silo janssen --config configs/default.ini --out out/janssen\n"
       "    Janssen and EN 1991-4 filling and discharge pressures at 41 depths"},
      {"ca", "--config FILE [options]", "one run of the hexagonal-lattice layer automaton", run_ca, model,
       "silo material reference ca output.plot",
       "silo ca --config configs/glass_beads_hexagon.ini --set ca.rule=friction --out out/ca\n"
       "    the deterministic friction rule, one lattice layer per grain layer to the wall top"},
      {"ensemble", "--config FILE [options]", "N stochastic CA runs and their statistics", run_ensemble,
       model | kThreads, "silo material reference ca ensemble output.plot",
       "silo ensemble --config configs/glass_beads_hexagon.ini --set ensemble.runs=50 --out out/ens\n"
       "    50 runs of the random rule: mean, std and quantiles of p_h per layer"},
      {"dem", "--config FILE [options]", "DEM filling: settle grains in the silo, wall loads per band",
       run_dem, model | kThreads | kResume, "silo material reference dem output",
       "silo dem --config configs/dem_heap.ini --out out/heap\n"
       "    a 300-grain heap poured from a point; prints its angle of repose"},
      {"deposit", "--config FILE [options]", "sequential deposition + back-propagated forces", run_deposit,
       model, "silo material reference deposit output",
       "silo deposit --config configs/glass_beads_hexagon.ini --out out/dep\n"
       "    ~90,000 glass beads rained to 0.3 m, their static forces and the wall loads per band"},
      {"compare", "--config FILE [options]", "every model on one silo: one table, agreement with the DEM",
       run_compare, model | kThreads | kNoDem | kResume,
       "silo material reference ca ensemble deposit dem compare calibrate output",
       "silo compare --config configs/compare_square.ini --out out/cmp\n"
       "    every model and reference on one silo (minutes: a 20,000-grain DEM): compare_layers.csv,\n"
       "    compare_report.html"},
      {"calibrate", "--config FILE [options]", "fit the lattice automaton to the DEM: calibration.ini",
       run_calibrate, model | kThreads, "silo material reference ca dem calibrate output",
       "silo calibrate --config configs/compare_square.ini --out out/cal\n"
       "    the CA fitted to a DEM of the same silo (minutes: the DEM runs first): calibration.ini"},
      {"export", "liggghts --config FILE --out DIR", "the silo's DEM as a LIGGGHTS-PUBLIC 3.8 deck",
       run_export, kSeed | kArguments, "silo material dem",
       "silo export liggghts --config configs/goda_ebert.ini --set dem.grains=20000 --out out/lig\n"
       "    in.silo, the wall meshes and the lattice; run `liggghts -in in.silo` in out/lig"},
      {"import", "liggghts DUMP... --config FILE --out DIR",
       "measure LIGGGHTS dumps as silo dem does: dem_layers.csv", run_import,
       kSeed | kAllowInvalid | kArguments, "silo material reference dem output",
       "silo import liggghts out/lig/dump.atoms.* --config configs/goda_ebert.ini "
       "--set dem.grains=20000 --out out/lig_import\n"
       "    the band pressures, stress and packing of the deck's window, with the references"},
      {"element", "--config FILE --test NAME [options]",
       "DEM element tests of the config's grains: K0 (oedometer), friction angles (triaxial)", run_element,
       kSeed | kThreads | kAllowInvalid | kTest, "material dem element output",
       "silo element --config configs/compare_square.ini --test all --out out/element\n"
       "    a 3,000-grain box: K0 on loading and unloading, phi_peak and phi_cs from two confining stresses"},
      {"check", "--config FILE", "validate the config and print the derived geometry", run_check, 0,
       "silo material reference ca ensemble deposit dem compare calibrate element output",
       "silo check --config configs/lshape_polygon.ini\n"
       "    the section's area, perimeter and A/U, and every model's set-up, without running one"},
  };
  return table;
}

}  // namespace silo::cli
