// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command-line program `poisson_mesh_merge`: one subcommand per pipeline step (see
// doc/Poisson_mesh_merging). Exit codes: 0 success, 1 bad input, 2 bad usage,
// 3 an internal error (a failure that is not the input's: please report it).

#include "cli/common.h"
#include "cli/boundary.h"
#include "cli/correspondence.h"
#include "cli/merge.h"
#include "cli/select.h"
#include "cli/solver_threads.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <string>

namespace {

#ifdef __linux__
__attribute__((section(".preinit_array"), used)) void (*const run_before_libraries)(int, char**, char**) =
  &pmm_cli::limit_openmp_threads_before_libraries;
#endif

struct Subcommand
{
  const char* name;
  int (*run)(const pmm_cli::Arguments&);
  const char* (*usage)();
  std::set<std::string> flags;
};

const Subcommand subcommands[] = {
  {"boundary", pmm_cli::run_boundary, pmm_cli::boundary_usage, {"--quiet"}},
  {"correspondence", pmm_cli::run_correspondence, pmm_cli::correspondence_usage, {"--quiet"}},
  {"demo", pmm_cli::run_demo, pmm_cli::demo_usage, {"--quiet"}},
  {"merge", pmm_cli::run_merge, pmm_cli::merge_usage, {"--quiet"}},
  {"select", pmm_cli::run_select, pmm_cli::select_usage, {"--quiet"}},
};

void print_usage(std::ostream& os)
{
  os << "usage: poisson_mesh_merge SUBCOMMAND [options]\n\n";
  for(const Subcommand& s : subcommands) os << s.usage() << "\n\n";
}

} // namespace

int main(int argc, char** argv)
{
  pmm_cli::limit_openmp_threads(argv);
  pmm_cli::use_single_threaded_blas();
  pmm_cli::keep_freed_memory();
  if(argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  for(const Subcommand& s : subcommands) {
    if(std::strcmp(argv[1], s.name)) continue;
    try {
      const pmm_cli::Arguments args(argc, argv, 2, s.flags);
      if(args.wants_help()) {
        std::cout << "usage: " << s.usage() << "\n";
        return 0;
      }
      pmm_cli::Progress_log::instance().set_quiet(args.has("--quiet"));
      return s.run(args);
    } catch(const pmm_cli::Usage_error& e) {
      std::cerr << "poisson_mesh_merge " << s.name << ": " << e.what() << "\nusage: " << s.usage() << "\n";
      return 2;
    } catch(const CGAL::Poisson_mesh_merging::Invalid_input& e) { // the input's fault: what to change
      std::cerr << "poisson_mesh_merge " << s.name << ": error: " << e.what() << "\n";
      return 1;
    } catch(const std::bad_alloc&) {
      std::cerr << "poisson_mesh_merge " << s.name << ": internal error: out of memory\n";
      return 3;
    } catch(const std::exception& e) { // a failure that is not the user's input: say so
      std::cerr << "poisson_mesh_merge " << s.name << ": " << e.what()
                << (dynamic_cast<const CGAL::Poisson_mesh_merging::Internal_error*>(&e) ? "" : " (internal error)")
                << "\nThis is not a problem of the input: please report it with the command line and the files.\n";
      return 3;
    }
  }
  std::cerr << "poisson_mesh_merge: unknown subcommand '" << argv[1] << "'\n";
  print_usage(std::cerr);
  return 2;
}
