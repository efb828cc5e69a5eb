// silo export / import liggghts (issue 21): the deck's text for small
// configs, and the import of a dump that LIGGGHTS-PUBLIC 3.8 wrote from the
// exported deck of tests/peer/data/tiny.ini (the bed's balance, the split of
// a wall force over facets, the parser's refusals).

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../cli/run_silo.hpp"
#include "cli.hpp"
#include "silo/common/error.hpp"
#include "silo/geometry/surfaces.hpp"
#include "silo/io/dem_config.hpp"
#include "silo/io/output.hpp"
#include "silo/io/stl.hpp"
#include "silo/peer/liggghts.hpp"

using namespace silo;

namespace {

const std::filesystem::path kData = std::filesystem::path(SILO_SOURCE_DIR) / "tests/peer/data";

io::Config config_of(const std::map<std::string, std::string>& keys) {
  io::RawConfig raw;
  for (const auto& [k, v] : keys) raw.set(k, v);
  return io::build_config(raw);
}

std::map<std::string, std::string> square_keys(const std::string& insert) {
  return {{"silo.shape", "square"},
          {"silo.side", "0.036"},
          {"silo.height", "0.12"},
          {"material.grain_diameter", "0.006"},
          {"material.density", "1150"},
          {"material.friction_angle", "26.565"},
          {"material.wall_friction_angle", "20"},
          {"dem.grains", "30"},
          {"dem.insert", insert}};
}

struct Deck {
  io::Config c;
  dem::DemParams p;
  dem::SiloEngine built;
  std::map<std::string, std::string> files;
};

Deck deck_of(const std::map<std::string, std::string>& keys) {
  io::Config c = config_of(keys);
  dem::DemParams p = io::read_dem_params(c);
  dem::SiloEngine built =
      dem::make_silo_engine(c.silo, c.material.grain_diameter_m, c.material.density_kg_m3, p);
  Deck d{c, p, std::move(built), {}};
  for (auto& f : peer::liggghts_deck(d.c, d.p, d.built)) d.files[f.name] = f.text;
  return d;
}

std::string num(double v) { return io::format_double(v); }

bool has_line(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l == line) return true;
  return false;
}

void expect_same_mesh(const std::vector<geometry::Triangle>& a, const std::vector<geometry::Triangle>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].a, b[k].a);
    EXPECT_EQ(a[k].b, b[k].b);
    EXPECT_EQ(a[k].c, b[k].c);
  }
}

}  // namespace

TEST(LiggghtsDeck, LatticeDeckCarriesTheSiloTheLawAndTheGrains) {
  const Deck d = deck_of(square_keys("lattice"));
  for (const char* f : {"in.silo", "walls.stl", "floor.stl", "grains.data"})
    EXPECT_TRUE(d.files.count(f)) << f;
  EXPECT_FALSE(d.files.count("hopper.stl"));
  EXPECT_FALSE(d.files.count("outlet.stl"));  // no outlet: the floor is whole
  const std::string& in = d.files.at("in.silo");
  const dem::EngineSetup& s = d.built.engine.setup();
  EXPECT_TRUE(has_line(in, "timestep        " + num(s.dt_s))) << in;
  EXPECT_TRUE(has_line(in, "pair_style gran model hooke tangential history ktToKnUser on"));
  EXPECT_TRUE(
      has_line(in, "fix  coefficientFriction all property/global coefficientFriction peratomtypepair 2 " +
                       num(d.p.friction) + " " + num(d.p.wall_friction) + " " + num(d.p.wall_friction) + " " +
                       num(d.p.wall_friction)));
  EXPECT_TRUE(has_line(in, "fix  m1 all property/global youngsModulus peratomtype " +
                               num(d.p.law.youngs_modulus_Pa) + " " + num(d.p.law.youngs_modulus_Pa)));
  EXPECT_TRUE(has_line(in,
                       "fix  walls all wall/gran model hooke tangential history mesh n_meshes 2 meshes "
                       "mesh_walls mesh_floor store_force yes ktToKnUser on"));
  EXPECT_TRUE(has_line(in, "read_data       grains.data"));
  EXPECT_TRUE(has_line(in, "neighbor        " + num(s.skin_m) + " bin"));
  // The window of silo dem: average_time / dt steps, a dump every sample_every.
  EXPECT_TRUE(has_line(in, "run      " + std::to_string(std::llround(d.p.average_time_s / s.dt_s))));
  EXPECT_NE(in.find("dump     atoms all custom " + std::to_string(d.p.sample_every) + " dump.atoms.*"),
            std::string::npos);

  // The meshes are the section's surfaces, to the bit.
  const geometry::SiloSurfaces surf = geometry::silo_surfaces(d.c.silo);
  expect_same_mesh(io::read_stl(d.files.at("walls.stl"), "walls.stl"), surf.walls);
  expect_same_mesh(io::read_stl(d.files.at("floor.stl"), "floor.stl"), surf.floor);

  // grains.data holds silo dem's own lattice, to the bit.
  const dem::Particles& g = d.built.engine.grains();
  std::istringstream data(d.files.at("grains.data"));
  std::string line;
  while (std::getline(data, line) && line != "Atoms") {
  }
  std::getline(data, line);
  for (std::size_t i = 0; i < g.size(); ++i) {
    ASSERT_TRUE(std::getline(data, line));
    std::istringstream row(line);
    std::uint32_t id = 0, type = 0;
    std::string dia, rho, x, y, z;
    row >> id >> type >> dia >> rho >> x >> y >> z;
    EXPECT_EQ(id, g.id[i] + 1);
    EXPECT_EQ(type, 1u);
    EXPECT_EQ(std::strtod(dia.c_str(), nullptr), 2 * g.radius[i]);
    EXPECT_EQ(Vec3(std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                   std::strtod(z.c_str(), nullptr)),
              g.pos[i]);
  }
}

TEST(LiggghtsDeck, RainIsSilosBatchesIntoTheSectionLessARadius) {
  auto keys = square_keys("rain");
  keys["dem.rate"] = "1000";
  keys["dem.rolling_friction"] = "0.2";
  const Deck d = deck_of(keys);
  const std::string& in = d.files.at("in.silo");
  const dem::Inserter& ins = *d.built.inserter;
  EXPECT_NE(in.find("particlerate " + num(ins.rate_grains_s()) + " insert_every " +
                    std::to_string(ins.batch_steps())),
            std::string::npos);
  EXPECT_TRUE(
      has_line(in, "pair_style gran model hooke tangential history rolling_friction cdt ktToKnUser on"));
  // A convex section: its four edges' half-planes, each moved in by r = 3 mm.
  EXPECT_TRUE(has_line(in, "region   rain intersect 5 rain_box rain_e0 rain_e1 rain_e2 rain_e3 units box"));
  EXPECT_NE(in.find("region   rain_e0 plane " + num(-0.018) + " " + num(-0.018 + 0.003) + " 0 "),
            std::string::npos)
      << in;
  EXPECT_FALSE(d.files.count("grains.data"));

  // A non-convex section: the union of its triangles.
  auto l = keys;
  l.erase("silo.side");
  l["silo.shape"] = "polygon";
  l["silo.vertices"] = "0 0, 0.06 0, 0.06 0.03, 0.03 0.03, 0.03 0.06, 0 0.06";
  const Deck dl = deck_of(l);
  EXPECT_NE(
      dl.files.at("in.silo").find("region   rain_pieces union 4 rain_t0 rain_t1 rain_t2 rain_t3 units box"),
      std::string::npos)
      << dl.files.at("in.silo");
  // less the disc of radius r about its one reflex vertex, (0.03, 0.03)
  EXPECT_TRUE(has_line(dl.files.at("in.silo"), "region   rain intersect 2 rain_pieces rain_r0 units box"));
  EXPECT_NE(dl.files.at("in.silo").find("region   rain_r0 cylinder z 0.03 0.03 0.003 "), std::string::npos);
}

TEST(LiggghtsDeck, HopperOutletAndHertzGetTheirMeshesAndWords) {
  auto keys = square_keys("lattice");
  keys["silo.hopper_height"] = "0.02";
  keys["silo.hopper_outlet"] = "0.018";
  keys["silo.outlet_shape"] = "circle";
  keys["silo.outlet_size"] = "0.012";
  keys["dem.contact"] = "hertz";
  const Deck d = deck_of(keys);
  for (const char* f : {"walls.stl", "hopper.stl", "floor.stl", "outlet.stl"})
    EXPECT_TRUE(d.files.count(f)) << f;
  const geometry::SiloSurfaces surf = geometry::silo_surfaces(d.c.silo);
  expect_same_mesh(io::read_stl(d.files.at("hopper.stl"), "hopper.stl"), surf.hopper);
  expect_same_mesh(io::read_stl(d.files.at("outlet.stl"), "outlet.stl"), surf.outlet);
  const std::string& in = d.files.at("in.silo");
  EXPECT_TRUE(has_line(in, "pair_style gran model hertz tangential history"));
  EXPECT_TRUE(has_line(in,
                       "fix  walls all wall/gran model hertz tangential history mesh n_meshes 4 meshes "
                       "mesh_walls mesh_hopper mesh_floor mesh_outlet store_force yes"));
}

TEST(LiggghtsDeck, RefusesDampingThatLiggghtsCannotScaleByMass) {
  auto keys = square_keys("lattice");
  keys["dem.damping"] = "5";
  keys["dem.r_min"] = "0.002";
  keys["dem.r_max"] = "0.003";
  EXPECT_THROW(deck_of(keys), InputError);
  keys.erase("dem.r_min");
  keys.erase("dem.r_max");
  const Deck d = deck_of(keys);  // one size: F = -c m v is LIGGGHTS' fix viscous with gamma = c m
  const double m = 1150 * 4.0 / 3.0 * pi * 0.003 * 0.003 * 0.003;
  const std::string& in = d.files.at("in.silo");
  const auto at = in.find("fix  damp all viscous ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::strtod(in.c_str() + at + 22, nullptr), 5 * m, 1e-14 * 5 * m);
}

namespace {

std::vector<std::pair<std::string, std::string>> tiny_dumps() {
  std::vector<std::pair<std::string, std::string>> files;
  for (const char* f : {"dump.atoms.85500", "mesh_forces.txt", "dump.atoms.87400"})
    files.emplace_back(f, test::slurp_file(kData / f));
  return files;
}

io::Config tiny_config() {
  io::RawConfig raw;
  cli::merge_config_file(raw, kData / "tiny.ini");
  return io::build_config(raw);
}

}  // namespace

TEST(LiggghtsImport, TheDumpOfTheExportedDeckBalancesAndSplitsWallForcesExactly) {
  const io::Config c = tiny_config();
  const dem::DemParams p = io::read_dem_params(c);
  const dem::SiloEngine built =
      dem::make_silo_engine(c.silo, c.material.grain_diameter_m, c.material.density_kg_m3, p);
  const auto snaps = peer::read_dumps(tiny_dumps());
  ASSERT_EQ(snaps.size(), 2u);
  EXPECT_EQ(snaps[0].step, 85500u);
  EXPECT_EQ(snaps[1].step, 87400u);
  const dem::EngineSetup& setup = built.engine.setup();
  dem::BandSums sums;
  const dem::BandLayout layout =
      dem::make_bands(snaps[0].grains, dem::band_geometry(c.silo.section.area_m2(), setup.walls),
                      2 * c.material.grain_diameter_m);
  std::size_t split = 0;
  for (const peer::Snapshot& s : snaps) {
    ASSERT_EQ(s.grains.size(), 40u);
    // The meshes' forces (mesh/surface/stress, from the window's second
    // sample on) are the grains' wall forces with the sign turned, to their
    // 6 printed digits.
    ASSERT_EQ(s.mesh_force_N.has_value(), s.step == 87400u);
    Vec3 on_grains(0, 0, 0);
    for (const Vec3& f : s.wall_force) on_grains += f;
    if (s.mesh_force_N) {
      EXPECT_LT((on_grains + *s.mesh_force_N).norm(), 1e-5 * on_grains.norm());
    }
    const peer::ImportedBed bed = peer::import_bed(s, setup);
    EXPECT_EQ(bed.unplaced, 0u);
    split += bed.split_grains;
    // Per grain, the facets' shares sum to LIGGGHTS' wall force, to round-off.
    for (std::size_t i = 0; i < s.grains.size(); ++i) {
      Vec3 sum(0, 0, 0);
      for (std::uint32_t e = bed.wall_offset[i]; e < bed.wall_offset[i + 1]; ++e) {
        sum += bed.wall_force[e];
        // each share pushes the grain off its facet (no tension), along the facet's normal
        const Vec3 n = -setup.walls.outward_normal(bed.wall_facet[e]);
        EXPECT_GT(bed.wall_force[e].dot(n), 0.0);
      }
      EXPECT_LT((sum - s.wall_force[i]).norm(), 1e-12 * (1e-3 + s.wall_force[i].norm()));
    }
    dem::add_sample(sums, bed.view(s, setup.walls, setup.gravity.norm()), layout);
  }
  EXPECT_GT(split, 0u);  // the 4 d section's corners and floor edges
  // The weight is the dumped masses'; a settled bed's floor and walls carry
  // it. LIGGGHTS stopped on E_kin < 1e-5 N m g d only: the balance of its
  // last dumps is 1.3e-3 (silo dem's own stop test gets 5.5e-5).
  double w = 0.0;
  for (double m : snaps[1].grains.mass) w += m * setup.gravity.norm();
  EXPECT_NEAR(sums.weight_N, w, 1e-15 * w);
  EXPECT_NEAR((sums.floor_N + sums.wall_vertical_N_total) / sums.samples / sums.weight_N, 1.0, 0.005);
  const LayerProfile prof = dem::band_profile(sums, layout);
  for (const LayerRow& r : prof.rows) {
    EXPECT_GT(r.p_v_Pa, 0.0);
    EXPECT_GT(r.p_h_Pa, 0.0);
  }
}

TEST(LiggghtsImport, AGrainOnAWallAndTheFloorGetsEachFacetsShare) {
  // One grain in the corner of a 0.1 m square's x = 0 wall and the floor,
  // overlapping each by delta, pressed by a force with parts along all axes.
  const io::Config c = config_of({{"silo.shape", "square"},
                                  {"silo.side", "0.1"},
                                  {"silo.height", "0.2"},
                                  {"material.grain_diameter", "0.006"},
                                  {"material.density", "1150"},
                                  {"material.friction_angle", "30"},
                                  {"material.wall_friction_angle", "20"}});
  const dem::DemParams p = io::read_dem_params(c);
  const dem::SiloEngine built =
      dem::make_silo_engine(c.silo, c.material.grain_diameter_m, c.material.density_kg_m3, p);
  const dem::EngineSetup& setup = built.engine.setup();
  const double r = 0.003, delta = 2e-6, m = 1150 * 4.0 / 3.0 * pi * r * r * r;
  peer::Snapshot s;
  const Vec2 lo = c.silo.section.bbox_min(), hi = c.silo.section.bbox_max();
  s.grains.add(Vec3(lo.x() + r - delta, 0.5 * (lo.y() + hi.y()), r - delta), Vec3(0, 0, 0), r, 1150);
  s.pair_moment.push_back({0, 0, 0, 0, 0, 0});
  // Hooke by hand (shared/peers/liggghts/README.md): the grain-wall k_n.
  const double y = 5e7 / (2 * (1 - 0.3 * 0.3));
  const double k_n = 16.0 / 15.0 * std::sqrt(r) * y * std::pow(15 * m * 1.0 / (16 * std::sqrt(r) * y), 0.2);
  const double n_N = k_n * delta;
  const Vec3 t(1e-5, 2e-5, 3e-5);  // tangential parts: x on the floor, z on the wall, y shared
  s.wall_force.push_back(Vec3(n_N, 0, n_N) + t);
  const peer::ImportedBed bed = peer::import_bed(s, setup);
  EXPECT_EQ(bed.split_grains, 1u);
  ASSERT_EQ(bed.wall_offset[1], 2u);
  Vec3 wall(0, 0, 0), floor(0, 0, 0);
  for (std::uint32_t e = 0; e < 2; ++e)
    (setup.walls.is_floor(bed.wall_facet[e]) ? floor : wall) = bed.wall_force[e];
  const double tol = 1e-9 * n_N;
  EXPECT_NEAR(wall.x(), n_N, tol);
  EXPECT_NEAR(wall.y(), 1e-5, tol);  // half of the y part each
  EXPECT_NEAR(wall.z(), 3e-5, tol);
  EXPECT_NEAR(floor.x(), 1e-5, tol);
  EXPECT_NEAR(floor.y(), 1e-5, tol);
  EXPECT_NEAR(floor.z(), n_N, tol);
}

TEST(LiggghtsImport, BadDumpsAreRefusedWithTheFileAndLine) {
  const std::string good = test::slurp_file(kData / "dump.atoms.87400");
  auto refused = [](const std::string& text, const std::string& expect) {
    try {
      peer::read_dumps({{"bad.dump", text}});
      ADD_FAILURE() << "accepted: " << expect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  std::string no_col = good;
  no_col.replace(no_col.find(" c_sa[6]"), 8, " c_xx[6]");
  refused(no_col, "bad.dump:9: the dump has no column 'c_sa[6]'");
  std::string bad_num = good;
  bad_num.replace(bad_num.find("\n37 1 ") + 6, 1, "x");
  refused(bad_num, "bad.dump:10: not a finite number");
  refused(good.substr(0, good.size() / 2), "bad.dump:");
  refused(good + good, "step 87400 is given twice");
  refused(
      "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ENTRIES\n0\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: "
      "ENTRIES "
      "c_pl[1]\n",
      "a local dump");
  refused("hello\n", "bad.dump:1: expected 'ITEM: TIMESTEP'");
  refused("# Time-averaged data for fix meshf\n# TimeStep a b\n1 2 3\n", "bad.dump:2: 2 force columns");
  refused("# Time-averaged data for fix meshf\n# TimeStep a b c\n1 2 3\n",
          "bad.dump:3: 3 values where the header names 4");
}

TEST(LiggghtsCli, ExportThenImportOnTheCommittedDumps) {
  const auto out = test::scratch_dir("liggghts_cli");
  const std::string cfg = (kData / "tiny.ini").string();
  auto r =
      test::run_silo("export liggghts --quiet --config " + cfg + " --out " + (out / "deck").string(), "exp");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "deck" / "in.silo"));
  r = test::run_silo("import liggghts " + (kData / "dump.atoms.85500").string() + " " +
                         (kData / "dump.atoms.87400").string() + " --quiet --config " + cfg + " --out " +
                         (out / "imp").string(),
                     "imp");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(test::slurp_file(out / "imp" / "dem_summary.json"));
  EXPECT_EQ(s["command"], "import liggghts");
  EXPECT_EQ(s["import"]["files"], 2);
  EXPECT_EQ(s["counts"]["grains"], 40);
  EXPECT_TRUE(std::filesystem::exists(out / "imp" / "dem_layers.csv"));
  EXPECT_TRUE(s["import"]["mesh_force_mismatch"].is_null());  // not given

  // compare takes the imported run as its reference (compare.dem_run), and
  // refuses one of another silo.
  r = test::run_silo("compare --quiet --config " + cfg + " --set compare.dem_run=" + (out / "imp").string() +
                         " --set compare.deposit_grains=500 --set compare.ensemble_runs=4 --out " +
                         (out / "cmp").string(),
                     "cmp");
  // The 4 d silo's one band is too shallow to compare, and says so: the
  // reference came from the imported run.
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("dem: 1 depths below its surface"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "cmp" / "dem"));  // no DEM run now
  r = test::run_silo("compare --quiet --config " + cfg + " --set silo.side=0.03 --set compare.dem_run=" +
                         (out / "imp").string() + " --out " + (out / "cmp2").string(),
                     "cmp2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nor similar to it"), std::string::npos) << r.err;

  // mesh_forces.txt of another run: the walls' check fails, the result is not valid.
  std::string mesh = test::slurp_file(kData / "mesh_forces.txt");
  mesh.replace(mesh.find("-0.0512275"), 10, "-0.0612275");
  { std::ofstream(out / "mesh_forces.txt") << mesh; }
  r = test::run_silo("import liggghts " + (kData / "dump.atoms.85500").string() + " " +
                         (kData / "dump.atoms.87400").string() + " " + (out / "mesh_forces.txt").string() +
                         " --quiet --config " + cfg + " --out " + (out / "imp2").string(),
                     "imp2");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("differ by 0.196 of their total"), std::string::npos) << r.err;

  // Refusals: exit status 2 and a message that names what is wrong.
  r = test::run_silo("export lammps --config " + cfg + " --out " + (out / "x").string(), "bad_peer");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'liggghts' (got 'lammps')"), std::string::npos) << r.err;
  r = test::run_silo("import liggghts " + (out / "none.dump").string() + " --config " + cfg, "no_dump");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot open the dump"), std::string::npos) << r.err;
  r = test::run_silo("import liggghts --config " + cfg, "no_files");
  EXPECT_EQ(r.status, 2);
  r = test::run_silo("ca liggghts --config " + cfg, "stray_word");
  EXPECT_EQ(r.status, 2);
}
