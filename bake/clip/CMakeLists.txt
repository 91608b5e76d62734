# np_clip: clip.h5 reader/writer (HDF5 C API) and the XDMF sidecar. The only code that sees HDF5.
add_library(np_clip
  clip_pose.cpp
  clip_reader.cpp
  clip_writer.cpp
  h5_handle.cpp
  xdmf.cpp
)
target_include_directories(np_clip PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_clip PUBLIC np_atlas PRIVATE hdf5::hdf5 hdf5::hdf5_cpp np_warnings)
