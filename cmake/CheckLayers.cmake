# cmake -DSOURCE_DIR=... -P cmake/CheckLayers.cmake
# Fails when a file includes a header of a layer above its own. The layers,
# lowest first; a file of a layer may include its own layer and those below.
# tests/<layer>/ follow their layer (plus tests/ helpers); fuzz/ and bench/ may
# include anything. python/ (the Python module's extension) sits above cli/.
set(layers io core continuation problems settings studies output cli python)
set(failures "")
foreach(layer IN LISTS layers)
  list(FIND layers ${layer} rank)
  foreach(root "${layer}" "tests/${layer}")
    file(GLOB_RECURSE files "${SOURCE_DIR}/${root}/*.h" "${SOURCE_DIR}/${root}/*.cc")
    foreach(file IN LISTS files)
      file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"")
      foreach(line IN LISTS lines)
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([^/\"]+)/.*" "\\1" top "${line}")
        list(FIND layers "${top}" included_rank)
        if(included_rank GREATER rank)
          file(RELATIVE_PATH shown "${SOURCE_DIR}" "${file}")
          string(STRIP "${line}" line)
          list(APPEND failures "  ${shown} (layer ${layer}) has ${line} (layer ${top})")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(failures)
  list(JOIN failures "\n" text)
  message(FATAL_ERROR "platebif: includes that point up the layers (docs/development.md, Layout):\n${text}")
endif()
