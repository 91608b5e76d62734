# player: the real-time kiosk program. One folder per concern:
#   model/  pure solid-group heightfield model (Eigen only; no GL, no devices, no I/O)
#   config/ player YAML config -> model constants and app settings
#   input/  device backends (xwiimote, SDL2 controllers, keyboard/mouse, trace replay) + pure mapping
#   view/   OpenGL renderer (SDL2 window or headless EGL)
#   app/    the `player` executable
foreach(dir model config input view app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
