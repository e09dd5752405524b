// The document walker: visits the element tree in document (painter's) order with the
// computed style and the current transform, expands <use>, resolves paints and appends
// the filled outlines of fills and strokes to the VectorScene.
#pragma once

#include <pugixml.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <areal/packer/svg.hpp>
#include <areal/packer/vector_scene.hpp>

#include "flatten.hpp"
#include "geometry.hpp"
#include "gradient.hpp"
#include "path.hpp"
#include "style.hpp"
#include "xml_document.hpp"

namespace areal::packer::svg {

/// Deepest element nesting walked (recursion bound; deeper is an error). Real documents
/// stay far below; the walker's stack frame is about 1 KiB.
inline constexpr std::uint32_t MAX_ELEMENT_DEPTH = 256;
/// Warnings kept in the scene; the rest are counted in one final warning.
inline constexpr std::size_t MAX_WARNINGS = 1000;

class SceneBuilder {
  public:
    SceneBuilder(const XmlDocument& doc, const ParseOptions& options);
    VectorScene build();

  private:
    struct Viewport {
        double width = 1, height = 1;  ///< the user-space size percentages refer to
    };
    struct Context {
        ComputedStyle style;
        Affine ctm;  ///< user space -> texture plane
        Viewport viewport;
        std::uint32_t layer = 0;
        std::uint32_t depth = 0;
        std::uint32_t use_depth = 0;
    };

    void warn(std::uint32_t line, const std::string& message);
    void index_ids();
    void setup_root();
    void walk(const pugi::xml_node& element, const Context& parent);
    void walk_children(const pugi::xml_node& element, const Context& context);
    void group(const pugi::xml_node& element, Context context);
    void switch_element(const pugi::xml_node& element, Context context);
    void nested_viewport(const pugi::xml_node& element, Context context, const pugi::xml_node& use);
    void use(const pugi::xml_node& element, const Context& context);
    void shape(const std::string& name, const pugi::xml_node& element, const Context& context);
    /// A fill or stroke paint to a scene paint; false when it paints nothing.
    bool resolve(const Paint& paint, const ComputedStyle& style, double opacity, const Path& path,
                 const Context& context, std::uint32_t line, ScenePaint& out);
    void emit_fill(const Path& path, const ScenePaint& paint, const Context& context,
                   std::uint32_t layer, std::uint32_t line);
    void emit_stroke(const Path& path, const ScenePaint& paint, const Context& context,
                     std::uint32_t layer, std::uint32_t line);
    void add_shape(std::vector<SceneRing> rings, FillRule rule, const ScenePaint& paint,
                   std::uint32_t layer, std::uint32_t line);
    std::uint32_t new_layer(std::uint32_t parent, double opacity);
    /// Warns when `style` asks for linearRGB compositing of a translucent element.
    void warn_linear_compositing(const ComputedStyle& style, bool translucent, std::uint32_t line);
    bool translucent(const ScenePaint& paint) const;

    const XmlDocument& m_doc;
    ParseOptions m_options;
    VectorScene m_scene;
    PointBudget m_budget;
    std::unordered_map<std::string, pugi::xml_node> m_ids;
    std::vector<pugi::xml_node> m_stack;  ///< elements being walked, for <use> cycles
    std::uint64_t m_use_instances = 0;
    std::size_t m_dropped_warnings = 0;
    Context m_root;
};

}  // namespace areal::packer::svg
