#pragma once
// SILO_TARGET_CLONES("avx2", "default"): the function is compiled once per
// listed instruction set and an ifunc resolver picks one when the program
// is loaded (GCC's and clang's target_clones). Each clone computes the same
// bits (-ffp-contract=off, the same lane operations), so only the speed
// depends on the choice.
//
// Under ThreadSanitizer the compiler instruments the resolver like any
// function (a __tsan_func_entry call), and the dynamic loader runs it
// while relocating, before TSan's runtime is initialised: the program
// crashes before main (clang 14). A TSan build (tools/tsan.sh) therefore
// compiles the default version alone; its instrumentation is complete.

#if defined(__SANITIZE_THREAD__)
#define SILO_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SILO_THREAD_SANITIZER 1
#endif
#endif

#ifdef SILO_THREAD_SANITIZER
#define SILO_TARGET_CLONES(...)
#else
#define SILO_TARGET_CLONES(...) __attribute__((target_clones(__VA_ARGS__)))
#endif
