// `silo compare`: every model on one silo (issue 17, DESIGN §7). Runs the
// references, the CA (deterministic rule), an ensemble (stochastic rule), the
// deposition model, the DEM (the reference) and the calibrated CA, each into
// its own subdirectory of --out with its own command's files, then writes
// compare_layers.csv and compare_summary.json. A silo too large for a model
// at the real grain size runs as the geometrically similar silo (every
// length times s, the grains kept) and is compared in p / (gamma A/U)
// against z / (A/U) (io/comparison.hpp).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "cli.hpp"
#include "model_run.hpp"
#include "report.hpp"
#include "silo/calibrate/calibration.hpp"
#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/ca_config.hpp"
#include "silo/io/comparison.hpp"
#include "silo/io/output.hpp"
#include "silo/io/references.hpp"
#include "silo/reference/janssen.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::cli {
namespace {

struct Budget {
  std::int64_t dem_grains = 20000;
  std::int64_t deposit_grains = 20000;
  double ca_seconds = 4.0;
  int ensemble_runs = 32;
};

Budget read_budget(const io::Config& c) {
  Budget b;
  const auto& raw = c.raw;
  b.dem_grains = io::read_int(raw, "compare.dem_grains", 20000);
  if (b.dem_grains < 100 || b.dem_grains > 10000000)
    throw InputError(io::describe(raw, "compare.dem_grains") + ": must be in [100, 1e7]");
  b.deposit_grains = io::read_int(raw, "compare.deposit_grains", 20000);
  if (b.deposit_grains < 100 || b.deposit_grains > 100000000)
    throw InputError(io::describe(raw, "compare.deposit_grains") + ": must be in [100, 1e8]");
  b.ca_seconds = io::read_double(raw, "compare.ca_seconds", 4.0);
  if (!(b.ca_seconds > 0.0 && b.ca_seconds <= 1e5))
    throw InputError(io::describe(raw, "compare.ca_seconds") + ": must be in (0, 1e5] s");
  b.ensemble_runs = io::read_int(raw, "compare.ensemble_runs", 32);
  if (b.ensemble_runs < 2 || b.ensemble_runs > 100000)
    throw InputError(io::describe(raw, "compare.ensemble_runs") + ": must be in [2, 1e5]");
  return b;
}

// Grains filling the silo to its wall top at a poured packing of 0.6.
double grains_to_fill(const io::Config& c) {
  const double d = c.material.grain_diameter_m;
  return c.silo.section.area_m2() * c.silo.height_m * 0.6 / (pi * d * d * d / 6.0);
}

// The scale at which a model's cost, growing as size^3, is `budget / cost`
// of the real silo's: 1 if the real silo fits.
double scale_for(double cost, double budget) { return cost <= budget ? 1.0 : std::cbrt(budget / cost); }

io::Config scaled(const io::Config& c, double s,
                  const std::vector<std::pair<std::string, std::string>>& sets) {
  io::RawConfig raw = s == 1.0 ? c.raw : io::scale_lengths(c.raw, s);
  for (const auto& [k, v] : sets) raw.set(k, v, "silo compare");
  return io::build_config(raw);
}

// A model's run inside the comparison: its files in --out/<command>, its
// stdout table left out; the DEM, which can take minutes, keeps its progress.
CommonOptions sub(const CommonOptions& opts, const char* command) {
  CommonOptions o = opts;
  o.command = command;
  o.out_dir = opts.out_dir / command;
  o.quiet = opts.quiet || std::string(command) != "dem";
  io::ensure_output_dir(o.out_dir);
  // compare --resume continues its DEM, the one long model, from the newest
  // checkpoint in OUT/dem (written every dem.checkpoint_every steps); every
  // other model, and a DEM without a checkpoint, runs afresh.
  o.resume = opts.resume && std::string(command) == "dem" && has_dem_checkpoint(o.out_dir);
  o.resume_file.clear();
  return o;
}

struct Entry {
  io::ModelProfile model;
  io::Validity validity;
  double seconds = 0.0;
  double d_m = 0.0;
  double wall_fraction = 0.0;
  double packing = 0.0;
};

// A model's entry from its run result alone: its unit weight rho_s g phi
// takes the packing its own run has (DESIGN §2).
Entry entry(const std::string& name, io::RunResult&& run, const io::Config& ran_on, double s) {
  Entry e;
  e.model.name = name;
  e.model.profile = std::move(run.profile);
  e.model.scale = s;
  e.model.hydraulic_radius_m = ran_on.silo.section.hydraulic_radius_m();
  e.model.gamma_N_m3 = ran_on.material.density_kg_m3 * gravity_m_s2 * run.packing_fraction;
  e.validity = std::move(run.validity);
  e.seconds = run.seconds;
  e.d_m = run.grain_diameter_m;
  e.packing = run.packing_fraction;
  e.wall_fraction = run.totals.wall_fraction;
  return e;
}

// The references at the real silo: Janssen with mean values and EN 1991-4's
// filling loads, the config's unit weight.
std::vector<Entry> references(const io::Config& c) {
  const auto ref = io::make_reference_setup(c, c.reference.packing_fraction, io::UnitWeightBasis::config);
  LayerProfile p;
  const int n = 200;
  for (int i = 1; i <= n; ++i) {
    const double z = c.silo.height_m * i / n;
    const auto j = reference::janssen(ref.janssen, z);
    p.rows.push_back({i, z, j.p_v_Pa, j.p_h_Pa, j.p_w_Pa});
  }
  io::add_reference_columns(p, ref);
  LayerProfile en = p;
  for (std::size_t i = 0; i < en.rows.size(); ++i) {
    en.rows[i].p_v_Pa = p.extra_columns.at("p_vf_en1991_Pa")[i];
    en.rows[i].p_h_Pa = p.extra_columns.at("p_hf_en1991_Pa")[i];
    en.rows[i].p_w_Pa = p.extra_columns.at("p_wf_en1991_Pa")[i];
  }
  const double gamma = ref.gamma.gamma_N_m3, R = c.silo.section.hydraulic_radius_m();
  std::vector<Entry> out;
  for (auto [name, prof] : {std::pair{"janssen", p}, std::pair{"en1991", en}}) {
    Entry e;
    e.model = {name, prof, 1.0, R, gamma, {}, {}};
    e.packing = c.reference.packing_fraction;
    e.d_m = c.material.grain_diameter_m;
    out.push_back(std::move(e));
  }
  return out;
}

// A rectangular section's stress distribution factors (the DEM's and the
// deposition's, D_wx_11 ... D_wy_33) into the table as D_w.._<model>.
void add_distribution_factors(Entry& e) {
  for (const auto& name : e.model.profile.extra_order)
    if (name.rfind("D_w", 0) == 0) e.model.ratios.emplace_back(name, name + "_" + e.model.name);
}

nlohmann::json model_json(const Entry& e, double real_R, double mu_w) {
  // The Janssen fit of the model's p_h at the real silo (its dimensionless
  // profile at the real A/U).
  std::vector<double> z, ph;
  const double k = real_R / e.model.hydraulic_radius_m;
  for (const auto& r : e.model.profile.rows) {
    z.push_back(r.z_m * k);
    ph.push_back(r.p_h_Pa * k);
  }
  const auto fit = reference::fit_janssen(z, ph, mu_w, real_R);
  return {{"scale", e.model.scale},
          {"grain_diameter_m", e.d_m},
          {"hydraulic_radius_m", e.model.hydraulic_radius_m},
          {"unit_weight_N_m3", e.model.gamma_N_m3},
          {"packing", e.packing},
          {"seconds", e.seconds},
          {"wall_fraction", e.wall_fraction},
          {"mobilised_wall_friction", io::deep_ratio(e.model.profile, true)},
          {"K_deep", io::deep_ratio(e.model.profile, false)},
          {"fit", fit_json(fit)},
          {"valid", e.validity.valid()},
          {"invalid_reasons", e.validity.reasons}};
}

// compare.calibration names a calibration.ini whose [ca] keys are valid:
// bad input fails before any model runs.
void check_calibration_file(const io::Config& c) {
  if (!io::has_key(c.raw, "compare.calibration")) return;
  io::RawConfig probe = c.raw;
  const std::filesystem::path file = io::read_word(c.raw, "compare.calibration", "");
  if (!std::filesystem::is_regular_file(file))
    throw InputError(io::describe(c.raw, "compare.calibration") +
                     ": no such file (a calibration.ini of silo calibrate)");
  merge_config_file(probe, file);
  io::read_ca_setup(io::build_config(probe), "random");
}

// compare.dem_run = DIR: the reference from an earlier DEM's files
// (silo dem's, or silo import liggghts' of a LIGGGHTS run: the same
// dem_layers.csv and dem_summary.json) instead of a DEM run now. Its silo
// must be this config's or a geometrically similar one (every length times
// s), which it then stands for at scale s, as compare's own DEM does.
struct DemRun {
  std::filesystem::path dir;
  std::string origin;
  double scale = 1.0;
  nlohmann::json summary;
  std::string layers;
};

std::optional<DemRun> dem_run_of(const io::Config& c) {
  if (!io::has_key(c.raw, "compare.dem_run")) return std::nullopt;
  DemRun r;
  r.dir = io::read_word(c.raw, "compare.dem_run", "");
  r.origin = io::describe(c.raw, "compare.dem_run");
  auto text = [&](const char* name) {
    return read_whole_file(r.dir / name,
                           r.origin + ": no " + name + " there (a directory of silo dem or silo import)");
  };
  r.layers = text("dem_layers.csv");
  try {
    r.summary = nlohmann::json::parse(text("dem_summary.json"));
    const auto& g = r.summary.at("geometry");
    const double area = g.at("area_m2").get<double>(), rh = g.at("hydraulic_radius_m").get<double>();
    const auto& sec = c.silo.section;
    r.scale = rh / sec.hydraulic_radius_m();
    if (!(std::abs(area / (r.scale * r.scale * sec.area_m2()) - 1.0) < 1e-6) ||
        !(std::abs(g.at("height_m").get<double>() / (r.scale * c.silo.height_m) - 1.0) < 1e-6))
      throw InputError(
          r.origin + ": its silo (A = " + io::format_double(area) + " m^2, A/U = " + io::format_double(rh) +
          " m) is neither this config's (A = " + io::format_double(sec.area_m2()) +
          " m^2, A/U = " + io::format_double(sec.hydraulic_radius_m()) + " m) nor similar to it");
    (void)r.summary.at("packing").at("references").get<double>();
    (void)r.summary.at("material").at("density_kg_m3").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(r.origin + ": dem_summary.json: " + e.what());
  }
  return r;
}

// The reference's entry from its files, as run_dem_model's from its run.
Entry dem_run_model(const io::Config& c, const DemRun& r) {
  const auto cols = io::csv_columns(r.layers, r.origin + " dem_layers.csv");
  for (const char* need : {"layer", "z_m", "p_v_Pa", "p_h_Pa", "p_w_Pa"})
    if (!cols.count(need)) throw InputError(r.origin + ": dem_layers.csv has no column " + need);
  io::RunResult run;
  const std::size_t n = cols.at("z_m").size();
  for (std::size_t i = 0; i < n; ++i)
    run.profile.rows.push_back({int(cols.at("layer")[i]), cols.at("z_m")[i], cols.at("p_v_Pa")[i],
                                cols.at("p_h_Pa")[i], cols.at("p_w_Pa")[i]});
  for (const auto& [name, v] : cols)
    if (name != "layer" && name != "z_m" && name.rfind("p_", 0) != 0) run.profile.add_column(name, v);
  const nlohmann::json& s = r.summary;
  run.packing_fraction = s["packing"]["references"].get<double>();
  run.grain_diameter_m = s["material"]["grain_diameter_m"].get<double>();
  run.totals.wall_fraction = s["totals"].value("wall_fraction", std::nan(""));
  run.seconds = 0.0;  // not run by this comparison
  for (const auto& why : s.value("invalid_reasons", nlohmann::json::array()))
    run.validity.reasons.push_back(r.origin + ": " + why.get<std::string>());
  io::Config ran_on = scaled(c, r.scale, {});
  ran_on.material.density_kg_m3 = s["material"]["density_kg_m3"].get<double>();
  Entry e = entry("dem", std::move(run), ran_on, r.scale);
  add_distribution_factors(e);
  return e;
}

// The ensemble's band in the table: its lowest and highest p_h quantile.
void carry_ensemble_band(Entry& ens) {
  std::vector<std::string> q;
  for (const auto& name : ens.model.profile.extra_order)
    if (name.rfind("p_h_q", 0) == 0) q.push_back(name);
  if (q.size() >= 2)
    ens.model.extra = {{q.front(), "p_h_ensemble_" + q.front().substr(4, q.front().size() - 7)},
                       {q.back(), "p_h_ensemble_" + q.back().substr(4, q.back().size() - 7)}};
}

// The DEM's keys over the config's at the scale s_dem. Rain-filled by
// default, all grains in over kRainSeconds at 0.5 m/s from under the rim,
// then settled; the config's [dem] keys win. A config that chooses its own
// insertion keeps all its [dem] keys. The rain is the slower of the two
// measured in docs/calibration.md (impact 0.8 gamma A/U, not 3 as all in
// over 1 s at 2 m/s): on it a calibration transfers to another shape and to
// half and twice the size, on the fast one it does not. The step is
// t_contact / 25, as the LIGGGHTS-checked deck runs.
std::vector<std::pair<std::string, std::string>> dem_sets(const io::Config& c, double n_fill, double s_dem) {
  const auto grains = std::int64_t(0.85 * n_fill * s_dem * s_dem * s_dem);
  std::vector<std::pair<std::string, std::string>> defaults{{"dem.grains", std::to_string(grains)},
                                                            {"dem.steps_per_contact", "25"},
                                                            {"dem.checkpoint_every", "20000"}};
  constexpr double kRainSeconds = 1.8;
  if (!io::has_key(c.raw, "dem.insert"))
    defaults.insert(defaults.end(), {{"dem.insert", "rain"},
                                     {"dem.rate", std::to_string(double(grains) / kRainSeconds)},
                                     {"dem.insert_speed", "0.5"},
                                     {"dem.settle_time", "2"},
                                     {"dem.max_time", "4"}});
  std::vector<std::pair<std::string, std::string>> sets;
  for (const auto& [key, value] : defaults)
    if (!io::has_key(c.raw, key)) sets.emplace_back(key, value);
  return sets;
}

// A model with fewer than two depths below its surface has no profile to
// compare: left out of the table, and the comparison says so.
void drop_shallow(std::vector<Entry>& models, io::Validity& validity) {
  std::erase_if(models, [&](const Entry& e) {
    const auto depths = std::count_if(e.model.profile.rows.begin(), e.model.profile.rows.end(),
                                      [](const LayerRow& row) { return row.z_m > 0.0; });
    if (depths >= 2) return false;
    validity.reasons.push_back(e.model.name + ": " + std::to_string(depths) +
                               " depths below its surface, too few to compare; left out");
    return true;
  });
}

void print_table(const std::vector<Entry>& models, const nlohmann::json& per, const std::string& ref_name) {
  std::printf("%-14s %7s %9s %9s %9s %9s %8s\n", "model", "scale", "p_h/ref", "p_w/ref", "p_v/ref", "rms p_h",
              "seconds");
  for (const auto& e : models) {
    const auto& j = per[e.model.name];
    auto num = [&](const char* q, const char* k) {
      const std::string key = "against_" + ref_name;
      return j.contains(key) && j[key][q][k].is_number() ? j[key][q][k].get<double>() : 1.0;
    };
    std::printf("%-14s %7.3g %9.3f %9.3f %9.3f %9.3f %8.3g\n", e.model.name.c_str(), e.model.scale,
                num("p_h", "deep_ratio"), num("p_w", "deep_ratio"), num("p_v", "deep_ratio"),
                e.model.name == ref_name ? 0.0 : num("p_h", "rms_relative_to_max"), e.seconds);
  }
}

// Each model's scale factor s: the largest similar silo its budget allows.
// The CA's budget covers its three models, a third each, each run costing
// sites x layers updates at the rates of this machine, loaded: `normal`
// ~1e8 a second; `random` on the rough wall ~3e7 a thread; the calibrated
// CA, `random` on the smooth wall, whose wall sites draw one at a time,
// ~3e6 a thread. The budget is in core-seconds, whatever --threads says: the
// scales, and so the files, must not depend on the thread count (more
// threads finish sooner). The deposition and the DEM: their grain budgets.
struct Scales {
  double ca = 1, ensemble = 1, calibrated = 1, deposit = 1, dem = 1;
  double n_fill = 0;  // grains filling the real silo
};

Scales scales(const io::Config& c, const Budget& b) {
  const double d = c.material.grain_diameter_m;
  const double h = d * std::sqrt(2.0 / 3.0);
  const double updates = c.silo.section.area_m2() / (0.866 * d * d) * (c.silo.height_m / h);
  const double share = b.ca_seconds / 3.0, runs_n = b.ensemble_runs;
  Scales sc;
  sc.ca = scale_for(updates / 1e8, share);
  sc.ensemble = scale_for(updates * runs_n / 3e7, share);
  sc.calibrated = scale_for(updates * runs_n / 3e6, share);
  sc.n_fill = grains_to_fill(c);
  sc.deposit = scale_for(sc.n_fill, double(b.deposit_grains));
  sc.dem = scale_for(sc.n_fill, double(b.dem_grains));
  return sc;
}

Entry run_ca_model(const CommonOptions& opts, const char* name, const io::Config& cc, double s,
                   bool ensemble) {
  const CommonOptions o = sub(opts, name);
  return entry(name, ensemble ? run_ensemble_files(o, cc) : run_ca_files(o, cc), cc, s);
}

// The deposition model, filled to the (scaled) wall top: a grain costs about 1e-5 s.
io::Config deposit_config(const io::Config& c, const Scales& sc) {
  const double s = sc.deposit;
  return scaled(c, s,
                {{"deposit.fill_height", io::format_double(s * c.silo.height_m)},
                 {"deposit.grains", std::to_string(std::int64_t(2 * sc.n_fill * s * s * s) + 100)}});
}

io::Config dem_config(const io::Config& c, const Scales& sc) {
  return scaled(c, sc.dem, dem_sets(c, sc.n_fill, sc.dem));
}

io::Config ensemble_config(const io::Config& c, const Scales& sc, const Budget& b) {
  return scaled(c, sc.ensemble, {{"ensemble.runs", std::to_string(b.ensemble_runs)}});
}

Entry run_deposit_model(const CommonOptions& opts, const io::Config& c, const Scales& sc) {
  const io::Config cd = deposit_config(c, sc);
  Entry e = entry("deposit", run_deposit_files(sub(opts, "deposit"), cd), cd, sc.deposit);
  add_distribution_factors(e);
  return e;
}

Entry run_dem_model(const CommonOptions& opts, const io::Config& c, const Scales& sc) {
  const io::Config cm = dem_config(c, sc);
  Entry e = entry("dem", run_dem_files(sub(opts, "dem"), cm), cm, sc.dem);
  add_distribution_factors(e);
  return e;
}

// Every model's memory before the first one runs: a refusal after the DEM
// would cost the DEM's hour. (Each run checks its own again.)
void require_models_memory(const CommonOptions& opts, const io::Config& c, const Scales& sc,
                           const Budget& b) {
  const io::Config ca = scaled(c, sc.ca, {}), ens = ensemble_config(c, sc, b), dep = deposit_config(c, sc);
  require_memory(opts, io::ca_footprint(ca, io::read_ca_setup(ca), nullptr, 1));
  const io::EnsembleSetup e = io::read_ensemble_setup(ens);
  require_memory(opts, io::ca_footprint(ens, io::read_ca_setup(ens, "random"), &e, worker_threads(opts)));
  require_memory(opts, io::deposit_footprint(dep, io::read_deposit_setup(dep)));
  if (opts.no_dem) return;
  const io::Config dem = dem_config(c, sc);
  require_memory(opts, io::dem_footprint(dem, io::read_dem_params(dem)));
}

// The calibrated CA: compare.calibration's fragment, else one fitted now
// to the DEM on the DEM's silo (calibrate/); either way merged over the
// config and run as an ensemble at the CA's scale. Returns the summary's
// "calibration": where the fragment came from.
nlohmann::json add_calibrated_ca(const CommonOptions& opts, const io::Config& c, const Scales& sc,
                                 const Budget& b, std::vector<Entry>& models, const DemRun* dem_run) {
  std::filesystem::path fragment;
  nlohmann::json calibration = {{"source", "none: give compare.calibration, or let the DEM run"}};
  if (io::has_key(c.raw, "compare.calibration")) {
    fragment = io::read_word(c.raw, "compare.calibration", "");
    calibration = {{"source", io::describe(c.raw, "compare.calibration")}};
  } else if (!opts.no_dem) {
    io::RawConfig raw = io::scale_lengths(c.raw, dem_run ? dem_run->scale : sc.dem);
    raw.set("calibrate.dem_run", dem_run ? dem_run->dir.string() : (opts.out_dir / "dem").string(),
            "silo compare");
    const CommonOptions o = sub(opts, "calibrate");
    const io::Validity v = calibrate_files(o, io::build_config(raw));
    calibration = {{"source", "fitted to the DEM of this comparison"}, {"directory", o.out_dir.string()}};
    if (v.valid()) fragment = o.out_dir / "calibration.ini";
    for (const auto& why : v.reasons) calibration["not_valid"].push_back(why);
  }
  if (!fragment.empty()) {
    io::RawConfig raw = c.raw;
    merge_config_file(raw, fragment);
    const io::Config cc =
        scaled(io::build_config(raw), sc.calibrated, {{"ensemble.runs", std::to_string(b.ensemble_runs)}});
    models.push_back(run_ca_model(opts, "ca_calibrated", cc, sc.calibrated, true));
  }
  return calibration;
}

// Every model in one table on the reference's depths, and the summary:
// each model's agreement with the reference (the DEM; Janssen without one).
struct Comparison {
  io::ComparisonTable table;
  nlohmann::json summary;
  nlohmann::json per_model;
  std::string reference;
};

Comparison compare(const io::Config& c, const std::vector<Entry>& models, io::Validity& validity) {
  const double R = c.silo.section.hydraulic_radius_m();
  std::size_t reference = 0;  // Janssen, without a DEM
  for (std::size_t m = 0; m < models.size(); ++m)
    if (models[m].model.name == "dem") reference = m;
  std::vector<io::ModelProfile> profiles;
  for (const auto& e : models) profiles.push_back(e.model);
  Comparison out{io::compare_profiles(profiles, R, reference),
                 {},
                 nlohmann::json::object(),
                 models[reference].model.name};
  const std::string& ref_name = out.reference;
  nlohmann::json s = summary_header("compare", c, io::make_reference_setup(c, c.reference.packing_fraction));
  s["reference_model"] = ref_name;
  s["depth_range"] = {{"z_over_R_from", out.table.zeta_from}, {"z_over_R_to", out.table.zeta_to}};
  s["form"] =
      "p / (gamma A/U) against z / (A/U), each model's gamma its own packing's; pressures in Pa at the real "
      "silo's A/U with that gamma";
  for (const auto& e : models) {
    nlohmann::json j = model_json(e, R, c.material.mu_w());
    if (e.model.name != ref_name)
      j["against_" + ref_name] = io::agreement_json(out.table, e.model.name, ref_name);
    out.per_model[e.model.name] = j;
    for (const auto& why : e.validity.reasons) validity.reasons.push_back(e.model.name + ": " + why);
  }
  s["models"] = out.per_model;
  out.summary = std::move(s);
  return out;
}

}  // namespace

void check_compare_keys(const io::Config& c) {
  read_budget(c);
  check_calibration_file(c);
  dem_run_of(c);
}

int run_compare(const CommonOptions& opts) {
  const auto t0 = Clock::now();
  if (opts.resume && !opts.resume_file.empty())
    throw InputError(
        "--resume " + opts.resume_file.string() +
        ": silo compare takes no file; --resume continues its DEM from the newest checkpoint in " +
        (opts.out_dir / "dem").string());
  const io::Config c = load_config(opts);
  io::require_flat_floor(c, "silo compare (its CA and deposition model)");
  const Budget b = read_budget(c);
  check_calibration_file(c);
  const std::optional<DemRun> dem_run = dem_run_of(c);
  const Scales sc = scales(c, b);
  CommonOptions run_opts = opts;
  run_opts.no_dem = opts.no_dem || dem_run.has_value();  // no DEM run now
  require_models_memory(run_opts, c, sc, b);
  io::ensure_output_dir(opts.out_dir);

  std::vector<Entry> models = references(c);
  models.push_back(run_ca_model(opts, "ca", scaled(c, sc.ca, {}), sc.ca, false));
  Entry ens = run_ca_model(opts, "ensemble", ensemble_config(c, sc, b), sc.ensemble, true);
  carry_ensemble_band(ens);
  models.push_back(std::move(ens));
  models.push_back(run_deposit_model(opts, c, sc));
  if (dem_run && !opts.no_dem)
    models.push_back(dem_run_model(c, *dem_run));
  else if (!opts.no_dem)
    models.push_back(run_dem_model(opts, c, sc));
  const nlohmann::json calibration =
      add_calibrated_ca(opts, c, sc, b, models, dem_run && !opts.no_dem ? &*dem_run : nullptr);

  io::Validity validity;
  drop_shallow(models, validity);
  Comparison cmp = compare(c, models, validity);
  cmp.summary["calibration"] = calibration;
  cmp.summary["elapsed_s"] = seconds_since(t0);
  validity.add_to(cmp.summary);
  io::write_file_atomic(opts.out_dir / "compare_layers.csv",
                        validity.csv_comment() + io::profile_csv(cmp.table.table));
  io::write_json_atomic(opts.out_dir / "compare_summary.json", cmp.summary);
  std::vector<std::string> wrote{"compare_layers.csv", "compare_summary.json"};
  if (write_compare_report(opts)) wrote.push_back("compare_report.html");
  if (plot_profile(c, opts)) wrote.push_back("compare_profile.png");
  wrote.push_back("each model's own files in its subdirectory");
  if (!opts.quiet) {
    std::printf("compare: %zu models on z/(A/U) = %.3g .. %.3g, against %s, in %.3g s\n", models.size(),
                cmp.table.zeta_from, cmp.table.zeta_to, cmp.reference.c_str(),
                cmp.summary["elapsed_s"].get<double>());
    print_table(models, cmp.per_model, cmp.reference);
    print_wrote(opts, wrote);
  }
  return finish(opts, validity);
}

}  // namespace silo::cli
