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

SiloEngine small_silo(const DemParams& p) {
  const geometry::SiloGeometry g{geometry::make_square(6 * 2 * kRadius), 0.045};
  return make_silo_engine(g, 2 * kRadius, kDensity, p);
}

std::string state_bytes(const Engine& e, const FillState& st) {
  ByteWriter w;
  e.save_state(w);
  st.save(w);
  return w.bytes();
}

TEST(Checkpoint, ResumedRunIsBitIdenticalToTheStraightRun) {
  // Straight: the whole run, saving the state at the checkpoints of steps 2100
  // (in the settle phase) and 4200 (in the averaging window). Resumed: a new
  // engine built from the same set-up, loaded with a saved state and run to
  // the end on 2 threads. Every array of the final states (positions,
  // velocities, spins, forces, contact histories, lists, records, energy
  // accumulators, band sums) must agree byte for byte.
  const DemParams p = small_params();
  const double d = 2 * kRadius, area = std::pow(6 * d, 2);
  omp_set_num_threads(1);
  SiloEngine a = small_silo(p);
  FillState st_a;
  std::vector<std::string> saved;
  FillHooks h;
  h.checkpoint_every = 2100;
  h.checkpoint = [&](const Engine& e, const FillState& st) { saved.push_back(state_bytes(e, st)); };
  run_filling(a.engine, st_a, p, d, area, h);
  ASSERT_EQ(saved.size(), 2u);
  EXPECT_GT(a.engine.lists().builds, 2u);
  const std::string straight = state_bytes(a.engine, st_a);
  for (const std::string& ck : saved) {
    omp_set_num_threads(2);
    SiloEngine b = small_silo(p);
    FillState st_b;
    ByteReader r(ck);
    b.engine.load_state(r);
    st_b.load(r);
    EXPECT_TRUE(r.at_end());
    run_filling(b.engine, st_b, p, d, area, FillHooks{});
    const std::string resumed = state_bytes(b.engine, st_b);
    ASSERT_EQ(resumed.size(), straight.size());
    EXPECT_TRUE(resumed == straight);
    EXPECT_EQ(st_b.sums.samples, st_a.sums.samples);
  }
  omp_set_num_threads(1);
  // The second checkpoint lies in the averaging window, the first before it.
  FillState first;
  SiloEngine c = small_silo(p);
  ByteReader r0(saved[0]);
  c.engine.load_state(r0);
  first.load(r0);
  EXPECT_EQ(first.phase, FillPhase::settle);
  ByteReader r1(saved[1]);
  c.engine.load_state(r1);
  first.load(r1);
  EXPECT_EQ(first.phase, FillPhase::average);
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
