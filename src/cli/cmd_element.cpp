// `silo element`: the DEM element tests (element/): load -> run -> write.

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli.hpp"
#include "report.hpp"
#include "silo/common/text.hpp"
#include "silo/io/element_config.hpp"
#include "silo/io/output.hpp"
#include "silo/io/summary.hpp"

namespace silo::cli {
namespace {

struct Tests {
  bool oedometer = false, triaxial = false, wave = false;
};

Tests parse_tests(const std::string& list) {
  if (list.empty())
    throw InputError("--test NAME is required: oedometer | triaxial | wave | all (see silo element --help)");
  Tests t;
  std::stringstream ss(list);
  for (std::string w; std::getline(ss, w, ',');) {
    w = trim(w);
    if (w == "all")
      t.oedometer = t.triaxial = t.wave = true;
    else if (w == "oedometer")
      t.oedometer = true;
    else if (w == "triaxial")
      t.triaxial = true;
    else if (w == "wave")
      t.wave = true;
    else
      throw InputError("--test " + list + ": unknown test '" + w + "' (oedometer | triaxial | wave | all)");
  }
  return t;
}

// The measured material as a config fragment: the critical-state friction
// angle, and K from the oedometer (else Jaky's rule of that angle).
std::string material_fragment(const io::Config& c, const element::TriaxialResult& tx, const double* k0) {
  const double phi = tx.critical.phi_deg;
  const double k = k0 ? *k0 : 1.0 - std::sin(phi * pi / 180.0);
  char text[1200];
  std::snprintf(
      text, sizeof text,
      "# silo element: the material its DEM grains make (config %s)\n"
      "# triaxial: phi_peak %.3f deg, phi_cs %.3f deg (envelope c = %.4g Pa); config friction_angle %.3f "
      "deg\n"
      "# K: %s\n"
      "[material]\nfriction_angle = %.4f\nK = %.4f\n[reference]\nK_rule = given\n",
      c.raw.file.c_str(), tx.peak.phi_deg, phi, tx.critical.cohesion_Pa, c.material.friction_angle_deg,
      k0 ? "the oedometer's K0 at the top of its first loading" : "Jaky 1 - sin phi_cs (no oedometer run)",
      phi, k);
  return text;
}

}  // namespace

int run_element(const CommonOptions& opts) {
  const auto t0 = Clock::now();
  const Tests tests = parse_tests(opts.test);
  const io::Config c = load_config(opts);
  dem::DemParams p = io::read_dem_params(c);
  p.seed = opts.seed.value_or(1);
  const element::ElementParams e = io::read_element_params(c);
  if (!opts.write_material.empty() && !tests.triaxial)
    throw InputError("--write-material " + opts.write_material.string() +
                     ": needs the triaxial (--test triaxial or all)");
  io::ensure_output_dir(opts.out_dir);
  if (!opts.write_material.empty()) io::ensure_output_dir(opts.write_material);
  if (opts.threads) omp_set_num_threads(*opts.threads);
  const double d = c.material.grain_diameter_m, rho = c.material.density_kg_m3;
  const element::ProgressFn progress = [&](const std::string& line) {
    if (!opts.quiet) std::fprintf(stderr, "%s\n", line.c_str());
  };
  nlohmann::json summary{
      {"command", "element"}, {"inputs", io::inputs_json(c.raw)}, {"material", io::material_json(c)}};
  io::Validity v;
  std::vector<std::string> wrote;
  // Each test's reasons prefix the run's, and mark its own CSV.
  const auto book = [&](const nlohmann::json& part, const char* test) {
    io::Validity own;
    for (const auto& r : part["invalid_reasons"]) {
      own.reasons.push_back(r.get<std::string>());
      v.reasons.push_back(std::string(test) + ": " + r.get<std::string>());
    }
    return own;
  };
  std::optional<element::TriaxialResult> tx;
  if (tests.triaxial) {
    tx = element::run_triaxial(p, d, rho, e, progress);
    summary["triaxial"] = io::triaxial_summary(*tx, c.material.friction_angle_deg);
    const io::Validity own = book(summary["triaxial"], "triaxial");
    io::write_file_atomic(opts.out_dir / "element_triaxial.csv", own.csv_comment() + io::triaxial_csv(*tx));
    wrote.push_back("element_triaxial.csv");
  }
  const bool tx_valid = tx && summary["triaxial"]["valid"].get<bool>();
  std::optional<double> k0;  // only from a valid oedometer
  bool oe_valid = true;
  if (tests.oedometer) {
    const element::OedometerResult oe = element::run_oedometer(p, d, rho, e, progress);
    const double phi_cs = tx ? tx->critical.phi_deg : 0.0;
    summary["oedometer"] =
        io::oedometer_summary(oe, c.material.friction_angle_deg, tx_valid ? &phi_cs : nullptr);
    const io::Validity own = book(summary["oedometer"], "oedometer");
    oe_valid = own.valid();
    if (oe_valid) k0 = summary["oedometer"]["K0_loading_top"].get<double>();
    io::write_file_atomic(opts.out_dir / "element_oedometer.csv", own.csv_comment() + io::oedometer_csv(oe));
    wrote.push_back("element_oedometer.csv");
  }
  std::optional<element::WaveResult> wave;
  if (tests.wave) {
    wave = element::run_wave(p, d, rho, e, progress);
    summary["wave"] = io::wave_summary(*wave);
    const io::Validity own = book(summary["wave"], "wave");
    io::write_file_atomic(opts.out_dir / "element_wave.csv", own.csv_comment() + io::wave_csv(*wave));
    wrote.push_back("element_wave.csv");
  }
  summary["seconds"] = seconds_since(t0);
  summary["threads"] = omp_get_max_threads();
  v.add_to(summary);
  io::write_json_atomic(opts.out_dir / "element_summary.json", summary);
  wrote.push_back("element_summary.json");
  // A fragment only from valid results (an oedometer that ran must be valid too).
  if (!opts.write_material.empty() && tx_valid && oe_valid) {
    io::write_file_atomic(opts.write_material / "material.ini",
                          material_fragment(c, *tx, k0 ? &*k0 : nullptr));
    if (!opts.quiet) std::printf("wrote %s/material.ini\n", opts.write_material.c_str());
  }
  if (!opts.quiet) {
    if (tx_valid)
      std::printf(
          "triaxial: phi_peak %.2f deg, phi_cs %.2f deg (envelopes; config friction_angle %.2f deg)\n",
          tx->peak.phi_deg, tx->critical.phi_deg, c.material.friction_angle_deg);
    else if (tx)
      std::printf("triaxial: no result (not valid: element_summary.json's invalid_reasons)\n");
    if (k0)
      std::printf("oedometer: K0 %.4f at the top of the first loading (Jaky of the config's phi %.4f)\n", *k0,
                  summary["oedometer"]["jaky_K0_config_phi"].get<double>());
    else if (tests.oedometer)
      std::printf("oedometer: no result (not valid: element_summary.json's invalid_reasons)\n");
    if (wave) {
      for (const auto& f : wave->fits)
        if (f.determined)
          std::printf("wave: %s contacts: c ~ p^%.3f (+- %.3f); at a fixed fabric p^%.3f (+- %.3f)\n",
                      f.law.c_str(), f.exponent, f.exponent_se, f.fabric_exponent, f.fabric_exponent_se);
        else
          std::printf("wave: %s contacts: no exponent (not valid: element_summary.json's invalid_reasons)\n",
                      f.law.c_str());
    }
    print_wrote(opts, wrote);
  }
  return finish(opts, v);
}

}  // namespace silo::cli
