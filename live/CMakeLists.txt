# The live partner: a stored model answering a tracked person at sensor rate, published over
# ZeroMQ (docs/live.md). Above capture (frames) and trainer (the Generator).
pairlab_library(live)
target_link_libraries(live PUBLIC pairlab::capture pairlab::trainer
                      PRIVATE cppzmq nlohmann_json::nlohmann_json)
