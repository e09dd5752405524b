// The areal-view command line (docs/VIEWER.md "Command line").
#pragma once

namespace areal::view {
int run_cli(int argc, char** argv);
}
