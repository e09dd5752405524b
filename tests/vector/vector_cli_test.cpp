// `areal-pack pack --max-svg-points N`: the SVG point limit (ParseOptions::max_points, 2^21
// by default) raised or lowered from the command line. The budget counts flattened points
// exactly (tests/svg/hostile_test.cpp: two 600-point polygons pass 1200 and fail 1199), so a
// 600-point polygon packs at N = 600 and fails at 599 with the one-line error that names the
// option; the limit changes no byte of a file that fits; 0 is a usage error. (The default
// limit: SvgHostile.TenMillionPointPathHitsTheDefaultPointLimit.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int status;
    std::string err;
};

CliRun pack(const fs::path& dir, const fs::path& svg, const fs::path& out,
            const std::string& args) {
    const fs::path err = dir / "stderr.txt";
    const std::string cmd = std::string(AREAL_PACK_EXE) + " pack -q '" + svg.string() + "' -o '" +
                            out.string() + "' " + args + " 2>'" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    std::ifstream in(err);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1,
            std::string(std::istreambuf_iterator<char>(in), {})};
}

std::string bytes_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(VectorCli, MaxSvgPointsRaisesAndLowersTheLimit) {
    const fs::path dir = fs::temp_directory_path() / ("areal_vcli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path svg = dir / "ring.svg";
    {
        std::ofstream f(svg);
        f << "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>\n<polygon "
             "points='";
        for (int i = 0; i < 600; ++i) {
            const double a = 2 * 3.14159265358979 * i / 600;
            f << 50 + 40 * std::cos(a) << ',' << 50 + 40 * std::sin(a) << ' ';
        }
        f << "'/>\n</svg>\n";
    }
    const CliRun fails = pack(dir, svg, dir / "a.areal", "--max-svg-points 599");
    EXPECT_EQ(fails.status, 1) << fails.err;
    EXPECT_NE(fails.err.find("ring.svg:2: "), std::string::npos) << fails.err;
    EXPECT_NE(fails.err.find("limit of 599 points"), std::string::npos) << fails.err;
    EXPECT_NE(fails.err.find("--max-svg-points"), std::string::npos) << fails.err;
    EXPECT_FALSE(fs::exists(dir / "a.areal"));

    // (Each run costs ~0.4 s of CPU, mostly start-up: four runs in all.)
    const CliRun fits = pack(dir, svg, dir / "b.areal", "--max-svg-points 600");
    EXPECT_EQ(fits.status, 0) << fits.err;
    const CliRun raised = pack(dir, svg, dir / "d.areal", "--max-svg-points 100000000");
    EXPECT_EQ(raised.status, 0) << raised.err;
    const std::string b = bytes_of(dir / "b.areal");
    EXPECT_GT(b.size(), 0u);
    EXPECT_EQ(bytes_of(dir / "d.areal"), b);

    const CliRun zero = pack(dir, svg, dir / "e.areal", "--max-svg-points 0");
    EXPECT_EQ(zero.status, 2) << zero.err;
    EXPECT_NE(zero.err.find("--max-svg-points"), std::string::npos) << zero.err;
    fs::remove_all(dir);
}

}  // namespace
