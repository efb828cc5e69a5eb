// The only translation unit that includes Boost.Program_options: command-line
// options and the INI config file (its syntax: [section] headers, key = value,
// '#' comments).

#include <algorithm>
#include <boost/make_shared.hpp>
#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>
#include <utility>

#include "cli.hpp"
#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/input_ranges.hpp"
#include "silo/io/raw_config.hpp"

namespace po = boost::program_options;

namespace silo::cli {
namespace {

// Boost reports neither line numbers nor the text of a malformed line, so a
// first pass checks the line syntax and remembers where each key stands.
std::map<std::string, int> scan_lines(const std::string& text, const std::string& file) {
  std::map<std::string, int> line_of;
  std::istringstream in(text);
  std::string line, section;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::string t = trim(line.substr(0, line.find('#')));
    if (t.empty()) continue;
    const std::string where = file + ":" + std::to_string(n);
    if (t.front() == '[') {
      if (t.back() != ']') throw InputError(where + ": malformed section header '" + t + "'");
      section = trim(t.substr(1, t.size() - 2));
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos) throw InputError(where + ": expected 'key = value', got '" + t + "'");
    const std::string key = trim(t.substr(0, eq));
    if (key.empty()) throw InputError(where + ": missing key before '='");
    if (section.empty()) throw InputError(where + ": key '" + key + "' stands before any [section]");
    const std::string full = section + "." + key;
    if (line_of.count(full))
      throw InputError(where + ": " + full + " given twice (first at line " + std::to_string(line_of[full]) +
                       ")");
    line_of[full] = n;
  }
  return line_of;
}

// An option the command does not read is an error, as an unknown config key
// is: it would otherwise be ignored without a word.
void refuse_unused_options(const Command& cmd, const po::variables_map& vm) {
  const std::pair<unsigned, const char*> optional[] = {{kSeed, "seed"},
                                                       {kThreads, "threads"},
                                                       {kResume, "resume"},
                                                       {kNoDem, "no-dem"},
                                                       {kAllowInvalid, "allow-unsettled"},
                                                       {kTest, "test"},
                                                       {kTest, "write-material"}};
  for (const auto& [bit, name] : optional) {
    if ((cmd.options & bit) != 0 || vm.count(name) == 0 || vm[name].defaulted()) continue;
    const std::string why =
        bit == kResume ? "only silo dem writes checkpoints" : "not read by silo " + std::string(cmd.name);
    throw InputError("--" + std::string(name) + ": " + why + " (see silo " + cmd.name + " --help)");
  }
}

}  // namespace

void merge_config_file(io::RawConfig& raw, const std::filesystem::path& path) {
  const std::string file = path.string();
  merge_config_text(raw, read_whole_file(path, "--config " + file + ": cannot open the file"), file);
}

void merge_config_text(io::RawConfig& raw, const std::string& text, const std::string& file) {
  const auto line_of = scan_lines(text, file);

  po::options_description desc;
  for (const auto& k : io::known_keys()) desc.add_options()(k.key, po::value<std::string>());
  std::istringstream stream(text);
  try {
    // Unregistered keys are kept here and reported by io::build_config with
    // the list of valid keys of their section.
    const auto parsed = po::parse_config_file(stream, desc, /*allow_unregistered=*/true);
    for (const auto& o : parsed.options) {
      const auto it = line_of.find(o.string_key);
      const std::string origin = file + ":" + (it == line_of.end() ? "?" : std::to_string(it->second));
      raw.set(o.string_key, o.value.empty() ? std::string() : o.value.front(), origin);
    }
  } catch (const po::error& e) {
    throw InputError("--config " + file + ": " + e.what());
  }
}

void apply_set(io::RawConfig& raw, const std::string& s) {
  const auto eq = s.find('=');
  const std::string key = trim(s.substr(0, eq));
  if (eq == std::string::npos || key.find('.') == std::string::npos)
    throw InputError("--set '" + s + "': expected section.key=value");
  raw.set(key, trim(s.substr(eq + 1)), "--set");
}

io::RawConfig read_raw_config(const CommonOptions& opts) {
  io::RawConfig raw;
  for (const auto& path : opts.config_paths) {
    raw.file += (raw.file.empty() ? "" : " + ") + path.string();
    merge_config_file(raw, path);
  }
  for (const auto& s : opts.sets) apply_set(raw, s);
  return raw;
}

int worker_threads(const CommonOptions& opts) {
  return opts.threads.value_or(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

void require_memory(const CommonOptions& opts, const io::Footprint& f) {
  io::require_memory(f, io::memory_limit(opts.max_memory_bytes));
}

void warn(const CommonOptions& opts, const std::string& message) {
  std::cerr << "silo " << opts.command << ": warning: " << message << "\n";
}

io::Config load_config(const CommonOptions& opts) {
  io::Config c = io::build_config(read_raw_config(opts));
  for (const auto& w : io::range_warnings(c)) warn(opts, w);
  return c;
}

std::optional<CommonOptions> parse_command_line(const Command& cmd, int argc, char** argv) {
  CommonOptions o;
  o.command = cmd.name;
  std::vector<std::string> configs;
  std::string out = "out", resume, write_material;
  std::uint64_t seed = 0;
  int threads = 0;
  std::string max_memory;
  // `all` parses every option, so that one a command does not take is named
  // in its refusal; `shown` is the command's own, for its --help.
  po::options_description all,
      shown(std::string("silo ") + cmd.name + " " + cmd.args + "\n  " + cmd.summary + "\n\nOptions");
  auto add = [&](unsigned bit, const char* name, const po::value_semantic* value, const char* help) {
    const auto d = boost::make_shared<po::option_description>(name, value, help);
    all.add(d);
    if (bit == 0 || (cmd.options & bit) != 0) shown.add(d);
  };
  add(0, "help,h", new po::untyped_value(true), "this help");
  add(0, "config,c", po::value<std::vector<std::string>>(&configs)->composing(),
      "config file (INI); repeatable: merged in order, a later key wins");
  add(0, "set", po::value<std::vector<std::string>>(&o.sets)->composing(),
      "override a config value: --set section.key=value (repeatable)");
  add(0, "out,o", po::value<std::string>(&out), "output directory (default out/)");
  add(kSeed, "seed", po::value<std::uint64_t>(&seed), "random seed (fixes every random choice; default 1)");
  add(kThreads, "threads", po::value<int>(&threads), "worker threads (default: all cores)");
  add(kResume, "resume", po::value<std::string>(&resume)->implicit_value(""),
      "continue from a checkpoint: --resume (the newest in --out) or --resume FILE");
  add(kNoDem, "no-dem", po::bool_switch(&o.no_dem),
      "no DEM; the calibrated CA takes compare.calibration (or is left out)");
  add(kAllowInvalid, "allow-unsettled", po::bool_switch(&o.allow_invalid),
      "exit 0 for a finished run whose result is not valid (a DEM bed that did not settle); the files "
      "still say so");
  add(kTest, "test", po::value<std::string>(&o.test),
      "the element test: oedometer | triaxial | wave | all, or a comma list");
  add(kTest, "write-material", po::value<std::string>(&write_material),
      "write the measured material as a config fragment material.ini into DIR (needs the triaxial)");
  add(0, "max-memory", po::value<std::string>(&max_memory),
      "refuse a run estimated to need more (e.g. 4GiB; default: the memory available)");
  add(0, "quiet,q", po::bool_switch(&o.quiet), "no progress or table on stdout/stderr");
  // The words after the command, for the commands that take them.
  po::positional_options_description words;
  if ((cmd.options & kArguments) != 0) {
    all.add_options()("argument", po::value<std::vector<std::string>>(&o.positional)->composing());
    words.add("argument", -1);
  }
  // An implicit value is only taken from "--resume=FILE": join "--resume FILE".
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--resume" && !args[i + 1].empty() && args[i + 1][0] != '-') {
      args[i] += "=" + args[i + 1];
      args.erase(args.begin() + std::ptrdiff_t(i) + 1);
    }
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(words).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string(e.what()) + " (see silo " + cmd.name + " --help)");
  }
  if (vm.count("help")) {
    std::cout << shown << "\n";
    print_command_keys(cmd);
    return std::nullopt;
  }
  refuse_unused_options(cmd, vm);
  if (configs.empty())
    throw InputError("--config FILE is required (see silo " + std::string(cmd.name) + " --help)");
  o.config_paths.assign(configs.begin(), configs.end());
  o.out_dir = out;
  if (vm.count("seed")) o.seed = seed;
  if (vm.count("write-material")) o.write_material = write_material;
  if (vm.count("resume")) {
    o.resume = true;
    o.resume_file = resume;
  }
  if (vm.count("max-memory")) o.max_memory_bytes = io::parse_memory_size(max_memory, "--max-memory");
  if (vm.count("threads")) {
    if (threads < 1 || threads > 1024)
      throw InputError("--threads " + std::to_string(threads) + ": must be in [1, 1024]");
    o.threads = threads;
  }
  return o;
}

}  // namespace silo::cli
