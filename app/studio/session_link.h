// The Session page's private parts shared by its files (session_page*.cpp): the bridge from the
// session's worker thread, and which events the session allows now.
#pragma once

#include <QMetaObject>
#include <algorithm>
#include <atomic>
#include <mutex>

#include "app/studio/session_page.h"

namespace pairlab::studio {

// The bridge from the session's worker (session_worker.h) to the page: each copy it publishes
// posts one queued call at a time (pending), and never after the page let go of the link
// (page == nullptr).
struct SessionLink {
  std::mutex mutex;
  SessionPage* page = nullptr;
  std::atomic<bool> pending{false};

  void notify() {
    if (pending.exchange(true)) return;
    std::lock_guard lock(mutex);
    if (page) QMetaObject::invokeMethod(page, "onSessionChanged", Qt::QueuedConnection);
  }
  void release() {
    std::lock_guard lock(mutex);
    page = nullptr;
  }
};

inline bool eventAllowed(const capture::SessionView& view, capture::SessionEvent event) {
  return std::find(view.allowed.begin(), view.allowed.end(), event) != view.allowed.end();
}

}  // namespace pairlab::studio
