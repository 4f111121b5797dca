pairlab_gtest(trainer_test DIRS ${CMAKE_CURRENT_SOURCE_DIR}
              LIBS pairlab::trainer pairlab::capture nlohmann_json::nlohmann_json)
