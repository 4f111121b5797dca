#include "live/zmq_publisher.h"

#include <algorithm>
#include <stdexcept>
#include <zmq.hpp>

namespace pairlab::live {

struct ZmqPublisher::Impl {
  zmq::context_t context{1};
  zmq::socket_t socket{context, zmq::socket_type::xpub};
  std::string endpoint;
  int subscriptions = 0;
  long long sent = 0;
  long long failed = 0;

  // XPUB hands us one message per (un)subscription: first byte 1 = subscribe, 0 = unsubscribe.
  void read_subscriptions(std::chrono::milliseconds wait) {
    zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, wait) <= 0) return;
    zmq::message_t notice;
    while (socket.recv(notice, zmq::recv_flags::dontwait)) {
      if (notice.size() > 0) {
        subscriptions += static_cast<const unsigned char*>(notice.data())[0] == 1 ? 1 : -1;
        if (subscriptions < 0) subscriptions = 0;
      }
    }
  }
};

ZmqPublisher::ZmqPublisher(const std::string& endpoint, int send_hwm)
    : impl_(std::make_unique<Impl>()) {
  try {
    impl_->socket.set(zmq::sockopt::sndhwm, send_hwm);
    // Closing must never wait for a subscriber that stopped reading.
    impl_->socket.set(zmq::sockopt::linger, 0);
    // Every subscriber's (un)subscription, not only a topic's first and last: they are counted.
    impl_->socket.set(zmq::sockopt::xpub_verboser, 1);
    impl_->socket.bind(endpoint);
    impl_->endpoint = impl_->socket.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    throw std::runtime_error("cannot publish on " + endpoint + ": " + e.what());
  }
}

ZmqPublisher::~ZmqPublisher() = default;

const std::string& ZmqPublisher::endpoint() const {
  return impl_->endpoint;
}

int ZmqPublisher::wait_for_subscribers(int count, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (impl_->subscriptions < count) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    impl_->read_subscriptions(std::min(left, std::chrono::milliseconds(50)));
  }
  return impl_->subscriptions;
}

int ZmqPublisher::subscribers() {
  impl_->read_subscriptions(std::chrono::milliseconds(0));
  return impl_->subscriptions;
}

void ZmqPublisher::publish(const std::string& message) {
  impl_->read_subscriptions(std::chrono::milliseconds(0));
  try {
    if (impl_->socket.send(zmq::buffer(message), zmq::send_flags::dontwait)) {
      ++impl_->sent;
    } else {
      ++impl_->failed;
    }
  } catch (const zmq::error_t&) {
    ++impl_->failed;
  }
}

long long ZmqPublisher::sent() const {
  return impl_->sent;
}

long long ZmqPublisher::failed() const {
  return impl_->failed;
}

}  // namespace pairlab::live
