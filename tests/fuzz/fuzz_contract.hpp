#pragma once
// The contract of every fuzz harness: an InputError (the project's refusal
// of bad input) is an accepted outcome; a crash, a sanitizer report, a hang
// or any other exception is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "silo/common/error.hpp"

namespace silo::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `f`; an InputError (the project's bad-input refusal) is fine, any
// other exception escapes to libFuzzer (or the replay test) as a failure.
template <class F>
int refusal_is_fine(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace silo::fuzz
