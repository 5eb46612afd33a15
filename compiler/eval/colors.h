// eval/colors.h — the colour names color() accepts (SVG/CSS names, any case) and "#rgb[a]"
// / "#rrggbb[aa]" hex forms, as RGBA in 0..1.
#pragma once
#include <array>
#include <string_view>

namespace bspcsg::eval {

// False if `text` is neither a known name nor a valid hex colour.
bool ParseColor(std::string_view text, std::array<double, 4>* rgba);

}  // namespace bspcsg::eval
