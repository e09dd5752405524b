// What an opened Texture holds.
#pragma once

#include "content.hpp"
#include "mapped_file.hpp"

#include <areal/areal.hpp>
#include <areal/format/reader.hpp>

namespace areal {

struct Texture::Impl {
    detail::MappedFile file;  ///< empty for open_memory
    format::TextureView view;
    TextureInfo info;
    detail::Content content;
};

}  // namespace areal
