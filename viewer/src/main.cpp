// areal-view: parses the command line and runs a headless render, the interactive window or
// the benchmark. All the work lives in areal_view_core.
#include "cli.hpp"

int main(int argc, char** argv) { return areal::view::run_cli(argc, argv); }
