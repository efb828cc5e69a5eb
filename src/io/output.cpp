#include "silo/io/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <ext/stdio_filebuf.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "silo/common/error.hpp"

namespace silo::io {

namespace {

[[noreturn]] void fail_errno(const std::string& what, int err) {
  throw std::runtime_error(what + ": " + std::strerror(err));
}

// An unnamed file in `dir` (O_TMPFILE): a process killed while writing it
// leaves nothing behind. -1 where the file system cannot make one.
int open_unnamed(const std::filesystem::path& dir) {
#ifdef O_TMPFILE
  return ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
#else
  (void)dir;
  errno = EOPNOTSUPP;
  return -1;
#endif
}

// Whether open_unnamed failed because the file system has no O_TMPFILE (then
// a named temporary file does), not because the directory is unwritable.
bool no_unnamed_files(int err) { return err == EOPNOTSUPP || err == EISDIR || err == EINVAL; }

// Gives the unnamed file `fd` the name `name` (which must not exist).
int link_unnamed(int fd, const std::filesystem::path& name) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
#ifdef AT_EMPTY_PATH
  if (errno == ENOENT && ::linkat(fd, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0) return 0;
#endif
  return -1;
}

std::filesystem::path temp_name(const std::filesystem::path& path) {
  // The pid keeps two concurrent runs into one directory from sharing a name.
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

// Writes everything `write` puts into the stream to `fd`, then closes it;
// throws naming `shown` on a short write (disk full, file size limit).
void write_fd(int fd, const std::string& shown, const std::function<void(std::ostream&)>& write) {
  int err = 0;
  {
    __gnu_cxx::stdio_filebuf<char> buf(fd, std::ios::out | std::ios::binary, 1 << 16);
    std::ostream out(&buf);
    write(out);
    out.flush();
    if (!out) err = errno ? errno : EIO;
  }  // the filebuf closes fd
  if (err) fail_errno("write to " + shown + " failed", err);
}

}  // namespace

void ensure_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    if (!std::filesystem::is_directory(dir, ec))
      throw InputError("--out " + dir.string() + ": exists and is not a directory");
  } else {
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw std::runtime_error("--out " + dir.string() + ": cannot create the directory (" + ec.message() +
                               ")");
  }
  // Found now, not after an hour of DEM: the directory takes a file.
  int fd = open_unnamed(dir);
  if (fd < 0 && no_unnamed_files(errno)) {
    const std::filesystem::path probe = temp_name(dir / ".silo-probe");
    fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) ::unlink(probe.c_str());
  }
  if (fd < 0) fail_errno("--out " + dir.string() + ": cannot write a file there", errno);
  ::close(fd);
}

void write_stream_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::filesystem::path tmp = temp_name(path);
  errno = 0;
  const int fd = open_unnamed(dir);
  if (fd >= 0) {
    // Unnamed until whole: linked straight to the target where there is none
    // (atomic, fails if one appeared), else to the temporary name and renamed
    // over the target; only a kill between those two calls leaves the
    // temporary name, and then with the whole content.
    const int dup_fd = ::dup(fd);
    if (dup_fd < 0) {
      const int err = errno;
      ::close(fd);
      fail_errno("cannot write " + path.string(), err);
    }
    try {
      write_fd(fd, path.string(), write);
    } catch (...) {
      ::close(dup_fd);
      throw;
    }
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    const int linked = link_unnamed(dup_fd, exists ? tmp : path);
    const int err = errno;
    ::close(dup_fd);
    if (linked != 0) fail_errno("cannot name " + path.string(), err);
    if (!exists) return;
  } else {
    if (!no_unnamed_files(errno)) fail_errno("cannot write " + path.string(), errno);
    const int named = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (named < 0) fail_errno("cannot open " + tmp.string() + " for writing", errno);
    try {
      write_fd(named, tmp.string(), write);
    } catch (...) {
      ::unlink(tmp.c_str());
      throw;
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
