# The performer simulator on its own: bodies, motion, the sensor model and the take stream.
pairlab_gtest(sim_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::sim)
