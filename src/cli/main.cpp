// silo: loads of granular solids on silo walls and floors.
// Exit status: 0 success, 2 bad input (config, file, value), 3 finished but
// the result is not valid (io/validity.hpp), 1 anything else.

#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "cli.hpp"
#include "mpi_team.hpp"
#include "silo/common/error.hpp"

#ifndef SILO_VERSION
#define SILO_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  using namespace silo::cli;
  // A file size limit (ulimit -f) then fails the write with EFBIG, which the
  // atomic writer reports (exit 1, no file), instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  const MpiSession mpi(argc, argv);
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_main_help();
    return argc < 2 ? 2 : 0;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::cout << "silo " << SILO_VERSION << "\n";
    return 0;
  }
  const Command* cmd = nullptr;
  for (const auto& c : commands())
    if (c.name == std::string(argv[1])) cmd = &c;
  if (!cmd) {
    std::cerr << "silo: unknown command '" << argv[1] << "'; commands are:";
    for (const auto& c : commands()) std::cerr << " " << c.name;
    std::cerr << "\n(see silo --help)\n";
    return 2;
  }
  // Under mpirun every rank parses the same input and meets the same bad
  // input: rank 0 alone reports it; a failure of another kind may be one
  // rank's own, so every rank reports its own. Either way all ranks end
  // together (mpi_abort), none left waiting for the others.
  const bool speaks = mpi_rank() == 0;
  const auto fail = [&](int code) {
    if (mpi_ranks() > 1) mpi_abort(code);
    return code;
  };
  try {
    auto opts = parse_command_line(*cmd, argc - 1, argv + 1);
    if (!opts) return 0;
    if (mpi_ranks() > 1 && cmd->name != std::string("ensemble"))
      throw silo::InputError(std::string("only silo ensemble shares its work over MPI ranks; run silo ") +
                             cmd->name + " without mpirun (or with -np 1)");
    if (!speaks) opts->quiet = true;
    return cmd->run(*opts);
  } catch (const silo::InputError& e) {
    if (speaks) std::cerr << "silo " << cmd->name << ": error: " << e.what() << "\n";
    return fail(2);
  } catch (const std::exception& e) {
    std::cerr << "silo " << cmd->name << (speaks ? "" : " (rank " + std::to_string(mpi_rank()) + ")")
              << ": failed: " << e.what() << "\n";
    return fail(1);
  }
}
