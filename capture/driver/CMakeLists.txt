# The virtual Kinect: an OpenNI2 driver plugin, built straight into a private OpenNI2 folder
# (${PAIRLAB_OPENNI_DIR}) that every PairLab program loads first through its RUNPATH, so the
# real OpenNI2 runtime finds the driver without any environment (docs/virtual-kinect.md).
get_filename_component(openni_lib_dir "${OPENNI2_LINK_LIBRARIES}" DIRECTORY)
if(NOT openni_lib_dir)
  set(openni_lib_dir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
endif()
set(PAIRLAB_SYSTEM_OPENNI2 ${openni_lib_dir}/libOpenNI2.so.0 CACHE FILEPATH
    "The OpenNI2 runtime the private folder points to")
set(driver_dir ${PAIRLAB_OPENNI_DIR}/OpenNI2/Drivers)
file(MAKE_DIRECTORY ${driver_dir})
file(CREATE_LINK ${PAIRLAB_SYSTEM_OPENNI2} ${PAIRLAB_OPENNI_DIR}/libOpenNI2.so.0 SYMBOLIC)
# Every driver the system has (OniFile for .oni playback, PS1080, libfreenect2's if installed).
file(GLOB system_drivers ${openni_lib_dir}/OpenNI2/Drivers/lib*.so.0)
foreach(system_driver ${system_drivers})
  get_filename_component(name ${system_driver} NAME)
  file(CREATE_LINK ${system_driver} ${driver_dir}/${name} SYMBOLIC)
endforeach()

# The simulator comes in as the `sim` library (Eigen and dataset only): the plugin must not pull
# the capture library (OpenNI2 itself, libusb) into the runtime that loads it.
file(GLOB driver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pairlab_virtual_kinect MODULE ${driver_sources})
target_include_directories(pairlab_virtual_kinect PRIVATE ${PAIRLAB_INCLUDE_ROOT}
                           ${OPENNI2_INCLUDE_DIRS})
target_link_libraries(pairlab_virtual_kinect PRIVATE pairlab::sim Threads::Threads)
target_link_options(pairlab_virtual_kinect PRIVATE
                    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map"
                    "LINKER:--as-needed" "LINKER:-z,defs")
set_target_properties(pairlab_virtual_kinect PROPERTIES
                      PREFIX "lib" OUTPUT_NAME PairLabVirtualKinect SUFFIX ".so.0"
                      LIBRARY_OUTPUT_DIRECTORY ${driver_dir})
pairlab_warnings(pairlab_virtual_kinect)
install(TARGETS pairlab_virtual_kinect
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/OpenNI2/Drivers)

# Programs link this (through pairlab::capture): it builds the driver first. The private
# folder is in every program's RUNPATH in the build tree only (CMAKE_BUILD_RPATH, set at the
# top): an installed program has no RUNPATH and finds the driver where the package put it, in
# the system's OpenNI2 driver folder (docs/decisions/2026-12-24-debian-packages.md).
add_library(pairlab_openni_runtime INTERFACE)
add_dependencies(pairlab_openni_runtime pairlab_virtual_kinect)
