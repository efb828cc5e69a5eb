#include "silo/dem/filling.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "silo/common/rng.hpp"

#include "silo/common/error.hpp"
#include "silo/common/text.hpp"

namespace silo::dem {
namespace {

// The deck's per-site pseudo-random velocity component (header comment).
double lattice_velocity(int i, int j, int k, int c, double v0) {
  const double h = std::sin(12.9898 * i + 78.233 * j + 37.719 * k + c) * 43758.5453;
  return v0 * (2.0 * (h - std::floor(h)) - 1.0);
}

Progress progress(const Engine& e, const char* phase, double d_m) {
  Progress pr;
  pr.phase = phase;
  pr.time_s = e.time_s();
  pr.step = e.steps();
  pr.energies = e.energies();
  pr.unbalanced = e.unbalanced_force_ratio();
  double mgd = 0.0;
  const auto& p = e.grains();
  for (std::size_t i = 0; i < p.size(); ++i) mgd += p.mass[i] * e.setup().gravity.norm() * d_m;
  pr.kinetic_ratio = mgd > 0 ? pr.energies.kinetic_J / mgd : 0.0;
  pr.grains = p.size();
  return pr;
}

}  // namespace

const char* to_string(StopReason r) { return r == StopReason::settled ? "settled" : "time_limit"; }

Particles lattice_grains(const geometry::SiloSection& section, double height_m, double d_m, double rho_kg_m3,
                         const DemParams& p) {
  const RadiusDistribution sizes = grain_sizes(p, d_m);
  // Spacing and wall clearance for the largest grain: 2 r_max is d for one size.
  const double d_site = 2.0 * sizes.max_radius_m();
  const double a = p.lattice_spacing_d * d_site;
  const double r = 0.5 * d_site;
  // A stream of its own for the sites' radii; a single size draws nothing.
  Rng radii(p.seed ^ 0x6c61747469636572ULL);  // "latticer"
  const Vec2 lo = section.bbox_min();
  const Vec2 hi = section.bbox_max();
  const int ni = static_cast<int>(std::floor((hi.x() - lo.x()) / a));
  const int nj = static_cast<int>(std::floor((hi.y() - lo.y()) / a));
  const int k_top = static_cast<int>(std::floor((height_m - r) / a - 0.5));
  Particles out;
  std::uint64_t capacity = 0;
  for (int k = k_top; k >= 0 && out.size() < p.grains; --k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const Vec2 xy(lo.x() + (i + 0.5) * a, lo.y() + (j + 0.5) * a);
        if (!section.contains(xy) || section.distance_to_wall_m(xy) < r) continue;
        ++capacity;
        if (out.size() >= p.grains) continue;
        const Vec3 v(lattice_velocity(i, j, k, 0, p.initial_speed_m_s),
                     lattice_velocity(i, j, k, 1, p.initial_speed_m_s),
                     lattice_velocity(i, j, k, 2, p.initial_speed_m_s));
        out.add(Vec3(xy.x(), xy.y(), (k + 0.5) * a), v, sizes.draw(radii), rho_kg_m3);
      }
  if (out.size() < p.grains)
    throw InputError("dem.grains = " + std::to_string(p.grains) + ": the lattice (spacing " +
                     number_text(p.lattice_spacing_d, 6) + " d) holds only " + std::to_string(capacity) +
                     " grains below silo.height");
  return out;
}

EngineSetup make_engine_setup(double d_m, double rho_kg_m3, const DemParams& p, double& t_contact_s) {
  validate(p);
  const RadiusDistribution sizes = grain_sizes(p, d_m);
  const double r = sizes.max_radius_m();
  // The law's two classes: the largest grains (all of them for one size).
  const double m = rho_kg_m3 * pi * (2 * r) * (2 * r) * (2 * r) / 6.0;
  PairConstants grain, wall;
  grain.r_eff_m = 0.5 * r;
  grain.m_eff_kg = 0.5 * m;
  grain.mu = p.friction;
  wall.r_eff_m = r;
  wall.m_eff_kg = m;
  wall.mu = p.wall_friction;
  grain.mu_roll = wall.mu_roll = p.rolling_friction;
  grain.roll_spring = wall.roll_spring =
      from_word(kRollingModels, p.rolling_model, "dem.rolling_model", "rolling model");
  grain.roll_damping = wall.roll_damping = p.rolling_damping;
  EngineSetup s;
  s.law = make_contact_law(p.contact, p.law, grain, wall);
  double t_c = contact_time_s(s.law, p.law);
  if (!sizes.one_size()) {
    // The shortest collision of any pair (per pair in the force stage): the
    // extremes of r* and m* lie at the smallest and largest radii.
    const double r_lo = sizes.min_radius_m();
    const auto mass = [&](double r_m) { return rho_kg_m3 * 4.0 / 3.0 * pi * r_m * r_m * r_m; };
    t_c = std::visit(
        [&](const auto& law) {
          using Law = std::decay_t<decltype(law)>;
          double t = t_c;
          for (double r_j : {r_lo, r})
            t = std::min(t,
                         Law::contact_time_s(pair_of_grains(law, r_lo, mass(r_lo), r_j, mass(r_j)), p.law));
          for (double r_i : {r_lo, r})
            t = std::min(t, Law::contact_time_s(pair_with_wall(law, r_i, mass(r_i)), p.law));
          return t;
        },
        s.law);
  }
  s.per_pair_constants = !sizes.one_size();
  s.dt_s = resolve_time_step(p, t_c);
  s.max_radius_m = r;
  s.grid_grains = p.grains;
  s.skin_m = p.skin_m.value_or(0.5 * d_m);
  s.damping_1_s = p.damping_1_s;
  t_contact_s = t_c;
  return s;
}

SiloEngine make_silo_engine(const geometry::SiloGeometry& silo, double d_m, double rho_kg_m3,
                            const DemParams& p) {
  if (p.discharge_at_s && silo.outlet.shape == geometry::OutletShape::none)
    throw InputError("dem.discharge_at = " + number_text(*p.discharge_at_s, 6) +
                     " s: the silo has no outlet to open (silo.outlet_shape = none)");
  double t_c = 0.0;
  EngineSetup s = make_engine_setup(d_m, rho_kg_m3, p, t_c);
  s.walls = make_walls(silo);
  s.walls.outlet = silo.outlet;
  const Vec2 lo = silo.section.bbox_min(), hi = silo.section.bbox_max();
  s.domain_min = Vec3(lo.x() - d_m, lo.y() - d_m, s.walls.floor_z_m - d_m);
  s.domain_max = Vec3(hi.x() + d_m, hi.y() + d_m, silo.height_m + 2 * d_m);
  const double dt = s.dt_s;
  if (p.insert == "lattice") {
    Particles grains = lattice_grains(silo.section, silo.height_m, d_m, rho_kg_m3, p);
    return SiloEngine{Engine(std::move(s), std::move(grains)), t_c, dt, std::nullopt};
  }
  Inserter ins(silo.section, silo.height_m, d_m, rho_kg_m3, dt, p);
  return SiloEngine{Engine(std::move(s), Particles{}), t_c, dt, std::move(ins)};
}

namespace {

// One settle step; on output steps the stop test; at the stop the band
// layout and the averaging window.
void settle_iteration(Engine& e, FillState& st, const DemParams& p, double d_m, double area_m2, bool record,
                      const FillHooks& h, const Inserter* ins) {
  const auto every = static_cast<std::uint64_t>(p.output_every);
  const double dt = e.setup().dt_s;
  const bool out = (e.steps() + 1) % every == 0;
  if (ins) ins->before_step(e, st.insert);
  e.step(out || record);
  bool stop = false;
  if (out) {
    st.at_stop = progress(e, "settle", d_m);
    if (h.output) h.output(st.at_stop);
    const bool all_in = !ins || ins->done(st.insert);
    if (all_in && e.time_s() >= p.settle_time_s && st.at_stop.unbalanced < p.settle_unbalanced &&
        st.at_stop.kinetic_ratio < p.settle_kinetic) {
      st.stop = StopReason::settled;
      stop = true;
    }
  }
  if (!stop && e.time_s() >= p.max_time_s - 0.5 * dt) {
    st.stop = StopReason::time_limit;
    stop = true;
    if (!out) {
      e.step(true);  // the stop state needs a recorded force stage
      st.at_stop = progress(e, "settle", d_m);
      if (h.output) h.output(st.at_stop);
    }
  }
  if (!stop) return;
  st.stop_time_s = e.time_s();
  st.layout = make_bands(e.grains(), band_geometry(area_m2, e.setup().walls), band_height_or_default(p, d_m));
  st.window_steps =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(p.average_time_s / dt)));
  st.phase = FillPhase::average;
}

// One step of the averaging window, sampled every sample_every steps and at its end.
void average_iteration(Engine& e, FillState& st, const DemParams& p, double d_m, bool record,
                       const FillHooks& h) {
  const std::uint64_t s = ++st.window_done;
  const bool sample = s % static_cast<std::uint64_t>(p.sample_every) == 0 || s == st.window_steps;
  const bool out = (e.steps() + 1) % static_cast<std::uint64_t>(p.output_every) == 0;
  e.step(sample || out || record);
  if (sample) add_sample(st.sums, e, st.layout);
  if (out && h.output) h.output(progress(e, "average", d_m));
  if (s == st.window_steps) st.phase = p.discharge_at_s ? FillPhase::discharge : FillPhase::done;
}

// One step of the discharge: the outlet opens at discharge_at (at once if
// the fill ended later); grains 2 d below the floor leave before each step;
// the discharged mass is logged at the opening and every output step, the
// wall loads per window (discharge_loads.hpp).
void discharge_iteration(Engine& e, FillState& st, const DemParams& p, double d_m, double area_m2,
                         bool record, const FillHooks& h) {
  const double dt = e.setup().dt_s;
  bool open = e.setup().walls.outlet_open;
  if (!open && e.time_s() >= *p.discharge_at_s - 0.5 * dt) {
    e.open_outlet();
    open = true;
    st.discharge_open_s = e.time_s();
    st.discharge_t_s.push_back(e.time_s());
    st.discharge_kg.push_back(e.removed_kg());
  }
  if (open) e.remove_below(e.setup().walls.floor_z_m - std::max(2.0 * d_m, 2.0 * e.setup().max_radius_m));
  DischargeLoads& w = st.loads;
  if (w.window_done == 0) {
    w.window_from_s = e.time_s();
    w.window_open = open;
  }
  const auto window_steps = std::max<std::uint64_t>(1, std::llround(p.window_time_s / dt));
  const bool close = ++w.window_done == window_steps;
  const bool sample = close || w.window_done % static_cast<std::uint64_t>(p.sample_every) == 0;
  const double end_s = st.discharge_open_s + p.discharge_time_s - 0.5 * dt;
  const bool out = (e.steps() + 1) % static_cast<std::uint64_t>(p.output_every) == 0;
  const bool last = open && e.time_s() + dt >= end_s;  // the final state is a recorded one (frames)
  e.step(out || record || last || sample);
  const BandGeometry geometry = sample ? band_geometry(area_m2, e.setup().walls) : BandGeometry{};
  if (sample && e.grains().size()) {
    add_sample(w.window, e, st.layout);
    if (w.window_open) add_flow_sample(w.flow, e.grains(), e.setup().walls, geometry, st.layout);
  }
  if (close) {
    if (w.window.samples > 0)
      w.windows.push_back(close_window(w.window, st.layout, geometry, e.grains(), w.window_from_s, e.time_s(),
                                       w.window_open));
    w.window = BandSums{};
    w.window_done = 0;
  }
  if (out) {
    if (h.output) h.output(progress(e, "discharge", d_m));
    if (open) {
      st.discharge_t_s.push_back(e.time_s());
      st.discharge_kg.push_back(e.removed_kg());
    }
  }
  if (open && (e.time_s() >= end_s || e.grains().size() == 0)) st.phase = FillPhase::done;
}

}  // namespace

void run_filling(Engine& e, FillState& st, const DemParams& p, double d_m, double area_m2, const FillHooks& h,
                 const Inserter* ins) {
  const std::uint64_t frame_every = h.frame ? h.frame_every : 0;
  const std::uint64_t ck_every = h.checkpoint ? h.checkpoint_every : 0;
  while (st.phase != FillPhase::done) {
    const std::uint64_t before = e.steps();
    const bool frame = frame_every != 0 && (before + 1) % frame_every == 0;
    if (st.phase == FillPhase::settle)
      settle_iteration(e, st, p, d_m, area_m2, frame, h, ins);
    else if (st.phase == FillPhase::average)
      average_iteration(e, st, p, d_m, frame, h);
    else
      discharge_iteration(e, st, p, d_m, area_m2, frame, h);
    if (frame) h.frame(e);
    // The time-limit stop may take two steps: a multiple can be passed, not hit.
    if (ck_every != 0 && st.phase != FillPhase::done && e.steps() / ck_every != before / ck_every)
      h.checkpoint(e, st);
  }
}

FillResult run_filling(Engine& e, const DemParams& p, double d_m, double area_m2,
                       const std::function<void(const Progress&)>& observe) {
  FillState st;
  FillHooks h;
  h.output = observe;
  run_filling(e, st, p, d_m, area_m2, h);
  return st;
}

}  // namespace silo::dem
