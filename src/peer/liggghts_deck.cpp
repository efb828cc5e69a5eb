// `silo export liggghts`: the deck (liggghts.hpp). Every number is written
// as the shortest text that reads back as the same double, so the deck holds
// silo's values to the bit;
// LIGGGHTS derives the pair constants from E, nu, e and v_c itself, by the
// formulas silo's laws copy (shared/peers/liggghts/README.md).

#include <cmath>
#include <cstdio>
#include <sstream>

#include "silo/common/error.hpp"
#include "silo/geometry/surfaces.hpp"
#include "silo/io/output.hpp"
#include "silo/io/stl.hpp"
#include "silo/peer/liggghts.hpp"

namespace silo::peer {
namespace {

// Shortest text that reads back as the same double.
std::string num(double v) { return io::format_double(v); }

std::string mesh_text(const std::string& name, const std::vector<geometry::Triangle>& t) {
  std::ostringstream out;
  io::write_stl(out, name, t);
  return out.str();
}

// The pair style's words beyond the normal model: LIGGGHTS' names for silo's
// slots (dem/contact_law.hpp).
std::string model_words(const dem::DemParams& p) {
  std::string w = "model " + p.contact + " tangential history";
  if (p.law.cohesion_Pa > 0) w += " cohesion sjkr";
  if (p.rolling_friction > 0) w += " rolling_friction cdt";
  return w;
}
std::string model_tail(const dem::DemParams& p) { return p.contact == "hooke" ? " ktToKnUser on" : ""; }

// Two atom types, 1 grains and 2 walls: a per-type-pair property.
std::string pair_property(const char* name, double grain, double wall) {
  return "fix  " + std::string(name) + " all property/global " + name + " peratomtypepair 2 " + num(grain) +
         " " + num(wall) + " " + num(wall) + " " + num(wall) + "\n";
}

// The centres' region of rain insertion in plan: the section less a band of
// one radius along the walls, between z_lo and z_hi. A convex section is the
// intersection of its edges' half-planes moved in by r, exactly. A
// non-convex one is the union of its triangles, each moved in by r along the
// section's own edges, less a disc of radius r about each reflex vertex
// (docs/liggghts.md).
std::string rain_region(std::ostringstream& deck, const geometry::SiloSection& s, double r, double z_lo,
                        double z_hi) {
  auto block = [&](const std::string& id, Vec2 lo, Vec2 hi) {
    deck << "region   " << id << " block " << num(lo.x()) << " " << num(hi.x()) << " " << num(lo.y()) << " "
         << num(hi.y()) << " " << num(z_lo) << " " << num(z_hi) << " units box\n";
  };
  // The half-plane left of a -> b (inside a counter-clockwise outline), moved in by `in`.
  auto plane = [&](const std::string& id, Vec2 a, Vec2 b, double in) {
    const Vec2 t = (b - a).normalized();
    const Vec2 n(-t.y(), t.x());
    const Vec2 p = a + in * n;
    deck << "region   " << id << " plane " << num(p.x()) << " " << num(p.y()) << " 0 " << num(n.x()) << " "
         << num(n.y()) << " 0 side in units box\n";
  };
  const auto& v = s.vertices();
  if (s.is_convex()) {
    std::string parts;
    block("rain_box", s.bbox_min(), s.bbox_max());
    for (std::size_t k = 0; k < v.size(); ++k) {
      plane("rain_e" + std::to_string(k), v[k], v[(k + 1) % v.size()], r);
      parts += " rain_e" + std::to_string(k);
    }
    deck << "region   rain intersect " << v.size() + 1 << " rain_box" << parts << " units box\n";
    return "rain";
  }
  const auto tris = geometry::plane_polygon(v, {}, 0.0);
  auto on_outline = [&](Vec2 a, Vec2 b) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 &p = v[k], &q = v[(k + 1) % v.size()];
      if (((p - a).norm() < 1e-12 && (q - b).norm() < 1e-12) ||
          ((p - b).norm() < 1e-12 && (q - a).norm() < 1e-12))
        return true;
    }
    return false;
  };
  std::string pieces;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Vec2 c[3] = {
        {tris[t].a.x(), tris[t].a.y()}, {tris[t].b.x(), tris[t].b.y()}, {tris[t].c.x(), tris[t].c.y()}};
    const std::string id = "rain_t" + std::to_string(t);
    Vec2 lo = c[0].cwiseMin(c[1]).cwiseMin(c[2]), hi = c[0].cwiseMax(c[1]).cwiseMax(c[2]);
    block(id + "_box", lo, hi);
    std::string parts = " " + id + "_box";
    for (int e = 0; e < 3; ++e) {
      const std::string pid = id + "_e" + std::to_string(e);
      plane(pid, c[e], c[(e + 1) % 3], on_outline(c[e], c[(e + 1) % 3]) ? r : 0.0);
      parts += " " + pid;
    }
    deck << "region   " << id << " intersect 4" << parts << " units box\n";
    pieces += " " + id;
  }
  deck << "region   rain_pieces union " << tris.size() << pieces << " units box\n";
  // Less a disc of radius r about each reflex vertex: a triangle that meets
  // one only by its inner edges would otherwise let a centre come within r of it.
  std::string holes;
  int reflex = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 a = v[(k + v.size() - 1) % v.size()], b = v[k], c = v[(k + 1) % v.size()];
    const Vec2 u = b - a, w = c - b;
    if (u.x() * w.y() - u.y() * w.x() >= 0) continue;  // a convex turn of the counter-clockwise outline
    const std::string id = "rain_r" + std::to_string(reflex++);
    deck << "region   " << id << " cylinder z " << num(b.x()) << " " << num(b.y()) << " " << num(r) << " "
         << num(z_lo) << " " << num(z_hi) << " side out units box\n";
    holes += " " + id;
  }
  deck << "region   rain intersect " << reflex + 1 << " rain_pieces" << holes << " units box\n";
  return "rain";
}

// The particle templates of the size distribution: one size, the listed
// classes (number weights, as silo draws them), or r_min .. r_max uniform in
// ten classes of equal width at their midpoints (LIGGGHTS 3.8 has no uniform
// radius: the deck says so).
void templates(std::ostringstream& deck, const RadiusDistribution& d, double rho) {
  std::vector<RadiusClass> classes = d.radii;
  if (classes.empty()) {
    if (d.one_size())
      classes.push_back({d.r_min_m, 1.0});
    else
      for (int k = 0; k < 10; ++k)
        classes.push_back({d.r_min_m + (k + 0.5) * (d.r_max_m - d.r_min_m) / 10, 1.0});
    if (!d.one_size())
      deck << "# dem.r_min .. dem.r_max uniform, as ten classes of equal width at their midpoints\n";
  }
  double total = 0.0;
  for (const RadiusClass& c : classes) total += c.weight;
  std::string list;
  // LIGGGHTS wants prime seeds above 10000: the k-th template takes the k-th prime from 15485863.
  static const long primes[] = {15485867, 15485917, 15485927, 15485933, 15485941, 15485959,
                                15485989, 15485993, 15486013, 15486041, 15486047, 15486059};
  if (classes.size() > sizeof primes / sizeof primes[0])
    throw InputError("dem.radii: " + std::to_string(classes.size()) +
                     " classes; silo export liggghts writes at most 12 particle templates");
  for (std::size_t k = 0; k < classes.size(); ++k) {
    deck << "fix  pts" << k << " all particletemplate/sphere " << primes[k]
         << " atom_type 1 density constant " << num(rho) << " radius constant " << num(classes[k].radius_m)
         << "\n";
    list += " pts" + std::to_string(k) + " " + num(classes[k].weight / total);
  }
  deck << "fix  pdd all particledistribution/discrete/numberbased 32452843 " << classes.size() << list
       << "\n";
}

// LIGGGHTS takes prime seeds above 10000: the first prime from 10007 + 7919 seed.
long prime_seed(std::uint64_t seed) {
  auto prime = [](long n) {
    for (long k = 2; k * k <= n; ++k)
      if (n % k == 0) return false;
    return true;
  };
  long n = 10007 + 7919 * static_cast<long>(seed % 100000);
  while (!prime(n)) ++n;
  return n;
}

std::string grains_data(const dem::Particles& g, Vec3 lo, Vec3 hi, double rho) {
  std::ostringstream out;
  out << "LIGGGHTS data file: silo export liggghts, the lattice of silo dem\n\n"
      << g.size() << " atoms\n2 atom types\n\n"
      << num(lo.x()) << " " << num(hi.x()) << " xlo xhi\n"
      << num(lo.y()) << " " << num(hi.y()) << " ylo yhi\n"
      << num(lo.z()) << " " << num(hi.z()) << " zlo zhi\n\nAtoms\n\n";
  // atom-ID atom-type diameter density x y z
  for (std::size_t i = 0; i < g.size(); ++i)
    out << g.id[i] + 1 << " 1 " << num(2 * g.radius[i]) << " " << num(rho) << " " << num(g.pos[i].x()) << " "
        << num(g.pos[i].y()) << " " << num(g.pos[i].z()) << "\n";
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < g.size(); ++i)
    out << g.id[i] + 1 << " " << num(g.vel[i].x()) << " " << num(g.vel[i].y()) << " " << num(g.vel[i].z())
        << " " << num(g.omega[i].x()) << " " << num(g.omega[i].y()) << " " << num(g.omega[i].z()) << "\n";
  return out.str();
}

}  // namespace

std::vector<DeckFile> liggghts_deck(const io::Config& c, const dem::DemParams& p,
                                    const dem::SiloEngine& built) {
  const geometry::SiloGeometry& silo = c.silo;
  const double d = c.material.grain_diameter_m, rho = c.material.density_kg_m3;
  const dem::EngineSetup& setup = built.engine.setup();
  const RadiusDistribution sizes = dem::grain_sizes(p, d);
  if (p.damping_1_s > 0 && !sizes.one_size())
    throw InputError(
        "dem.damping = " + num(p.damping_1_s) +
        " 1/s with a size distribution: LIGGGHTS' fix viscous damps every grain by one coefficient "
        "(N s/m), not in proportion to its mass; export one size, or dem.damping = 0");
  const double floor_z = silo.has_hopper() ? -silo.hopper_height_m : 0.0;
  const double margin = 2 * sizes.max_radius_m() + d;
  const Vec3 lo(silo.section.bbox_min().x() - margin, silo.section.bbox_min().y() - margin, floor_z - margin);
  const Vec3 hi(silo.section.bbox_max().x() + margin, silo.section.bbox_max().y() + margin,
                silo.height_m + margin);
  const geometry::SiloSurfaces surf = geometry::silo_surfaces(silo);

  std::vector<DeckFile> files;
  std::vector<std::string> meshes;
  auto mesh = [&](const std::string& id, const std::vector<geometry::Triangle>& t) {
    if (t.empty()) return;
    files.push_back({id + ".stl", mesh_text(id, t)});
    meshes.push_back(id);
  };
  mesh("walls", surf.walls);
  mesh("hopper", surf.hopper);
  mesh("floor", surf.floor);
  mesh("outlet", surf.outlet);

  const std::uint64_t avg_steps = std::max<std::uint64_t>(1, std::llround(p.average_time_s / setup.dt_s));
  const double g = setup.gravity.norm();
  std::ostringstream deck;
  deck << "# LIGGGHTS-PUBLIC 3.8 deck of " << c.raw.file << ", written by silo export liggghts.\n"
       << "# The silo, material, contact law, insertion, time step and measurement window of\n"
       << "# `silo dem` on the same config (docs/liggghts.md). Run it in this directory:\n"
       << "#   liggghts -in in.silo          or   mpirun -np P liggghts -in in.silo\n"
       << "# then measure its dumps with silo dem's own band code:\n"
       << "#   silo import liggghts dump.atoms.* --config <the same config> --out DIR\n\n"
       << "atom_style      granular\natom_modify     map array\n"
       << "boundary        f f m\n"  // z shrink-wraps: a grain bouncing over the rim is not lost
       << "newton          off\ncommunicate     single vel yes\nunits           si\n"
       << "processors      * * 1\n\n";
  if (p.insert == "lattice") {
    files.push_back({"grains.data", grains_data(built.engine.grains(), lo, hi, rho)});
    deck << "read_data       grains.data\n";
  } else {
    deck << "region          box block " << num(lo.x()) << " " << num(hi.x()) << " " << num(lo.y()) << " "
         << num(hi.y()) << " " << num(lo.z()) << " " << num(hi.z()) << " units box\n"
         << "create_box      2 box\n";
  }
  deck << "neighbor        " << num(setup.skin_m) << " bin\nneigh_modify    delay 0\n\n"
       << "# contact law: type 1 grains, type 2 walls of the same elastic material\n"
       << "fix  m1 all property/global youngsModulus peratomtype " << num(p.law.youngs_modulus_Pa) << " "
       << num(p.law.youngs_modulus_Pa) << "\n"
       << "fix  m2 all property/global poissonsRatio peratomtype " << num(p.law.poisson_ratio) << " "
       << num(p.law.poisson_ratio) << "\n"
       << pair_property("coefficientRestitution", p.law.restitution, p.law.restitution)
       << pair_property("coefficientFriction", p.friction, p.wall_friction)
       << "fix  m5 all property/global characteristicVelocity scalar "
       << num(p.law.characteristic_velocity_m_s) << "\n";
  if (p.rolling_friction > 0)
    deck << pair_property("coefficientRollingFriction", p.rolling_friction, p.rolling_friction);
  if (p.law.cohesion_Pa > 0)
    deck << pair_property("cohesionEnergyDensity", p.law.cohesion_Pa, p.law.cohesion_Pa);
  deck << "pair_style gran " << model_words(p) << model_tail(p) << "\npair_coeff * *\n"
       << "timestep        " << num(setup.dt_s)
       << "\n\n# walls: one mesh per part, one wall fix for them all\n";
  std::string list;
  for (const std::string& m : meshes) {
    deck << "fix  mesh_" << m << " all mesh/surface/stress file " << m << ".stl type 2\n";
    list += " mesh_" + m;
  }
  deck << "fix  walls all wall/gran " << model_words(p) << " mesh n_meshes " << meshes.size() << " meshes"
       << list << " store_force yes" << model_tail(p) << "\n\n"
       << "fix  gravi all gravity " << num(g) << " vector 0.0 0.0 -1.0\nfix  integr all nve/sphere\n";
  if (p.damping_1_s > 0)
    deck << "fix  damp all viscous " << num(p.damping_1_s * rho * sizes.mean_volume_m3())
         << "   # dem.damping x the grain's mass\n";

  std::string mesh_columns;
  for (const std::string& m : meshes)
    for (int k = 1; k <= 3; ++k) mesh_columns += " f_mesh_" + m + "[" + std::to_string(k) + "]";
  std::uint64_t total = p.grains;
  if (p.insert != "lattice") {
    const dem::Inserter& in = *built.inserter;
    const double r = sizes.max_radius_m();
    const double z_top = p.insert_height_m.value_or(silo.height_m - 0.5 * d);
    deck << "\n# " << p.insert << " insertion: batches every " << in.batch_steps()
         << " steps into the slab of " << num(in.slab_m()) << " m under " << num(z_top)
         << " m (silo's own inserter's figures)\n";
    templates(deck, sizes, rho);
    const double z_lo = z_top - in.slab_m();
    std::string region = rain_region(deck, silo.section, r, z_lo, z_top);
    if (p.insert == "point") {
      const Vec2 o = in.centre();
      const double inlet_r = 0.5 * p.inlet_diameter_m.value_or(6 * d);
      deck << "region   inlet cylinder z " << num(o.x()) << " " << num(o.y()) << " " << num(inlet_r) << " "
           << num(z_lo) << " " << num(z_top) << " units box\n"
           << "region   fill intersect 2 inlet rain units box\n";
      region = "fill";
    }
    deck << "fix  ins all insert/rate/region seed " << prime_seed(p.seed)
         << " distributiontemplate pdd nparticles " << total << " particlerate " << num(in.rate_grains_s())
         << " insert_every " << in.batch_steps()
         << " overlapcheck yes all_in no maxattempt 200 vel constant 0.0 0.0 " << num(-p.insert_speed_m_s)
         << " region " << region << "\n";
  }

  // stress/atom (pair part only: the import adds the walls' own) is
  // evaluated only on the steps a dump asks for it.
  deck << "\ncompute  rke all erotate/sphere\ncompute  tke all ke\ncompute  sa all stress/atom pair\n"
       << "thermo_style custom step atoms c_tke c_rke cpu\nthermo_modify lost error norm no flush yes\n"
       << "thermo       " << p.output_every << "\n\n"
       << "# settle as silo dem does: from dem.settle_time, all grains in, E_kin below dem.settle_kinetic\n"
       << "# N m g d (silo also asks for an unbalanced-force ratio below dem.settle_unbalanced; the\n"
       << "# import measures the dumps' balance instead), or stop at dem.max_time\n"
       << "variable tnow  equal step*dt\nvariable ekin  equal c_tke+c_rke\n"
       << "variable kestop equal " << num(p.settle_kinetic * g * d)
       << "*mass(all)\n"
       // all in: the inserter's own count (a grain lost through a wall must not keep the run going)
       << "variable rest  equal (v_tnow>=" << num(p.settle_time_s) << ")*("
       << (p.insert == "lattice" ? std::string("atoms") : std::string("f_ins[1]")) << ">=" << total
       << ")*(v_ekin<v_kestop)\n"
       << "variable limit equal v_tnow>=" << num(p.max_time_s - 0.5 * setup.dt_s) << "\n"
       << "label    settle\nrun      " << p.output_every << "\n"
       << "if \"${rest} > 0\" then \"print 'SILO settled at t = ${tnow} s'\" \"jump SELF measure\"\n"
       << "if \"${limit} > 0\" then \"print 'SILO time_limit at t = ${tnow} s'\" \"jump SELF measure\"\n"
       << "jump     SELF settle\n\n"
       << "# the averaging window, dem.average_time: a dump every dem.sample_every steps\n"
       << "label    measure\n"
       << "# each mesh's force (mesh/surface/stress), for the import's check against the grains' wall\n"
       << "# forces (from the window's second sample: see docs/liggghts.md)\n"
       << "fix      meshf all ave/time " << p.sample_every << " 1 " << p.sample_every << mesh_columns
       << " file mesh_forces.txt\n"
       << "dump     atoms all custom " << p.sample_every
       << " dump.atoms.* id type x y z vx vy vz omegax omegay omegaz fx fy fz radius mass f_force_walls[1] "
          "f_force_walls[2] f_force_walls[3] c_sa[1] c_sa[2] c_sa[3] c_sa[4] c_sa[5] c_sa[6]\n";
  // 17 digits: the import recomputes the walls' overlaps and moments from these numbers
  auto digits = [](int n) {
    std::string f;
    for (int k = 0; k < n; ++k) f += (f.empty() ? "" : " ") + std::string("%.17g");
    return f;
  };
  deck << "dump_modify atoms format \"%d %d " << digits(23) << "\"\n"
       << "run      " << avg_steps << "\nprint    \"SILO done at t = ${tnow} s\"\n";
  if (p.discharge_at_s)
    deck << "# dem.discharge_at is not exported: the deck fills, settles and measures (outlet.stl stays "
            "shut)\n";
  files.insert(files.begin(), {"in.silo", deck.str()});
  return files;
}

}  // namespace silo::peer
