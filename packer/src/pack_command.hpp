// `areal-pack pack`: what main() parsed, and the one call that runs it.
#pragma once

#include <areal/packer/batch.hpp>

#include <string>
#include <vector>

namespace areal::packer {

struct PackCommand {
    std::vector<std::string> inputs;
    std::string output;    ///< a file (one input) or a directory
    std::string manifest;  ///< a JSON manifest instead of / besides inputs
    std::string depfile;   ///< write a Make/Ninja depfile here
    std::string progress = "auto";
    bool quiet = false;
    PackOptions options;  ///< what every entry starts from
    BatchOptions batch;
};

/// Runs the command and returns the exit status: 0 all packed or up to date, 1 if any entry
/// failed (each has printed its one-line error, and a summary says how many), 2 for a usage
/// error.
int run_pack_command(const PackCommand& command);

}  // namespace areal::packer
