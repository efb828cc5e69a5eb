#include "silo/io/references.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"

namespace silo::io {
namespace {

// EN 1991-4's vertical-wall filling pressures at depth z (en1991.hpp). Where
// the standard's expressions do not cover the silo and material (the squat
// silo's h_o >= z_o: a very rough wall, a steep repose angle, a wide section),
// the refusal names the config keys they come from, r.en1991_inputs.
reference::En1991Pressures en1991_at(const ReferenceSetup& r, reference::LoadCase c, double z_m) {
  try {
    return reference::en1991_pressures(r.en1991, r.en1991_silo, c, z_m);
  } catch (const InputError& e) {
    throw InputError(r.en1991_inputs + ": " + e.what());
  }
}

// The hopper of DESIGN §1: the section scaled about the outlet centre from 1
// at the transition to k = outlet/d_c at the floor, linearly, so the scale is
// 0 (the virtual apex) hopper_height/(1 - k) below the transition, and
// tan(beta) = (d_c/2)/h_h at the inscribed circle (SiloGeometry's half-angle).
// S: (6.9) conical under a circle; (6.11) 1 + b/a under a rectangle of sides
// a >= b (b/a = 1: the square pyramid's 2); (6.9) S = 2 for every other
// section too: a pyramid to a point has the cone's A ~ x^2, which is where
// S = 2 comes from, exact where every facet has the same slope (a regular
// polygon about its centre) and an approximation otherwise (the standard
// gives no rule for other planforms). beta at the inscribed circle is the
// steepest facet's for a centred outlet in a convex section.
HopperReference hopper_geometry(const Config& c) {
  using reference::HopperPlanform;
  const geometry::SiloGeometry& g = c.silo;
  HopperReference h;
  h.geometry.beta_deg = g.hopper_half_angle_deg();
  h.geometry.h_h_m = g.hopper_height_m / (1.0 - g.hopper_outlet_m / g.section.inscribed_diameter_m());
  if (c.shape == "circle") {
    h.planform = "conical";
    h.geometry.S = reference::hopper_shape_factor(HopperPlanform::conical);
  } else if (c.shape == "rectangle") {
    const Vec2 size = g.section.bbox_max() - g.section.bbox_min();
    h.planform = "rectangular pyramidal";
    h.geometry.S = reference::hopper_shape_factor(HopperPlanform::rectangular_pyramid,
                                                  size.minCoeff() / size.maxCoeff());
  } else {
    h.planform = "pyramidal";
    h.geometry.S = reference::hopper_shape_factor(HopperPlanform::square_pyramid);
  }
  return h;
}

// The loads for the transition depth z_t. The fill's top boundary, where
// p_v = p_vft, is the transition (x = h_h) if the surface lies above it, else
// the surface itself with p_vft = 0: (6.7) with h_h := the surface's height
// above the apex (the same slice equilibrium; EN 1991-4 assumes a hopper
// filled to the transition).
void compute_hopper_loads(HopperReference& h, const ReferenceSetup& r) {
  using reference::LoadCase;
  const double z_t = h.transition_depth_m;
  const bool covered = z_t > 0.0;
  h.x_top_m = std::max(h.geometry.h_h_m + std::min(z_t, 0.0), 1e-9 * h.geometry.h_h_m);
  reference::HopperGeometry top = h.geometry;
  top.h_h_m = h.x_top_m;
  // EN 1991-4: characteristic values, gamma_u; the class by the lower K and
  // mu_h (6.1), which are the filling case's.
  const auto vf = reference::characteristic_values(r.en1991, LoadCase::max_hopper_filling);
  const auto ve = reference::characteristic_values(r.en1991, LoadCase::max_hopper_discharge);
  const double gamma_u = r.en1991.gamma_u_N_m3;
  auto p_vft = [&](LoadCase c) {  // (6.2) with the vertical wall's p_vf at z = h_c (6.1.2(2))
    return covered ? h.C_b * en1991_at(r, c, z_t).p_vf_Pa : 0.0;
  };
  h.en1991_class = reference::classify_hopper(top.beta_deg, vf.K, vf.mu);
  h.filling = reference::hopper_filling(h.en1991_class, {gamma_u, vf.K, vf.mu, vf.phi_i_deg}, top,
                                        p_vft(LoadCase::max_hopper_filling));
  h.discharge = reference::hopper_discharge(h.en1991_class, {gamma_u, ve.K, ve.mu, ve.phi_i_deg}, top,
                                            p_vft(LoadCase::max_hopper_discharge), h.filling);
  // Janssen: the mean values (K by reference.K_rule, mu_w, the model's gamma)
  // and C_b = 1, from Janssen's own p_v at the transition.
  const reference::JanssenParams& j = r.janssen;
  h.janssen_class = reference::classify_hopper(top.beta_deg, j.K, j.mu_w);
  h.janssen =
      reference::hopper_filling(h.janssen_class, {j.unit_weight_N_m3, j.K, j.mu_w, r.en1991.phi_im_deg}, top,
                                covered ? reference::janssen(j, z_t).p_v_Pa : 0.0);
}

}  // namespace

double HopperReference::x_of_depth(double z_m) const {
  return x_top_m - (z_m - std::max(transition_depth_m, 0.0));
}

ReferenceSetup make_reference_setup(const Config& c, double packing_fraction, UnitWeightBasis basis) {
  ReferenceSetup r;
  r.gamma = reference_unit_weight(
      c, basis == UnitWeightBasis::config ? packing_fraction : c.reference.packing_fraction);
  if (basis == UnitWeightBasis::model)
    r.model_gamma =
        UnitWeight{c.material.density_kg_m3 * gravity_m_s2 * packing_fraction,
                   "model: rho_s g packing with the model's packing " + std::to_string(packing_fraction)};
  const auto& section = c.silo.section;
  r.janssen.unit_weight_N_m3 = r.gamma.gamma_N_m3;
  r.janssen.K = reference::lateral_ratio(c.reference.K_rule, c.material.friction_angle_deg, c.material.K);
  r.janssen.mu_w = c.material.mu_w();
  r.janssen.hydraulic_radius_m = section.hydraulic_radius_m();
  r.en1991 = material::to_en1991(c.material, r.gamma.gamma_N_m3);
  r.en1991_silo.area_m2 = section.area_m2();
  r.en1991_silo.perimeter_m = section.perimeter_m();
  r.en1991_silo.d_c_m = section.inscribed_diameter_m();
  // The fill is taken level with the top of the wall: h_c is the wall height.
  r.en1991_silo.h_c_m = c.silo.height_m;
  r.en1991_silo.circular = c.shape == "circle";
  const double slender = r.en1991_silo.h_c_m / r.en1991_silo.d_c_m;
  r.slenderness = reference::classify_slenderness(slender);
  r.discharge = reference::discharge_factors(slender);
  r.en1991_inputs = describe(c.raw, "material.friction_angle") + ", " +
                    describe(c.raw, "material.wall_friction_angle") + ", " +
                    describe(c.raw, "material.repose_angle") +
                    (c.material.name.empty() ? "" : " of " + describe(c.raw, "material.name"));
  // A squat or intermediate silo outside the standard's expressions is
  // refused here, before a model runs (a model's fill lower than the wall
  // can make a slender silo squat: add_reference_columns refuses that).
  if (r.slenderness != reference::Slenderness::slender)
    for (const auto lc :
         {reference::LoadCase::max_p_h, reference::LoadCase::max_p_w, reference::LoadCase::max_p_v})
      en1991_at(r, lc, 0.0);
  if (c.silo.has_hopper()) {
    r.hopper = hopper_geometry(c);
    r.hopper->transition_depth_m = r.en1991_silo.h_c_m;  // the fill level with the wall top
    compute_hopper_loads(*r.hopper, r);
  }
  return r;
}

void set_hopper_transition(ReferenceSetup& r, double transition_depth_m) {
  if (!r.hopper) return;
  r.hopper->transition_depth_m = transition_depth_m;
  r.hopper->rows = true;
  compute_hopper_loads(*r.hopper, r);
}

void set_fill_height(ReferenceSetup& r, double h_c_m) {
  r.en1991_silo.h_c_m = h_c_m;
  r.vertical_wall = h_c_m > 0.0;
  if (r.vertical_wall) {
    const double slender = h_c_m / r.en1991_silo.d_c_m;
    r.slenderness = reference::classify_slenderness(slender);
    r.discharge = reference::discharge_factors(slender);
  }
  set_hopper_transition(r, h_c_m);
}

bool is_hopper_row(const ReferenceSetup& r, double z_m) {
  return r.hopper && r.hopper->rows && std::max(0.0, z_m) > r.hopper->transition_depth_m;
}

void add_reference_columns(LayerProfile& profile, const ReferenceSetup& r) {
  const std::size_t n = profile.rows.size();
  std::vector<double> pv(n), ph(n), pw(n), phf(n), pwf(n), pvf(n), phe(n), pwe(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Above the equivalent surface (the slope of a heap) the references are zero.
    const double z = std::max(0.0, profile.rows[i].z_m);
    if (is_hopper_row(r, z)) {
      const double x = r.hopper->x_of_depth(z);
      const auto j = reference::hopper_pressures(r.hopper->janssen, x);
      const auto f = reference::hopper_pressures(r.hopper->filling, x);
      const auto e = reference::hopper_pressures(r.hopper->discharge, x);
      pv[i] = j.p_v_Pa;
      ph[i] = j.p_n_Pa;
      pw[i] = j.p_t_Pa;
      phf[i] = f.p_n_Pa;
      pwf[i] = f.p_t_Pa;
      pvf[i] = f.p_v_Pa;
      phe[i] = e.p_n_Pa;
      pwe[i] = e.p_t_Pa;
      continue;
    }
    const auto j = reference::janssen(r.janssen, z);
    pv[i] = j.p_v_Pa;
    ph[i] = j.p_h_Pa;
    pw[i] = j.p_w_Pa;
    // Without a vertical wall in the fill a row off the hopper lies above
    // the surface (z = 0): every load there is zero.
    if (!r.vertical_wall) continue;
    const auto h = en1991_at(r, reference::LoadCase::max_p_h, z);
    const auto w = en1991_at(r, reference::LoadCase::max_p_w, z);
    const auto v = en1991_at(r, reference::LoadCase::max_p_v, z);
    phf[i] = h.p_hf_Pa;
    phe[i] = h.p_he_Pa;
    pwf[i] = w.p_wf_Pa;
    pwe[i] = w.p_we_Pa;
    pvf[i] = v.p_vf_Pa;
  }
  profile.add_column("p_v_janssen_Pa", std::move(pv));
  profile.add_column("p_h_janssen_Pa", std::move(ph));
  profile.add_column("p_w_janssen_Pa", std::move(pw));
  profile.add_column("p_hf_en1991_Pa", std::move(phf));
  profile.add_column("p_wf_en1991_Pa", std::move(pwf));
  profile.add_column("p_vf_en1991_Pa", std::move(pvf));
  profile.add_column("p_he_en1991_Pa", std::move(phe));
  profile.add_column("p_we_en1991_Pa", std::move(pwe));
  if (!r.model_gamma) return;
  // Janssen's loads, and the hopper's with p_vft from them, are linear in gamma.
  const double scale = r.model_gamma->gamma_N_m3 / r.gamma.gamma_N_m3;
  for (const char* q : {"p_v", "p_h", "p_w"}) {
    std::vector<double> v = profile.extra_columns.at(std::string(q) + "_janssen_Pa");
    for (double& x : v) x *= scale;
    profile.add_column(std::string(q) + "_janssen_model_gamma_Pa", std::move(v));
  }
}

namespace {

nlohmann::json load_json(const reference::HopperLoad& l, const char* F_name) {
  return {{"mu_heff", l.mu_heff}, {F_name, l.F}, {"n", l.n}, {"p_vft_Pa", l.p_vft_Pa}};
}

nlohmann::json hopper_summary(const HopperReference& h, const reference::En1991Material& m) {
  using reference::LoadCase;
  nlohmann::json cases = nlohmann::json::object();
  for (LoadCase c : {LoadCase::max_hopper_filling, LoadCase::max_hopper_discharge}) {
    const auto v = reference::characteristic_values(m, c);
    cases[reference::to_string(c)] = {{"K", v.K}, {"mu_h", v.mu}, {"phi_i_deg", v.phi_i_deg}};
  }
  const auto vf = reference::characteristic_values(m, LoadCase::max_hopper_filling);
  nlohmann::json discharge = load_json(h.discharge, "F_e");
  if (h.en1991_class == reference::HopperClass::steep) {
    discharge["epsilon_deg"] = h.discharge.epsilon_deg;
    discharge["rule"] = "steep: Walker's F_e (6.21)-(6.23), n (6.8)";
  } else {
    discharge["rule"] = "shallow: the filling loads (6.4.3)";
  }
  return {{"planform", h.planform},
          {"beta_deg", h.geometry.beta_deg},
          {"h_h_m", h.geometry.h_h_m},
          {"S", h.geometry.S},
          {"b", reference::kHopperB},
          {"C_b", h.C_b},
          {"transition_depth_m", h.transition_depth_m},
          {"top_above_apex_m", h.x_top_m},
          {"rows", h.rows ? "the rows deeper than transition_depth_m" : "none (this model has no hopper)"},
          {"en1991",
           {{"class", reference::to_string(h.en1991_class)},
            {"tan_beta", std::tan(deg_to_rad(h.geometry.beta_deg))},
            {"steep_limit_tan_beta", reference::steep_limit_tan_beta(vf.K, vf.mu)},
            {"filling", load_json(h.filling, "F_f")},
            {"discharge", discharge},
            {"load_cases", cases}}},
          {"janssen",
           {{"class", reference::to_string(h.janssen_class)}, {"filling", load_json(h.janssen, "F_f")}}}};
}

}  // namespace

nlohmann::json reference_summary(const ReferenceSetup& r) {
  using reference::LoadCase;
  nlohmann::json j;
  j["janssen"] = {
      {"unit_weight_N_m3", r.gamma.gamma_N_m3},
      {"unit_weight_source", r.gamma.source},
      {"model_unit_weight_N_m3",
       r.model_gamma ? nlohmann::json(r.model_gamma->gamma_N_m3) : nlohmann::json()},
      {"model_unit_weight_source", r.model_gamma ? r.model_gamma->source : "none: no model in this command"},
      {"K", r.janssen.K},
      {"mu_w", r.janssen.mu_w},
      {"z0_m", reference::janssen_depth_m(r.janssen)},
      {"p_h_saturation_Pa", reference::janssen_saturation_p_h_Pa(r.janssen)}};
  nlohmann::json cases = nlohmann::json::object();
  for (LoadCase c : {LoadCase::max_p_h, LoadCase::max_p_w, LoadCase::max_p_v}) {
    const auto v = reference::characteristic_values(r.en1991, c);
    cases[reference::to_string(c)] = {{"K", v.K}, {"mu", v.mu}, {"phi_i_deg", v.phi_i_deg}};
  }
  nlohmann::json wall = {{"d_c_m", r.en1991_silo.d_c_m},
                         {"h_c_m", r.en1991_silo.h_c_m},
                         {"hc_over_dc", r.en1991_silo.h_c_m / r.en1991_silo.d_c_m},
                         {"slenderness", reference::to_string(r.slenderness)},
                         {"C_h", r.discharge.C_h},
                         {"C_w", r.discharge.C_w}};
  if (!r.vertical_wall)
    wall = {{"d_c_m", r.en1991_silo.d_c_m},
            {"h_c_m", r.en1991_silo.h_c_m},
            {"vertical_wall", "absent: the fill's surface lies at or below the transition (in the hopper)"}};
  j["en1991"] = {{"gamma_u_N_m3", r.en1991.gamma_u_N_m3},
                 {"K_m", r.en1991.K_m},
                 {"mu_m", r.en1991.mu_m},
                 {"phi_im_deg", r.en1991.phi_im_deg},
                 {"phi_r_deg", r.en1991.phi_r_deg},
                 {"a_K", r.en1991.a_K},
                 {"a_mu", r.en1991.a_mu},
                 {"a_phi", r.en1991.a_phi},
                 {"load_cases", cases}};
  j["en1991"].update(wall);
  if (r.hopper) j["hopper"] = hopper_summary(*r.hopper, r.en1991);
  return j;
}

}  // namespace silo::io
