// LIGGGHTS text dumps (liggghts.hpp): `dump custom` of the grains as the
// exported deck writes them, one step or more per file.

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>

#include "silo/common/error.hpp"
#include "silo/peer/liggghts.hpp"

namespace silo::peer {
namespace {

struct Lines {
  const std::string& text;
  const std::string& what;
  std::size_t pos = 0;
  int number = 0;
  bool next(std::string& line) {
    if (pos >= text.size()) return false;
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++number;
    return true;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(what + ":" + std::to_string(number) + ": " + why);
  }
  std::string expect(const std::string& prefix) {
    std::string line;
    if (!next(line)) fail("ends where '" + prefix + "' was expected");
    if (line.rfind(prefix, 0) != 0) fail("expected '" + prefix + "', got '" + line.substr(0, 60) + "'");
    return line.substr(prefix.size());
  }
  std::vector<double> numbers(std::size_t count) {
    std::string line;
    if (!next(line)) fail("ends inside a block of rows");
    std::vector<double> v;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      if (p == end) break;
      double x = 0.0;
      const auto r = std::from_chars(p, end, x);
      if (r.ec != std::errc() || !std::isfinite(x))
        fail("not a finite number in '" + line.substr(0, 60) + "'");
      v.push_back(x);
      p = r.ptr;
    }
    if (v.size() != count)
      fail(std::to_string(v.size()) + " values where the header names " + std::to_string(count));
    return v;
  }
};

std::uint64_t count_of(Lines& in, const std::string& text) {
  std::uint64_t n = 0;
  const std::string t =
      text.substr(text.find_first_not_of(' ') == std::string::npos ? 0 : text.find_first_not_of(' '));
  const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
  if (r.ec != std::errc()) in.fail("not a count: '" + text + "'");
  return n;
}

// One block's header up to its column names; returns them.
std::vector<std::string> header(Lines& in, std::uint64_t& step, std::uint64_t& rows, bool& atoms) {
  std::string line;
  step = count_of(in, (in.next(line), line));
  const std::string what = in.expect("ITEM: NUMBER OF ");
  atoms = what == "ATOMS";
  if (!atoms && what != "ENTRIES") in.fail("expected NUMBER OF ATOMS or ENTRIES, got '" + what + "'");
  in.next(line);
  rows = count_of(in, line);
  in.expect("ITEM: BOX BOUNDS");
  for (int k = 0; k < 3; ++k) in.next(line);
  const std::string cols = in.expect(atoms ? "ITEM: ATOMS" : "ITEM: ENTRIES");
  std::istringstream s(cols);
  std::vector<std::string> names;
  for (std::string w; s >> w;) names.push_back(w);
  return names;
}

template <class F>
void for_each_block(const std::string& text, const std::string& what, F&& f) {
  Lines in{text, what};
  std::string line;
  while (in.next(line)) {
    if (line.empty()) continue;
    if (line != "ITEM: TIMESTEP") in.fail("expected 'ITEM: TIMESTEP', got '" + line.substr(0, 60) + "'");
    std::uint64_t step = 0, rows = 0;
    bool atoms = false;
    const std::vector<std::string> names = header(in, step, rows, atoms);
    f(in, step, rows, atoms, names);
  }
}

std::size_t column(Lines& in, const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) in.fail("the dump has no column '" + name + "' (the exported deck dumps it)");
  return static_cast<std::size_t>(it - names.begin());
}

// mesh_forces.txt of the deck's fix ave/time: per step, each mesh's force
// (x, y, z per mesh); their sum per step.
void read_mesh_forces(const std::string& text, const std::string& what, std::map<std::uint64_t, Vec3>& out) {
  Lines in{text, what};
  std::string line;
  in.next(line);  // "# Time-averaged data for fix meshf"
  const std::string names = in.expect("# TimeStep");
  std::istringstream cols(names);
  std::size_t n = 0;
  for (std::string w; cols >> w;) ++n;
  if (n == 0 || n % 3 != 0) in.fail(std::to_string(n) + " force columns, not three per mesh");
  while (in.pos < text.size()) {
    const std::vector<double> v = in.numbers(n + 1);
    Vec3 sum(0, 0, 0);
    for (std::size_t k = 0; k < n; ++k) sum[static_cast<int>(k % 3)] += v[k + 1];
    if (!out.emplace(static_cast<std::uint64_t>(v[0]), sum).second)
      in.fail("step " + std::to_string(static_cast<std::uint64_t>(v[0])) + " is given twice");
  }
}

}  // namespace

std::vector<Snapshot> read_dumps(const std::vector<std::pair<std::string, std::string>>& files) {
  std::map<std::uint64_t, Snapshot> steps;
  std::map<std::uint64_t, Vec3> mesh_force;
  for (const auto& [what, text] : files) {
    if (text.rfind("# Time-averaged data for fix meshf", 0) == 0) {
      read_mesh_forces(text, what, mesh_force);
      continue;
    }
    for_each_block(
        text, what,
        [&](Lines& in, std::uint64_t step, std::uint64_t rows, bool atoms,
            const std::vector<std::string>& names) {
          if (!atoms)
            in.fail("a local dump (ITEM: ENTRIES): silo import reads the grain dumps, dump.atoms.*");
          if (steps.count(step)) in.fail("step " + std::to_string(step) + " is given twice");
          const char* wanted[] = {"id",
                                  "x",
                                  "y",
                                  "z",
                                  "vx",
                                  "vy",
                                  "vz",
                                  "omegax",
                                  "omegay",
                                  "omegaz",
                                  "fx",
                                  "fy",
                                  "fz",
                                  "radius",
                                  "mass",
                                  "f_force_walls[1]",
                                  "f_force_walls[2]",
                                  "f_force_walls[3]",
                                  "c_sa[1]",
                                  "c_sa[2]",
                                  "c_sa[3]",
                                  "c_sa[4]",
                                  "c_sa[5]",
                                  "c_sa[6]"};
          constexpr std::size_t kCols = sizeof wanted / sizeof wanted[0];
          std::size_t col[kCols];
          for (std::size_t k = 0; k < kCols; ++k) col[k] = column(in, names, wanted[k]);
          std::vector<std::pair<std::uint32_t, std::vector<double>>> grains;
          for (std::uint64_t r = 0; r < rows; ++r) {
            auto v = in.numbers(names.size());
            const double id = v[col[0]];
            if (!(id >= 1 && id < 4.0e9 && id == std::floor(id)))
              in.fail("grain id " + std::to_string(id) + " is not an id");
            if (!(v[col[13]] > 0 && v[col[14]] > 0)) in.fail("a grain with radius or mass <= 0");
            grains.emplace_back(static_cast<std::uint32_t>(id), std::move(v));
          }
          std::sort(grains.begin(), grains.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
          for (std::size_t k = 1; k < grains.size(); ++k)
            if (grains[k].first == grains[k - 1].first)
              in.fail("grain id " + std::to_string(grains[k].first) + " twice in step " +
                      std::to_string(step));
          Snapshot& s = steps[step];
          s.step = step;
          dem::Particles& g = s.grains;
          auto vec = [&](const std::vector<double>& v, std::size_t c0) {
            return Vec3(v[col[c0]], v[col[c0 + 1]], v[col[c0 + 2]]);
          };
          for (const auto& [id, v] : grains) {
            g.pos.push_back(vec(v, 1));
            g.vel.push_back(vec(v, 4));
            g.omega.push_back(vec(v, 7));
            g.force.push_back(vec(v, 10));
            g.torque.emplace_back(0, 0, 0);
            g.radius.push_back(v[col[13]]);
            g.mass.push_back(v[col[14]]);
            g.inv_mass.push_back(1.0 / v[col[14]]);
            g.inv_inertia.push_back(1.0 / (0.4 * v[col[14]] * v[col[13]] * v[col[13]]));
            g.id.push_back(id - 1);
            for (auto* a : {&g.diss_normal, &g.diss_tangential, &g.diss_damping, &g.work}) a->push_back(0.0);
            s.wall_force.push_back(vec(v, 15));
            // stress/atom's pair part is -(1/2) sum_j r_ij f_ij: minus silo's moment (liggghts.hpp)
            std::array<double, 6> m{};
            for (int c = 0; c < 6; ++c) m[std::size_t(c)] = -v[col[18 + std::size_t(c)]];
            s.pair_moment.push_back(m);
          }
        });
  }
  std::vector<Snapshot> out;
  for (auto& [step, s] : steps) {
    if (const auto it = mesh_force.find(step); it != mesh_force.end()) s.mesh_force_N = it->second;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace silo::peer
