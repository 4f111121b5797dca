#include "app/studio/shortcuts.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QGuiApplication>
#include <QHeaderView>
#include <QScreen>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

namespace pairlab::studio {

const std::vector<ShortcutEntry>& shortcutList() {
  static const std::vector<ShortcutEntry> list = {
      {"Everywhere", "Ctrl+N / Ctrl+O / Ctrl+W / Ctrl+Q", "new, open, close study; quit"},
      {"Everywhere", "? or F1", "this sheet"},
      {"Clips", "Down / Up (also from the list)", "next / previous clip"},
      {"Clips", "Enter", "save and go to the next clip"},
      {"Clips", "Left / Right, Shift+Left / Right", "one frame / ten frames"},
      {"Clips", "Home / End", "first / last frame"},
      {"Clips", "Space", "play / pause"},
      {"Clips", "J", "jump to the suggested contact"},
      {"Clips", "C", "contact frame = this frame"},
      {"Clips", "1 2 3", "hand of A: left, right, both"},
      {"Clips", "7 8 9", "hand of B: left, right, both"},
      {"Clips", "[ ]", "trim start / end = this frame"},
      {"Clips", "G O S N T", "flags: glitch, occlusion, swapped, incomplete, other"},
      {"Clips", "A / X", "accept / reject"},
      {"Clips", "D", "adjudicate: choose the annotators' version training uses"},
      {"Clips", "Ctrl+Z, Ctrl+Y (Ctrl+Shift+Z)", "undo, redo"},
      {"Clips", "Ctrl+S", "save a new version"},
      {"Takes", "Down / Up", "next / previous take"},
      {"Takes", "Enter or double-click", "open the take in Clips at its contact frame"},
      {"Takes", "Left / Right, Shift+Left / Right, Home / End, Space", "frames and playback"},
      {"Grid", "Enter or double-click a cell", "its takes on the Takes page"},
      {"Session", "Space", "record / stop"},
      {"Session", "F", "start anyway (pre-flight failed)"},
      {"Session", "A / R / S", "accept / retake / skip"},
      {"Session", "U / Z", "undo the last skip / the last accept"},
      {"Session", "P", "replay the take under review"},
  };
  return list;
}

QDialog* makeShortcutSheet(QWidget* parent) {
  auto* dialog = new QDialog(parent);
  dialog->setObjectName(QStringLiteral("shortcutSheet"));
  dialog->setWindowTitle(QObject::tr("Keyboard shortcuts"));
  const auto& list = shortcutList();
  auto* table = new QTableWidget(static_cast<int>(list.size()), 3, dialog);
  table->setObjectName(QStringLiteral("shortcutTable"));
  table->setHorizontalHeaderLabels({QObject::tr("page"), QObject::tr("keys"), QObject::tr("does")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int r = 0; r < static_cast<int>(list.size()); ++r) {
    table->setItem(r, 0, new QTableWidgetItem(list[r].page));
    table->setItem(r, 1, new QTableWidgetItem(list[r].keys));
    table->setItem(r, 2, new QTableWidgetItem(list[r].what));
  }
  // On a screen narrower than the lines, what a key does wraps instead of being cut.
  table->setWordWrap(true);
  table->setTextElideMode(Qt::ElideNone);
  table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  QObject::connect(table->horizontalHeader(), &QHeaderView::sectionResized, table,
                   [table] { table->resizeRowsToContents(); });
  table->resizeColumnsToContents();
  table->resizeRowsToContents();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::hide);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(table);
  layout->addWidget(buttons);
  // As wide as its longest lines (a fixed 640 px cut the keys and what they do), as tall as
  // its rows, within the screen.
  int width = table->frameWidth() * 2 + table->verticalScrollBar()->sizeHint().width();
  for (int c = 0; c < table->columnCount(); ++c) width += table->columnWidth(c);
  int height = table->frameWidth() * 2 + table->horizontalHeader()->sizeHint().height();
  for (int r = 0; r < table->rowCount(); ++r) height += table->rowHeight(r);
  const QMargins margins = layout->contentsMargins();
  QSize size(
      width + margins.left() + margins.right(),
      height + margins.top() + margins.bottom() + layout->spacing() + buttons->sizeHint().height());
  if (const QScreen* screen = parent ? parent->screen() : QGuiApplication::primaryScreen())
    size = size.boundedTo(screen->availableGeometry().size() * 0.9);
  // What a key does takes the width left (wrapping when the screen is narrow).
  table->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
  dialog->resize(size);
  return dialog;
}

}  // namespace pairlab::studio
