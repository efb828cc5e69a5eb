#include "silo/io/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "silo/common/bytes.hpp"
#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/output.hpp"

namespace silo::io {
namespace {

constexpr char kMagic[8] = {'S', 'I', 'L', 'O', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kByteOrder = 0x01020304;

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string file_name(const std::string& prefix, std::uint64_t step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%012llu", static_cast<unsigned long long>(step));
  return prefix + buf + ".bin";
}

// Checkpoints of `prefix` in `dir` by step.
std::map<std::uint64_t, std::filesystem::path> list_checkpoints(const std::filesystem::path& dir,
                                                                const std::string& prefix) {
  std::map<std::uint64_t, std::filesystem::path> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != prefix.size() + 16 || name.rfind(prefix, 0) != 0 || !name.ends_with(".bin")) continue;
    const std::string digits = name.substr(prefix.size(), 12);
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    out[std::stoull(digits)] = entry.path();
  }
  return out;
}

std::map<std::string, std::string> config_lines(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

}  // namespace

std::string config_fingerprint(const RawConfig& raw, std::uint64_t seed,
                               const std::vector<std::string>& exclude) {
  std::string out;
  for (const auto& [key, v] : raw.values)
    if (std::find(exclude.begin(), exclude.end(), key) == exclude.end()) out += key + " = " + v.value + "\n";
  return out + "seed = " + std::to_string(seed) + "\n";
}

std::filesystem::path write_checkpoint(const std::filesystem::path& dir, const std::string& prefix,
                                       const CheckpointFile& ck) {
  ByteWriter w;
  for (char c : kMagic) w.put(c);
  w.put(kVersion);
  w.put(kByteOrder);
  w.put(fnv1a(ck.config));
  w.put(ck.config);
  w.put(ck.step);
  w.put(ck.time_s);
  w.put(ck.payload);
  w.put(fnv1a(ck.payload));
  const auto path = dir / file_name(prefix, ck.step);
  write_file_atomic(path, w.bytes());
  const auto all = list_checkpoints(dir, prefix);
  // Keep this one and the one before it.
  std::size_t newer = 0;
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    if (it->first > ck.step) continue;
    if (++newer > 2) std::filesystem::remove(it->second);
  }
  return path;
}

CheckpointFile read_checkpoint(const std::filesystem::path& path) {
  const std::string bytes =
      read_whole_file(path, "--resume " + path.string() + ": cannot open the checkpoint");
  CheckpointFile ck;
  try {
    ByteReader r(bytes);
    for (char c : kMagic)
      if (r.get<char>() != c) throw InputError("not a silo checkpoint");
    const auto version = r.get<std::uint32_t>();
    if (version != kVersion)
      throw InputError("checkpoint format " + std::to_string(version) + ", this silo reads format " +
                       std::to_string(kVersion));
    if (r.get<std::uint32_t>() != kByteOrder) throw InputError("written on a machine of another byte order");
    const auto hash = r.get<std::uint64_t>();
    r.get(ck.config);
    if (fnv1a(ck.config) != hash) throw InputError("config hash does not match (corrupt file)");
    r.get(ck.step);
    r.get(ck.time_s);
    r.get(ck.payload);
    if (r.get<std::uint64_t>() != fnv1a(ck.payload)) throw InputError("checksum mismatch (corrupt file)");
    if (!r.at_end()) throw InputError("trailing bytes after the checksum");
  } catch (const InputError& e) {
    throw InputError("--resume " + path.string() + ": " + e.what());
  }
  return ck;
}

std::optional<std::filesystem::path> newest_checkpoint(const std::filesystem::path& dir,
                                                       const std::string& prefix) {
  const auto all = list_checkpoints(dir, prefix);
  if (all.empty()) return std::nullopt;
  return all.rbegin()->second;
}

std::vector<ConfigChange> config_changes(const CheckpointFile& ck, const std::string& config) {
  std::vector<ConfigChange> out;
  if (ck.config == config) return out;
  const auto was = config_lines(ck.config);
  const auto now = config_lines(config);
  std::map<std::string, std::pair<std::string, std::string>> diff;
  for (const auto& [k, v] : was)
    if (!now.count(k) || now.at(k) != v) diff[k] = {v, now.count(k) ? now.at(k) : "(absent)"};
  for (const auto& [k, v] : now)
    if (!was.count(k)) diff[k] = {"(absent)", v};
  for (const auto& [k, v] : diff) out.push_back({k, v.first, v.second});
  return out;
}

void refuse_changes(const std::filesystem::path& file, const std::vector<ConfigChange>& refused,
                    const std::string& why) {
  if (refused.empty()) return;
  std::string list;
  int shown = 0;
  for (const ConfigChange& c : refused) {
    if (shown++ == 4) {
      list += "; ...";
      break;
    }
    list += (list.empty() ? "" : "; ") + c.key + " = " + c.was + " there, " + c.now + " here";
  }
  throw InputError("--resume: " + file.string() + " was written for another config: " + list + " (" + why +
                   ")");
}

void require_same_config(const std::filesystem::path& file, const CheckpointFile& ck,
                         const std::string& config) {
  refuse_changes(file, config_changes(ck, config), "a resume needs the same config and --seed");
}

}  // namespace silo::io
