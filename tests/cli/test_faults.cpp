// Faults (issue 20): an --out that cannot take a file and a write that fails
// (a file-size limit, ulimit -f, fails it as a full disk does: EFBIG instead
// of ENOSPC, through the same write) give exit status 1, a message naming the
// file, and no partial file. And the memory bounds: a run estimated to need
// more than --max-memory, or than the machine has, is refused before it
// allocates, with exit 2, the estimate and the key to change.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "run_silo.hpp"

using namespace silo::test;
namespace fs = std::filesystem;

namespace {

struct Case {
  const char* command;
  std::string config;
  std::string args;
  std::string key;  // what a memory refusal must name
};

const std::string kDem =
    "[silo]\nshape = square\nside = 0.024\nheight = 0.04\n[material]\ngrain_diameter = 0.006\n"
    "density = 1150\nfriction_angle = 26.565\nwall_friction_angle = 26.565\n"
    "[dem]\ngrains = 45\ndamping = 20\ndt = 1e-5\nsettle_time = 0.05\nmax_time = 0.8\n";

// One small run of every command that writes files.
std::vector<Case> cases() {
  const std::string square = bead_square("0.2");
  return {
      {"janssen", square, "", ""},
      {"ca", square, "", "material.grain_diameter"},
      {"ensemble", square, "--set ensemble.runs=4 --threads 2", "ensemble.runs"},
      {"deposit", square, "--set deposit.grains=300", "deposit.grains"},
      {"dem", kDem, "--threads 2", "dem.grains"},
      {"compare", square, "--no-dem --set compare.ensemble_runs=4 --set compare.deposit_grains=300",
       "material.grain_diameter"},
  };
}

// Every regular file under `dir`, recursively.
std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

// A file silo wrote whole: no temporary name, a CSV's rows as wide as its
// header and ending in a newline, a JSON object closed.
void expect_whole(const fs::path& f) {
  const std::string name = f.filename().string(), text = slurp_file(f);
  EXPECT_EQ(name.find(".tmp."), std::string::npos) << f;
  ASSERT_FALSE(text.empty()) << f;
  if (f.extension() == ".csv") {
    EXPECT_EQ(text.back(), '\n') << f;
    std::size_t commas = std::string::npos, start = 0;
    for (std::size_t end = text.find('\n'); end != std::string::npos;
         start = end + 1, end = text.find('\n', start)) {
      const std::string row = text.substr(start, end - start);
      if (row.empty() || row[0] == '#') continue;
      const auto n = static_cast<std::size_t>(std::count(row.begin(), row.end(), ','));
      if (commas == std::string::npos) commas = n;
      EXPECT_EQ(n, commas) << f << ": " << row;
    }
  } else if (f.extension() == ".json") {
    EXPECT_EQ(text[text.find_last_not_of(" \n")], '}') << f;
  }
}

std::string run_line(const Case& c, const fs::path& out, const std::string& tag) {
  return std::string(c.command) + " --quiet --config " + write_config(tag + ".ini", c.config).string() +
         " --out " + out.string() + " " + c.args;
}

}  // namespace

TEST(Faults, AWriteThatFailsExitsOneAndLeavesNoPartialFile) {
  // ulimit -f 1: no file may grow past 1 KiB, so the first output of each
  // command fails part-way; a smaller one before it may land whole.
  for (const Case& c : cases()) {
    const std::string tag = std::string("fsize_") + c.command;
    const fs::path out = scratch_dir(tag);
    const auto r = run_program("ulimit -f 1; exec " SILO_BINARY, run_line(c, out, tag), tag);
    EXPECT_EQ(r.status, 1) << c.command << ": " << r.err;
    EXPECT_NE(r.err.find("silo " + std::string(c.command) + ": failed: write to "), std::string::npos)
        << c.command << ": " << r.err;
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << c.command << ": " << r.err;
    for (const fs::path& f : files_in(out)) expect_whole(f);
  }
}

TEST(Faults, AnOutThatTakesNoFileExitsOneBeforeTheRun) {
  // /proc/self is a directory no one can create a file in (root included);
  // under it no directory can be made. Both are found before the model runs.
  for (const Case& c : cases()) {
    for (const std::string out : {"/proc/self", "/proc/self/silo_out"}) {
      const std::string tag = std::string("procout_") + c.command;
      const auto r = run_silo(run_line(c, out, tag), tag);
      EXPECT_EQ(r.status, 1) << c.command << " --out " << out << ": " << r.err;
      EXPECT_NE(r.err.find("--out " + out + ": cannot "), std::string::npos) << c.command << ": " << r.err;
    }
  }
}

TEST(Faults, AnOutputReplacesAnOldOneWhole) {
  // A second run into the same --out: each file is the new run's, and no
  // temporary file is left.
  const Case c = cases()[1];
  const fs::path out = scratch_dir("replace");
  ASSERT_EQ(run_silo(run_line(c, out, "replace1") + " --seed 1", "replace1").status, 0);
  const std::string first = slurp_file(out / "ca_summary.json");
  ASSERT_EQ(run_silo(run_line(c, out, "replace2") + " --set ca.layers=7", "replace2").status, 0);
  EXPECT_NE(slurp_file(out / "ca_summary.json"), first);
  EXPECT_NE(slurp_file(out / "ca_summary.json").find("\"layers\": 7"), std::string::npos);
  for (const fs::path& f : files_in(out)) expect_whole(f);
}

TEST(MemoryBound, ARunAboveMaxMemoryIsRefusedBeforeItAllocates) {
  for (const Case& c : cases()) {
    if (c.key.empty()) continue;  // janssen: a few kilobytes of depths
    const std::string tag = std::string("maxmem_") + c.command;
    const fs::path out = scratch_dir(tag) / "not_made";
    auto r = run_silo(run_line(c, out, tag) + " --max-memory 1K", tag);
    EXPECT_EQ(r.status, 2) << c.command << ": " << r.err;
    EXPECT_NE(r.err.find("needs about"), std::string::npos) << c.command << ": " << r.err;
    EXPECT_NE(r.err.find("--max-memory 1 KiB"), std::string::npos) << c.command << ": " << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.command << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.command << ": refused, yet --out was made";
    // The same run within a generous bound goes ahead.
    r = run_silo(run_line(c, out, tag) + " --max-memory 8GiB", tag + "_ok");
    EXPECT_EQ(r.status, 0) << c.command << ": " << r.err;
  }
}

TEST(MemoryBound, ALatticeLargerThanTheMachineIsRefused) {
  // The 6 m wheat bin at d = 0.2 mm: about 8e8 lattice sites a layer, some
  // 90 GiB, beyond any machine this runs on; refused in well under a second,
  // with the diameter's value and origin.
  const auto cfg = write_config("huge.ini",
                                "[silo]\nshape = circle\ndiameter = 6\nheight = 24\n"
                                "[material]\nname = wheat\ngrain_diameter = 0.0002\n");
  const auto r = run_silo("ca --config " + cfg.string() + " --out " + scratch_dir("huge").string(), "huge");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("the lattice automaton needs about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("GiB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("material.grain_diameter = 0.0002 (" + cfg.string() + ":7)"), std::string::npos)
      << r.err;
}

TEST(MemoryBound, AnEnsembleKeepingEveryValueIsCountedAndRefused) {
  // 2e6 runs of exact quantiles over ~600 layers would keep 2e6 x 600 x 3
  // doubles (29 GiB): the statistics alone are refused.
  const auto cfg = write_config("ens_huge.ini", bead_square("3"));
  const auto r = run_silo("ensemble --config " + cfg.string() + " --out " + scratch_dir("ens_huge").string() +
                              " --set ensemble.runs=2000000 --set ensemble.exact_runs=2000000",
                          "ens_huge");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("exact quantiles"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ensemble.exact_runs = 2000000 (--set)"), std::string::npos) << r.err;
}
