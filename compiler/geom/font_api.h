// geom/font_api.h — the FreeType, HarfBuzz and fontconfig functions text() calls, loaded from
// their shared libraries (dlopen) the first time text() needs them.
//
// Linking the three (and, through them, glib, graphite2, libpng, brotli, expat, pcre2) into
// the program cost every run about 1 ms of dynamic-loader work before main, while few models
// use text(). Loaded on demand, a run without text() pays nothing for them.
#pragma once
#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_GLYPH_H
#include FT_OUTLINE_H
#include <hb-ft.h>
#include <hb.h>

#include <string>

namespace bspcsg::geom {

// X(library, function): library 0 is FreeType, 1 HarfBuzz, 2 fontconfig.
#define BSPCSG_FONT_FUNCTIONS(X)                                                                \
  X(0, FT_Done_Face) X(0, FT_Done_FreeType) X(0, FT_Done_Glyph) X(0, FT_Get_First_Char)         \
  X(0, FT_Get_Glyph) X(0, FT_Glyph_Get_CBox) X(0, FT_Init_FreeType) X(0, FT_Load_Glyph)         \
  X(0, FT_New_Face) X(0, FT_Outline_Decompose) X(0, FT_Select_Charmap) X(0, FT_Set_Char_Size)   \
  X(0, FT_Set_Charmap)                                                                          \
  X(1, hb_buffer_add_utf32) X(1, hb_buffer_add_utf8) X(1, hb_buffer_create)                     \
  X(1, hb_buffer_destroy) X(1, hb_buffer_get_direction) X(1, hb_buffer_get_glyph_infos)         \
  X(1, hb_buffer_get_glyph_positions) X(1, hb_buffer_set_direction)                             \
  X(1, hb_buffer_set_language) X(1, hb_buffer_set_script) X(1, hb_direction_from_string)        \
  X(1, hb_direction_to_string) X(1, hb_font_destroy) X(1, hb_ft_font_create)                    \
  X(1, hb_language_from_string) X(1, hb_script_from_string)                                     \
  X(1, hb_script_get_horizontal_direction) X(1, hb_script_to_iso15924_tag) X(1, hb_shape)       \
  X(1, hb_tag_to_string) X(1, hb_unicode_funcs_get_default) X(1, hb_unicode_script)             \
  X(2, FcConfigAppFontAddDir) X(2, FcConfigDestroy) X(2, FcConfigSubstitute)                    \
  X(2, FcDefaultSubstitute) X(2, FcFini) X(2, FcFontMatch) X(2, FcInitLoadConfigAndFonts)       \
  X(2, FcNameParse) X(2, FcPatternAddBool) X(2, FcPatternDestroy) X(2, FcPatternGetInteger)     \
  X(2, FcPatternGetString)

struct FontApi {
#define BSPCSG_FONT_POINTER(lib, name) decltype(&::name) name = nullptr;
  BSPCSG_FONT_FUNCTIONS(BSPCSG_FONT_POINTER)
#undef BSPCSG_FONT_POINTER
};

// The functions, loaded once (thread-safe); nullptr when a library or a symbol is missing,
// with the loader's reason in *why.
const FontApi* LoadFontApi(std::string* why);

}  // namespace bspcsg::geom
