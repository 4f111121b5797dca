pairlab_library(capture DIRS sim)
target_link_libraries(capture PUBLIC pairlab::dataset Threads::Threads
                      PRIVATE PkgConfig::OPENNI2 PkgConfig::LIBUSB ${OpenCV_LIBS} ${CMAKE_DL_LIBS})
target_include_directories(capture PRIVATE ${OpenCV_INCLUDE_DIRS})
