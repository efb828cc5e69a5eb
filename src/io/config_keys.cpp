#include <algorithm>

#include "silo/ca/split_rules.hpp"
#include "silo/common/keywords.hpp"
#include "silo/dem/contact_law.hpp"
#include "silo/io/raw_config.hpp"
#include "silo/reference/janssen.hpp"

namespace silo::io {

// The default of every fill point, outlet and apex: SiloSection::central_point.
#define SILO_CENTRAL_POINT "default: section centroid, or the inscribed circle's centre if that is outside"

// Every key a config may hold (DESIGN §8). Units are SI, angles in degrees.
const std::vector<KeyInfo>& known_keys() {
  static const std::vector<KeyInfo> keys{
      {"silo.shape", "circle|rectangle|square|hexagon|polygon"},
      {"silo.diameter", "circle diameter, hexagon across corners (m)"},
      {"silo.segments", "circle: number of polygon sides (default 64)"},
      {"silo.circle_mode", "circle: area (area-preserving n-gon, default) | inscribed"},
      {"silo.width", "rectangle: extent along x (m)"},
      {"silo.depth", "rectangle: extent along y (m)"},
      {"silo.side", "square: side (m)"},
      {"silo.vertices", "polygon: \"x1 y1, x2 y2, ...\" (m)"},
      {"silo.height", "wall height of the prismatic part (m)"},
      {"silo.outlet_shape", "none|circle|rectangle (default none)"},
      {"silo.outlet_size", "outlet diameter (circle) or extent along x (rectangle) (m)"},
      {"silo.outlet_depth", "rectangular outlet: extent along y (m, default outlet_size)"},
      {"silo.outlet_x", "outlet centre x (m, " SILO_CENTRAL_POINT ")"},
      {"silo.outlet_y", "outlet centre y (m, " SILO_CENTRAL_POINT ")"},
      {"silo.hopper_height", "hopper height below the walls (m; 0 = flat floor)"},
      {"silo.hopper_outlet", "hopper bottom opening, measured like d_c (m)"},
      {"material.name",
       "EN 1991-4 Table E.1 row: default|barley|cement|coal|flyash|iron_ore_pellets|maize|sand|wheat"},
      {"material.grain_diameter", "grain diameter d (m)"},
      {"material.density", "solid density rho_s (kg/m^3)"},
      {"material.friction_angle", "internal (grain-grain) friction angle phi (deg)"},
      {"material.wall_friction_angle", "wall friction angle phi_w (deg)"},
      {"material.repose_angle", "angle of repose phi_r (deg, default friction_angle)"},
      {"material.wall_class", "EN 1991-4 wall class for a named material: D1|D2|D3 (default D2)"},
      {"material.K", "lateral pressure ratio (with reference.K_rule = given)"},
      {"material.unit_weight", "bulk unit weight for the references (N/m^3)"},
      {"reference.K_rule", reference::k_rule_words() + " (default jaky)"},
      {"reference.packing_fraction", "solid fraction for gamma = rho_s g packing (default 0.6)"},
      {"reference.points", "depth samples of `silo janssen` (default 41)"},
      {"ca.rule", word_list(ca::rule_table(), "|") + " (default normal; silo ensemble: random)"},
      {"ca.supports", "3 (the FCC tripod, default) | 6 (the ring of six base grains around the hollow)"},
      {"ca.wall", "grains (rough wall of fixed grains, default) | smooth (wall plane with phi_w)"},
      {"ca.surface", "flat (default) | heap (cone at the angle of repose from ca.heap_x/y)"},
      {"ca.heap_x", "heap apex x (m, " SILO_CENTRAL_POINT ")"},
      {"ca.heap_y", "heap apex y (m, " SILO_CENTRAL_POINT ")"},
      {"ca.layers", "grain layers (default: fill to silo.height)"},
      {"ca.periodic", "true: laterally periodic rectangle without walls, for validation (default false)"},
      {"ca.friction_angle",
       "the lattice's grain-grain friction angle (deg, default material.friction_angle)"},
      {"ca.wall_friction_angle",
       "the smooth wall's friction angle in the lattice (deg, default material.wall_friction_angle)"},
      {"ca.packing_fraction",
       "solid fraction whose weight the lattice carries (default: the clipped lattice's own, ~0.74)"},
      {"ca.lateral_ratio",
       "horizontal / vertical stress of the lattice's in-layer contacts, which push grains apart (default 0: "
       "none)"},
      {"ca.lateral_depth",
       "the depth, in A/U, over which the lateral ratio runs from ca.lateral_ratio_surface to "
       "ca.lateral_ratio (default 0: ca.lateral_ratio at every depth)"},
      {"ca.lateral_ratio_surface", "the lateral ratio at the surface, with ca.lateral_depth > 0"},
      {"ca.wall_mobilisation",
       "smooth wall: the depth, in A/U, over which its friction limit grows from 0 to tan(phi_w) (default 0: "
       "full)"},
      {"ca.wall_mobilisation_surface",
       "smooth wall: the fraction of tan(phi_w) mobilised at the surface, -1..1 (< 0: the wall holds the top "
       "down; default 0)"},
      {"ca.random_tries", "draws of the random rule before it shrinks toward a feasible split (default 16)"},
      {"compare.dem_grains",
       "grains of the DEM's silo: a larger silo runs geometrically similar (default 20000)"},
      {"compare.deposit_grains", "grains of the deposition's silo, likewise (default 20000)"},
      {"compare.ca_seconds",
       "the CA's time budget, all its models, in core-seconds: a larger silo runs geometrically similar (s, "
       "default 4)"},
      {"compare.dem_run",
       "directory of an earlier silo dem or silo import liggghts run of this silo (or a similar one): the "
       "reference, run no DEM now"},
      {"compare.calibration",
       "a calibration.ini of silo calibrate for the calibrated CA (default: fit it to the DEM)"},
      {"compare.ensemble_runs", "runs of the comparison's ensemble (default 32)"},
      {"calibrate.dem_run", "directory of an earlier silo dem run of this silo (default: run the DEM now)"},
      {"calibrate.runs", "runs in each CA ensemble the calibration evaluates (default 32)"},
      {"calibrate.screen_runs",
       "runs of the ensembles that rank the search's first grid (default 8; the fit itself runs "
       "calibrate.runs)"},
      {"calibrate.resolution",
       "the fitted angles' resolution (deg, default 0.2: the 32-run misfit is rough at ~1 deg)"},
      {"calibrate.band_height",
       "the DEM's bands are averaged in groups to at least this height before the fit (m, default 4 d or "
       "silo.height if lower)"},
      {"ensemble.runs", "stochastic CA runs (default 100)"},
      {"ensemble.quantiles", "\"0.05, 0.5, 0.95\" quantiles per layer"},
      {"ensemble.exact_runs",
       "quantiles are exact order statistics up to this many runs, a sketch of relative error 1e-3 beyond "
       "(default 5000; stored values: runs x layers x 24 bytes)"},
      {"dem.contact",
       dem::contact_law_keywords() + " (default hooke, LIGGGHTS' hooke with tangential history)"},
      {"dem.youngs_modulus", "Young's modulus E of grains and walls (Pa, default 5e7)"},
      {"dem.poisson_ratio", "Poisson's ratio nu (default 0.3)"},
      {"dem.restitution", "normal coefficient of restitution e in (0, 1] (default 0.5)"},
      {"dem.characteristic_velocity",
       "v_c of the Hooke stiffness and the Hertz contact time (m/s, default 1)"},
      {"dem.friction", "grain-grain Coulomb coefficient (default tan(material.friction_angle))"},
      {"dem.wall_friction", "grain-wall Coulomb coefficient (default tan(material.wall_friction_angle))"},
      {"dem.rolling_friction",
       "rolling resistance mu_r, constant torque mu_r |F_n| r* against rolling (default 0: free rolling)"},
      {"dem.rolling_model",
       "cdt (default: a constant torque, as LIGGGHTS' cdt) | epsd (an elastic-plastic rolling spring "
       "k_r = 2.25 k_n mu_r^2 r*^2 capped at mu_r |F_n| r*, with a dashpot: holds a heap at rest)"},
      {"dem.rolling_damping",
       "epsd: the rolling dashpot's ratio to critical damping eta_r (default 0.3, in [0, 1])"},
      {"dem.cohesion", "cohesion energy density k_c (Pa, default 0)"},
      {"dem.damping", "global viscous damping rate (1/s, default 0)"},
      {"dem.grains", "number of grains (default 2000)"},
      {"dem.r_min", "smallest grain radius, uniform distribution (m, default grain_diameter / 2: one size)"},
      {"dem.r_max", "largest grain radius, uniform distribution (m, default grain_diameter / 2: one size)"},
      {"dem.radii",
       "listed distribution \"r1 w1, r2 w2, ...\" (radius m, number weight) instead of r_min/r_max; "
       "every insertion mode; pair constants per pair"},
      {"dem.insert",
       "lattice (simple cubic in the upper silo, default) | rain (from the top over the section) | point "
       "(from an inlet at fill_x, fill_y: a heap)"},
      {"dem.rate", "rain/point: grains inserted per second (or dem.mass_rate)"},
      {"dem.mass_rate", "rain/point: kg inserted per second (or dem.rate)"},
      {"dem.fill_x", "point: inlet centre x (m, " SILO_CENTRAL_POINT ")"},
      {"dem.fill_y", "point: inlet centre y (m, " SILO_CENTRAL_POINT ")"},
      {"dem.inlet_diameter", "point: inlet diameter (m, default 6 grain diameters)"},
      {"dem.insert_height", "rain/point: highest insertion centre (m, default silo.height - d/2)"},
      {"dem.insert_speed", "rain/point: downward speed of an inserted grain (m/s, default 0)"},
      {"dem.lattice_spacing", "lattice spacing in grain diameters (default 1.08)"},
      {"dem.initial_speed", "amplitude of the pseudo-random initial velocity components (m/s, default 0.1)"},
      {"dem.dt", "time step (s, default t_contact/dem.steps_per_contact; refused above t_contact/15)"},
      {"dem.steps_per_contact", "without dem.dt: steps per contact time (default 25, at least 15)"},
      {"dem.skin", "Verlet-list skin (m, default d/2)"},
      {"dem.settle_time", "the stop test starts after this time (s, default 0.2)"},
      {"dem.max_time", "time limit of filling + settling (s, default 2)"},
      {"dem.settle_unbalanced", "stop when the unbalanced-force ratio is below this (default 0.01) ..."},
      {"dem.settle_kinetic", "... and E_kin < this * N m g d (default 1e-5)"},
      {"dem.average_time", "averaging window after the stop (s, default 0.02)"},
      {"dem.sample_every", "steps between samples in the window (default 100)"},
      {"dem.output_every", "steps between energy rows, progress lines and stop tests (default 1000)"},
      {"dem.band_height", "height of the measurement bands (m, default 2 d)"},
      {"dem.discharge_at",
       "open the floor outlet at this time (s; not before the fill's averaging window ends; absent: no "
       "discharge)"},
      {"dem.discharge_time", "length of the discharge (s, default 1); grains 2 d below the floor leave"},
      {"dem.window_time",
       "the discharge's load windows: p_h, p_w, p_v per band and window, dem_discharge_layers.csv (s, "
       "default 0.05)"},
      {"dem.checkpoint_every",
       "steps between checkpoints dem_checkpoint_<step>.bin in --out (0 = none, default); silo dem --resume"},
      {"dem.vtk_every",
       "steps between VTK frames dem_grains_<step>.vtp + dem_grains.pvd (default 10 output_every with "
       "output.vtk = true, else none)"},
      {"deposit.grains",
       "grains to drop (default: enough to fill deposit.fill_height at 0.6 solid fraction)"},
      {"deposit.fill", "rain (uniform over the section, default) | point (inlet at fill_x, fill_y)"},
      {"deposit.fill_x", "point inlet x (m, " SILO_CENTRAL_POINT ")"},
      {"deposit.fill_y", "point inlet y (m, " SILO_CENTRAL_POINT ")"},
      {"deposit.fill_height", "stop when the packing top reaches this height (m, default silo.height)"},
      {"deposit.r_min", "smallest grain radius, uniform distribution (m, default 0.45 grain_diameter)"},
      {"deposit.r_max", "largest grain radius, uniform distribution (m, default 0.55 grain_diameter)"},
      {"deposit.radii",
       "listed distribution \"r1 w1, r2 w2, ...\" (radius m, number weight) instead of r_min/r_max"},
      {"deposit.wall", "spheres (fixed wall spheres, default) | planes (the exact wall planes)"},
      {"deposit.friction",
       "back-propagate with the CA's friction rule, no-lift condition (true, default) or frictionless "
       "(false)"},
      {"deposit.max_roll_steps", "bound on fall/roll stages per grain (default 200)"},
      {"element.grains", "grains of an element test's box (default 3000)"},
      {"element.inertial_number",
       "cap on I = eps_dot d / sqrt(p / rho_s) while a sample is loaded (default 2e-4; quasi-static: < "
       "1e-3)"},
      {"element.prep_inertial_number",
       "the same for the isotropic compression that makes the sample (default 5e-3)"},
      {"element.prep_friction",
       "grain friction while the sample is compressed: lower gives a denser sample (default dem.friction; 0, "
       "dense, for the wave test)"},
      {"element.stresses",
       "oedometer: vertical stresses to load to, then unload through (Pa, default 1e4, 2e4, 4e4)"},
      {"element.confining", "triaxial: confining stresses, one sample each (Pa, default 1e4, 2e4)"},
      {"element.max_strain", "triaxial: axial strain to load to (default 0.2)"},
      {"element.wave_pressures", "wave: the confining stresses (Pa, default \"2.5e3, 1e4, 4e4\")"},
      {"element.wave_laws", "wave: the contact laws it runs (default \"hooke, hertz\")"},
      {"element.wave_speed", "wave: the piston's speed over sqrt(p / rho_s) (default 0.002)"},
      {"element.tolerance", "relative stress error of a servo at rest (default 0.01)"},
      {"element.max_time", "time limit of one stage of a test (s, default 10)"},
      {"output.vtk", "write VTK files (true|false, default false)"},
      {"output.plot",
       "write <command>_profile.png of p_h(z) by share/silo/plot_profile.py beside bin/ (or "
       "$SILO_PLOT_SCRIPT); "
       "true|false, default false"},
  };
#undef SILO_CENTRAL_POINT
  return keys;
}

std::vector<std::string> known_sections() {
  std::vector<std::string> out;
  for (const auto& k : known_keys()) {
    std::string key = k.key;
    std::string section = key.substr(0, key.find('.'));
    if (std::find(out.begin(), out.end(), section) == out.end()) out.push_back(section);
  }
  return out;
}

}  // namespace silo::io
