# The studio: pages and widgets in a library (so QTest can drive them), a thin main.
set(CMAKE_AUTOMOC ON)  # Qt only here: the libraries know nothing of Qt
file(GLOB studio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER studio_sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(studio STATIC ${studio_sources})
add_library(pairlab::studio ALIAS studio)
target_include_directories(studio PUBLIC ${PAIRLAB_INCLUDE_ROOT})
target_link_libraries(studio PUBLIC pairlab::dataset pairlab::capture pairlab::annotate
                      pairlab::trainer pairlab::formats pairlab::live Qt6::Widgets Qt6::Charts)
# The Session page colour-maps depth with OpenCV (capture itself does not use it).
target_link_libraries(studio PRIVATE ${OpenCV_LIBS})
target_include_directories(studio SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
pairlab_warnings(studio)
add_executable(pairlab-studio main.cpp)
target_link_libraries(pairlab-studio PRIVATE pairlab::studio)
pairlab_warnings(pairlab-studio)
include(GNUInstallDirs)
install(TARGETS pairlab-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
