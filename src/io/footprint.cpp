#include "silo/io/footprint.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "silo/ca/automaton.hpp"
#include "silo/ca/lattice.hpp"
#include "silo/common/layer_profile.hpp"
#include "silo/common/text.hpp"
#include "silo/dem/contact_law.hpp"

namespace silo::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The estimates count element sizes and multiply by this for the allocator
// and the arrays not counted (tools/memory_check.sh measures the rest).
constexpr double kSlack = 1.1;

std::string sci(double v) { return number_text(v, 3); }

// First number of a /proc or /sys file's line that starts with `prefix`
// (the whole file for an empty prefix); nullopt when absent or "max".
std::optional<double> read_number(const char* path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, prefix.size(), prefix) != 0) continue;
    std::istringstream s(line.substr(prefix.size()));
    double v = 0.0;
    if (s >> v) return v;
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

double parse_memory_size(const std::string& text, const std::string& origin) {
  const auto bad = [&](const std::string& why) {
    return InputError(origin + " '" + text + "': " + why +
                      " (a size such as 2GiB, 512M, 1.5e9; K/M/G/T are powers of 1024, kB/MB/GB/TB of 1000)");
  };
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw bad("not a size");
  }
  std::string unit;
  for (std::size_t i = used; i < text.size(); ++i)
    if (!std::isspace(static_cast<unsigned char>(text[i]))) unit += text[i];
  static const std::pair<const char*, double> units[] = {
      {"", 1.0},       {"B", 1.0},    {"K", 0x1p10},   {"KiB", 0x1p10}, {"kB", 1e3},
      {"KB", 1e3},     {"M", 0x1p20}, {"MiB", 0x1p20}, {"MB", 1e6},     {"G", 0x1p30},
      {"GiB", 0x1p30}, {"GB", 1e9},   {"T", 0x1p40},   {"TiB", 0x1p40}, {"TB", 1e12}};
  const auto it =
      std::find_if(std::begin(units), std::end(units), [&](const auto& u) { return unit == u.first; });
  if (it == std::end(units)) throw bad("unknown unit '" + unit + "'");
  if (!std::isfinite(v) || v <= 0.0) throw bad("must be a positive size");
  return v * it->second;
}

std::string format_bytes(double bytes) {
  const char* names[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int k = 0;
  while (bytes >= 1024.0 && k < 5) {
    bytes /= 1024.0;
    ++k;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, k == 0 ? "%.0f %s" : "%.3g %s", bytes, names[k]);
  return buf;
}

MemoryLimit memory_limit(std::optional<double> max_memory_bytes) {
  MemoryLimit lim{kInf, ""};
  const auto take = [&](double bytes, const std::string& source) {
    if (bytes < lim.bytes) lim = {bytes, source};
  };
  if (const auto kb = read_number("/proc/meminfo", "MemAvailable:"))
    take(*kb * 1024.0,
         "the memory available on this machine (MemAvailable, " + format_bytes(*kb * 1024.0) + ")");
  const auto cg_max = read_number("/sys/fs/cgroup/memory.max", "");
  const auto cg_now = read_number("/sys/fs/cgroup/memory.current", "");
  if (cg_max && cg_now)
    take(*cg_max - *cg_now, "the cgroup's memory.max less its use (" + format_bytes(*cg_max - *cg_now) + ")");
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    const double vm = read_number("/proc/self/status", "VmSize:").value_or(0.0) * 1024.0;
    const double room = static_cast<double>(as.rlim_cur) - vm;
    take(room, "the address-space limit (ulimit -v) less this process's size (" + format_bytes(room) + ")");
  }
  if (max_memory_bytes) take(*max_memory_bytes, "--max-memory " + format_bytes(*max_memory_bytes));
  return lim;
}

void require_memory(const Footprint& f, const MemoryLimit& limit) {
  if (f.bytes <= limit.bytes) return;
  throw InputError(f.model + " needs about " + format_bytes(f.bytes) + " (" + f.detail + "); at most " +
                   format_bytes(std::max(0.0, limit.bytes)) + " may be used: " + limit.source + ". " +
                   f.remedy);
}

Footprint ca_footprint(const Config& c, const CaSetup& s, const EnsembleSetup* ensemble, int threads) {
  const double d = c.material.grain_diameter_m;
  // Material sites of a layer: the section over a hexagonal site's area
  // (sqrt 3 / 2 d^2), and the rows' ends along the wall.
  const double area = c.silo.section.area_m2();
  const double perimeter = c.silo.section.perimeter_m();
  const double sites = area / (std::sqrt(3.0) / 2.0 * d * d) + perimeter / d;
  const double boundary = 2.0 * perimeter / d;  // within a grain of the wall, per phase
  const double layers = std::max(1, s.params.layers);
  // The lattice: three phases of positions and material flags, boundary
  // sites, the six-support stencil where asked.
  double lattice_B = 3.0 * (sizeof(Vec2) + 1.0) * sites + 3.0 * sizeof(ca::BoundarySite) * boundary;
  if (s.supports == 6) lattice_B += 3.0 * sizeof(ca::SixSite) * sites;
  // A sweep: two layers of x, y, z loads, and a heap's appearance order.
  const double sweep_B = (2.0 * 3.0 * sizeof(double) +
                          (s.params.surface == ca::Surface::heap ? 3.0 * sizeof(std::int32_t) : 0.0)) *
                         sites;
  // A run's result: its layers and, for one run, the floor's loads.
  const double row_B = sizeof(ca::CaLayerResult) + sizeof(LayerRow) + 16.0 * sizeof(double);
  const double run_B = layers * row_B;
  Footprint f;
  f.model = ensemble ? "the ensemble" : "the lattice automaton";
  f.remedy =
      "A coarser " + describe(c.raw, "material.grain_diameter") + " or a smaller section reduces the lattice";
  const std::string lattice_text = sci(sites) + " sites a layer x (" + sci(lattice_B / sites) +
                                   " B lattice + " + sci(sweep_B / sites) + " B a sweep";
  if (!ensemble) {
    const double floor_B = 2.0 * sizeof(ca::FloorLoad) * sites;  // grown by push_back: the last copy
    f.bytes = kSlack * (lattice_B + sweep_B + run_B + floor_B);
    f.detail = lattice_text + " + " + sci(floor_B / sites) + " B floor loads), " + sci(layers) + " layers";
    f.remedy += "; fewer ca.layers shortens the profile.";
    return f;
  }
  const double batch = 4.0 * threads;  // ensemble.cpp: results awaiting the ordered merge
  const double kept = std::min<double>(ensemble->runs, ensemble->exact_runs);
  const double stats_B = 3.0 * layers * kept * sizeof(double);  // exact quantiles keep every value
  f.bytes = kSlack * (lattice_B + threads * (sweep_B + run_B) + batch * run_B + stats_B);
  f.detail = lattice_text + ") on " + std::to_string(threads) + " threads, and " + sci(layers) +
             " layers x " + sci(kept) + " runs x 3 quantities x 8 B of exact quantiles (" +
             format_bytes(kSlack * stats_B) + ")";
  f.remedy += "; fewer " + describe(c.raw, "ensemble.runs") + " or a smaller " +
              describe(c.raw, "ensemble.exact_runs") +
              " (quantiles from a sketch beyond it) shrinks the statistics.";
  return f;
}

Footprint deposit_footprint(const Config& c, const DepositSetup& s) {
  const auto& p = s.params;
  // The run stops at the fill height: a random packing (0.64 at most) of the
  // grains' mean volume bounds what is placed.
  const double fits =
      c.silo.section.area_m2() * std::min(c.silo.height_m, p.fill_height_m) * 0.64 / p.mean_volume_m3();
  const double grains = std::min(static_cast<double>(p.grains), std::ceil(fits));
  // Fixed wall spheres line the wall to the fill height, one a diameter.
  const double r_min = p.min_radius_m();
  const double height = std::min(c.silo.height_m, p.fill_height_m);
  const double wall = p.wall == deposit::WallModel::spheres
                          ? c.silo.section.perimeter_m() / (2.0 * r_min) * height / (2.0 * r_min)
                          : 0.0;
  // Per sphere: centre, radius, wall flag, supports (packing.hpp); its load,
  // support forces and flags (forces.hpp); the cell grid's link; the wall
  // or floor load of the spheres that take one.
  const double sphere_B = 4.0 * sizeof(double) + 1.0 + 3.0 * sizeof(std::int32_t) + 1.0 +
                          4.0 * sizeof(double) + 3.0 * 3.0 * sizeof(double) + 2.0 + sizeof(std::int32_t);
  Footprint f;
  f.model = "the deposition";
  f.bytes = kSlack * sphere_B * (grains + wall);
  f.detail = sci(grains) + " grains and " + sci(wall) + " wall spheres x " + sci(sphere_B) + " B";
  f.remedy = "Fewer " + describe(c.raw, "deposit.grains") + ", a lower " +
             describe(c.raw, "deposit.fill_height") + " or coarser grains reduce it.";
  return f;
}

Footprint dem_footprint(const Config& c, const dem::DemParams& p) {
  const RadiusDistribution sizes = dem::grain_sizes(p, c.material.grain_diameter_m);
  const double grains = static_cast<double>(p.grains);
  const double r_max = sizes.max_radius_m(), r_min = sizes.min_radius_m();
  const double skin = p.skin_m.value_or(c.material.grain_diameter_m / 2.0);
  // Verlet entries (half list) per grain: the grains of a random close
  // packing (0.64) in the shell between contact and the largest cut-off
  // around the smallest grain.
  const double cut = 2.0 * r_max + skin;
  const double entries = std::max(6.0, 0.5 * 0.64 * (std::pow(cut / r_min, 3.0) - 1.0));
  const double entry_B =
      sizeof(std::uint32_t) + 3.0 * sizeof(Vec3) + 1.0 + sizeof(std::uint32_t) +
      (sizes.radii.size() > 1 || sizes.r_max_m > sizes.r_min_m ? sizeof(dem::PairConstants) : 0.0);
  // The rebuild's saved history (key, slot, xi) is alive beside the list.
  const double rebuild_B = 2.0 * sizeof(std::uint32_t) + sizeof(Vec3);
  // Per grain: the state (particles.hpp: 5 vectors, 4 scalars, id, the
  // ledger's 4), the list's offsets and positions at the last build, half a
  // wall contact on average (facet, history, force, point), the
  // measurement's moment, energy and counts, and the sort's keys at a build.
  const double grain_B = 5.0 * sizeof(Vec3) + 8.0 * sizeof(double) + sizeof(std::uint32_t) +
                         3.0 * sizeof(std::uint32_t) + sizeof(Vec3) +
                         0.5 * (sizeof(std::uint32_t) + 3.0 * sizeof(Vec3)) + 6.0 * sizeof(double) +
                         sizeof(std::uint32_t) + 2.0 * sizeof(std::uint32_t);
  // The cell grid over the silo's bounding box: a start per cell.
  const Vec2 lo = c.silo.section.bbox_min(), hi = c.silo.section.bbox_max();
  const double cell = std::max(cut, 1e-12);
  const double cells = std::ceil((hi.x() - lo.x()) / cell + 2.0) * std::ceil((hi.y() - lo.y()) / cell + 2.0) *
                       std::ceil((c.silo.height_m + c.silo.hopper_height_m) / cell + 2.0);
  Footprint f;
  f.model = "the DEM";
  // The lists are sized exactly at each build (neighbours.cpp, fill_tight).
  f.bytes =
      kSlack * (grains * (grain_B + entries * (entry_B + rebuild_B)) + 2.0 * cells * sizeof(std::uint32_t));
  f.detail = sci(grains) + " grains x (" + sci(grain_B) + " B + " + sci(entries) + " neighbour entries x " +
             sci(entry_B + rebuild_B) + " B), " + sci(cells) + " cells";
  f.remedy = "Fewer " + describe(c.raw, "dem.grains") + " (or compare.dem_grains for compare) reduces it.";
  return f;
}

}  // namespace silo::io
