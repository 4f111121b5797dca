// A C++ subscriber of `pairlab live` (docs/live.md): prints one line per message (B's root and
// right hand, the predicted contact) and, at the end, how many messages it lost and the
// latencies (frame arrival to B generated, and to the message received here: both stamps are
// the host's steady clock, which every process on the machine shares).
// Run: build/bench/live_subscriber tcp://127.0.0.1:5555 [messages] [--summary] [--idle S]
//   messages: stop after this many (0: no limit); --summary: no line per message;
//   --idle S: stop S seconds after the last message (once one has come).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "dataset/layout.h"
#include "live/live_message.h"

namespace {

long long steady_now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double percentile_ms(std::vector<long long> us, double p) {
  if (us.empty()) return 0.0;
  std::sort(us.begin(), us.end());
  return static_cast<double>(us[static_cast<std::size_t>(p * static_cast<double>(us.size() - 1))]) /
         1000.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string endpoint = "tcp://127.0.0.1:5555";
  long long limit = 0;
  bool summary = false;
  int idle_ms = 0;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--summary") {
      summary = true;
    } else if (a == "--idle" && i + 1 < argc) {
      idle_ms = static_cast<int>(std::atof(argv[++i]) * 1000.0);
    } else if (positional++ == 0) {
      endpoint = a;
    } else {
      limit = std::atoll(a.c_str());
    }
  }
  zmq::context_t context;
  zmq::socket_t sub(context, zmq::socket_type::sub);
  sub.set(zmq::sockopt::subscribe, "");
  if (idle_ms > 0) sub.set(zmq::sockopt::rcvtimeo, idle_ms);
  sub.connect(endpoint);
  long long received = 0, lost = 0, next = -1;
  std::vector<long long> generated_us, received_us;
  while (limit == 0 || received < limit) {
    zmq::message_t msg;
    if (!sub.recv(msg)) {
      if (received > 0) break;  // idle after the last message: the run has ended
      continue;
    }
    const long long now = steady_now_us();
    try {
      const auto m = pairlab::live::live_message_from_json(msg.to_string_view());
      if (next >= 0 && m.seq > next) lost += m.seq - next;
      next = m.seq + 1;
      ++received;
      generated_us.push_back(m.generated_us - m.host_time_us);
      received_us.push_back(now - m.host_time_us);
      if (summary) continue;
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
  std::printf("frame arrival -> B generated: median %.3f ms, p99 %.3f ms, max %.3f ms\n",
              percentile_ms(generated_us, 0.5), percentile_ms(generated_us, 0.99),
              percentile_ms(generated_us, 1.0));
  std::printf("frame arrival -> message received: median %.3f ms, p99 %.3f ms, max %.3f ms\n",
              percentile_ms(received_us, 0.5), percentile_ms(received_us, 0.99),
              percentile_ms(received_us, 1.0));
  return 0;
}
