// `silo calibrate`: the lattice automaton fitted to the DEM of the same silo
// and material (issue 17; docs/calibration.md). Writes calibration.ini (a
// config fragment of [ca] keys with a header comment saying what it was
// fitted on and how well) and calibration.json (the fit's report).

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli.hpp"
#include "model_run.hpp"
#include "report.hpp"
#include "silo/calibrate/calibration.hpp"
#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/ca_config.hpp"
#include "silo/io/output.hpp"

namespace silo::cli {
namespace {

// The reference: its vertical-wall bands (the hopper's, if any, are not the
// CA's), the Janssen and EN 1991-4 columns at the same depths, and the bed.
struct Reference {
  calibrate::WallProfile wall, janssen, en1991;
  double packing = 0.0;    // bulk solid fraction of the settled bed
  double surface_m = 0.0;  // fill height above the floor
  io::Validity validity;
  std::string source;
};

std::string slurp(const std::filesystem::path& p) {
  return read_whole_file(p, "calibrate.dem_run: cannot read " + p.string());
}

// The DEM profile's columns (dem_layers.csv's), all that the calibration reads.
using Columns = std::map<std::string, std::vector<double>>;
const Columns& require_dem_columns(const Columns& cols, const std::string& origin) {
  for (const char* need : {"z_m", "p_h_Pa", "p_w_Pa", "p_h_janssen_model_gamma_Pa",
                           "p_w_janssen_model_gamma_Pa", "p_hf_en1991_Pa", "p_wf_en1991_Pa"})
    if (!cols.count(need) || cols.at(need).size() != cols.at("z_m").size())
      throw InputError(origin + ": no complete column " + need + " (a dem_layers.csv of silo dem?)");
  return cols;
}

// Consecutive bands averaged in groups to at least min_band_m: a DEM band
// of 2 d scatters about any smooth profile by some 5 % (p_h) and 11 % (p_w)
// of the maximum (the grains' layering against the walls aliases into
// alternate bands), more than the fit could tell apart; 4 d bands halve it
// (docs/calibration.md).
calibrate::WallProfile merged(const calibrate::WallProfile& w, double min_band_m) {
  if (w.z_m.size() < 2) return w;
  const double spacing = (w.z_m.back() - w.z_m.front()) / double(w.z_m.size() - 1);
  const auto k = static_cast<std::size_t>(std::max(1.0, std::round(min_band_m / spacing)));
  if (k == 1) return w;
  calibrate::WallProfile out;
  for (std::size_t i = 0; i + k <= w.z_m.size(); i += k) {
    double z = 0, h = 0, v = 0;
    for (std::size_t j = i; j < i + k; ++j) {
      z += w.z_m[j];
      h += w.p_h_Pa[j];
      v += w.p_w_Pa[j];
    }
    out.z_m.push_back(z / double(k));
    out.p_h_Pa.push_back(h / double(k));
    out.p_w_Pa.push_back(v / double(k));
  }
  return out;
}

Reference reference_from(const Columns& columns, const nlohmann::json& s, const std::string& origin,
                         double min_band_m) {
  Reference r;
  r.source = origin;
  const Columns& cols = require_dem_columns(columns, origin);
  try {
    r.packing = s.at("packing").at("bulk").get<double>();
    r.surface_m = s.at("packing").at("surface_height_m").get<double>();
    for (const auto& why : s.at("invalid_reasons")) r.validity.reasons.push_back(why.get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": dem_summary.json lacks " + e.what());
  }
  const double transition = s["references"].contains("hopper")
                                ? s["references"]["hopper"]["transition_depth_m"].get<double>()
                                : 1e300;
  const auto& z = cols.at("z_m");
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] < 0.0 || z[i] > transition) continue;  // above the surface, or in the hopper
    auto add = [&](calibrate::WallProfile& w, const char* h, const char* v) {
      w.z_m.push_back(z[i]);
      w.p_h_Pa.push_back(cols.at(h)[i]);
      w.p_w_Pa.push_back(cols.at(v)[i]);
    };
    add(r.wall, "p_h_Pa", "p_w_Pa");
    add(r.janssen, "p_h_janssen_model_gamma_Pa", "p_w_janssen_model_gamma_Pa");
    add(r.en1991, "p_hf_en1991_Pa", "p_wf_en1991_Pa");
  }
  for (auto* w : {&r.wall, &r.janssen, &r.en1991}) *w = merged(*w, min_band_m);
  if (!(r.packing > 0.0 && r.packing <= 0.7405))
    r.validity.reasons.push_back("the DEM bed has no bulk packing to carry (" + std::to_string(r.packing) +
                                 ")");
  if (r.wall.z_m.size() < 3)
    r.validity.reasons.push_back("the DEM profile has " + std::to_string(r.wall.z_m.size()) +
                                 " vertical-wall bands; at least 3 are needed");
  return r;
}

// calibrate.dem_run = DIR: an earlier `silo dem` run of the same silo;
// otherwise the DEM runs now, into --out/dem.
Reference dem_reference(const CommonOptions& opts, const io::Config& c, double min_band_m) {
  if (io::has_key(c.raw, "calibrate.dem_run")) {
    const std::filesystem::path dir = io::read_word(c.raw, "calibrate.dem_run", "");
    const std::string origin = io::describe(c.raw, "calibrate.dem_run");
    nlohmann::json s;
    try {
      s = nlohmann::json::parse(slurp(dir / "dem_summary.json"));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(origin + ": dem_summary.json: " + e.what());
    }
    const std::string where = origin + " " + dir.string();
    return reference_from(io::csv_columns(slurp(dir / "dem_layers.csv"), where), s, where, min_band_m);
  }
  CommonOptions dem_opts = opts;
  dem_opts.command = "dem";
  dem_opts.out_dir = opts.out_dir / "dem";
  dem_opts.resume = false;
  const io::RunResult run = run_dem_files(dem_opts, c);
  return reference_from(io::profile_columns(run.profile), run.summary,
                        "the DEM run in " + dem_opts.out_dir.string(), min_band_m);
}

nlohmann::json misfit_json(const calibrate::Misfit& m) {
  return {{"p_h", m.p_h}, {"p_w", m.p_w}, {"combined", m.combined}, {"bands", m.bands}};
}

std::string fragment(const io::Config& c, const Reference& ref, const calibrate::Calibration& fit,
                     const calibrate::CaModel& model) {
  char buf[1024];
  std::string s = "# silo calibrate: the lattice automaton fitted to the DEM (docs/calibration.md)\n";
  std::snprintf(buf, sizeof buf,
                "# silo: %s, A = %.6g m^2, U = %.6g m, A/U = %.6g m, fill %.6g m (config %s)\n"
                "# material: d = %.6g m, rho_s = %.6g kg/m^3, phi = %.6g deg, phi_w = %.6g deg\n"
                "# reference: %s, bulk packing %.4f\n"
                "# fit: RMS misfit relative to the DEM's maximum p_h %.4f, p_w %.4f over %d bands; "
                "CA ensemble of %d runs from seed %llu\n",
                c.shape.c_str(), c.silo.section.area_m2(), c.silo.section.perimeter_m(),
                c.silo.section.hydraulic_radius_m(), ref.surface_m, c.raw.file.c_str(),
                c.material.grain_diameter_m, c.material.density_kg_m3, c.material.friction_angle_deg,
                c.material.wall_friction_angle_deg, ref.source.c_str(), ref.packing, fit.misfit.p_h,
                fit.misfit.p_w, fit.misfit.bands, model.runs, static_cast<unsigned long long>(model.seed0));
  s += buf;
  std::snprintf(buf, sizeof buf,
                "[ca]\nrule = random\nwall = smooth\nfriction_angle = %.4f\nwall_friction_angle = %.4f\n"
                "lateral_ratio = %.4f\nwall_mobilisation = %.4f\nwall_mobilisation_surface = %.4f\n"
                "packing_fraction = %.6g\n",
                fit.knobs.friction_angle_deg, fit.knobs.wall_friction_angle_deg, fit.knobs.lateral_ratio,
                fit.knobs.wall_mobilisation_R, fit.knobs.wall_mobilisation_surface, ref.packing);
  s += buf;
  if (fit.knobs.lateral_depth_R > 0.0) {
    std::snprintf(buf, sizeof buf, "lateral_depth = %.4f\nlateral_ratio_surface = %.4f\n",
                  fit.knobs.lateral_depth_R, fit.knobs.lateral_ratio_surface);
    s += buf;
  }
  return s;
}

}  // namespace

CalibrateKeys read_calibrate_keys(const io::Config& c) {
  CalibrateKeys k;
  k.runs = io::read_int(c.raw, "calibrate.runs", 32);
  if (k.runs < 2 || k.runs > 100000)
    throw InputError(io::describe(c.raw, "calibrate.runs") + ": must be in [2, 1e5]");
  k.screen_runs = io::read_int(c.raw, "calibrate.screen_runs", std::min(8, k.runs));
  if (k.screen_runs < 2 || k.screen_runs > k.runs)
    throw InputError(io::describe(c.raw, "calibrate.screen_runs") +
                     ": must be in [2, calibrate.runs = " + std::to_string(k.runs) + "]");
  k.resolution_deg = io::read_double(c.raw, "calibrate.resolution", 0.2);
  if (!(k.resolution_deg >= 1e-3 && k.resolution_deg <= 5.0))
    throw InputError(io::describe(c.raw, "calibrate.resolution") + ": must be in [0.001, 5] degrees");
  // The default, 4 d, is held to the wall height: a silo lower than 4 d (a
  // very flat one) is averaged over its whole height.
  k.band_height_m = io::read_double(c.raw, "calibrate.band_height",
                                    std::min(4.0 * c.material.grain_diameter_m, c.silo.height_m));
  if (!(k.band_height_m > 0.0 && k.band_height_m <= c.silo.height_m))
    throw InputError(io::describe(c.raw, "calibrate.band_height") + ": must be in (0, silo.height] m");
  return k;
}

namespace {

// The CA the calibration fits: the random rule on the smooth wall, filled to
// the DEM's height and carrying the DEM bed's weight.
calibrate::CaModel ca_model(const CommonOptions& opts, const io::Config& c, const io::CaSetup& setup,
                            const Reference& ref, const CalibrateKeys& keys) {
  const int runs = keys.runs;
  calibrate::CaModel model;
  model.section = &c.silo.section;
  model.lattice = setup.lattice;
  model.params = setup.params;
  // The layer spacing is the lattice's h = d sqrt(2/3): the memory is checked
  // before the first lattice is built.
  const double h_m = setup.lattice.grain_diameter_m * std::sqrt(2.0 / 3.0);
  model.params.layers = std::max(1, static_cast<int>(std::lround(ref.surface_m / h_m)));
  model.threads = worker_threads(opts);
  io::CaSetup sized = setup;
  sized.params.layers = model.params.layers;
  io::EnsembleSetup runs_of{};
  runs_of.runs = runs;
  require_memory(opts, io::ca_footprint(c, sized, &runs_of, model.threads));
  const ca::Lattice probe(c.silo.section, setup.lattice);
  model.params.grain_weight_N *= ref.packing / io::lattice_packing(probe);
  model.runs = runs;
  model.screen_runs = keys.screen_runs;
  model.seed0 = opts.seed.value_or(1);
  return model;
}

// calibration.json's fit: the knobs, the misfits of the CA and of the
// references, the search's trace and the CA it ran.
void add_fit(nlohmann::json& s, const calibrate::Calibration& fit, const Reference& ref,
             const calibrate::CaModel& model) {
  s["knobs"] = {{"friction_angle_deg", fit.knobs.friction_angle_deg},
                {"wall_friction_angle_deg", fit.knobs.wall_friction_angle_deg},
                {"lateral_ratio", fit.knobs.lateral_ratio},
                {"wall_mobilisation_R", fit.knobs.wall_mobilisation_R},
                {"wall_mobilisation_surface", fit.knobs.wall_mobilisation_surface},
                {"lateral_depth_R", fit.knobs.lateral_depth_R},
                {"lateral_ratio_surface", fit.knobs.lateral_ratio_surface},
                {"packing_fraction", ref.packing},
                {"resolution_deg", fit.step_deg}};
  s["misfit"] = {
      {"calibrated_ca", misfit_json(fit.misfit)},
      {"janssen", misfit_json(calibrate::misfit(ref.wall, ref.janssen))},
      {"en1991_filling", misfit_json(calibrate::misfit(ref.wall, ref.en1991))},
      {"rule", "RMS over the DEM's vertical-wall bands of (model - DEM), relative to the DEM's maximum"}};
  nlohmann::json trace = nlohmann::json::array();
  for (const auto& e : fit.trace)
    trace.push_back({e.knobs.friction_angle_deg, e.knobs.wall_friction_angle_deg, e.knobs.lateral_ratio,
                     e.knobs.wall_mobilisation_R, e.knobs.wall_mobilisation_surface, e.knobs.lateral_depth_R,
                     e.knobs.lateral_ratio_surface, e.misfit.combined,
                     e.screened ? model.screen_runs : model.runs});
  s["trace"] = {{"columns",
                 {"friction_angle_deg", "wall_friction_angle_deg", "lateral_ratio", "wall_mobilisation_R",
                  "wall_mobilisation_surface", "lateral_depth_R", "lateral_ratio_surface", "misfit", "runs"}},
                {"rows", trace}};
  s["ca"] = {{"rule", "random"},     {"wall", "smooth"},
             {"runs", model.runs},   {"screen_runs", model.screen_runs},
             {"seed0", model.seed0}, {"layers", model.params.layers}};
}

void print_calibration(const CommonOptions& opts, const calibrate::Calibration& fit, const nlohmann::json& s,
                       const Reference& ref, double fit_s, int runs, bool valid) {
  const auto screened =
      std::count_if(fit.trace.begin(), fit.trace.end(), [](const auto& e) { return e.screened; });
  std::printf(
      "calibrate: %zu evaluations in %.3g s (CA ensembles of %d runs; %zu of them grid points ranked by "
      "%d)\n",
      fit.trace.size(), fit_s, runs, std::size_t(screened),
      screened > 0 ? int(s["ca"]["screen_runs"]) : runs);
  if (valid)
    std::printf(
        "calibrated CA: friction_angle %.2f deg, wall_friction_angle %.2f deg, lateral_ratio %.3f (from "
        "%.3f at the surface over %.1f A/U), wall_mobilisation %.2f A/U from %.3f at the surface, packing "
        "%.4f\n",
        fit.knobs.friction_angle_deg, fit.knobs.wall_friction_angle_deg, fit.knobs.lateral_ratio,
        fit.knobs.lateral_ratio_surface, fit.knobs.lateral_depth_R, fit.knobs.wall_mobilisation_R,
        fit.knobs.wall_mobilisation_surface, ref.packing);
  std::printf(
      "misfit against the DEM (p_h / p_w): calibrated CA %.3f / %.3f, Janssen %.3f / %.3f, EN 1991-4 "
      "%.3f / %.3f\n",
      fit.misfit.p_h, fit.misfit.p_w, s["misfit"]["janssen"]["p_h"].get<double>(),
      s["misfit"]["janssen"]["p_w"].get<double>(), s["misfit"]["en1991_filling"]["p_h"].get<double>(),
      s["misfit"]["en1991_filling"]["p_w"].get<double>());
  if (valid)
    print_wrote(opts, {"calibration.ini", "calibration.json"});
  else
    print_wrote(opts, {"calibration.json"});
}

}  // namespace

io::Validity calibrate_files(const CommonOptions& opts, const io::Config& c) {
  const auto t0 = Clock::now();
  io::require_flat_floor(c, "the calibrated lattice automaton");
  const io::CaSetup setup = io::read_ca_setup(c, "random");
  const CalibrateKeys keys = read_calibrate_keys(c);
  io::ensure_output_dir(opts.out_dir);

  const Reference ref = dem_reference(opts, c, keys.band_height_m);
  nlohmann::json s =
      summary_header("calibrate", c, io::make_reference_setup(c, c.reference.packing_fraction));
  s["reference"] = {{"source", ref.source},
                    {"packing", ref.packing},
                    {"surface_height_m", ref.surface_m},
                    {"bands", ref.wall.z_m.size()},
                    {"band_height_m", keys.band_height_m}};
  io::Validity validity;
  for (const auto& why : ref.validity.reasons) validity.reasons.push_back("the DEM reference: " + why);
  if (!validity.valid()) {  // no fit on a reference that is not one
    validity.add_to(s);
    io::write_json_atomic(opts.out_dir / "calibration.json", s);
    return validity;
  }

  const calibrate::CaModel model = ca_model(opts, c, setup, ref, keys);
  const auto t_fit = Clock::now();
  const calibrate::Calibration fit =
      calibrate::calibrate(model, ref.wall, calibrate::Bounds{}, keys.resolution_deg);
  const double fit_s = seconds_since(t_fit);
  validity.require(!fit.at_bound, "the best knobs lie on the search box's edge: the fit is not determined");
  add_fit(s, fit, ref, model);
  s["fit_s"] = fit_s;
  s["elapsed_s"] = seconds_since(t0);
  validity.add_to(s);
  if (validity.valid()) io::write_file_atomic(opts.out_dir / "calibration.ini", fragment(c, ref, fit, model));
  io::write_json_atomic(opts.out_dir / "calibration.json", s);
  if (!opts.quiet) print_calibration(opts, fit, s, ref, fit_s, keys.runs, validity.valid());
  return validity;
}

int run_calibrate(const CommonOptions& opts) {
  return finish(opts, calibrate_files(opts, load_config(opts)));
}

}  // namespace silo::cli
