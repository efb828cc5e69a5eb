// libFuzzer harness: a config file's text through the INI reader
// (cli::merge_config_text, what --config FILE calls) and the typed build.

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return silo::fuzz::refusal_is_fine([&] {
    silo::io::RawConfig raw;
    silo::cli::merge_config_text(raw, silo::fuzz::as_text(data, size), "fuzz.ini");
    silo::fuzz::build_everything(raw);
  });
}
