// libFuzzer harness: each line of the input one --set option
// (cli::apply_set) over a valid config, then the typed build.

#include <sstream>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return silo::fuzz::refusal_is_fine([&] {
    silo::io::RawConfig raw = silo::fuzz::base_config(
        "[silo]\nshape = circle\ndiameter = 6\nheight = 24\n[material]\nname = wheat\ngrain_diameter = "
        "0.005\n");
    std::istringstream lines(silo::fuzz::as_text(data, size));
    for (std::string line; std::getline(lines, line);) silo::cli::apply_set(raw, line);
    silo::fuzz::build_everything(raw);
  });
}
