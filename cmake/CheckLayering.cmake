# Fails when a source file includes a layer it must not see (run with cmake -P at every build, and as
# the `layering` test):
#   - pipeline layers, lowest first core, io, spatial, engine, app, include only their own or lower
#     layers; none includes stages/ (but app, which registers the built-in stages);
#   - a stage family (stages/<family>/) includes only its own family and pipeline/: stage families
#     reach each other only through pipeline/ formats and core types.
# Usage: cmake -DSOURCE_DIR=<repo> -P CheckLayering.cmake
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "CheckLayering.cmake: pass -DSOURCE_DIR=<repository root>")
endif()

set(layers core io spatial engine app)
set(problems "")

function(includes_of file out)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"(pipeline|stages)/")
  set(result "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*" "\\1" path "${line}")
    list(APPEND result "${path}")
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# pipeline/<layer>/...
list(LENGTH layers layer_count)
math(EXPR last "${layer_count} - 1")
foreach(i RANGE ${last})
  list(GET layers ${i} layer)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/pipeline/${layer}/*.h" "${SOURCE_DIR}/pipeline/${layer}/*.cpp")
  foreach(file IN LISTS sources)
    includes_of("${file}" paths)
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
    foreach(path IN LISTS paths)
      if(path MATCHES "^stages/")
        if(NOT (layer STREQUAL "app" AND path STREQUAL "stages/builtin.h"))
          string(APPEND problems "  ${rel} includes ${path}: pipeline/ never includes stages/\n")
        endif()
      elseif(path MATCHES "^pipeline/([a-z_]+)/")
        set(other "${CMAKE_MATCH_1}")
        list(FIND layers "${other}" j)
        if(j EQUAL -1 OR j GREATER i)
          string(APPEND problems "  ${rel} includes ${path}: layer ${layer} may include only ${layer} and the layers below it\n")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

# stages/<family>/...
file(GLOB families LIST_DIRECTORIES true "${SOURCE_DIR}/stages/*")
foreach(dir IN LISTS families)
  if(NOT IS_DIRECTORY "${dir}")
    continue()
  endif()
  get_filename_component(family "${dir}" NAME)
  file(GLOB_RECURSE sources "${dir}/*.h" "${dir}/*.cpp")
  foreach(file IN LISTS sources)
    includes_of("${file}" paths)
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
    foreach(path IN LISTS paths)
      if(path MATCHES "^stages/([a-z_]+)/" AND NOT CMAKE_MATCH_1 STREQUAL family)
        string(APPEND problems
               "  ${rel} includes ${path}: stage families meet only through pipeline/ formats and core types\n")
      elseif(path MATCHES "^stages/[^/]+$")
        string(APPEND problems "  ${rel} includes ${path}: only pipeline/app uses the stage list\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(problems)
  message(FATAL_ERROR "layering: includes across layers or stage families:\n${problems}")
endif()
