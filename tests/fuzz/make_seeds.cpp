// Writes the fuzz harnesses' seed corpora (tests/fuzz/corpus): the valid textures of
// fuzz_textures.hpp for the reader, a few query inputs (one per texture and mode family),
// and small images of each format OpenImageIO reads for the importer (first byte: the
// extension index of fuzz_import.cpp). Usage: fuzz_make_seeds CORPUS_DIR.
#include "fuzz_textures.hpp"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const std::vector<std::uint8_t>& b) {
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

std::vector<std::uint8_t> image_bytes(const std::string& ext, int w, int h, int c,
                                      OIIO::TypeDesc type) {
    const fs::path tmp = fs::temp_directory_path() / ("areal-seed" + ext);
    OIIO::ImageSpec spec(w, h, c, type);
    if (c == 4) spec.alpha_channel = 3;
    std::vector<float> pixels(std::size_t(w * h * c));
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = float(i % 7) / 6.0f;
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out || !out->open(tmp.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close()) {
        std::fprintf(stderr, "cannot write %s\n", tmp.c_str());
        std::exit(1);
    }
    std::ifstream in(tmp, std::ios::binary);
    std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
    fs::remove(tmp);
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
        return 2;
    }
    const fs::path root = argv[1];
    for (const char* d : {"reader", "query", "import"}) fs::create_directories(root / d);
    const auto textures = areal::fuzz::seed_textures();
    for (std::size_t i = 0; i < textures.size(); ++i)
        write(root / "reader" / ("texture" + std::to_string(i) + ".areal"), textures[i]);
    // Query inputs: texture, modes, limits, coordinate mode, then corners (small integers
    // over 2^-4: a quad across a tile border, a bow-tie, a thin sliver; raw doubles: one
    // subnormal quad, the issue's).
    for (std::uint8_t t = 0; t < textures.size(); ++t) {
        write(root / "query" / ("border" + std::to_string(t)),
              {t,    0x21, 0,  8, 0xF0, 0xFF, 0xF8, 0xFF, 20, 0,
               0xFC, 0xFF, 22, 0, 18,   0,    0xF4, 0xFF, 16, 0});
        write(root / "query" / ("bowtie" + std::to_string(t)),
              {t, 0x25, 0, 8, 0, 0, 0, 0, 16, 0, 16, 0, 16, 0, 0, 0, 0, 0, 16, 0});
    }
    std::vector<std::uint8_t> subnormal = {0, 0x01, 0, 1};
    const double corners[8] = {1e-310, 0, 3.5, 1e-309, 1e-309, 3.5, 0, 8};
    for (double d : corners) {
        std::uint8_t b[8];
        std::memcpy(b, &d, 8);
        subnormal.insert(subnormal.end(), b, b + 8);
    }
    subnormal[1] = 0x60;  // delta 0.5 (index 3), periodic, cover allowed
    write(root / "query" / "subnormal", subnormal);
    // Import seeds: first byte selects the extension in fuzz_import.cpp's table.
    struct Image {
        std::uint8_t index;
        const char* ext;
        int c;
        OIIO::TypeDesc type;
    };
    for (const Image& im :
         {Image{0, ".png", 4, OIIO::TypeDesc::UINT8}, Image{0, ".png", 1, OIIO::TypeDesc::UINT16},
          Image{1, ".jpg", 3, OIIO::TypeDesc::UINT8}, Image{2, ".tif", 2, OIIO::TypeDesc::UINT16},
          Image{3, ".exr", 4, OIIO::TypeDesc::HALF}, Image{4, ".tga", 3, OIIO::TypeDesc::UINT8},
          Image{5, ".bmp", 3, OIIO::TypeDesc::UINT8}, Image{6, ".hdr", 3, OIIO::TypeDesc::FLOAT},
          Image{7, ".pnm", 3, OIIO::TypeDesc::UINT8}}) {
        std::vector<std::uint8_t> b = {im.index};
        const auto body = image_bytes(im.ext, 5, 3, im.c, im.type);
        b.insert(b.end(), body.begin(), body.end());
        write(root / "import" / (std::string("image") + im.ext + "-" + std::to_string(im.c) + "ch"),
              b);
    }
    std::printf("seeds written to %s\n", root.c_str());
    return 0;
}
