#pragma once
// The `silo` command line: one table of subcommands (STYLE §5), each a
// function of the common options. Boost.Program_options is confined to
// options.cpp.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "silo/io/config.hpp"

namespace silo::cli {

struct CommonOptions {
  std::string command;
  // --config, repeatable: merged in order, a later file's key wins (each
  // value keeps the file:line it came from).
  std::vector<std::filesystem::path> config_paths;
  std::vector<std::string> sets;  // "section.key=value"
  std::filesystem::path out_dir = "out";
  std::optional<std::uint64_t> seed;
  std::optional<int> threads;
  bool quiet = false;
  bool no_dem = false;                // compare --no-dem
  bool allow_invalid = false;         // --allow-unsettled: exit 0 for an invalid result
  bool resume = false;                // --resume [FILE]
  std::filesystem::path resume_file;  // empty: the newest checkpoint in out_dir
};

struct Command {
  const char* name;
  const char* args;
  const char* summary;
  int (*run)(const CommonOptions&);
};

const std::vector<Command>& commands();

// Parses `argv` after the subcommand word. Returns nullopt after printing
// help. Throws InputError on bad options.
std::optional<CommonOptions> parse_command_line(const Command& cmd, int argc, char** argv);

// Reads the INI files in order (Boost.Program_options syntax, line numbers
// kept for messages; a later file's key replaces an earlier one's) and
// applies --set overrides. Throws InputError.
io::RawConfig read_raw_config(const CommonOptions& opts);

// read_raw_config + io::build_config; warns of values outside their
// plausible ranges (io::range_warnings), once per run, whatever --quiet says.
// One INI file's keys into `raw`, over those already there (origins file:line).
void merge_config_file(io::RawConfig& raw, const std::filesystem::path& path);

io::Config load_config(const CommonOptions& opts);

// "silo COMMAND: warning: MESSAGE" on stderr.
void warn(const CommonOptions& opts, const std::string& message);

// output.plot = true: <command>_profile.png from the <command>_layers.csv the
// command has written, by the plot_profile.py installed beside the binary
// (docs/inputs.md). A missing script or python3 costs the plot only: a
// warning, not a failure.
void plot_profile(const io::Config& c, const CommonOptions& opts);
// compare_report.html from compare's outputs, by tools/compare_report.py
// installed beside the binary; a warning if it cannot be made.
void write_compare_report(const CommonOptions& opts);

void print_main_help();

int run_check(const CommonOptions& opts);
// The [compare] and [calibrate] keys, validated as those commands read them
// (InputError naming the key): for `silo check`.
void check_compare_keys(const io::Config& c);
struct CalibrateKeys {
  int runs = 32;
  double resolution_deg = 0.2;
  double band_height_m = 0.0;
};
CalibrateKeys read_calibrate_keys(const io::Config& c);
int run_janssen(const CommonOptions& opts);
int run_ca(const CommonOptions& opts);
int run_ensemble(const CommonOptions& opts);
int run_dem(const CommonOptions& opts);
int run_deposit(const CommonOptions& opts);
int run_calibrate(const CommonOptions& opts);
int run_compare(const CommonOptions& opts);

}  // namespace silo::cli
