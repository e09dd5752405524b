// The runtime tests' in-memory fixture (tests/support/packed_texture_fixture.hpp) produces
// files this reader accepts, with the table SPEC.md 3.3 describes: a guard so a change on
// either side is caught here, not as a puzzling runtime test failure.
#include "format_test_util.hpp"

#include <packed_texture_fixture.hpp>

namespace areal::format::test {
namespace {

TEST(FixtureCompat, FixtureFilesReadBackExactly) {
    for (int channels = 1; channels <= 4; ++channels)
        for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 6}, std::pair{7, 1}, std::pair{13, 5}}) {
            const areal::test::Image img =
                areal::test::random_image(w, h, 77u + unsigned(channels));
            const Bytes f = areal::test::pack_bytes(img, channels);
            TextureView v;
            AlignedCopy keep;
            std::string error;
            ASSERT_TRUE(read_bytes(f, &error, &v, {}, &keep)) << error;
            ASSERT_NE(v.raster, nullptr);
            ASSERT_EQ(int(v.raster->channels), channels);
            // Each texel's stored value (a 1x1 block of the table) is within 2^-(s+1) of the
            // image's double (SPEC.md 3.3); channel 1 of a Y+A table is the image's alpha.
            const double tol = std::ldexp(1.0, -(v.raster->fraction_bits + 1));
            const std::size_t C = std::size_t(channels), row = std::size_t(w + 1) * C;
            const std::int64_t* F = v.raster_table;
            for (int j = 0; j < h; ++j)
                for (int i = 0; i < w; ++i)
                    for (int c = 0; c < channels; ++c) {
                        auto at = [&](int x, int y) {
                            return F[std::size_t(y) * row + std::size_t(x) * C + std::size_t(c)];
                        };
                        const double q = std::ldexp(
                            double(at(i + 1, j + 1) - at(i, j + 1) - at(i + 1, j) + at(i, j)),
                            -v.raster->fraction_bits);
                        const int src = channels == 2 && c == 1 ? 3 : c;
                        ASSERT_NEAR(q, img.at(i, j, src), tol) << w << "x" << h << " C" << channels;
                    }
        }
}

}  // namespace
}  // namespace areal::format::test
