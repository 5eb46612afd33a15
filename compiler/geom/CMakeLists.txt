# compiler/geom: primitive geometry and OpenSCAD-2021.01-identical tessellation (bspcsg_geom).
# 2D geometry goes through Clipper 1 (Debian libpolyclipping-dev), the library OpenSCAD 2021.01 uses.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
# text(): fontconfig + FreeType + HarfBuzz, the libraries OpenSCAD 2021.01 renders text with.
# Their headers only: the libraries are loaded when text() first needs them (font_api.cpp).
pkg_check_modules(FONTS REQUIRED IMPORTED_TARGET freetype2 harfbuzz fontconfig)
find_package(Boost REQUIRED)
add_library(bspcsg_geom
  fragments.cpp
  predicates.cpp
  soup.cpp
  primitives.cpp
  polygon2d.cpp
  ops2d.cpp
  triangulate.cpp
  extrude.cpp
  hull3d.cpp
  minkowski.cpp
  resize.cpp
  text.cpp
  font_api.cpp
  surface.cpp
  dxf.cpp
  svg_path.cpp
  svg.cpp
)
target_include_directories(bspcsg_geom
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
# svg.cpp reads its XML with io's scanner (io/xml_scan.h).
target_link_libraries(bspcsg_geom PUBLIC bspcsg_runtime PRIVATE bspcsg_io PkgConfig::POLYCLIPPING
                      Boost::headers ${CMAKE_DL_LIBS})
target_include_directories(bspcsg_geom PRIVATE ${FONTS_INCLUDE_DIRS})
