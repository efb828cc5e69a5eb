// libFuzzer harness: deposit.radii, the radius-list reader (io::parse_radius_list)
// and the [deposit] set-up it feeds (io::read_deposit_setup on a small bin).

#include "fuzz_common.hpp"
#include "silo/io/deposit_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return silo::fuzz::refusal_is_fine([&] {
    silo::io::RawConfig raw = silo::fuzz::base_config(
        "[silo]\nshape = square\nside = 0.1\nheight = 0.3\n[material]\nname = wheat\ngrain_diameter = "
        "0.005\n");
    raw.set("deposit.radii", silo::fuzz::as_text(data, size), "fuzz");
    (void)silo::io::parse_radius_list(raw, "deposit.radii");
    (void)silo::io::read_deposit_setup(silo::io::build_config(raw));
  });
}
