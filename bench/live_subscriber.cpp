// A C++ subscriber of `pairlab live` (docs/live.md): prints one line per message (B's root and
// right hand, the predicted contact) and, at the end, how many messages it lost.
// Run: build/bench/live_subscriber tcp://127.0.0.1:5555 [messages]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <zmq.hpp>

#include "dataset/layout.h"
#include "live/live_message.h"

int main(int argc, char** argv) {
  const std::string endpoint = argc > 1 ? argv[1] : "tcp://127.0.0.1:5555";
  const long long limit = argc > 2 ? std::atoll(argv[2]) : 0;
  zmq::context_t context;
  zmq::socket_t sub(context, zmq::socket_type::sub);
  sub.set(zmq::sockopt::subscribe, "");
  sub.connect(endpoint);
  long long received = 0, lost = 0, next = -1;
  while (limit == 0 || received < limit) {
    zmq::message_t msg;
    if (!sub.recv(msg)) continue;
    try {
      const auto m = pairlab::live::live_message_from_json(msg.to_string_view());
      if (next >= 0 && m.seq > next) lost += m.seq - next;
      next = m.seq + 1;
      ++received;
      const auto& layout = pairlab::layout_by_name(m.layout);
      const auto root = m.b.position.col(layout.root);
      const auto hand = m.b.position.col(layout.hand_right);
      std::printf("seq %lld frame %lld B root %.3f %.3f %.3f right hand %.3f %.3f %.3f", m.seq,
                  m.frame, root.x(), root.y(), root.z(), hand.x(), hand.y(), hand.z());
      if (m.contact) std::printf(" contact in %d frames", m.contact->frames_ahead);
      std::printf("\n");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "live_subscriber: %s\n", e.what());
      return 1;
    }
  }
  std::printf("%lld messages, %lld lost\n", received, lost);
  return 0;
}
