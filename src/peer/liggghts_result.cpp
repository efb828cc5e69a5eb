// `silo import liggghts`'s result (liggghts.hpp): silo dem's band result
// with the reasons an imported bed is not a result.

#include <cmath>
#include <cstdio>

#include "silo/io/dem_result.hpp"
#include "silo/peer/liggghts.hpp"

namespace silo::peer {
namespace {

// mesh_forces.txt carries 6 digits (fix ave/time's %g): the grains' and the
// meshes' forces, the two sides of the same contacts, agree to that.
constexpr double kMeshTolerance = 1e-4;

io::Validity import_validity(const dem::DemParams& p, std::size_t grains, const ImportLog& log,
                             double balance) {
  io::Validity v;
  char buf[320];
  if (log.kinetic_ratio >= p.settle_kinetic) {
    std::snprintf(buf, sizeof buf,
                  "the window's first dump has E_kin/(N m g d) = %.3g, not below dem.settle_kinetic = %g: "
                  "the bed had not "
                  "settled",
                  log.kinetic_ratio, p.settle_kinetic);
    v.reasons.push_back(buf);
  }
  if (grains < p.grains) {
    std::snprintf(buf, sizeof buf, "the dumps hold %zu of dem.grains = %llu grains", grains,
                  static_cast<unsigned long long>(p.grains));
    v.reasons.push_back(buf);
  }
  if (log.lost_wall_contacts > 0) {
    std::snprintf(
        buf, sizeof buf,
        "%zu grain states carry a wall force but touch no wall of the config's silo: the dumps are of "
        "another silo",
        log.lost_wall_contacts);
    v.reasons.push_back(buf);
  }
  if (log.mesh_mismatch > kMeshTolerance) {
    std::snprintf(
        buf, sizeof buf,
        "the grains' wall forces and the meshes' (mesh_forces.txt) differ by %.3g of their total (tolerance "
        "%g): the files are of different runs",
        log.mesh_mismatch, kMeshTolerance);
    v.reasons.push_back(buf);
  }
  io::add_balance_reason(v, balance);
  return v;
}

}  // namespace

io::RunResult imported_result(const io::Config& c, const dem::DemParams& p, const dem::SiloEngine& built,
                              const dem::BandLayout& layout, const dem::BandSums& sums,
                              const ImportLog& log) {
  io::RunResult out = io::dem_band_result(c, p, layout, sums, "import liggghts");
  out.validity = import_validity(p, log.grains, log, out.totals.balance_error);
  nlohmann::json& s = out.summary;
  s["dem"] = io::dem_params_json(c, p, built);
  s["counts"]["grains"] = log.grains;
  s["import"] = {
      {"peer", "LIGGGHTS-PUBLIC 3.8"},
      {"files", log.files.size()},
      {"first_file", log.files.empty() ? std::string() : log.files.front()},
      {"first_step", log.first_step},
      {"last_step", log.last_step},
      {"window_s", double(log.last_step - log.first_step) * built.engine.setup().dt_s},
      {"kinetic_ratio", log.kinetic_ratio},
      {"split_wall_grains", log.split_grains},
      {"split_rule",
       "a grain on several facets: each facet's normal force from the contact law at its overlap, the "
       "tangential rest shared over the facets' planes by least squares"},
      {"wall_forces_off_the_silo", log.lost_wall_contacts},
      {"mesh_force_mismatch", log.mesh_mismatch >= 0 ? nlohmann::json(log.mesh_mismatch) : nlohmann::json()},
      {"mesh_force_tolerance", kMeshTolerance},
      {"seconds", log.seconds}};
  out.validity.add_to(s);
  out.counts = s["counts"];
  out.seconds = log.seconds;
  return out;
}

}  // namespace silo::peer
