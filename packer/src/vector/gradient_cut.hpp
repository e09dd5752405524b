// Gradient paints, cut into pieces on which the composed colour is stored affine.
//
// SVG interpolates gradient stops (and composes) in sRGB-encoded premultiplied values; the
// texture stores linear light. (color-interpolation="linearRGB" on the gradient interpolates
// the stops in linear light instead: the colour is then affine along t between stops, and
// the same cutting finds that every stop interval passes whole unless translucency over
// other shapes, composed in sRGB, curves it.) Along a linear gradient the encoded colour is affine
// in the gradient parameter t between consecutive stops, so the colour in linear light is the sRGB
// decoding of an affine function: smooth, not affine. The packer cuts the shape with lines
// of constant t at every stop offset (and its repeats and reflections) and in between at
// enough further values of t that, on each piece, the linear-light colour differs from its
// chord (the affine function through its values on the piece's two bounding lines) by at
// most GRADIENT_TOLERANCE. The stored field is then affine on each piece and every integral
// of it is exact (vgeo.hpp); the only approximation is the chord, and it is bounded.
//
// Radial gradients: the parameter t is not affine on the plane, but it is proportional to the
// distance from the focus along every ray. The plane is cut into sectors about the focus; in
// each the circles are replaced by their chords, which makes the sector a linear gradient
// (gradient_cut.cpp says how and bounds the error: RADIAL_TOLERANCE, half for the sRGB
// chord and half for the arcs, per channel in linear light). The arcs' error grows with t, so
// the sectors are grouped in rings, wider towards the focus.
#pragma once

#include <areal/packer/vector_scene.hpp>

#include <cstddef>
#include <vector>

namespace areal::packer::vector {

/// Pointwise tolerance of the stored colour against SVG's, per channel, in linear
/// premultiplied values: below one 8-bit sRGB level everywhere (the smallest step, at
/// black, is 1/3295).
inline constexpr double GRADIENT_TOLERANCE = 1.0 / 4096;
/// The same for radial gradients (looser: the sectors multiply the lines, see the .cpp).
inline constexpr double RADIAL_TOLERANCE = 1.0 / 256;
/// Most cut lines one gradient-painted shape may add (a repeat gradient whose period is far
/// smaller than the shape would otherwise add millions); beyond it the shape is painted with
/// the gradient's mean colour and a warning.
inline constexpr std::size_t GRADIENT_MAX_CUTS = 1u << 14;

struct CutLine {
    double x0, y0, x1, y1;
};

/// An affine function on the texture plane, p(u, v) = pu*u + pv*v + p0, and the values lo <
/// hi it takes at the piece's two reference corners.
struct AffineParam {
    double pu = 0, pv = 0, p0 = 0;
    double lo = 0, hi = 1;
};

/// The piece of a gradient around a point: base + d[j] is the gradient's encoded colour
/// (premultiplied sRGB, opacity applied) where p_j = hi_j, base where every p_j = lo_j; with
/// sRGB interpolation the encoded colour on the piece is base + sum_j d[j] * (p_j - lo_j) /
/// (hi_j - lo_j), with linearRGB its linear-light value is affine instead (the packer stores
/// the chord through the corners either way). params = 0: constant base.
struct GradientPiece {
    int params = 0;
    AffineParam p[2];
    SceneColor base, d[2];
};

struct Box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// The cuts and pieces of one gradient over one shape.
class GradientCut {
  public:
    /// `box`: the bounding box of the shape's rings clipped to the unit square, `points`
    /// their points.
    GradientCut(const SceneGradient& g, const Box& box, const std::vector<ScenePoint>& points);
    /// False when the gradient needs more than GRADIENT_MAX_CUTS lines over the shape.
    bool ok() const { return m_ok; }
    const std::vector<CutLine>& lines() const { return m_lines; }
    /// The piece containing (u, v) (a point of the shape's face; on a cut line either side).
    GradientPiece piece_at(double u, double v) const;
    /// Radial: the values of t where a ring of wider sectors ends (innermost first; none for
    /// linear gradients or a single ring).
    std::vector<double> ring_boundaries() const;

  private:
    GradientPiece linear_piece(double u, double v) const;
    GradientPiece radial_piece(double u, double v) const;
    void cut_linear(const Box& box, const std::vector<ScenePoint>& points);
    void cut_radial(const Box& box, const std::vector<ScenePoint>& points);

    const SceneGradient* m_g;
    bool m_ok = true;
    std::vector<CutLine> m_lines;
    // linear: t(u, v) = tu*u + tv*v + t0; the cut values of t, sorted; the shape's t range.
    double m_tu = 0, m_tv = 0, m_t0 = 0;
    std::vector<double> m_breaks;
    double m_tmin = 0, m_tmax = 0;
    // radial: the sectors about the focus (m_breaks then holds chord parameters) and the
    // inverse of to_gradient's linear part.
    /// A ring of sectors: chord parameters in [t_in, t_out) (gradient_cut.cpp, "Rings").
    struct RadialRing {
        double t_in, t_out;
        std::vector<double> theta;  ///< sector boundaries, 0 .. 2 pi, increasing
    };
    int m_sectors = 0;                ///< the outermost ring's
    std::vector<RadialRing> m_rings;  ///< innermost first; the last is unbounded outwards
    std::vector<double> m_ring_q;     ///< each inner ring's q (sag / dist bound)
    double m_treach = 0;              ///< chord parameters over the shape stay below it
    double m_inv[4] = {1, 0, 0, 1};
};

/// The gradient's encoded colour (premultiplied sRGB, opacity applied) at parameter t,
/// spread applied (pad, reflect, repeat).
SceneColor gradient_encoded_at(const SceneGradient& g, double t);
/// The same in the gradient's interpolation space, where it is affine between stops:
/// premultiplied sRGB-encoded (sRGB), premultiplied linear light (linearRGB).
SceneColor gradient_space_at(const SceneGradient& g, double t);
/// A colour of the interpolation space, encoded (premultiplied sRGB).
SceneColor gradient_encoded_from_space(const SceneGradient& g, const SceneColor& c);
/// The gradient parameter at texture point (u, v): linear, the projection onto p1 -> p2;
/// radial, the circle through the point of the family from the focus to the circle.
double gradient_parameter(const SceneGradient& g, double u, double v);

/// premultiplied linear <-> premultiplied sRGB-encoded (compose.cpp's composition space).
SceneColor premultiplied_srgb(const SceneColor& lin);
SceneColor premultiplied_linear(const SceneColor& enc);

}  // namespace areal::packer::vector
