#include "silo/io/output.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "silo/common/error.hpp"

namespace silo::io {

void ensure_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    if (!std::filesystem::is_directory(dir, ec))
      throw InputError("--out " + dir.string() + ": exists and is not a directory");
    return;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out " + dir.string() + ": cannot create the directory (" + ec.message() + ")");
}

void write_stream_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  // The pid keeps two concurrent runs into one directory from sharing a temp file.
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + tmp.string() + " for writing");
    write(out);
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw std::runtime_error("write to " + tmp.string() + " failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  write_stream_atomic(path, [&](std::ostream& out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

std::string format_double(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

void write_profile_csv(std::ostream& out, const LayerProfile& profile) {
  out << "layer,z_m,p_v_Pa,p_h_Pa,p_w_Pa";
  for (const auto& name : profile.extra_order) out << "," << name;
  out << "\n";
  char buf[64];
  // 10 significant digits: enough for any plot or comparison, stable from run
  // to run; to_chars is several times faster than printf on large profiles.
  auto num = [&](double v) {
    buf[0] = ',';
    const auto res = std::to_chars(buf + 1, buf + sizeof buf, v, std::chars_format::general, 10);
    out.write(buf, res.ptr - buf);
  };

  for (std::size_t i = 0; i < profile.rows.size(); ++i) {
    const LayerRow& r = profile.rows[i];
    out << r.layer;
    for (double v : {r.z_m, r.p_v_Pa, r.p_h_Pa, r.p_w_Pa}) num(v);
    for (const auto& name : profile.extra_order) {
      const auto& col = profile.extra_columns.at(name);
      num(i < col.size() ? col[i] : std::nan(""));
    }
    out << "\n";
  }
}

std::string profile_csv(const LayerProfile& profile) {
  std::ostringstream out;
  write_profile_csv(out, profile);
  return out.str();
}

std::map<std::string, std::vector<double>> csv_columns(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line, cell;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    if (names.empty()) {
      while (std::getline(row, cell, ',')) names.push_back(cell);
      continue;
    }
    for (std::size_t k = 0; k < names.size() && std::getline(row, cell, ','); ++k) {
      double v = 0.0;
      const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (res.ec != std::errc() || res.ptr != cell.data() + cell.size())
        throw InputError(origin + ": column " + names[k] + ": '" + cell + "' is not a number");
      cols[names[k]].push_back(v);
    }
  }
  return cols;
}

std::map<std::string, std::vector<double>> profile_columns(const LayerProfile& profile) {
  std::map<std::string, std::vector<double>> cols = profile.extra_columns;
  for (const LayerRow& r : profile.rows) {
    cols["layer"].push_back(r.layer);
    cols["z_m"].push_back(r.z_m);
    cols["p_v_Pa"].push_back(r.p_v_Pa);
    cols["p_h_Pa"].push_back(r.p_h_Pa);
    cols["p_w_Pa"].push_back(r.p_w_Pa);
  }
  return cols;
}

void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& j) {
  write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace silo::io
