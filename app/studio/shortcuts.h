// The studio's keys, page by page: the one list the Help > Keyboard shortcuts sheet (and `?`)
// shows. Pages handle their keys themselves; this list is what they promise.
#pragma once

#include <QString>
#include <vector>

class QDialog;
class QWidget;

namespace pairlab::studio {

struct ShortcutEntry {
  QString page;  // "Clips", "Takes", "Session", "Everywhere"
  QString keys;
  QString what;
};

const std::vector<ShortcutEntry>& shortcutList();

// A non-modal sheet (object name "shortcutSheet") listing shortcutList(); owned by `parent`.
QDialog* makeShortcutSheet(QWidget* parent);

}  // namespace pairlab::studio
