// libFuzzer harness for the SVG front end (packer/src/svg): any bytes must either parse
// into a scene or fail with PackError; never crash, hang or exhaust memory. Small limits
// keep each run fast (the limits themselves are tested in tests/svg/hostile_test.cpp).
//
// Build (clang): clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined
//   -Ipacker/include tests/fuzz/svg_parse_fuzz.cpp <areal_packer built with the same flags>
//   -lpugixml ...; seed corpus: tests/data/svg/*.svg. Without libFuzzer, define
//   AREAL_FUZZ_REPLAY_MAIN to get a main() that replays the files named on the command line.
#include <areal/packer/pack.hpp>
#include <areal/packer/svg.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    areal::packer::svg::ParseOptions options;
    options.max_points = 1u << 18;
    options.max_use_instances = 1u << 12;
    options.flatten_tolerance = 1e-3;
    try {
        const areal::packer::VectorScene scene = areal::packer::svg::parse_string(
            std::string(reinterpret_cast<const char*>(data), size), "fuzz.svg", options);
        // The contract's invariants (vector_scene.hpp).
        if (scene.layers.empty()) __builtin_trap();
        for (const areal::packer::SceneShape& s : scene.shapes)
            for (const areal::packer::SceneRing& r : s.rings)
                for (const areal::packer::ScenePoint& p : r)
                    if (!(p.x == p.x) || !(p.y == p.y)) __builtin_trap();
    } catch (const areal::packer::PackError&) {}
    return 0;
}

#ifdef AREAL_FUZZ_REPLAY_MAIN
#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::ifstream in(argv[i], std::ios::binary);
        std::stringstream buffer;
        buffer << in.rdbuf();
        const std::string bytes = buffer.str();
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        std::cout << argv[i] << ": ok\n";
    }
    return 0;
}
#endif
