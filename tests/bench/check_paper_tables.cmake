# Runs `bspcsg_bench_paper --small --reps 1` and checks that both tables are printed with every
# row of the paper (no timing asserted). Usage: cmake -DBENCH=<binary> -P check_paper_tables.cmake
execute_process(COMMAND ${BENCH} --small --reps 1 RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bspcsg_bench_paper exited with ${rc}: ${err}")
endif()
set(expected
  "## Table 1: size reduction by collapse"
  "| Example | No Collapse | Collapsed | % Reduced |"
  "| Sphere (Unbalanced) | " "| Sphere (Balanced) | " "| Mushroom | " "| Pig | "
  "| Beethoven | " "| Bunny | "
  "## Table 2: Alg. 2 vs the Naylor et al. 1990 merge"
  "| Benchmark | Result Size | Collapsed | Result Height | Naylor Time (s) | Alg. 2 Time (s) | Speedup"
  "| Horizontal Planes ∩ Vertical Planes | " "| Beethoven ∩ Sphere (Unbalanced) | "
  "| Beethoven ∩ Sphere (Balanced) | " "| Beethoven ∩ Goblet | " "Machine: ")
foreach(line IN LISTS expected)
  string(FIND "${out}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing from the output: '${line}'\n${out}")
  endif()
endforeach()
# The repeated operations appear in both tables (Table 1 and Table 2): twice each.
foreach(row "| Pig ∪ Mushroom | " "| Bunny ∩ Knot | ")
  string(FIND "${out}" "${row}" first)
  string(FIND "${out}" "${row}" last REVERSE)
  if(first EQUAL -1 OR first EQUAL last)
    message(FATAL_ERROR "'${row}' must appear in both tables\n${out}")
  endif()
endforeach()
# The small checkerboard (6 x 6 slabs) gives the same tree under both merges: +0 extra nodes.
string(REGEX MATCH "\\| Horizontal Planes ∩ Vertical Planes \\|[^\n]*\\| \\+0 \\|" board "${out}")
if(board STREQUAL "")
  message(FATAL_ERROR "checkerboard row must show +0 extra nodes\n${out}")
endif()
message(STATUS "paper tables present")
