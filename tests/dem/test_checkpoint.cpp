// Checkpoints (issue 5): a run stopped at a checkpoint and resumed reaches
// the same state, bit for bit, as the run that went straight through; the
// file container refuses foreign, corrupt and other-config files.

#include <gtest/gtest.h>
#include <omp.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../cli/run_silo.hpp"
#include "dem_fixtures.hpp"
#include "silo/common/error.hpp"
#include "silo/dem/filling.hpp"
#include "silo/geometry/shapes.hpp"
#include "silo/io/checkpoint.hpp"

namespace silo::dem {
namespace {

using test::kDensity;
using test::kRadius;

DemParams small_params() {
  DemParams p;
  p.grains = 150;
  p.damping_1_s = 20.0;
  p.settle_time_s = 0.02;
  p.max_time_s = 0.04;  // stops on the time limit: both phases run
  p.average_time_s = 0.004;
  p.sample_every = 50;
  p.output_every = 200;
  p.dt_s = 1e-5;
  return p;
}

geometry::SiloGeometry small_geometry(double outlet_d = 0.0) {
  geometry::SiloGeometry g{geometry::make_square(6 * 2 * kRadius), 0.045};
  if (outlet_d > 0) {
    g.outlet.shape = geometry::OutletShape::circle;
    g.outlet.size_m = outlet_d * 2 * kRadius;
  }
  return g;
}

SiloEngine small_silo(const DemParams& p, double outlet_d = 0.0) {
  return make_silo_engine(small_geometry(outlet_d), 2 * kRadius, kDensity, p);
}

std::string state_bytes(const Engine& e, const FillState& st) {
  ByteWriter w;
  e.save_state(w);
  st.save(w);
  return w.bytes();
}

// Runs p straight through, saving the state at every checkpoint; then, for
// each checkpoint, a new engine built from the same set-up is loaded with it
// and run to the end with 2 OpenMP threads (loops over fewer than 512 grains
// run serially: the thread-count independence itself is
// Engine.DeterministicRunToRunAndAcrossThreadCounts). Every array of the final states
// (positions, velocities, spins, forces, contact histories, lists, records,
// energy accumulators, band sums, insertion RNG) must agree byte for byte.
// Returns the phases the checkpoints were taken in.
std::vector<FillPhase> expect_resume_identical(const DemParams& p, std::uint64_t every,
                                               double outlet_d = 0.0) {
  const double d = 2 * kRadius, area = std::pow(6 * d, 2);
  omp_set_num_threads(1);
  SiloEngine a = small_silo(p, outlet_d);
  const Inserter* ins_a = a.inserter ? &*a.inserter : nullptr;
  FillState st_a;
  if (ins_a) st_a.insert = ins_a->start(3);
  std::vector<std::string> saved;
  std::vector<FillPhase> phases;
  FillHooks h;
  h.checkpoint_every = every;
  h.checkpoint = [&](const Engine& e, const FillState& st) {
    saved.push_back(state_bytes(e, st));
    phases.push_back(st.phase);
  };
  run_filling(a.engine, st_a, p, d, area, h, ins_a);
  EXPECT_GT(a.engine.lists().builds, 2u);
  const std::string straight = state_bytes(a.engine, st_a);
  omp_set_num_threads(2);
  for (const std::string& ck : saved) {
    SiloEngine b = small_silo(p, outlet_d);
    FillState st_b;
    ByteReader r(ck);
    b.engine.load_state(r);
    st_b.load(r);
    EXPECT_TRUE(r.at_end());
    run_filling(b.engine, st_b, p, d, area, FillHooks{}, b.inserter ? &*b.inserter : nullptr);
    const std::string resumed = state_bytes(b.engine, st_b);
    EXPECT_EQ(resumed.size(), straight.size());
    EXPECT_TRUE(resumed == straight);
  }
  omp_set_num_threads(1);
  return phases;
}

TEST(Checkpoint, ResumedRunIsBitIdenticalToTheStraightRun) {
  // Lattice fill, checkpoints at 2100 (settle phase) and 4200 steps (in the
  // averaging window).
  const auto phases = expect_resume_identical(small_params(), 2100);
  EXPECT_EQ(phases, (std::vector<FillPhase>{FillPhase::settle, FillPhase::average}));
}

// 150 grains rained in at 1000/s: insertion runs to 0.15 s.
DemParams rain_params() {
  DemParams p = small_params();
  p.insert = "rain";
  p.rate_grains_s = 1000;
  p.insert_speed_m_s = 0.5;
  p.settle_time_s = 0.17;
  p.max_time_s = 0.18;
  return p;
}

TEST(Checkpoint, ResumeDuringRainIsBitIdentical) {
  // The checkpoints at 5000 and 10,000 steps fall into the insertion (the RNG
  // state and the count must carry over), the one at 15,000 after it.
  const auto phases = expect_resume_identical(rain_params(), 5000);
  EXPECT_EQ(phases.size(), 3u);
}

TEST(Checkpoint, PolydisperseRainResumesToTheSameBits) {
  // The rain above with two sizes (2 and 3 mm, equal numbers): the radii are
  // drawn from the inserter's stream, which the checkpoints carry.
  DemParams p = rain_params();
  p.sizes.radii = {{0.002, 1.0}, {0.003, 1.0}};
  const auto phases = expect_resume_identical(p, 5000);
  EXPECT_EQ(phases.size(), 3u);
}

TEST(Checkpoint, RollingSpringsResumeToTheSameBits) {
  // The rain with epsd rolling resistance: each contact's rolling torque is
  // history that the checkpoint must carry like the tangential spring.
  DemParams p = rain_params();
  p.rolling_friction = 0.3;
  p.rolling_model = "epsd";
  const auto phases = expect_resume_identical(p, 5000);
  EXPECT_EQ(phases.size(), 3u);
}

TEST(Checkpoint, ResumeDuringDischargeIsBitIdentical) {
  // The lattice fill of the first test, then a 4 d outlet opened for 0.1 s
  // (from step 4400; the first grains leave near step 10,400): the one at
  // 4000 steps falls into the averaging window (the time limit stops the
  // fill at step 4000), those at 8000 and 12,000 into the discharge, the last
  // after grains have left (the open outlet, the removed grains' mass and
  // energy, the renumbered ids and the discharge log must carry over).
  DemParams p = small_params();
  p.discharge_at_s = 0.0;
  p.discharge_time_s = 0.1;
  const auto phases = expect_resume_identical(p, 4000, 4.0);
  EXPECT_EQ(phases, (std::vector<FillPhase>{FillPhase::average, FillPhase::discharge, FillPhase::discharge}));
  SiloEngine a = small_silo(p, 4.0);
  FillHooks h;
  h.checkpoint_every = 12000;
  double removed_at_12000 = 0.0;
  h.checkpoint = [&](const Engine& e, const FillState&) { removed_at_12000 = e.removed_kg(); };
  FillState st;
  run_filling(a.engine, st, p, 2 * kRadius, std::pow(12 * kRadius, 2), h);
  EXPECT_GT(removed_at_12000, 0.0);
  EXPECT_GT(a.engine.removed_kg(), removed_at_12000);
}

TEST(Checkpoint, TruncatedStateIsRefused) {
  const DemParams p = small_params();
  SiloEngine a = small_silo(p);
  ByteWriter w;
  a.engine.save_state(w);
  const std::string bytes = w.bytes().substr(0, w.bytes().size() / 2);
  ByteReader r(bytes);
  EXPECT_THROW(a.engine.load_state(r), InputError);
}

TEST(CheckpointFile, RoundTripAndRefusals) {
  const auto dir = silo::test::scratch_dir("ckfile");
  for (const auto& f : std::filesystem::directory_iterator(dir)) std::filesystem::remove(f.path());
  io::RawConfig raw;
  raw.set("dem.friction", "0.5", "x.ini:3");
  raw.set("dem.checkpoint_every", "100", "x.ini:4");
  const std::string text = io::config_fingerprint(raw, 7, {"dem.checkpoint_every"});
  EXPECT_EQ(text, "dem.friction = 0.5\nseed = 7\n");
  for (std::uint64_t step : {100, 200, 300}) io::write_checkpoint(dir, "ck_", {text, step, 0.5, "state"});
  // Two are kept: the newest and the one before.
  EXPECT_FALSE(std::filesystem::exists(dir / "ck_000000000100.bin"));
  const auto newest = io::newest_checkpoint(dir, "ck_");
  ASSERT_TRUE(newest);
  EXPECT_EQ(newest->filename(), "ck_000000000300.bin");
  const io::CheckpointFile ck = io::read_checkpoint(*newest);
  EXPECT_EQ(ck.payload, "state");
  EXPECT_EQ(ck.step, 300u);
  EXPECT_NO_THROW(io::require_same_config(*newest, ck, text));
  raw.set("dem.friction", "0.3");
  try {
    io::require_same_config(*newest, ck, io::config_fingerprint(raw, 7, {"dem.checkpoint_every"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dem.friction = 0.5 there, 0.3 here"), std::string::npos)
        << e.what();
  }
  // A flipped payload byte fails the checksum; a cut file is truncated.
  std::string bytes = silo::test::slurp_file(*newest);
  bytes[bytes.size() - 12] ^= 1;
  std::ofstream(dir / "bad.bin", std::ios::binary) << bytes;
  EXPECT_THROW(io::read_checkpoint(dir / "bad.bin"), InputError);
  std::ofstream(dir / "cut.bin", std::ios::binary) << bytes.substr(0, 20);
  EXPECT_THROW(io::read_checkpoint(dir / "cut.bin"), InputError);
}

}  // namespace
}  // namespace silo::dem
