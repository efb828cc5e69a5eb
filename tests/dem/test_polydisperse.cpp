// Mixed grain sizes (issue 18): every pair's constants from its own r* and
// m*, written out here by hand from LIGGGHTS' formulas; the force stage uses
// them; the insertion draws the distribution; a bidisperse bed at rest
// carries its weight, and its run is the same bits on any thread count.

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <set>

#include "dem_fixtures.hpp"
#include "silo/dem/filling.hpp"
#include "silo/geometry/shapes.hpp"

namespace silo::dem {
namespace {

using test::kDensity;

constexpr double kSmall = 0.001, kLarge = 0.003;  // m: a size ratio of 3

double mass_of(double r) { return kDensity * 4.0 / 3.0 * pi * r * r * r; }

LawInputs inputs() {
  LawInputs in;  // E = 5e7 Pa, nu = 0.3, e = 0.5, v_c = 1 m/s
  in.cohesion_Pa = 100.0;
  return in;
}

// The law's classes are those of the large grains (they set the test's dt).
ContactLaw make(const std::string& word) {
  PairConstants g, w;
  g.r_eff_m = kLarge / 2, g.m_eff_kg = mass_of(kLarge) / 2;
  w.r_eff_m = kLarge / 4, w.m_eff_kg = mass_of(kLarge) / 4;  // a short contact time: a safe dt for the small
  g.mu = w.mu = 0.4;
  g.mu_roll = w.mu_roll = 0.1;
  return make_contact_law(word, inputs(), g, w);
}

// The formulas of contact_law.hpp, evaluated independently.
struct ByHand {
  double k_n, gamma_n, k_t, gamma_t, k_coh;
};
ByHand hooke_by_hand(double rs, double ms) {
  const LawInputs in = inputs();
  const double ys = in.youngs_modulus_Pa / (2 * (1 - in.poisson_ratio * in.poisson_ratio));
  const double kn =
      16.0 / 15.0 * std::sqrt(rs) * ys * std::pow(15 * ms * 1.0 / (16 * std::sqrt(rs) * ys), 1.0 / 5.0);
  const double lne = std::log(in.restitution);
  const double gn = std::sqrt(4 * ms * kn / (1 + pi * pi / (lne * lne)));
  return {kn, gn, 2.0 / 7.0 * kn, gn, 2 * pi * rs * in.cohesion_Pa};
}
ByHand hertz_by_hand(double rs, double ms) {
  const LawInputs in = inputs();
  const double nu = in.poisson_ratio, E = in.youngs_modulus_Pa;
  const double ys = E / (2 * (1 - nu * nu)), gs = E / (4 * (2 - nu) * (1 + nu));
  const double lne = std::log(in.restitution);
  const double beta = lne / std::sqrt(lne * lne + pi * pi);
  const double sn = 2 * ys * std::sqrt(rs), st = 8 * gs * std::sqrt(rs);  // per sqrt(delta)
  return {4.0 / 3.0 * ys * std::sqrt(rs), -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * ms), st,
          -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(st * ms), 2 * pi * rs * in.cohesion_Pa};
}

void expect_constants(const PairConstants& c, const ByHand& h, double rs, double ms) {
  // 1e-13: the same formulas in another operation order (a few ulps).
  EXPECT_NEAR(c.r_eff_m / rs, 1.0, 1e-14);
  EXPECT_NEAR(c.m_eff_kg / ms, 1.0, 1e-14);
  EXPECT_NEAR(c.k_n / h.k_n, 1.0, 1e-13);
  EXPECT_NEAR(c.gamma_n / h.gamma_n, 1.0, 1e-13);
  EXPECT_NEAR(c.k_t / h.k_t, 1.0, 1e-13);
  EXPECT_NEAR(c.gamma_t / h.gamma_t, 1.0, 1e-13);
  EXPECT_NEAR(c.k_cohesion / h.k_coh, 1.0, 1e-13);
  EXPECT_EQ(c.mu, 0.4);
  EXPECT_EQ(c.mu_roll, 0.1);
}

TEST(Polydisperse, PairConstantsFollowTheFormulasByHand) {
  const double m1 = mass_of(kSmall), m2 = mass_of(kLarge);
  const double rs = kSmall * kLarge / (kSmall + kLarge), ms = m1 * m2 / (m1 + m2);
  const ContactLaw hooke = make("hooke"), hertz = make("hertz");
  const auto& h = std::get<HookeLaw>(hooke);
  const auto& z = std::get<HertzLaw>(hertz);
  expect_constants(pair_of_grains(h, kSmall, m1, kLarge, m2), hooke_by_hand(rs, ms), rs, ms);
  expect_constants(pair_of_grains(z, kSmall, m1, kLarge, m2), hertz_by_hand(rs, ms), rs, ms);
  // A wall: r* = r, m* = m of the grain.
  expect_constants(pair_with_wall(h, kSmall, m1), hooke_by_hand(kSmall, m1), kSmall, m1);
  expect_constants(pair_with_wall(z, kLarge, m2), hertz_by_hand(kLarge, m2), kLarge, m2);
  // The pair's constants do not depend on its order, bit for bit (F_ij = -F_ji).
  const PairConstants a = pair_of_grains(h, kSmall, m1, kLarge, m2),
                      b = pair_of_grains(h, kLarge, m2, kSmall, m1);
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
}

// Two grains of radii 1 and 3 mm overlapping by delta at rest, and the small
// one on the floor with the same overlap: with no velocity the force stage
// gives exactly the elastic force of each pair's own k_n.
TEST(Polydisperse, TheForceStageUsesEachPairsOwnConstants) {
  for (const char* word : {"hooke", "hertz"}) {
    const ContactLaw law = make(word);
    EngineSetup s = test::free_space(law, inputs().restitution, 50);
    s.per_pair_constants = true;
    s.walls.floor = true;
    s.law = std::visit(
        [](auto l) {  // no cohesion or friction: the force is the elastic one alone
          l.grain.k_cohesion = l.wall.k_cohesion = 0;
          l.factors.cohesion_Pa = 0;
          return ContactLaw{l};
        },
        law);
    const double delta = 1e-5;
    Particles p;
    p.add(Vec3(0, 0, kSmall - delta), Vec3::Zero(), kSmall, kDensity);
    p.add(Vec3(0, 0, 2 * kSmall - delta + kLarge - delta), Vec3::Zero(), kLarge, kDensity);
    const Engine e(s, std::move(p));  // its force stage at the positions given
    const double m1 = mass_of(kSmall), m2 = mass_of(kLarge);
    const double rs = kSmall * kLarge / (kSmall + kLarge), ms = m1 * m2 / (m1 + m2);
    const bool hertz = std::string(word) == "hertz";
    const auto f_el = [&](double r, double m) {
      const ByHand b = hertz ? hertz_by_hand(r, m) : hooke_by_hand(r, m);
      return hertz ? b.k_n * std::sqrt(delta) * delta : b.k_n * delta;
    };
    const Particles& g = e.grains();
    const std::size_t big = g.radius[0] == kLarge ? 0 : 1, small = 1 - big;
    // The large grain feels only the pair; the small one the floor less the pair.
    EXPECT_NEAR(g.force[big].z() / f_el(rs, ms), 1.0, 1e-9) << word;
    EXPECT_NEAR((g.force[small].z() + g.force[big].z()) / f_el(kSmall, m1), 1.0, 1e-9) << word;
  }
}

// E = 5 MPa, softer than the default: a dt 2.5 times longer, a faster test.
DemParams bidisperse(const std::string& insert, std::uint64_t grains) {
  return {.law = {.youngs_modulus_Pa = 5e6},
          .damping_1_s = 20.0,
          .grains = grains,
          .sizes = {.radii = {{kSmall, 3.0}, {kLarge, 1.0}}},
          .insert = insert,
          .insert_height_m = 0.04,
          .settle_time_s = 0.1,
          .max_time_s = 0.4,
          .average_time_s = 0.002,
          .sample_every = 50,
          .output_every = 200};
}

TEST(Polydisperse, EveryInsertionDrawsTheDistributionWithoutOverlaps) {
  const geometry::SiloGeometry box{geometry::make_square(0.03), 0.08};
  // The uniform form on the lattice: every radius inside [r_min, r_max],
  // spread over it, and no two grains touching (spacing from r_max).
  DemParams lattice = bidisperse("lattice", 150);
  lattice.sizes = {};
  lattice.sizes.r_min_m = kSmall;
  lattice.sizes.r_max_m = kLarge;
  const SiloEngine l = make_silo_engine(box, 2 * kLarge, kDensity, lattice);
  const Particles& g = l.engine.grains();
  double lo = 1, hi = 0, sum = 0;
  for (double r : g.radius) lo = std::min(lo, r), hi = std::max(hi, r), sum += r;
  EXPECT_GE(lo, kSmall);
  EXPECT_LE(hi, kLarge);
  EXPECT_LT(lo, kSmall + 0.1 * (kLarge - kSmall));
  EXPECT_GT(hi, kLarge - 0.1 * (kLarge - kSmall));
  // The mean of 150 uniform draws: within 4 standard errors ((b - a)/sqrt(12 n)).
  EXPECT_NEAR(sum / double(g.size()), 0.5 * (kSmall + kLarge), 4 * (kLarge - kSmall) / std::sqrt(12.0 * 150));
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j)
      ASSERT_GT((g.pos[i] - g.pos[j]).norm(), g.radius[i] + g.radius[j]);
  // The listed form in rain and point insertion: only the listed radii, in
  // their proportions (3 : 1, within 4 binomial standard deviations), and
  // no overlap right after any batch.
  for (const char* mode : {"rain", "point"}) {
    DemParams p = bidisperse(mode, 300);
    p.rate_grains_s = 1000;
    p.insert_speed_m_s = 0.5;
    if (std::string(mode) == "point") p.inlet_diameter_m = 0.02;
    SiloEngine se = make_silo_engine(box, 2 * kLarge, kDensity, p);
    InsertState st = se.inserter->start(5);
    while (!se.inserter->done(st)) {
      const std::size_t before = se.engine.grains().size();
      se.inserter->before_step(se.engine, st);
      const Particles& q = se.engine.grains();
      for (std::size_t i = before; i < q.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          ASSERT_GE((q.pos[i] - q.pos[j]).norm(), q.radius[i] + q.radius[j]) << mode;
      se.engine.step();
    }
    std::size_t small = 0;
    for (double r : se.engine.grains().radius) {
      ASSERT_TRUE(r == kSmall || r == kLarge) << r;
      small += r == kSmall;
    }
    const double n = double(se.engine.grains().size());
    EXPECT_NEAR(double(small) / n, 0.75, 4 * std::sqrt(0.75 * 0.25 / n)) << mode;
  }
}

// A bed of 150 grains of 1 and 3 mm (3 small to 1 large) rained into a 3 cm
// square: at rest the floor and the walls carry its weight (1 %, as for one
// size: the residual motion of a settled bed).
TEST(Polydisperse, BidisperseBedCarriesItsWeight) {
  const geometry::SiloGeometry box{geometry::make_square(0.03), 0.08};
  DemParams p = bidisperse("rain", 150);
  p.rate_grains_s = 2000;
  p.insert_speed_m_s = 0.5;
  SiloEngine se = make_silo_engine(box, 2 * kLarge, kDensity, p);
  FillState st;
  st.insert = se.inserter->start(1);
  FillHooks h;
  run_filling(se.engine, st, p, 2 * kLarge, box.section.area_m2(), h, &*se.inserter);
  const double carried = (st.sums.floor_N + st.sums.wall_vertical_N_total) / st.sums.samples;
  EXPECT_NEAR(carried / st.sums.weight_N, 1.0, 0.01);
  std::set<double> sizes(se.engine.grains().radius.begin(), se.engine.grains().radius.end());
  EXPECT_EQ(sizes.size(), 2u);
}

// 100 grains of 1.5 and 3 mm on a touching lattice (spacing 2 r_max) with
// random velocities of 0.5 m/s and every loop on the OpenMP team
// (parallel_min = 1), for 1500 steps: they collide at once, and the lists
// are rebuilt.
std::vector<double> bidisperse_lattice(int threads) {
  omp_set_num_threads(threads);
  const geometry::SiloGeometry box{geometry::make_square(0.03), 0.08};
  DemParams p = bidisperse("lattice", 100);
  p.sizes.radii = {{0.0015, 1.0}, {kLarge, 1.0}};
  p.lattice_spacing_d = 1.0;
  p.initial_speed_m_s = 0.5;
  p.damping_1_s = 0.0;
  p.dt_s = 5e-6;
  const SiloEngine built = make_silo_engine(box, 2 * kLarge, kDensity, p);
  EngineSetup s = built.engine.setup();
  s.parallel_min = 1;
  Engine e(s, built.engine.grains());
  std::uint32_t contacts = 0;  // over the recorded steps
  for (int k = 0; k < 1500; ++k) {
    e.step(k % 100 == 0);
    if (k % 100 == 0)
      for (auto c : e.record().contacts) contacts += c;
  }
  EXPECT_GT(contacts, 4u);
  EXPECT_GT(e.lists().builds, 1u);
  std::vector<double> out;
  const Particles& g = e.grains();
  for (std::size_t i = 0; i < g.size(); ++i)
    for (const Vec3* v : {&g.pos[i], &g.vel[i], &g.omega[i], &g.force[i]})
      for (int c = 0; c < 3; ++c) out.push_back((*v)[c]);
  return out;
}

TEST(Polydisperse, BitIdenticalAcrossThreadCounts) {
  const auto a = bidisperse_lattice(1);
  const auto b = bidisperse_lattice(2);
  const auto c = bidisperse_lattice(3);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
  omp_set_num_threads(1);
}

}  // namespace
}  // namespace silo::dem
