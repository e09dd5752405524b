// What pack_vector_scene builds before it becomes bytes or a file: the builder and the VGEO
// bytes it points into (vector_pack.cpp; vector_pack_svg.cpp writes it atomically).
#pragma once

#include "vgeo_write.hpp"

#include <areal/format/builder.hpp>
#include <areal/packer/vector_pack.hpp>

#include <memory>
#include <string>
#include <vector>

namespace areal::packer::vector {

struct PackedVector {
    SerialisedTree tree;
    std::vector<std::uint8_t> meta;  ///< the META section, when options ask for one
    std::unique_ptr<format::TextureBuilder> builder;  ///< points into tree.vgeo
};

std::unique_ptr<PackedVector> build_vector_texture(const VectorScene& scene,
                                                   const std::string& source_name,
                                                   const VectorPackOptions& options,
                                                   VectorPackSummary& summary);

}  // namespace areal::packer::vector
