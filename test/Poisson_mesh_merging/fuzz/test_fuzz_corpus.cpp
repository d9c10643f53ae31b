// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs every fuzz target of fuzz_targets.h on its corpus (test/Poisson_mesh_merging/fuzz/corpus/
// <target>/: the seeds and every input that the fuzzers found failing once). A failing input
// aborts, so the test fails; it also fails if a corpus is missing or empty.
// Usage: test_fuzz_corpus CORPUS_DIR

#include "fuzz_targets.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

int main(int argc, char** argv)
{
  if(argc != 2) {
    std::cerr << "usage: test_fuzz_corpus CORPUS_DIR\n";
    return 2;
  }
  struct Target { const char* name; int (*run)(const std::uint8_t*, std::size_t); };
  const Target targets[] = {{"mesh_file", pmm_fuzz::fuzz_mesh_file},
                            {"selection_file", pmm_fuzz::fuzz_selection_file},
                            {"correspondence_file", pmm_fuzz::fuzz_correspondence_file},
                            {"options", pmm_fuzz::fuzz_options}};
  int status = 0;
  for(const Target& t : targets) {
    const std::filesystem::path dir = std::filesystem::path(argv[1]) / t.name;
    std::size_t n = 0;
    std::error_code ec;
    for(const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      t.run(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
      ++n;
    }
    std::cout << t.name << ": " << n << " inputs run\n";
    if(n == 0) {
      std::cerr << "no corpus in " << dir << "\n";
      status = 1;
    }
  }
  return status;
}
