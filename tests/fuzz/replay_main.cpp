// A driver for the fuzz harnesses without libFuzzer (any compiler, the normal CI build): runs
// LLVMFuzzerTestOneInput on every file of the corpus directories given, then on `--mutations
// N` deterministic mutations of each (bit flips, random bytes, interesting 32/64-bit values,
// truncation and extension), seeded so a failure reproduces. It keeps the harnesses compiling
// and their seeds passing; the coverage-guided search is scripts/fuzz.sh's libFuzzer build.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::uint8_t> mutate(std::vector<std::uint8_t> b, std::mt19937_64& rng) {
    static const std::uint64_t INTERESTING[] = {
        0, 1, 2, 4, 16, 63, 64, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0xFFFFFFFFFFFFFFFFull};
    const int count = 1 + int(rng() % 4);
    for (int k = 0; k < count && !b.empty(); ++k) {
        const std::size_t at = std::size_t(rng() % b.size());
        switch (rng() % 5) {
            case 0: b[at] ^= std::uint8_t(1u << (rng() % 8)); break;
            case 1: b[at] = std::uint8_t(rng()); break;
            case 2:
                if (at + 4 <= b.size()) {
                    const auto v = std::uint32_t(INTERESTING[rng() % 11]);
                    std::memcpy(&b[at], &v, 4);
                }
                break;
            case 3:
                if (at + 8 <= b.size()) {
                    const std::uint64_t v = INTERESTING[rng() % 11];
                    std::memcpy(&b[at], &v, 8);
                }
                break;
            default: b.resize(std::size_t(rng() % (b.size() + 64)), 0); break;
        }
    }
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    long mutations = 0;
    std::vector<std::vector<std::uint8_t>> inputs;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--mutations" && i + 1 < argc) {
            mutations = std::atol(argv[++i]);
            continue;
        }
        std::vector<std::filesystem::path> files;
        if (std::filesystem::is_directory(arg)) {
            for (const auto& e : std::filesystem::directory_iterator(arg))
                if (e.is_regular_file()) files.push_back(e.path());
        } else {
            files.push_back(arg);
        }
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            std::ifstream in(f, std::ios::binary);
            inputs.emplace_back(std::istreambuf_iterator<char>(in),
                                std::istreambuf_iterator<char>());
        }
    }
    if (inputs.empty()) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR_OR_FILE... [--mutations N]\n", argv[0]);
        return 2;
    }
    std::mt19937_64 rng(20261215);
    long runs = 0;
    for (const auto& input : inputs) {
        LLVMFuzzerTestOneInput(input.data(), input.size());
        ++runs;
    }
    // AREAL_FUZZ_LAST=path: each mutated input is written there before it runs, so the one a
    // crash leaves behind is the reproducer.
    const char* last = std::getenv("AREAL_FUZZ_LAST");
    for (long k = 0; k < mutations; ++k) {
        const auto m = mutate(inputs[std::size_t(k) % inputs.size()], rng);
        if (last)
            std::ofstream(last, std::ios::binary)
                .write(reinterpret_cast<const char*>(m.data()), std::streamsize(m.size()));
        LLVMFuzzerTestOneInput(m.data(), m.size());
        ++runs;
    }
    std::printf("%ld inputs run, no failure\n", runs);
    return 0;
}
