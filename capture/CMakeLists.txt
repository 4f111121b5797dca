pairlab_library(capture)
target_link_libraries(capture PUBLIC pairlab::dataset pairlab::sim Threads::Threads
                      PRIVATE PkgConfig::OPENNI2 PkgConfig::LIBUSB ${CMAKE_DL_LIBS})
# The virtual Kinect driver plugin and the private OpenNI2 folder programs load it from.
include(GNUInstallDirs)
add_subdirectory(driver)
target_link_libraries(capture PUBLIC pairlab_openni_runtime)
