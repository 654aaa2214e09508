# The editor's headless layer: the document model, commands, undo, files, picking and gizmo
# math. No GLFW, no ImGui: tests/app links it without a window.
add_library(bm_editor_model STATIC
  editor/navigation.cpp
  editor/model/connect_commands.cpp
  editor/model/display_names.cpp
  editor/model/document_files.cpp
  editor/model/editor_model.cpp
  editor/model/evaluation_status.cpp
  editor/model/export_commands.cpp
  editor/model/file_paths.cpp
  editor/model/gizmo.cpp
  editor/model/history.cpp
  editor/model/part_commands.cpp
  editor/model/extra_pair.cpp
  editor/model/second_trunk.cpp
  editor/model/picking.cpp
  editor/model/pose_commands.cpp
  editor/model/stand_command.cpp
  editor/model/whole_animal.cpp
)
target_include_directories(bm_editor_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_editor_model PUBLIC bm_render bm_io bm_engine)

# The desktop around the editor: its file dialogs (the XDG portal through sd-bus, zenity,
# kdialog) and the user's folders. No engine, io, render or window dependency.
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(bm_platform STATIC
  platform/child_process.cpp
  platform/command_dialog.cpp
  platform/file_dialog.cpp
  platform/portal_dialog.cpp
  platform/user_dirs.cpp
)
target_include_directories(bm_platform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bm_platform PRIVATE PkgConfig::SYSTEMD)

add_executable(beastmaster
  main.cpp
  cli/library_dirs.cpp
  editor/actions.cpp
  editor/actions_panel.cpp
  editor/dialogs.cpp
  editor/editor_app.cpp
  editor/file_dialogs.cpp
  editor/import_window.cpp
  # Headless like model/, but it needs bm_import (and so the builder), which the sanitizer build's
  # test_app does not build: it goes into the program only.
  editor/model/import_session.cpp
  editor/export_options.cpp
  editor/menu_bar.cpp
  editor/outliner_panel.cpp
  editor/pose_mode.cpp
  editor/part_selectors_panel.cpp
  editor/scene.cpp
  editor/screenshot.cpp
  editor/silhouette.cpp
  editor/transform_panel.cpp
  editor/viewport.cpp
  editor/x11_window.cpp
  cli/validate.cpp
  cli/animals.cpp
  cli/render.cpp
  cli/assemble.cpp
  cli/creature_scene.cpp
  cli/pose_option.cpp
  cli/build_animals.cpp
  cli/new_creature.cpp
  cli/import.cpp
)
target_include_directories(beastmaster PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(beastmaster PRIVATE
  BM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BM_VERSION="${PROJECT_VERSION}")
target_link_libraries(beastmaster PRIVATE bm_editor_model bm_platform bm_render bm_io bm_import bm_builder bm_engine glfw PkgConfig::IMGUI PkgConfig::EPOXY Threads::Threads)
# The ImGui backend headers live beside the prebuilt library (toolchain.md).
target_include_directories(beastmaster PRIVATE /usr/include/imgui/backends)

# The man page, from the program's own help texts (app/desktop/make_man.cmake).
set(BM_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/beastmaster.1)
add_custom_command(OUTPUT ${BM_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:beastmaster> -DVERSION=${PROJECT_VERSION} -DOUT=${BM_MAN_PAGE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/desktop/make_man.cmake
  DEPENDS beastmaster ${CMAKE_CURRENT_SOURCE_DIR}/desktop/make_man.cmake VERBATIM)
add_custom_target(beastmaster_man ALL DEPENDS ${BM_MAN_PAGE})

# Installed like a desktop application: the program, its animals and examples (found from
# <prefix>/bin as ../share/beastmaster, app/cli/library_dirs.cpp), the desktop entry, AppStream
# metadata, the MIME type of *.beast.json, the icon and the man page.
include(GNUInstallDirs)
set(BM_APP_ID org.beastmaster.Beastmaster)
install(TARGETS beastmaster RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/animals ${PROJECT_SOURCE_DIR}/assets/examples
        DESTINATION ${CMAKE_INSTALL_DATADIR}/beastmaster)
install(FILES desktop/${BM_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/${BM_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES desktop/${BM_APP_ID}.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES desktop/beastmaster.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps
        RENAME ${BM_APP_ID}.png)
install(FILES ${BM_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
