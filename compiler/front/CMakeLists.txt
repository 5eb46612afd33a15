# compiler/front: lexer, parser, AST, source files and the compiler-wide diagnostics sink
# (library bspcsg_front). Headers are included as "front/xxx.h".
add_library(bspcsg_front
  symbol.cpp
  source.cpp
  diagnostics.cpp
  lexer.cpp
  parser.cpp
  ast.cpp
  ast_dump.cpp
)
target_include_directories(bspcsg_front
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_compile_features(bspcsg_front PUBLIC cxx_std_20)
