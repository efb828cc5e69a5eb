#pragma once
// Output files are written whole or not at all: the content goes to a
// temporary file in the same directory, is flushed, and is renamed over the
// target (rename is atomic on POSIX within one file system). A reader never
// sees half a CSV, and a crash leaves the old file or none.

#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "silo/common/layer_profile.hpp"

namespace silo::io {

// Creates `dir` if needed; throws InputError if it cannot be created or is
// not a directory (a user mistake: a wrong --out).
void ensure_output_dir(const std::filesystem::path& dir);

// Atomic write; throws std::runtime_error on an I/O failure.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);
// The same, streaming: `write` fills the temporary file (no copy of a large
// output in memory).
void write_stream_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// CSV text of a profile: layer,z_m,p_v_Pa,p_h_Pa,p_w_Pa then the extra columns.
// Numbers with 10 significant digits (enough for any plot or comparison and
// stable from run to run).
std::string profile_csv(const LayerProfile& profile);
void write_profile_csv(std::ostream& out, const LayerProfile& profile);

// A CSV that silo wrote, as columns by name, each as long as the rows: '#'
// lines (an invalid run's mark, io/validity.hpp) are skipped. Throws
// InputError naming `origin` for a cell that is not a number.
std::map<std::string, std::vector<double>> csv_columns(const std::string& text, const std::string& origin);
// The same columns from the profile itself (what profile_csv would write).
std::map<std::string, std::vector<double>> profile_columns(const LayerProfile& profile);

void write_json_atomic(const std::filesystem::path& path, const nlohmann::json& j);

// Shortest decimal text of a double that reads back as the same double.
std::string format_double(double v);

}  // namespace silo::io
