// geom/text.cpp — text(): font lookup (fontconfig), shaping (HarfBuzz), outlines (FreeType),
// curve flattening and glyph union. The numbers follow OpenSCAD 2021.01 (FontCache.cc,
// FreetypeRenderer.cc, DrawingCallback.cc, text.cc), written from their documented behaviour:
//   - the face is always sized for size 100: FT_Set_Char_Size(0, 100·1000 [26.6 pt], 100 dpi,
//     100 dpi), so hinting is the same at every size; every coordinate is then scaled by
//     size/100 (measured against OpenSCAD 2021.01's own output: text("A", 5) is exactly half
//     of text("A", 10));
//   - outline points are divided by kOutlineScale (1000), HarfBuzz advances/offsets and the
//     grid-fitted glyph boxes by 64·16 (1024) — the two differ in OpenSCAD and we keep that;
//   - a quadratic/cubic Bézier becomes `segments` points at parameters i/segments, i = 1..n;
//   - halign/valign use the total advance and the largest ascent/descent of the glyph boxes;
//   - glyphs are unioned with non-zero fill, the first glyph as subject.
#include "geom/text.h"

#include "geom/font_api.h"  // FreeType, HarfBuzz, fontconfig: loaded on first use

#include FT_TRUETYPE_IDS_H

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include "geom/clipper_bridge.h"
#include "geom/fragments.h"

namespace bspcsg::geom {

namespace {

// The font functions (font_api.h); every caller below runs only once they loaded.
const FontApi* Api() { return LoadFontApi(nullptr); }

// OpenSCAD's FreetypeRenderer::scale: outline coordinates are divided by it.
constexpr double kOutlineScale = 1000;
// The size every face is rendered at (char size kBaseSize·kOutlineScale in 26.6 points); the
// result is scaled by size/kBaseSize.
constexpr double kBaseSize = 100;
// HarfBuzz positions and glyph boxes are divided by this (64 for 26.6, times 16) in OpenSCAD.
constexpr double kMetricScale = 64.0 * 16.0;
// OpenSCAD's default font (FontCache::DEFAULT_FONT).
constexpr const char* kDefaultFont = "Liberation Sans:style=Regular";
// Faces kept open (OpenSCAD keeps up to 3 and reopens; we keep more: they are only file maps).
constexpr size_t kMaxCachedFaces = 64;

// The process-wide font library: fontconfig configuration, FreeType library and opened faces.
// Guarded by its mutex; text() is evaluated on one thread, but the lock costs nothing.
class FontLibrary {
 public:
  static FontLibrary& Instance() {
    static FontLibrary lib;
    return lib;
  }
  std::mutex& Mutex() { return mu_; }
  bool Ok() const { return config_ && ft_; }
  const std::string& LoadError() const { return why_; }

  // FontCache::find_face_fontconfig: trim, default font for "", FcNameParse + outline/scalable,
  // substitute, match: the file and face index.
  bool Match(const std::string& name, std::string* file, int* index) {
    std::string trimmed = name;
    const char* ws = " \t\r\n";
    trimmed.erase(0, trimmed.find_first_not_of(ws));
    size_t last = trimmed.find_last_not_of(ws);
    trimmed.erase(last == std::string::npos ? 0 : last + 1);
    const std::string lookup = trimmed.empty() ? kDefaultFont : trimmed;
    FcPattern* pattern = Api()->FcNameParse(reinterpret_cast<const FcChar8*>(lookup.c_str()));
    if (!pattern) return false;
    Api()->FcPatternAddBool(pattern, FC_OUTLINE, FcTrue);
    Api()->FcPatternAddBool(pattern, FC_SCALABLE, FcTrue);
    Api()->FcConfigSubstitute(config_, pattern, FcMatchPattern);
    Api()->FcDefaultSubstitute(pattern);
    FcResult result;
    FcPattern* match = Api()->FcFontMatch(config_, pattern, &result);
    Api()->FcPatternDestroy(pattern);
    if (!match) return false;
    FcChar8* f = nullptr;
    bool ok = Api()->FcPatternGetString(match, FC_FILE, 0, &f) == FcResultMatch &&
              Api()->FcPatternGetInteger(match, FC_INDEX, 0, index) == FcResultMatch;
    if (ok) *file = reinterpret_cast<const char*>(f);
    Api()->FcPatternDestroy(match);
    return ok;
  }

  // The matched face opened, with a Unicode charmap (or the fallbacks OpenSCAD tries).
  FT_Face Face(const std::string& name) {
    auto it = faces_.find(name);
    if (it != faces_.end()) return it->second;
    std::string file;
    int index = 0;
    if (!Match(name, &file, &index)) return nullptr;
    FT_Face face = nullptr;
    if (Api()->FT_New_Face(ft_, file.c_str(), index, &face) != 0) return nullptr;
    if (Api()->FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0) {
      const int tries[][2] = {{TT_PLATFORM_MICROSOFT, TT_MS_ID_UNICODE_CS},
                              {TT_PLATFORM_ISO, TT_ISO_ID_10646},
                              {TT_PLATFORM_APPLE_UNICODE, -1},
                              {TT_PLATFORM_MICROSOFT, TT_MS_ID_SYMBOL_CS},
                              {TT_PLATFORM_MACINTOSH, TT_MAC_ID_ROMAN},
                              {TT_PLATFORM_ISO, TT_ISO_ID_8859_1},
                              {TT_PLATFORM_ISO, TT_ISO_ID_7BIT_ASCII}};
      bool set = false;
      for (const auto& t : tries) {
        for (int i = 0; i < face->num_charmaps && !set; ++i) {
          FT_CharMap cm = face->charmaps[i];
          if (cm->platform_id == t[0] && (t[1] < 0 || cm->encoding_id == t[1]))
            set = Api()->FT_Set_Charmap(face, cm) == 0;
        }
        if (set) break;
      }
    }
    if (faces_.size() >= kMaxCachedFaces) {
      for (auto& f : faces_) Api()->FT_Done_Face(f.second);
      faces_.clear();
    }
    faces_[name] = face;
    return face;
  }

 private:
  FontLibrary() {
    if (!LoadFontApi(&why_)) return;  // Ok() stays false; the error names the library
    config_ = Api()->FcInitLoadConfigAndFonts();
    // OpenSCAD also registers the directories of OPENSCAD_FONT_PATH (':'-separated).
    if (config_) {
      if (const char* env = std::getenv("OPENSCAD_FONT_PATH")) {
        std::string paths = env;
        size_t start = 0;
        while (start <= paths.size()) {
          size_t end = paths.find(':', start);
          if (end == std::string::npos) end = paths.size();
          std::string dir = paths.substr(start, end - start);
          std::error_code ec;
          if (!dir.empty() && std::filesystem::is_directory(dir, ec))
            Api()->FcConfigAppFontAddDir(config_, reinterpret_cast<const FcChar8*>(
                                               std::filesystem::absolute(dir).string().c_str()));
          start = end + 1;
        }
      }
    }
    if (Api()->FT_Init_FreeType(&ft_) != 0) ft_ = nullptr;
  }
  // At exit: the faces, FreeType, the configuration and fontconfig's own caches (FcFini), so
  // leak checkers see a clean exit.
  ~FontLibrary() {
    if (!Api()) return;
    for (auto& [name, face] : faces_)
      if (face) Api()->FT_Done_Face(face);
    if (ft_) Api()->FT_Done_FreeType(ft_);
    if (config_) Api()->FcConfigDestroy(config_);
    Api()->FcFini();
  }
  std::mutex mu_;
  std::string why_;  // why the font libraries did not load
  FcConfig* config_ = nullptr;
  FT_Library ft_ = nullptr;
  std::map<std::string, FT_Face> faces_;
};

bool IsIgnoredScript(hb_script_t s) {
  return s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN ||
         s == HB_SCRIPT_INVALID;
}

// Symbol fonts (Microsoft symbol charmap whose first code is in the 0xf000 page).
bool IsWindowsSymbolFont(FT_Face face) {
  if (!face->charmap || face->charmap->platform_id != TT_PLATFORM_MICROSOFT ||
      face->charmap->encoding_id != TT_MS_ID_SYMBOL_CS)
    return false;
  FT_UInt gindex;
  FT_ULong code = Api()->FT_Get_First_Char(face, &gindex);
  return gindex != 0 && code >= 0xf000;
}

// UTF-8 → code points; false if the text is not valid UTF-8.
bool DecodeUtf8(const std::string& s, std::vector<uint32_t>* out) {
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + n >= s.size() + (n == 0 ? 1 : 0)) return false;
    uint32_t cp = n == 0 ? c : (c & (0x3f >> n));
    for (int k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3f);
    }
    out->push_back(cp);
    i += n + 1;
  }
  return true;
}

// DrawingCallback: collects the contours of one glyph at the current pen offset.
struct Outliner {
  int segments = 2;
  double ox = 0, oy = 0;  // glyph offset (alignment + HarfBuzz offset)
  double ax = 0, ay = 0;  // accumulated advance
  double scale = 1;       // size / kBaseSize
  double px = 0, py = 0;  // pen, in outline units / kOutlineScale
  Outline2d current;
  Polygon2d glyph;

  void Add(double x, double y) {
    current.vertices.push_back({scale * (x + ox + ax), scale * (y + oy + ay)});
  }
  void Flush() {
    if (!current.vertices.empty()) glyph.outlines.push_back(std::move(current));
    current = Outline2d{};
  }
};

Outliner* Cb(void* user) { return static_cast<Outliner*>(user); }
double S(FT_Pos v) { return static_cast<double>(v) / kOutlineScale; }

int MoveTo(const FT_Vector* to, void* user) {
  Outliner* o = Cb(user);
  o->Flush();
  o->px = S(to->x), o->py = S(to->y);
  o->Add(o->px, o->py);
  return 0;
}
int LineTo(const FT_Vector* to, void* user) {
  Outliner* o = Cb(user);
  o->px = S(to->x), o->py = S(to->y);
  o->Add(o->px, o->py);
  return 0;
}
// Quadratic Bézier at a = i/n: pen·(1−a)² + c·2·(1−a)·a + to·a² (OpenSCAD's evaluation order).
int ConicTo(const FT_Vector* c, const FT_Vector* to, void* user) {
  Outliner* o = Cb(user);
  double cx = S(c->x), cy = S(c->y), tx = S(to->x), ty = S(to->y);
  for (int i = 1; i <= o->segments; ++i) {
    const double a = i * (1.0 / static_cast<double>(o->segments));
    const double b2 = std::pow(1 - a, 2), b1 = std::pow(1 - a, 1), a2 = std::pow(a, 2);
    o->Add(o->px * b2 + cx * 2 * b1 * a + tx * a2, o->py * b2 + cy * 2 * b1 * a + ty * a2);
  }
  o->px = tx, o->py = ty;
  return 0;
}
// Cubic Bézier: pen·(1−a)³ + c1·3·(1−a)²·a + c2·3·(1−a)·a² + to·a³.
int CubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  Outliner* o = Cb(user);
  double c1x = S(c1->x), c1y = S(c1->y), c2x = S(c2->x), c2y = S(c2->y);
  double tx = S(to->x), ty = S(to->y);
  for (int i = 1; i <= o->segments; ++i) {
    const double a = i * (1.0 / static_cast<double>(o->segments));
    const double b3 = std::pow(1 - a, 3), b2 = std::pow(1 - a, 2), b1 = std::pow(1 - a, 1);
    const double a2 = std::pow(a, 2), a3 = std::pow(a, 3);
    o->Add(o->px * b3 + c1x * 3 * b2 * a + c2x * 3 * b1 * a2 + tx * a3,
           o->py * b3 + c1y * 3 * b2 * a + c2y * 3 * b1 * a2 + ty * a3);
  }
  o->px = tx, o->py = ty;
  return 0;
}

// ostream's default double format (6 significant digits), which OpenSCAD's TextNode uses.
std::string Num6(double d) {
  std::ostringstream s;
  s << d;
  return s.str();
}

}  // namespace

std::string ResolvedFontFile(const std::string& font) {
  FontLibrary& lib = FontLibrary::Instance();
  std::lock_guard<std::mutex> lock(lib.Mutex());
  std::string file;
  int index = 0;
  if (!lib.Ok() || !lib.Match(font, &file, &index)) return "";
  return file;
}

void DetectTextProperties(TextParams* p) {
  if (!Api()) return;  // RenderText reports the missing library
  hb_script_t script = Api()->hb_script_from_string(p->script.c_str(), -1);
  if (script == HB_SCRIPT_INVALID) {
    std::vector<uint32_t> cps;
    DecodeUtf8(p->text, &cps);
    hb_unicode_funcs_t* uf = Api()->hb_unicode_funcs_get_default();
    for (uint32_t cp : cps) {
      hb_script_t s = Api()->hb_unicode_script(uf, cp);
      if (IsIgnoredScript(s)) continue;
      if (script == HB_SCRIPT_INVALID)
        script = s;
      else if (script != s && script != HB_SCRIPT_UNKNOWN)
        script = HB_SCRIPT_UNKNOWN;
    }
  }
  if (!IsIgnoredScript(script)) {
    char tag[5] = {0, 0, 0, 0, 0};
    Api()->hb_tag_to_string(Api()->hb_script_to_iso15924_tag(script), tag);
    p->script = tag;
  }
  hb_direction_t dir = Api()->hb_direction_from_string(p->direction.c_str(), -1);
  if (dir == HB_DIRECTION_INVALID) dir = Api()->hb_script_get_horizontal_direction(script);
  const char* ds = Api()->hb_direction_to_string(dir);
  p->direction = ds ? ds : "invalid";
}

std::string TextCsg(const TextParams& p) {
  std::string s = "text(text = \"" + p.text + "\", size = " + Num6(p.size) +
                  ", spacing = " + Num6(p.spacing) + ", font = \"" + p.font + "\", direction = \"" +
                  p.direction + "\", language = \"" + p.language + "\"";
  // OpenSCAD 2021.01 leaves the script out when none was given or detected.
  if (!p.script.empty()) s += ", script = \"" + p.script + "\"";
  s += ", halign = \"" + p.halign + "\", valign = \"" + p.valign + "\", $fn = " + Num6(p.fn) +
       ", $fa = " + Num6(p.fa) + ", $fs = " + Num6(p.fs) + ")";
  return s;
}

Result<int> TextSegments(const TextParams& p) {
  Result<int> f = Fragments(p.size, p.fn, p.fs, p.fa);
  if (!f.Ok()) return f;
  return Success(std::max(f.value / 8 + 1, 2));
}

Result<Polygon2d> RenderText(const TextParams& p, std::string* warning) {
  warning->clear();
  Result<int> segs = TextSegments(p);
  if (!segs.Ok()) return Result<Polygon2d>::Fail("text(): " + segs.error);
  FontLibrary& lib = FontLibrary::Instance();
  std::lock_guard<std::mutex> lock(lib.Mutex());
  if (!lib.Ok())
    return Result<Polygon2d>::Fail(
        "text(): " + (lib.LoadError().empty() ? std::string("cannot initialise fontconfig/FreeType")
                                              : "cannot load the font libraries: " + lib.LoadError()));
  FT_Face face = lib.Face(p.font);
  if (!face) return Result<Polygon2d>::Fail("text(): font '" + p.font + "' not found");
  if (!std::isfinite(p.size) ||
      Api()->FT_Set_Char_Size(face, 0, static_cast<FT_F26Dot6>(kBaseSize * kOutlineScale), 100, 100) !=
          0) {
    *warning = "Can't set font size for font " + p.font;
    return Success(Polygon2d{});
  }
  hb_font_t* hbFont = Api()->hb_ft_font_create(face, nullptr);
  hb_buffer_t* buf = Api()->hb_buffer_create();
  Api()->hb_buffer_set_direction(buf, Api()->hb_direction_from_string(p.direction.c_str(), -1));
  Api()->hb_buffer_set_script(buf, Api()->hb_script_from_string(p.script.c_str(), -1));
  Api()->hb_buffer_set_language(buf, Api()->hb_language_from_string(p.language.c_str(), -1));
  if (IsWindowsSymbolFont(face)) {
    std::vector<uint32_t> cps;
    if (DecodeUtf8(p.text, &cps)) {
      for (uint32_t& c : cps)
        if (c < 0x100) c += 0xf000;
      Api()->hb_buffer_add_utf32(buf, cps.data(), static_cast<int>(cps.size()), 0,
                          static_cast<int>(cps.size()));
    } else {
      *warning = "Warning: Ignoring text with invalid UTF-8 encoding: \"" + p.text + "\"";
    }
  } else {
    Api()->hb_buffer_add_utf8(buf, p.text.c_str(), static_cast<int>(p.text.size()), 0,
                       static_cast<int>(p.text.size()));
  }
  Api()->hb_shape(hbFont, buf, nullptr, 0);
  unsigned int count = 0;
  hb_glyph_info_t* info = Api()->hb_buffer_get_glyph_infos(buf, &count);
  if (count > kMaxTextGlyphs) {
    Api()->hb_buffer_destroy(buf);
    Api()->hb_font_destroy(hbFont);
    return Result<Polygon2d>::Fail("text(): too many glyphs: " + std::to_string(count) +
                                   " (limit kMaxTextGlyphs = " + std::to_string(kMaxTextGlyphs) +
                                   ")");
  }
  hb_glyph_position_t* pos = Api()->hb_buffer_get_glyph_positions(buf, &count);
  const bool horizontal = HB_DIRECTION_IS_HORIZONTAL(Api()->hb_buffer_get_direction(buf));

  struct Glyph {
    FT_Glyph glyph;
    hb_glyph_position_t pos;
  };
  std::vector<Glyph> glyphs;
  for (unsigned int i = 0; i < count; ++i) {
    if (Api()->FT_Load_Glyph(face, info[i].codepoint, FT_LOAD_DEFAULT) != 0) continue;
    FT_Glyph g;
    if (Api()->FT_Get_Glyph(face->glyph, &g) != 0) continue;
    glyphs.push_back({g, pos[i]});
  }
  double width = 0, ascend = 0, descend = 0;
  for (const Glyph& g : glyphs) {
    FT_BBox box;
    Api()->FT_Glyph_Get_CBox(g.glyph, FT_GLYPH_BBOX_GRIDFIT, &box);
    if (horizontal) {
      width += g.pos.x_advance / kMetricScale * p.spacing;
      ascend = std::max(ascend, std::max(0.0, box.yMax / kMetricScale));
      descend = std::max(descend, std::max(0.0, -box.yMin / kMetricScale));
    } else {
      width = std::max(width, (box.xMax - box.xMin) / kMetricScale);
      ascend += g.pos.y_advance / kMetricScale * p.spacing;
    }
  }
  double xOff = 0, yOff = 0;
  if (p.halign == "right") {
    xOff = -width;
  } else if (p.halign == "center") {
    xOff = -width / 2.0;
  } else if (p.halign != "left") {
    *warning = "Unknown value for the halign parameter (use \"left\", \"right\" or \"center\"): '" +
               p.halign + "'";
  }
  if (p.valign == "top") {
    yOff = -ascend;
  } else if (p.valign == "center") {
    yOff = descend / 2.0 - ascend / 2.0;
  } else if (p.valign == "bottom") {
    yOff = descend;
  } else if (p.valign != "baseline") {
    *warning =
        "Unknown value for the valign parameter (use \"baseline\", \"bottom\", \"top\" or "
        "\"center\"): '" +
        p.valign + "'";
  }

  FT_Outline_Funcs funcs{};
  funcs.move_to = MoveTo;
  funcs.line_to = LineTo;
  funcs.conic_to = ConicTo;
  funcs.cubic_to = CubicTo;
  Outliner o;
  o.segments = segs.value;
  o.scale = p.size / kBaseSize;
  std::vector<Polygon2d> shapes;
  double vertices = 0;
  for (const Glyph& g : glyphs) {
    if (vertices > kMaxTextVertices) {  // refused below; the glyphs are still freed
      Api()->FT_Done_Glyph(g.glyph);
      continue;
    }
    o.glyph = Polygon2d{};
    o.current = Outline2d{};
    o.ox = xOff + g.pos.x_offset / kMetricScale;
    o.oy = yOff + g.pos.y_offset / kMetricScale;
    if (g.glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
      FT_Outline outline = reinterpret_cast<FT_OutlineGlyph>(g.glyph)->outline;
      Api()->FT_Outline_Decompose(&outline, &funcs, &o);
    }
    o.ax += g.pos.x_advance / kMetricScale * p.spacing;
    o.ay += g.pos.y_advance / kMetricScale * p.spacing;
    o.Flush();
    for (const Outline2d& outline : o.glyph.outlines) vertices += outline.vertices.size();
    if (!o.glyph.outlines.empty()) {
      o.glyph.sanitized = true;  // DrawingCallback marks glyphs sanitised: orientation kept
      shapes.push_back(std::move(o.glyph));
    }
    Api()->FT_Done_Glyph(g.glyph);
  }
  Api()->hb_buffer_destroy(buf);
  Api()->hb_font_destroy(hbFont);
  if (vertices > kMaxTextVertices) {
    char msg[160];
    snprintf(msg, sizeof msg,
             "text(): too many vertices: more than %g (limit kMaxTextVertices = %g; check $fn "
             "and the length of the text)",
             vertices, kMaxTextVertices);
    return Result<Polygon2d>::Fail(msg);
  }

  if (shapes.empty()) return Success(Polygon2d{});
  std::vector<ClipperLib::Paths> paths(shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i)
    if (!clip::ToPaths(shapes[i], &paths[i]))
      return Result<Polygon2d>::Fail("text(): coordinates out of range (limit kMaxClipperCoord)");
  return Success(clip::UnionPaths(paths));
}

}  // namespace bspcsg::geom
