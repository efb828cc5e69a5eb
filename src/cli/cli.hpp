#pragma once
// The `silo` command line: one table of subcommands (STYLE §5), each a
// function of the common options. Boost.Program_options is confined to
// options.cpp.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "silo/io/ca_config.hpp"
#include "silo/io/config.hpp"
#include "silo/io/dem_config.hpp"
#include "silo/io/deposit_config.hpp"
#include "silo/io/footprint.hpp"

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
  bool no_dem = false;                     // compare --no-dem
  bool allow_invalid = false;              // --allow-unsettled: exit 0 for an invalid result
  bool resume = false;                     // --resume [FILE]
  std::filesystem::path resume_file;       // empty: the newest checkpoint in out_dir
  std::optional<double> max_memory_bytes;  // --max-memory: below the machine's available memory
  std::vector<std::string> positional;     // the words after the command (kArguments)
  std::string test;                        // element --test NAME[,NAME]
  std::filesystem::path write_material;    // element --write-material DIR
};

// --threads, or every core.
int worker_threads(const CommonOptions& opts);
// Refuses (InputError, exit status 2) a model whose estimated memory exceeds
// what this process may use (io/footprint.hpp); call before it allocates.
void require_memory(const CommonOptions& opts, const io::Footprint& f);

// The options beyond the ones every command takes (--config, --set, --out,
// --quiet, --help): a command names those it reads, and refuses the others.
enum OptionBit : unsigned {
  kSeed = 1u << 0,
  kThreads = 1u << 1,
  kResume = 1u << 2,
  kNoDem = 1u << 3,
  kAllowInvalid = 1u << 4,
  kArguments = 1u << 5,  // words after the command (export/import: the peer, the dump files)
  kTest = 1u << 6,       // element: --test, --write-material
};

struct Command {
  const char* name;
  const char* args;
  const char* summary;
  int (*run)(const CommonOptions&);
  unsigned options;      // OptionBit flags
  const char* sections;  // the config sections (or single keys) it reads: "silo material ca output.plot"
  const char* example;   // one command line, with what it does
};

const std::vector<Command>& commands();

// Parses `argv` after the subcommand word. Returns nullopt after printing
// help. Throws InputError on bad options.
std::optional<CommonOptions> parse_command_line(const Command& cmd, int argc, char** argv);

// Reads the INI files in order (Boost.Program_options syntax, line numbers
// kept for messages; a later file's key replaces an earlier one's) and
// applies --set overrides. Throws InputError.
io::RawConfig read_raw_config(const CommonOptions& opts);

// One INI file's keys into `raw`, over those already there (origins file:line).
void merge_config_file(io::RawConfig& raw, const std::filesystem::path& path);
// The same for the file's text, `file` naming it in origins and messages.
void merge_config_text(io::RawConfig& raw, const std::string& text, const std::string& file);
// One --set "section.key=value" into `raw` (origin "--set"). Throws InputError.
void apply_set(io::RawConfig& raw, const std::string& s);

// read_raw_config + io::build_config; warns of values outside their
// plausible ranges (io::range_warnings), once per run, whatever --quiet says.
io::Config load_config(const CommonOptions& opts);

// "silo COMMAND: warning: MESSAGE" on stderr.
void warn(const CommonOptions& opts, const std::string& message);

// output.plot = true: <command>_profile.png from the <command>_layers.csv the
// command has written, by the plot_profile.py installed beside the binary
// (docs/inputs.md). A missing script or python3 costs the plot only: a
// warning, not a failure. Returns whether the PNG was written.
bool plot_profile(const io::Config& c, const CommonOptions& opts);
// compare_report.html from compare's outputs, by tools/compare_report.py
// installed beside the binary; a warning if it cannot be made. Returns
// whether it was written.
bool write_compare_report(const CommonOptions& opts);

void print_main_help();
// `silo COMMAND --help` after its options: the config keys of the command's
// sections (help text with default and unit) and its example.
void print_command_keys(const Command& cmd);
// Whether the command reads this config key ("section.key"): its section,
// or the key itself, is in cmd.sections.
bool reads_key(const Command& cmd, const std::string& key);

int run_check(const CommonOptions& opts);
// The [compare] and [calibrate] keys, validated as those commands read them
// (InputError naming the key): for `silo check`.
void check_compare_keys(const io::Config& c);
struct CalibrateKeys {
  int runs = 32;
  int screen_runs = 8;
  double resolution_deg = 0.2;
  double band_height_m = 0.0;
};
CalibrateKeys read_calibrate_keys(const io::Config& c);
// Every section the commands read, read as they read it (silo check): a bad
// value throws InputError naming the key.
struct Sections {
  bool has_deposit = false, has_dem = false, has_calibrate = false;
  io::DepositSetup deposit;
  io::CaSetup ca;
  dem::DemParams dem;
  CalibrateKeys calibrate;
};
Sections read_sections(const io::Config& c);
int run_janssen(const CommonOptions& opts);
int run_ca(const CommonOptions& opts);
int run_ensemble(const CommonOptions& opts);
int run_dem(const CommonOptions& opts);
int run_deposit(const CommonOptions& opts);
int run_calibrate(const CommonOptions& opts);
int run_compare(const CommonOptions& opts);
int run_export(const CommonOptions& opts);
int run_import(const CommonOptions& opts);
int run_element(const CommonOptions& opts);

}  // namespace silo::cli
