# bake: the offline toolchain. One folder per concern:
#   sim/    pure spring-mass model (Eigen + Threads only; no I/O)
#   scene/  YAML scene -> sim::Model (strict loading with file:line:column diagnostics)
#   clip/   clip.h5 reader/writer (HDF5) and the XDMF sidecar
#   render/ OpenCV renderer of clip frames and the atlas writer
#   set/    clip sets: the set file and `bake set` (parallel bakes, cross-clip transitions)
#   cli/    the `bake` executable (CLI11)
foreach(dir sim scene clip render set cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
