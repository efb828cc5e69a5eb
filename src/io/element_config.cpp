#include "silo/io/element_config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "silo/common/text.hpp"
#include "silo/dem/contact_law.hpp"
#include "silo/io/output.hpp"

namespace silo::io {
namespace {

nlohmann::json box_json(const element::BoxMeasure& m) {
  return {{"time_s", m.time_s},
          {"face_stress_Pa", m.face_Pa},
          {"length_m", m.length_m},
          {"love_weber_Pa",
           {{"xx", m.love_weber_Pa[0]},
            {"yy", m.love_weber_Pa[1]},
            {"zz", m.love_weber_Pa[2]},
            {"xy", m.love_weber_Pa[3]},
            {"xz", m.love_weber_Pa[4]},
            {"yz", m.love_weber_Pa[5]}}},
          {"packing", m.packing},
          {"unbalanced", m.unbalanced},
          {"overlap_over_d", m.overlap_d},
          {"coordination", m.coordination},
          {"asymmetry_Pa", m.asymmetry_Pa}};
}

nlohmann::json prep_json(const element::Preparation& p) {
  return {{"stress_Pa", p.stress_Pa},
          {"friction", p.friction},
          {"at_rest", p.converged},
          {"steps", p.steps},
          {"box", box_json(p.at_end)}};
}

std::string number(double v) { return format_double(v); }

double jaky(double phi_deg) { return 1.0 - std::sin(phi_deg * pi / 180.0); }

}  // namespace

element::ElementParams read_element_params(const Config& c) {
  const RawConfig& raw = c.raw;
  element::ElementParams e;
  e.grains = read_uint64(raw, "element.grains", e.grains);
  e.inertial_number = read_double(raw, "element.inertial_number", e.inertial_number);
  e.prep_inertial_number = read_double(raw, "element.prep_inertial_number", e.prep_inertial_number);
  if (has_key(raw, "element.prep_friction")) e.prep_friction = read_double(raw, "element.prep_friction", 0.0);
  e.stresses_Pa = read_number_list(raw, "element.stresses", e.stresses_Pa);
  e.confining_Pa = read_number_list(raw, "element.confining", e.confining_Pa);
  e.max_strain = read_double(raw, "element.max_strain", e.max_strain);
  e.wave_pressures_Pa = read_number_list(raw, "element.wave_pressures", e.wave_pressures_Pa);
  e.wave_speed = read_double(raw, "element.wave_speed", e.wave_speed);
  if (has_key(raw, "element.wave_laws")) {
    e.wave_laws.clear();
    std::istringstream words(read_word(raw, "element.wave_laws", ""));
    for (std::string w; std::getline(words, w, ',');) {
      w = trim(w);
      if (w.empty()) continue;
      const auto& laws = dem::contact_laws();
      if (std::none_of(laws.begin(), laws.end(), [&](const auto& x) { return w == x.keyword; }))
        throw InputError(describe(raw, "element.wave_laws") + ": unknown contact law '" + w + "' (expected " +
                         dem::contact_law_keywords() + ")");
      e.wave_laws.push_back(w);
    }
  }
  e.tolerance = read_double(raw, "element.tolerance", e.tolerance);
  e.max_time_s = read_double(raw, "element.max_time", e.max_time_s);
  try {
    element::validate(e);
  } catch (const InputError& err) {
    throw with_origin(raw, err);
  }
  return e;
}

std::string oedometer_csv(const element::OedometerResult& r) {
  std::ostringstream o;
  o << "level,loading,target_Pa,sigma_v_Pa,sigma_h_Pa,K0,axial_strain,packing,sigma_xx_Pa,sigma_yy_Pa,"
       "sigma_zz_Pa,overlap_over_d,max_inertial,at_rest\n";
  for (std::size_t k = 0; k < r.levels.size(); ++k) {
    const auto& l = r.levels[k];
    const auto& m = l.at_rest;
    o << k << ',' << (l.loading ? 1 : 0) << ',' << number(l.target_Pa) << ',' << number(m.sigma_v_Pa()) << ','
      << number(m.sigma_h_Pa()) << ',' << number(l.K0()) << ',' << number(l.axial_strain) << ','
      << number(m.packing) << ',' << number(m.love_weber_Pa[0]) << ',' << number(m.love_weber_Pa[1]) << ','
      << number(m.love_weber_Pa[2]) << ',' << number(m.overlap_d) << ',' << number(l.max_inertial) << ','
      << (l.converged ? 1 : 0) << '\n';
  }
  return o.str();
}

nlohmann::json oedometer_summary(const element::OedometerResult& r, double config_phi_deg,
                                 const double* phi_cs_deg) {
  nlohmann::json levels = nlohmann::json::array();
  double max_i = 0.0;
  bool all = r.prep.converged;
  for (const auto& l : r.levels) {
    levels.push_back({{"loading", l.loading},
                      {"target_Pa", l.target_Pa},
                      {"K0", l.K0()},
                      {"axial_strain", l.axial_strain},
                      {"max_inertial", l.max_inertial},
                      {"at_rest", l.converged},
                      {"box", box_json(l.at_rest)}});
    max_i = std::max(max_i, l.max_inertial);
    all = all && l.converged;
  }
  // K0 of normal consolidation: the highest level of the first loading.
  double k0_nc = 0.0;
  for (const auto& l : r.levels)
    if (l.loading) k0_nc = l.K0();
  nlohmann::json j{{"preparation", prep_json(r.prep)},
                   {"levels", levels},
                   {"K0_loading_top", k0_nc},
                   {"jaky_K0_config_phi", jaky(config_phi_deg)},
                   {"config_friction_angle_deg", config_phi_deg},
                   {"max_inertial", max_i},
                   {"dt_s", r.dt_s},
                   {"t_contact_s", r.t_contact_s},
                   {"steps", r.steps}};
  if (phi_cs_deg) {
    j["jaky_K0_measured_phi_cs"] = jaky(*phi_cs_deg);
    j["K0_minus_jaky_measured"] = k0_nc - jaky(*phi_cs_deg);
  }
  nlohmann::json reasons = nlohmann::json::array();
  if (!all) reasons.push_back("a stage did not come to rest within element.max_time");
  if (max_i >= 1e-3)
    reasons.push_back("inertial number reached " + number(max_i) + " (quasi-static needs < 1e-3)");
  j["valid"] = reasons.empty();
  j["invalid_reasons"] = reasons;
  return j;
}

std::string wave_csv(const element::WaveResult& r) {
  std::ostringstream o;
  o << "law,pressure_Pa,packing,coordination,overlap_over_d,length_m,piston_m_s,step_Pa,"
       "t_depart_s,t_arrive_s,speed_m_s,strain_amplitude,arrived\n";
  for (const auto& w : r.runs) {
    const auto& m = w.prep.at_end;
    o << w.law << ',' << number(w.pressure_Pa) << ',' << number(m.packing) << ',' << number(m.coordination)
      << ',' << number(m.overlap_d) << ',' << number(w.length_m) << ',' << number(w.piston_m_s) << ','
      << number(w.step_Pa) << ',' << number(w.t_depart_s) << ',' << number(w.t_arrive_s) << ','
      << number(w.speed_m_s) << ',' << number(w.strain_amplitude) << ',' << (w.arrived ? 1 : 0) << '\n';
  }
  return o.str();
}

nlohmann::json wave_summary(const element::WaveResult& r) {
  nlohmann::json runs = nlohmann::json::array(), fits = nlohmann::json::array();
  nlohmann::json reasons = nlohmann::json::array();
  for (const auto& w : r.runs) {
    runs.push_back({{"law", w.law},
                    {"pressure_Pa", w.pressure_Pa},
                    {"preparation", prep_json(w.prep)},
                    {"speed_m_s", w.speed_m_s},
                    {"step_Pa", w.step_Pa},
                    {"strain_amplitude", w.strain_amplitude},
                    {"arrived", w.arrived}});
    if (!w.prep.converged)
      reasons.push_back(w.law + " at " + number(w.pressure_Pa) + " Pa: not prepared at rest");
    if (!w.arrived)
      reasons.push_back(w.law + " at " + number(w.pressure_Pa) + " Pa: no arrival within element.max_time");
  }
  for (const auto& f : r.fits) {
    fits.push_back({{"law", f.law},
                    {"exponent", f.exponent},
                    {"exponent_se", f.exponent_se},
                    {"fabric_exponent", f.fabric_exponent},
                    {"fabric_exponent_se", f.fabric_exponent_se},
                    {"determined", f.determined}});
    if (!f.determined) reasons.push_back(f.law + ": the exponent needs arrivals at two or more pressures");
  }
  return {{"runs", runs},
          {"fits", fits},
          {"steps", r.steps},
          {"valid", reasons.empty()},
          {"invalid_reasons", reasons}};
}

std::string triaxial_csv(const element::TriaxialResult& r) {
  std::ostringstream o;
  o << "confining_Pa,axial_strain,volumetric_strain,sigma_1_Pa,sigma_3_Pa,q_Pa,p_Pa,sin_phi_mobilised,"
       "packing,sigma_xx_Pa,sigma_yy_Pa,sigma_zz_Pa,inertial\n";
  for (const auto& run : r.runs)
    for (const auto& p : run.curve) {
      const auto& m = p.box;
      o << number(run.confining_Pa) << ',' << number(p.axial_strain) << ',' << number(p.volumetric_strain)
        << ',' << number(p.sigma_1_Pa) << ',' << number(p.sigma_3_Pa) << ','
        << number(p.sigma_1_Pa - p.sigma_3_Pa) << ',' << number((p.sigma_1_Pa + 2.0 * p.sigma_3_Pa) / 3.0)
        << ',' << number(p.sin_phi) << ',' << number(m.packing) << ',' << number(m.love_weber_Pa[0]) << ','
        << number(m.love_weber_Pa[1]) << ',' << number(m.love_weber_Pa[2]) << ',' << number(p.inertial)
        << '\n';
    }
  return o.str();
}

nlohmann::json triaxial_summary(const element::TriaxialResult& r, double config_phi_deg) {
  nlohmann::json runs = nlohmann::json::array();
  double max_i = 0.0;
  bool all = true;
  for (const auto& run : r.runs) {
    runs.push_back({{"confining_Pa", run.confining_Pa},
                    {"preparation", prep_json(run.prep)},
                    {"complete", run.complete},
                    {"phi_peak_deg", run.phi_peak_deg},
                    {"strain_at_peak", run.strain_at_peak},
                    {"phi_cs_deg", run.phi_cs_deg},
                    {"phi_cs_spread_deg", run.phi_cs_spread_deg},
                    {"dilatancy_angle_deg", run.psi_deg},
                    {"max_inertial", run.max_inertial},
                    {"samples", run.curve.size()}});
    max_i = std::max(max_i, run.max_inertial);
    all = all && run.complete && run.prep.converged;
  }
  const auto env = [](const element::Envelope& e) {
    return nlohmann::json{
        {"friction_angle_deg", e.phi_deg}, {"cohesion_Pa", e.cohesion_Pa}, {"determined", e.determined}};
  };
  nlohmann::json reasons = nlohmann::json::array();
  if (!all)
    reasons.push_back("a sample was not prepared at rest or did not reach element.max_strain in time");
  if (max_i >= 1e-3)
    reasons.push_back("inertial number reached " + number(max_i) + " (quasi-static needs < 1e-3)");
  if (!r.critical.determined) reasons.push_back("the envelope needs two or more confining stresses");
  return {{"runs", runs},
          {"peak_envelope", env(r.peak)},
          {"critical_envelope", env(r.critical)},
          {"config_friction_angle_deg", config_phi_deg},
          {"max_inertial", max_i},
          {"dt_s", r.dt_s},
          {"t_contact_s", r.t_contact_s},
          {"steps", r.steps},
          {"valid", reasons.empty()},
          {"invalid_reasons", reasons}};
}

}  // namespace silo::io
