// geom/text.h — text(): glyph outlines through fontconfig + FreeType + HarfBuzz, as OpenSCAD
// 2021.01's FontCache / FreetypeRenderer / DrawingCallback produce them (same font lookup, same
// scale factors, same Bézier subdivision, same alignment), unioned with non-zero fill.
#pragma once
#include <string>

#include "geom/polygon2d.h"
#include "geom/result.h"

namespace bspcsg::geom {

struct TextParams {
  std::string text;
  double size = 10;
  double spacing = 1;
  std::string font;       // "" → "Liberation Sans:style=Regular" through fontconfig
  std::string direction;  // "" → detected from the script (ltr, rtl, ttb, btt)
  std::string language = "en";
  std::string script;               // "" → detected from the text (ISO 15924, e.g. "Latn")
  std::string halign = "left";      // left, center, right
  std::string valign = "baseline";  // baseline, bottom, center, top
  double fn = 0, fa = 12, fs = 2;   // as written; they only set the curve segment count
};

// The font file fontconfig picks for `font` ("" → the default font), as text() opens it; empty
// if none. (Tests use it to know which machine-dependent font they measure.)
std::string ResolvedFontFile(const std::string& font);

// OpenSCAD's TextModule: fills an empty `script` from the text's characters (left empty when
// they are only common/inherited, e.g. digits) and an empty `direction` from the script.
void DetectTextProperties(TextParams* p);

// The node as OpenSCAD 2021.01 writes it in a .csg file (no trailing ';').
std::string TextCsg(const TextParams& p);

// Segments per Bézier curve: max(floor(Fragments(size)/8) + 1, 2) (OpenSCAD's TextModule).
Result<int> TextSegments(const TextParams& p);

// The shape: each glyph's contours (vertices in order, curves flattened with TextSegments
// equal steps in the curve parameter) and the union of all glyphs under non-zero fill, as
// OpenSCAD's ClipperUtils::apply(ctUnion) computes it. Sanitised. `warning` receives
// OpenSCAD's messages for unknown halign/valign values (empty if none).
// Fails beyond kMaxTextGlyphs glyphs (after shaping, before any is loaded) or
// kMaxTextVertices outline vertices (counted glyph by glyph, before the union).
Result<Polygon2d> RenderText(const TextParams& p, std::string* warning);
// A text() of 5 million characters ran for minutes toward gigabytes of loaded glyphs; its
// outline would be far beyond kMaxPrimitiveVertices once extruded anyway. 10^5 glyphs is ~30
// pages of text; 10^6 outline vertices is what one extrusion may have (fragments.h).
inline constexpr unsigned kMaxTextGlyphs = 100000;
inline constexpr double kMaxTextVertices = 1e6;

}  // namespace bspcsg::geom
