// `areal-pack info` on vector files: the packed size against the RGBA8 raster of the finest
// node level and against the raster at the finest level the file was built for (the level
// its geometry is exact to). Expected levels come from the documented rule (--max-level N;
// --finest-footprint X: ceil(log2(1/X)); default 16) worked out by hand here, and expected
// ratios from the file's size on disk, not from the packer's own arithmetic.
#include <areal/packer/inspect.hpp>
#include <areal/packer/metadata.hpp>
#include <areal/packer/pack.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string ratio(double bytes, int level) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", bytes / (4.0 * std::ldexp(1.0, 2 * level)));
    return buf;
}

struct Case {
    int max_level;
    double finest_footprint;
    int expected_level;
};

TEST(VectorSizeReport, InfoComparesWithBothRasters) {
    const fs::path dir = fs::temp_directory_path() / ("areal_vsize_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path svg = dir / "disc.svg";
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' width='64' height='64'>"
                          "<circle cx='32' cy='32' r='20' fill='#336699'/></svg>";
    for (const Case& c : {Case{-1, 0, 16}, Case{12, 0, 12}, Case{-1, 1.0 / 1000, 10}}) {
        areal::packer::PackOptions o;
        o.max_level = c.max_level;
        o.finest_footprint = c.finest_footprint;
        // What areal-pack pack records (META areal.options): the report reads the level there.
        o.metadata = areal::packer::pack_metadata({areal::packer::sha256_file(svg.string())}, o);
        const fs::path out = dir / ("disc" + std::to_string(c.expected_level) + ".areal");
        areal::packer::pack_file(svg.string(), out.string(), o);
        const std::string text = areal::packer::describe_file(out.string());
        const double bytes = double(fs::file_size(out));
        // The deepest node level, as the info report's tree line states it.
        const std::size_t at = text.find("depth ");
        ASSERT_NE(at, std::string::npos) << text;
        const int depth = std::stoi(text.substr(at + 6));
        EXPECT_LE(depth, c.expected_level);
        const std::string side = std::to_string(1ull << c.expected_level);
        EXPECT_NE(text.find(ratio(bytes, depth) + "x an RGBA8 raster of " +
                            std::to_string(1ull << depth) + "x" + std::to_string(1ull << depth) +
                            " texels (one per square of the finest node level, " +
                            std::to_string(depth) + ")"),
                  std::string::npos)
            << text;
        EXPECT_NE(text.find("= " + ratio(bytes, c.expected_level) + "x an RGBA8 raster of " + side +
                            "x" + side + " texels (level " + std::to_string(c.expected_level) +
                            ", the finest the file was built"),
                  std::string::npos)
            << text;
    }
    // Without META the level is not guessed.
    const fs::path bare = dir / "bare.areal";
    areal::packer::pack_file(svg.string(), bare.string(), areal::packer::PackOptions{});
    EXPECT_NE(areal::packer::describe_file(bare.string()).find("is not recorded"),
              std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
