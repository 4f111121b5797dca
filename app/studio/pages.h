// The studio's pages, in the order of the page list. To add a page: write a Page subclass in
// its own files and add one line to kPages in pages.cpp (docs/studio.md). A plain list rather
// than self-registering statics: the studio is a static library, and the linker drops object
// files nothing references, with their registrations.
#pragma once

#include <QString>
#include <functional>
#include <vector>

namespace pairlab::studio {

class Page;

struct PageEntry {
  QString id;     // stable name, for --page and settings: "participants"
  QString title;  // shown in the page list
  std::function<Page*()> make;
};

const std::vector<PageEntry>& registeredPages();

}  // namespace pairlab::studio
