// areal-view --bench: frame times and errors per sample scene and mode at 1024x768, split
// into tracing and integration, each frame's RMSE against the exact mode, in one run;
// writes bench.md and the frames as PNGs into the output folder.
#pragma once

#include <string>
#include <vector>

namespace areal::view {

int run_bench(const std::string& out_dir, const std::vector<std::string>& scenes);

}  // namespace areal::view
