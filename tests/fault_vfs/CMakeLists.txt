# The fault-injection VFS (fault_vfs.h), for tests only: a static library for the tests that
# arm it in their own process, and a preload library for the tests that run the real program.
add_library(pairlab_fault_vfs_preload SHARED preload.cpp fault_vfs.cpp)
add_library(pairlab_fault_vfs STATIC fault_vfs.cpp)
foreach(target pairlab_fault_vfs pairlab_fault_vfs_preload)
  target_include_directories(${target} PUBLIC ${PAIRLAB_INCLUDE_ROOT})
  target_link_libraries(${target} PUBLIC SQLite::SQLite3)
  target_compile_definitions(
    ${target} PRIVATE PAIRLAB_FAULT_VFS_PRELOAD="$<TARGET_FILE:pairlab_fault_vfs_preload>")
  pairlab_warnings(${target})
endforeach()
add_dependencies(pairlab_fault_vfs pairlab_fault_vfs_preload)
