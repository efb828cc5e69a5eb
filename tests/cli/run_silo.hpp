#pragma once
// Runs the silo binary (or a copy) in a shell and captures exit status, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "silo/io/output.hpp"

namespace silo::test {

struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("silo_cli_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(p);
  return p;
}

// `program` is a shell word: quote a path with spaces, prefix VAR=value.
inline RunResult run_program(const std::string& program, const std::string& args,
                             const std::string& tag = "run") {
  const auto dir = scratch_dir("io");
  const auto out = dir / (tag + ".out");
  const auto err = dir / (tag + ".err");
  const std::string cmd = program + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int raw = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp_file(out);
  r.err = slurp_file(err);
  return r;
}

inline RunResult run_silo(const std::string& args, const std::string& tag = "run") {
  return run_program(SILO_BINARY, args, tag);
}

// A CSV as columns by name (io::csv_columns: '#' lines skipped).
inline std::map<std::string, std::vector<double>> csv_columns(const std::string& csv) {
  return io::csv_columns(csv, "test");
}

// The glass-bead square of the CA, calibration and comparison tests (side
// 0.1 m, d = 6 mm, rho 1150, phi = atan 0.5, phi_w = 20 deg), `height_m` high.
inline std::string bead_square(const std::string& height_m) {
  return "[silo]\nshape = square\nside = 0.1\nheight = " + height_m +
         "\n[material]\ngrain_diameter = 0.006\ndensity = 1150\nfriction_angle = 26.565\n"
         "wall_friction_angle = 20\n";
}

inline std::filesystem::path write_config(const std::string& name, const std::string& text) {
  const auto p = scratch_dir("configs") / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace silo::test
