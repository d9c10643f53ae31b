// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One libFuzzer target of fuzz_targets.h, chosen at compile time: -DPMM_FUZZ_TARGET=fuzz_mesh_file
// (or fuzz_selection_file, fuzz_correspondence_file, fuzz_options). Built by scripts/fuzz.sh.

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return pmm_fuzz::PMM_FUZZ_TARGET(data, size);
}
