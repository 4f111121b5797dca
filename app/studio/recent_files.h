// The recently opened study files, newest first, kept in the user's QSettings.
#pragma once

#include <QString>
#include <QStringList>

namespace pairlab::studio {

class RecentFiles {
 public:
  static constexpr int kMax = 8;
  static QStringList list();
  static void add(const QString& path);     // moves it to the front
  static void remove(const QString& path);  // e.g. a file that no longer opens
  static void clear();
};

}  // namespace pairlab::studio
