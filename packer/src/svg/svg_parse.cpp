// The entry points of svg.hpp: read, parse, walk, and turn internal errors into the
// PackError "FILE:LINE: what".
#include <areal/packer/pack.hpp>
#include <areal/packer/svg.hpp>

#include <fstream>
#include <sstream>

#include "scene_builder.hpp"
#include "svg_error.hpp"
#include "xml_document.hpp"

namespace areal::packer::svg {

VectorScene parse_string(const std::string& text, const std::string& name,
                         const ParseOptions& options) {
    try {
        const XmlDocument doc(text);
        SceneBuilder builder(doc, options);
        return builder.build();
    } catch (const SvgError& e) {
        throw PackError(name + ":" + std::to_string(e.line()) + ": " + e.what());
    } catch (const std::bad_alloc&) {
        throw PackError(name + ": out of memory while parsing the SVG");
    }
}

VectorScene parse_file(const std::string& path, const ParseOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw PackError(path + ": cannot open the file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (!in && !in.eof()) throw PackError(path + ": read error");
    return parse_string(buffer.str(), path, options);
}

}  // namespace areal::packer::svg
