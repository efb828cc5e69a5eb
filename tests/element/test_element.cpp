// The element tests (element/): a sample's stress read from the walls and
// from Love-Weber agree, the box is in balance and its stress principal;
// the oedometer and the triaxial show the signs and orders of a granular
// solid (K0 < 1 on loading and higher on unloading; a dense sample peaks
// above its critical state, a loose one does not; frictionless grains give
// a small but non-zero friction angle); the envelope and the dilatancy
// angle against their closed forms. Samples of 150-300 grains at
// I = 1e-3: fast, and a few grains across, so the tolerances are loose;
// docs/elements.md has the 3,000-grain figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "box.hpp"
#include "silo/element/element.hpp"

namespace silo::element {
namespace {

constexpr double kD = 0.006, kRho = 1150;

dem::DemParams grains(double mu) {
  dem::DemParams p;
  p.friction = mu;
  return p;
}

ElementParams small(std::uint64_t n) {
  ElementParams e;
  e.grains = n;
  e.inertial_number = 1e-3;
  e.prep_inertial_number = 1e-2;
  e.stresses_Pa = {1e4, 2e4};
  e.confining_Pa = {1e4};
  e.max_strain = 0.1;
  return e;
}

double deg(double rad) { return rad * 180.0 / pi; }

// At rest under an isotropic stress p: every face within the servo's
// tolerance of p; opposite walls' forces in balance within it too (at rest
// the grains' net forces are below a per cent of their contact forces);
// the Love-Weber tensor's diagonal equal to the walls' stress within 2 % (a
// box in equilibrium: the grains' moments sum to the boundary's); and the
// unsymmetrised sum symmetric to 1 % of p (every grain in moment balance).
TEST(ElementBox, AnIsotropicSampleAtRestAgreesWithItsWallsAndIsPrincipal) {
  const ElementParams e = small(200);
  Box box = test_box(grains(0.5), kD, kRho, e);
  const double p = 1e4;
  const Preparation prep = prepare(box, p, grains(0.5), e);
  ASSERT_TRUE(prep.converged);
  const BoxMeasure& m = prep.at_end;
  for (int f = 0; f < 6; ++f) EXPECT_NEAR(m.face_Pa[std::size_t(f)], p, e.tolerance * p) << "face " << f;
  for (int f = 0; f < 6; f += 2)
    EXPECT_NEAR(m.face_Pa[std::size_t(f)], m.face_Pa[std::size_t(f + 1)], e.tolerance * p);
  for (int k = 0; k < 3; ++k) {
    const double wall = 0.5 * (m.face_Pa[std::size_t(2 * k)] + m.face_Pa[std::size_t(2 * k + 1)]);
    EXPECT_NEAR(m.love_weber_Pa[std::size_t(k)], wall, 0.02 * p) << "axis " << k;
  }
  EXPECT_LT(m.asymmetry_Pa, 0.01 * p);
  EXPECT_GT(m.asymmetry_Pa, 0.0);  // the sum is not symmetric by construction
  EXPECT_GT(m.packing, 0.5);
  EXPECT_LT(m.packing, 0.66);
  EXPECT_GT(m.coordination, 4.0);
}

// K0 of a frictional sample below 1 on loading, higher on unloading at
// the same stress (the overconsolidated sample keeps its horizontal
// stress), and the strain growing with each loading level.
TEST(ElementOedometer, KZeroIsBelowOneOnLoadingAndRisesOnUnloading) {
  const OedometerResult r = run_oedometer(grains(0.5), kD, kRho, small(200));
  ASSERT_EQ(r.levels.size(), 4u);  // 1e4, 2e4 up; 1e4, 2.5e3 down
  for (const auto& l : r.levels) EXPECT_TRUE(l.converged);
  EXPECT_LT(r.levels[1].K0(), 0.9);
  EXPECT_GT(r.levels[1].K0(), 0.2);
  EXPECT_GT(r.levels[2].K0(), r.levels[0].K0() + 0.03);  // 1e4 Pa, unloading against loading
  EXPECT_GT(r.levels[1].axial_strain, r.levels[0].axial_strain);
  EXPECT_LT(r.levels[2].axial_strain, r.levels[1].axial_strain);
  for (const auto& l : r.levels) EXPECT_LT(l.max_inertial, 1.5e-3);
}

// The same grains (mu = 0.5) compressed without friction (dense) and with
// it (loose): the dense sample peaks above its critical state and above the
// loose one; frictionless grains give a small, non-zero friction angle.
TEST(ElementTriaxial, ADenseSamplePeaksAboveItsCriticalStateAndTheLooseOne) {
  ElementParams dense = small(300);
  dense.prep_friction = 0.0;
  const TriaxialResult d = run_triaxial(grains(0.5), kD, kRho, dense);
  ElementParams loose = small(300);
  const TriaxialResult l = run_triaxial(grains(0.5), kD, kRho, loose);
  ASSERT_TRUE(d.runs[0].complete);
  ASSERT_TRUE(l.runs[0].complete);
  EXPECT_GT(d.runs[0].prep.at_end.packing, l.runs[0].prep.at_end.packing + 0.02);
  EXPECT_GT(d.runs[0].phi_peak_deg, d.runs[0].phi_cs_deg + 2.0);
  EXPECT_GT(d.runs[0].phi_peak_deg, l.runs[0].phi_peak_deg + 2.0);
  EXPECT_GT(d.runs[0].psi_deg, 0.0);  // the dense sample dilates at its peak
  EXPECT_GT(d.runs[0].phi_cs_deg, 12.0);
  EXPECT_LT(d.runs[0].phi_cs_deg, 35.0);
  for (const auto& p : d.runs[0].curve) EXPECT_NEAR(p.sigma_3_Pa, 1e4, 0.05e4);  // the servo holds sigma_3
}

TEST(ElementTriaxial, FrictionlessGrainsGiveASmallButNonZeroFriction) {
  ElementParams e = small(300);
  const TriaxialResult r = run_triaxial(grains(0.0), kD, kRho, e);
  ASSERT_TRUE(r.runs[0].complete);
  EXPECT_GT(r.runs[0].phi_cs_deg, 1.0);
  EXPECT_LT(r.runs[0].phi_cs_deg, 12.0);
}

// Circles drawn from phi and c lie on t = s sin phi + c cos phi: the fit
// returns them to round-off; one circle gives the cohesionless angle.
TEST(ElementEnvelope, RecoversTheAngleAndCohesionTheCirclesWereDrawnWith) {
  const double phi = 30.0 * pi / 180.0, c = 1500.0;
  std::vector<std::array<double, 2>> circles;
  for (double s3 : {1e4, 2e4, 4e4}) {
    // s1 = s3 (1 + sin) / (1 - sin) + 2 c cos / (1 - sin)
    const double s1 =
        s3 * (1 + std::sin(phi)) / (1 - std::sin(phi)) + 2 * c * std::cos(phi) / (1 - std::sin(phi));
    circles.push_back({s1, s3});
  }
  const Envelope env = mohr_coulomb_envelope(circles);
  EXPECT_TRUE(env.determined);
  EXPECT_NEAR(env.phi_deg, 30.0, 1e-9);
  EXPECT_NEAR(env.cohesion_Pa, c, 1e-6);
  const Envelope one = mohr_coulomb_envelope({{3e4, 1e4}});
  EXPECT_FALSE(one.determined);
  EXPECT_NEAR(one.phi_deg, 30.0, 1e-9);  // sin phi = (3 - 1) / (3 + 1)
}

// sin psi = -d e_v / (2 d e_1 - d e_v): no volume change 0, no lateral
// strain (d e_v = d e_1) -90 deg, d e_v = -d e_1 asin(1/3).
TEST(ElementEnvelope, DilatancyAngleOfItsLimitingCases) {
  EXPECT_EQ(dilatancy_sin(0.01, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(deg(std::asin(dilatancy_sin(0.01, 0.01))), -90.0);
  EXPECT_DOUBLE_EQ(dilatancy_sin(0.01, -0.01), 1.0 / 3.0);
}

// The speed's power law in logs: exact on a power law, with no error; the
// standard error of the slope from the scatter about it.
TEST(ElementWave, PowerLawFitRecoversTheExponent) {
  const WaveFit f = power_law({{{1e4, 2.0 * std::pow(1e4, 1.0 / 6.0)},
                                {4e4, 2.0 * std::pow(4e4, 1.0 / 6.0)},
                                {1.6e5, 2.0 * std::pow(1.6e5, 1.0 / 6.0)}}});
  ASSERT_TRUE(f.determined);
  EXPECT_NEAR(f.exponent, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(f.exponent_se, 0.0, 1e-9);
  const WaveFit g = power_law({{{1e4, 100.0}, {4e4, 110.0}, {1.6e5, 100.0}}});
  EXPECT_NEAR(g.exponent, 0.0, 1e-12);  // symmetric scatter about a flat line
  EXPECT_GT(g.exponent_se, 0.0);
  // The effective medium's fabric factor: sqrt(z) for linear contacts,
  // (phi z)^(1/3) / sqrt(phi) for Hertz.
  EXPECT_DOUBLE_EQ(fabric_factor("hooke", 4.0, 0.6), 2.0);
  EXPECT_DOUBLE_EQ(fabric_factor("hertz", 6.0, 0.6), std::cbrt(3.6) / std::sqrt(0.6));
  EXPECT_FALSE(power_law({{{1e4, 1.0}}}).determined);
  EXPECT_FALSE(power_law({{{1e4, 1.0}, {1e4, 2.0}}}).determined);
}

// A small dense sample (600 grains, about 8 across, prepared frictionless
// as the wave test's default): a front is found at every pressure, it is
// faster than the piston by orders, and the speed follows the effective
// medium: p^(1/6) with Hertz contacts, p^0 with linear ones (measured 0.166
// and 0.017; the 0.05 allowed covers a box this small; prepared loose, at
// the test's friction, its linear exponent is 0.096).
TEST(ElementWave, HertzContactsStiffenWithPressureAndLinearOnesHardly) {
  ElementParams e = small(600);
  e.wave_pressures_Pa = {1e4, 1.6e5};
  const WaveResult r = run_wave(grains(0.5), kD, kRho, e);
  ASSERT_EQ(r.runs.size(), 4u);
  ASSERT_EQ(r.fits.size(), 2u);
  EXPECT_GT(r.steps, 0u);  // the summary's step count: both laws' boxes
  for (const WaveRun& w : r.runs) {
    EXPECT_TRUE(w.prep.converged) << w.law << " " << w.pressure_Pa;
    ASSERT_TRUE(w.arrived) << w.law << " " << w.pressure_Pa;
    EXPECT_LT(w.strain_amplitude, 1e-3) << w.law;
    EXPECT_GT(w.step_Pa, 0.0);
  }
  EXPECT_EQ(r.fits[0].law, "hooke");
  EXPECT_EQ(r.fits[1].law, "hertz");
  std::printf("wave exponents: hooke %.3f, hertz %.3f\n", r.fits[0].exponent, r.fits[1].exponent);
  EXPECT_GT(r.fits[1].exponent, r.fits[0].exponent + 0.05);
  EXPECT_NEAR(r.fits[1].exponent, 1.0 / 6.0, 0.05);
  EXPECT_NEAR(r.fits[0].exponent, 0.0, 0.05);
}

TEST(ElementParams, BadValuesAreRefusedNamingTheKey) {
  ElementParams e;
  e.stresses_Pa = {2e4, 1e4};
  EXPECT_THROW(validate(e), InputError);
  e = ElementParams{};
  e.inertial_number = 0.0;
  try {
    validate(e);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("element.inertial_number"), std::string::npos);
  }
}

}  // namespace
}  // namespace silo::element
