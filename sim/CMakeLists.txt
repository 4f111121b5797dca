# The performer simulator and the virtual Kinect's ground-truth wire: Eigen and dataset only, so
# the driver plugin can link it without pulling OpenNI2 or libusb into the runtime that loads it.
pairlab_library(sim)
target_link_libraries(sim PUBLIC pairlab::dataset)
