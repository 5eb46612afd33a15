# cli/: the `bspcsg` program. Each subcommand lives in its own file.
add_executable(bspcsg
  main.cpp
  boolean_cmd.cpp
  model_cmd.cpp
  fold.cpp
  export.cpp
  build_cmd.cpp
  progress.cpp
  param_set.cpp
)
find_package(nlohmann_json REQUIRED)
target_link_libraries(bspcsg PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(bspcsg PRIVATE bspcsg_runtime)
target_link_libraries(bspcsg PRIVATE Threads::Threads)
foreach(lib bspcsg_front bspcsg_eval bspcsg_geom bspcsg_io bspcsg_backend)
  if(TARGET ${lib})
    target_link_libraries(bspcsg PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(bspcsg PRIVATE BSPCSG_VERSION="${PROJECT_VERSION}")
