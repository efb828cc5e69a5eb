#pragma once
// The analytic references of one config, set up once and added as columns to
// any model's profile (so every `<command>_layers.csv` carries them at the
// same depths).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "silo/common/layer_profile.hpp"
#include "silo/io/config.hpp"
#include "silo/reference/en1991.hpp"
#include "silo/reference/en1991_hopper.hpp"
#include "silo/reference/janssen.hpp"

namespace silo::io {

// EN 1991-4 §6 for the hopper under the section (DESIGN §1: the section
// scaled linearly to the outlet, so a cone under a circle and a pyramid under
// a polygon, its virtual apex below the outlet). Depth z_t of the transition
// below the equivalent surface: h_c (fill level with the wall top) unless a
// model that has the hopper sets it (the DEM: its settled surface height).
struct HopperReference {
  double transition_depth_m = 0.0;  // z_t
  bool rows = false;                // rows deeper than z_t take the hopper values
  std::string planform;             // "conical", "pyramidal" or "rectangular pyramidal"
  reference::HopperGeometry geometry;
  double C_b = 1.0;  // (6.3), Action Assessment Class 2, solid not prone to dynamic loading
  reference::HopperClass en1991_class = reference::HopperClass::steep;
  reference::HopperLoad filling, discharge;  // characteristic (Table 3.1 hopper rows)
  reference::HopperClass janssen_class = reference::HopperClass::steep;
  reference::HopperLoad janssen;  // the same theory with the Janssen mean values, C_b = 1
  double x_top_m = 0.0;           // height above the apex of the fill's top boundary: h_h, or the
                                  // surface if it lies inside the hopper (then p_vft = 0)
  // Height above the apex of a row at depth z (m); the row is in the hopper if z > z_t.
  double x_of_depth(double z_m) const;
};

struct ReferenceSetup {
  UnitWeight gamma;  // the config's bulk unit weight and where it came from
  // A model's own unit weight, rho_s g (its packing), where a model is
  // compared: the Janssen columns at that weight, *_janssen_model_gamma_Pa.
  std::optional<UnitWeight> model_gamma;
  reference::JanssenParams janssen;  // mean values: K by reference.K_rule, mu_w = tan(phi_w)
  reference::En1991Material en1991;  // characteristic basis (gamma_u, means, conversion factors)
  reference::En1991Silo en1991_silo;
  reference::Slenderness slenderness = reference::Slenderness::slender;
  reference::DischargeFactors discharge;
  std::optional<HopperReference> hopper;  // when the silo has a hopper
  // False when the fill ends at or below the transition (a DEM fill that
  // stays in the hopper): no vertical wall is loaded, and the references of
  // the vertical wall (EN 1991-4 §5, its slenderness and discharge factors)
  // are absent; every row is a hopper row.
  bool vertical_wall = true;
  // The config keys of EN 1991-4's expressions with their values and
  // origins ("material.friction_angle = 30 (x.ini:8), ..."), for a refusal.
  std::string en1991_inputs;
};

// Which unit weights the references take (DESIGN §2):
//  config: Janssen and EN 1991-4 take material.unit_weight, else the Table
//          E.1 mean of a named material (EN: its gamma_u), else rho_s g
//          reference.packing_fraction: the same numbers in every command
//          for the same config (`silo janssen` and `silo check` use only these);
//  model:  besides, the Janssen columns at the model's own unit weight
//          rho_s g packing_fraction (the packing the model actually has),
//          *_janssen_model_gamma_Pa, so that a model is compared with
//          Janssen at the weight it carries (every model command).
enum class UnitWeightBasis { model, config };
ReferenceSetup make_reference_setup(const Config& c, double packing_fraction,
                                    UnitWeightBasis basis = UnitWeightBasis::model);

// The transition lies z_t below the equivalent surface and the rows below it
// are in the hopper (a model that has the hopper: the DEM, z_t = its surface
// height above the hopper top). No effect without a hopper.
void set_hopper_transition(ReferenceSetup& r, double transition_depth_m);

// A model whose fill ends below the wall top (the DEM settles where it
// settles): EN 1991-4's h_c is the fill's height above the transition, not
// the wall's, and with it the slenderness class and the discharge factors;
// with a hopper, the transition lies h_c below the surface
// (set_hopper_transition). h_c <= 0 (the fill inside the hopper, or none) is
// a valid state: vertical_wall becomes false.
void set_fill_height(ReferenceSetup& r, double h_c_m);

// A row at depth z_m (below the equivalent surface) lies in the hopper
// (after set_hopper_transition): its columns take the hopper's values.
bool is_hopper_row(const ReferenceSetup& r, double z_m);

// Adds p_v/p_h/p_w_janssen_Pa and the EN 1991-4 columns at the rows' depths
// (and p_v/p_h/p_w_janssen_model_gamma_Pa with a model's unit weight):
// p_hf (load case max p_h), p_wf (max p_w), p_vf (max p_v), p_he, p_we.
// Rows in the hopper (set_hopper_transition) take EN 1991-4 §6 instead, each
// column its nearest meaning: p_hf := p_nf (normal to the hopper wall),
// p_wf := p_tf (traction along it), p_vf := p_v, p_he := p_ne, p_we := p_te,
// filling with Table 3.1's max_hopper_filling, discharge with
// max_hopper_discharge; the Janssen columns take the same theory with the
// mean values and C_b = 1 (p_v, p_h := p_n, p_w := p_t).
void add_reference_columns(LayerProfile& profile, const ReferenceSetup& r);

nlohmann::json reference_summary(const ReferenceSetup& r);

}  // namespace silo::io
