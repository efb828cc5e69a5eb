#include <chrono>
#include <cstdio>

#include "cli.hpp"
#include "report.hpp"
#include "silo/io/output.hpp"
#include "silo/io/references.hpp"
#include "silo/io/summary.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::cli {
namespace {}  // namespace

int run_janssen(const CommonOptions& opts) {
  const auto t0 = Clock::now();
  const io::Config c = load_config(opts);
  io::ensure_output_dir(opts.out_dir);
  const auto ref = io::make_reference_setup(c, c.reference.packing_fraction, io::UnitWeightBasis::config);

  // Depths from the surface to the floor (the fill is level with the wall top).
  LayerProfile profile;
  const int n = c.reference.points;
  for (int i = 0; i < n; ++i) {
    const double z = c.silo.height_m * i / (n - 1);
    const auto p = reference::janssen(ref.janssen, z);
    profile.rows.push_back({i, z, p.p_v_Pa, p.p_h_Pa, p.p_w_Pa});
  }
  io::add_reference_columns(profile, ref);

  std::vector<double> z, phf;
  for (const auto& r : profile.rows) z.push_back(r.z_m);
  phf = profile.extra_columns.at("p_hf_en1991_Pa");
  const double mu_h = reference::characteristic_values(ref.en1991, reference::LoadCase::max_p_h).mu;
  const auto fit_en = reference::fit_janssen(z, phf, mu_h, c.silo.section.hydraulic_radius_m());

  if (!opts.quiet) {
    std::printf("%8s %12s %12s %12s %12s %12s %12s %12s %12s\n", "z_m", "p_v_Pa", "p_h_Pa", "p_w_Pa",
                "p_hf_EN_Pa", "p_wf_EN_Pa", "p_vf_EN_Pa", "p_he_EN_Pa", "p_we_EN_Pa");
    for (std::size_t i = 0; i < profile.rows.size(); ++i) {
      const auto& r = profile.rows[i];
      auto col = [&](const char* k) { return profile.extra_columns.at(k)[i]; };
      std::printf("%8.3f %12.1f %12.1f %12.1f %12.1f %12.1f %12.1f %12.1f %12.1f\n", r.z_m, r.p_v_Pa,
                  r.p_h_Pa, r.p_w_Pa, col("p_hf_en1991_Pa"), col("p_wf_en1991_Pa"), col("p_vf_en1991_Pa"),
                  col("p_he_en1991_Pa"), col("p_we_en1991_Pa"));
    }
    std::printf("Janssen: gamma = %.6g N/m^3 (%s), K = %.4g, mu_w = %.4g, z0 = %.4g m, p_h,sat = %.6g Pa\n",
                ref.gamma.gamma_N_m3, ref.gamma.source.c_str(), ref.janssen.K, ref.janssen.mu_w,
                reference::janssen_depth_m(ref.janssen), reference::janssen_saturation_p_h_Pa(ref.janssen));
    std::printf("EN 1991-4: h_c/d_c = %.4g (%s), C_h = %.4g, C_w = %.4g\n",
                ref.en1991_silo.h_c_m / ref.en1991_silo.d_c_m, reference::to_string(ref.slenderness),
                ref.discharge.C_h, ref.discharge.C_w);
  }

  io::write_file_atomic(opts.out_dir / "janssen_layers.csv", io::profile_csv(profile));
  nlohmann::json s = summary_header("janssen", c, ref);
  s["references"]["K_rule"] = reference::to_string(c.reference.K_rule);
  s["fit"] = {{"p_hf_en1991", fit_json(fit_en)}};
  s["counts"] = {{"depths", n}};
  s["elapsed_s"] = seconds_since(t0);
  io::write_json_atomic(opts.out_dir / "janssen_summary.json", s);
  plot_profile(c, opts);
  if (!opts.quiet)
    std::printf("wrote %s and %s\n", (opts.out_dir / "janssen_layers.csv").c_str(),
                (opts.out_dir / "janssen_summary.json").c_str());
  return 0;
}

}  // namespace silo::cli
