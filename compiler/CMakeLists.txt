# compiler/: front end (front/), evaluator and CSG DAG (eval/), primitive geometry and
# tessellation (geom/), file formats and back ends (io/), and the command line (cli/).
# Each part has its own CMakeLists.txt defining one library; cli/ links them into `bspcsg`.
foreach(part front eval geom io backend)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
add_subdirectory(cli)
