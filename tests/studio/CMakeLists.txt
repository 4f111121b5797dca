# The studio under QTest on the offscreen platform: real widgets, real study files.
set(CMAKE_AUTOMOC ON)  # Qt only here: the libraries know nothing of Qt
file(GLOB studio_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(studio_test ${studio_test_sources})
target_link_libraries(studio_test PRIVATE pairlab::studio Qt6::Test)
pairlab_warnings(studio_test)
add_dependencies(studio_test pairlab pairlab-studio)  # the CLI beside it; --help of the program
pairlab_test_paths(FILES workflow_test.cpp DEFINITIONS PAIRLAB_STUDIO_BIN="$<TARGET_FILE:pairlab-studio>")
pairlab_test_paths(FILES server_study_test.cpp DEFINITIONS PAIRLAB_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# One test per class (main.cpp runs the classes PAIRLAB_STUDIO_TESTS names): a failure names its
# class, and CI's rerun of a failed test repeats that class, not the whole studio. Every class
# main.cpp runs is listed here; main.cpp refuses a name it does not know.
foreach(class WidgetsTest WindowTest ClipsTest WorkflowTest NewStudyTest PlanTest DraftsTest
              BusyStudyTest TakeVersionsTest SessionTest TrainTest DefaultPretrainTest LiveTest
              LongRunsTest ReloadTest ServerStudyTest)
  add_test(NAME studio.${class} COMMAND studio_test)
  set_tests_properties(studio.${class} PROPERTIES LABELS studio_test TIMEOUT 300 ENVIRONMENT
                       "QT_QPA_PLATFORM=offscreen;PAIRLAB_BUILD_DIR=${CMAKE_BINARY_DIR};PAIRLAB_PRETRAIN=off;PAIRLAB_STUDIO_TESTS=${class}")
endforeach()
# The window on real screens (Xvfb + openbox, 1024x700 and 1280x800); skipped without them.
add_test(NAME studio_on_screens COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/on_screen.sh
                                        $<TARGET_FILE:studio_test>)
set_tests_properties(studio_on_screens PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "PAIRLAB_BUILD_DIR=${CMAKE_BINARY_DIR};PAIRLAB_PRETRAIN=off")
