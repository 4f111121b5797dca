// The live partner's transport: a ZeroMQ publisher (XPUB, so it sees who subscribes). Sending
// never blocks: each subscriber has its own queue of at most `send_hwm` messages in ZeroMQ,
// and a subscriber that does not read loses its newest messages while the others get all of
// theirs (ZeroMQ's PUB drop policy); each message's `seq` lets a subscriber count its losses.
// Not thread-safe (a ZeroMQ socket is not): use it from one thread at a time, e.g. set up and
// wait_for_subscribers() on one, then hand it to the live partner's thread.
#pragma once

#include <chrono>
#include <memory>
#include <string>

namespace pairlab::live {

class ZmqPublisher {
 public:
  // Binds `endpoint` (tcp://127.0.0.1:5555, ipc:///tmp/x, tcp://127.0.0.1:* for any port).
  // Throws std::runtime_error naming the endpoint when it cannot be bound.
  explicit ZmqPublisher(const std::string& endpoint, int send_hwm = 256);
  ~ZmqPublisher();
  ZmqPublisher(const ZmqPublisher&) = delete;
  ZmqPublisher& operator=(const ZmqPublisher&) = delete;

  // The bound endpoint, with the port filled in.
  const std::string& endpoint() const;
  // Waits until at least `count` subscriptions are in, at most `timeout`; returns how many.
  int wait_for_subscribers(int count, std::chrono::milliseconds timeout);
  int subscribers();  // subscriptions in now (reads pending (un)subscribe notices)
  // Queues the message for every subscriber; never waits for one.
  void publish(const std::string& message);
  long long sent() const;
  long long failed() const;  // messages ZeroMQ refused outright (not per-subscriber losses)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pairlab::live
