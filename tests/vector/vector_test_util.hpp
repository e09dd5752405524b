// Packing scenes in memory and querying them through the public runtime API.
#pragma once

#include <areal/areal.hpp>
#include <areal/packer/vector_pack.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "vector_reference.hpp"

namespace areal::vtest {

struct Packed {
    std::vector<std::uint8_t> bytes;
    std::vector<std::uint64_t> words;  // 8-byte aligned copy the texture reads in place
    std::shared_ptr<const Texture> texture;
    packer::VectorPackSummary summary;
};

inline std::unique_ptr<Packed> pack(const VectorScene& sc, packer::VectorPackOptions opt = {}) {
    auto p = std::make_unique<Packed>();
    p->bytes = packer::pack_vector_scene(sc, "test.svg", opt, &p->summary);
    p->words.assign((p->bytes.size() + 7) / 8, 0);
    std::memcpy(p->words.data(), p->bytes.data(), p->bytes.size());
    Error err;
    p->texture = Texture::open_memory(p->words.data(), p->bytes.size(), &err);
    EXPECT_TRUE(p->texture) << err.message;
    return p;
}

inline Rgba rect_integral(const Texture& t, double u0, double v0, double u1, double v1) {
    AreaIntegral out;
    Error err;
    EXPECT_EQ(t.integrate_rect(u0, v0, u1, v1, SampleOptions{}, &out, &err), Status::ok)
        << err.message;
    return out.integral;
}

inline Rgba quad_exact(const Texture& t, const std::vector<ScenePoint>& q) {
    Vec2 c[4];
    for (int i = 0; i < 4; ++i) c[i] = {q[std::size_t(i)].x, q[std::size_t(i)].y};
    QuadResult out;
    Error err;
    EXPECT_EQ(t.integrate_quad_exact(c, SampleOptions{}, &out, &err), Status::ok) << err.message;
    return out.integral;
}

/// |got - want| <= rel * |want| + abs per channel.
inline void expect_close(const Rgba& got, const Col& want, double rel, const char* what,
                         double abs = 1e-15) {
    const long double w[4] = {want.r, want.g, want.b, want.a};
    const double g[4] = {got.r, got.g, got.b, got.a};
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(g[c], double(w[c]), rel * std::fabs(double(w[c])) + abs)
            << what << " channel " << c;
}

}  // namespace areal::vtest
