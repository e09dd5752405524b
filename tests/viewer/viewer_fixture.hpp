// Test support for the viewer: scenes built in code with textures packed in memory by the
// format writer (tests/support/packed_texture_fixture.hpp), so the tests need neither the
// packer nor image files, and every texel value is known exactly.
#pragma once

#include "packed_texture_fixture.hpp"
#include "render.hpp"
#include "scene.hpp"
#include "textures.hpp"
#include "tracer.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace areal::view::test {

/// A scene under construction plus the textures it uses.
struct TestScene {
    SceneDescription scene;
    std::vector<areal::test::PackedTexture> textures;
    std::vector<TriangleMesh> meshes;

    int add_texture(const areal::test::Image& img) {
        textures.push_back(areal::test::make_texture(img));
        scene.textures.push_back(TextureSource{"memory", true, "/textures"});
        return int(textures.size() - 1);
    }
    SceneObject& add(PrimitiveKind kind, int texture, const Affine3& to_world = {}) {
        SceneObject o;
        o.kind = kind;
        o.texture = texture;
        o.to_world = to_world;
        o.to_object = to_world.inverse();
        o.mapping = kind == PrimitiveKind::sphere     ? Mapping::spherical
                    : kind == PrimitiveKind::cylinder ? Mapping::cylindrical
                    : kind == PrimitiveKind::mesh     ? Mapping::uv
                                                      : Mapping::planar;
        o.pointer = "/objects/" + std::to_string(scene.objects.size());
        scene.objects.push_back(o);
        meshes.resize(scene.objects.size());
        return scene.objects.back();
    }
};

/// The tracer, textures and renderer of a TestScene (which must outlive it).
struct Rig {
    std::unique_ptr<Tracer> tracer;
    std::unique_ptr<TextureSet> textures;
    std::unique_ptr<Renderer> renderer;

    explicit Rig(const TestScene& t) {
        tracer = std::make_unique<Tracer>(t.scene, t.meshes);
        textures = std::make_unique<TextureSet>(t.scene);
        for (std::size_t i = 0; i < t.textures.size(); ++i)
            textures->set(int(i), t.textures[i].texture);
        renderer = std::make_unique<Renderer>(t.scene, *tracer, *textures);
    }
    Frame render(const Camera& cam, const RenderOptions& o) const {
        Frame f;
        renderer->render(cam, o, &f);
        return f;
    }
};

/// A W x H image from a colour function of the texel centre (u, v) in [0, 1)^2, alpha 1.
inline areal::test::Image image_of(int w, int h,
                                   const std::function<void(double, double, double*)>& f) {
    areal::test::Image img(w, h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            double rgb[3];
            f((i + 0.5) / w, (j + 0.5) / h, rgb);
            for (int c = 0; c < 3; ++c) img.at(i, j, c) = rgb[c];
            img.at(i, j, 3) = 1;
        }
    return img;
}

inline areal::test::Image uniform_image(double r, double g, double b) {
    return image_of(4, 4, [&](double, double, double* c) { c[0] = r, c[1] = g, c[2] = b; });
}

inline areal::test::Image checker_image(int n, int squares) {
    return image_of(n, n, [&](double u, double v, double* c) {
        const int k = (int(u * squares) + int(v * squares)) % 2;
        c[0] = c[1] = c[2] = k ? 0.9 : 0.1;
    });
}

}  // namespace areal::view::test
