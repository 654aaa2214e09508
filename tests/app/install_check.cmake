# `cmake --install` into a temporary prefix gives a program that finds its installed animals,
# and desktop files that the freedesktop validators accept (issue 15).
#   cmake -DBUILD=<build dir> -DPREFIX=<empty dir> -P install_check.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} OUTPUT_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
set(id org.beastmaster.Beastmaster)
foreach(f bin/beastmaster share/beastmaster/animals/horse/animal.json share/beastmaster/examples/griffin.beast.json
          share/applications/${id}.desktop share/metainfo/${id}.metainfo.xml share/mime/packages/${id}.xml
          share/icons/hicolor/256x256/apps/${id}.png share/man/man1/beastmaster.1)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# The installed program lists the installed animals, with no library named by the environment,
# run from a folder where no assets/ is near.
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=BEASTMASTER_LIBRARY ${PREFIX}/bin/beastmaster animals
                WORKING_DIRECTORY ${PREFIX} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "horse +Horse" OR NOT out MATCHES "dog +Dog")
  message(FATAL_ERROR "installed 'beastmaster animals' (${rc}) did not list the animals:\n${out}${err}")
endif()
# The man page has every command.
file(READ ${PREFIX}/share/man/man1/beastmaster.1 man)
foreach(cmd animals validate render assemble build-animals)
  if(NOT man MATCHES "\\.SS ${cmd}\n")
    message(FATAL_ERROR "the man page lacks ${cmd}")
  endif()
endforeach()
# The validators fail the test when missing (scripts/deps.sh test installs them).
execute_process(COMMAND desktop-file-validate ${PREFIX}/share/applications/${id}.desktop
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
  message(FATAL_ERROR "desktop-file-validate (${rc}; package desktop-file-utils):\n${out}${err}")
endif()
execute_process(COMMAND appstreamcli validate --no-net ${PREFIX}/share/metainfo/${id}.metainfo.xml
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "appstreamcli validate (${rc}; package appstream):\n${out}${err}")
endif()
file(REMOVE_RECURSE ${PREFIX})
