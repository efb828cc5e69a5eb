# ctest: `cmake --install` into a scratch prefix, then the installed silo
# plots a profile (it finds <prefix>/share/silo/plot_profile.py from
# <prefix>/bin/silo). -DBUILD_DIR= the build tree, -DPREFIX= the scratch prefix.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX}: ${rc}")
endif()
foreach(f bin/silo share/silo/plot_profile.py)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
file(WRITE ${PREFIX}/plot.ini "[silo]\nshape = square\nside = 2\nheight = 6\n[material]\nname = wheat\ngrain_diameter = 0.005\n")
execute_process(COMMAND ${PREFIX}/bin/silo janssen --quiet --config ${PREFIX}/plot.ini --out ${PREFIX}/out
  --set output.plot=true RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "installed silo janssen: exit ${rc}, stderr: ${err}")
endif()
file(SIZE ${PREFIX}/out/janssen_profile.png size)
if(size LESS 1000)
  message(FATAL_ERROR "${PREFIX}/out/janssen_profile.png: ${size} bytes")
endif()
file(REMOVE_RECURSE ${PREFIX})
