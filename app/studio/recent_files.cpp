#include "app/studio/recent_files.h"

#include <QFileInfo>
#include <QSettings>

namespace pairlab::studio {
namespace {
const QString kKey = QStringLiteral("recentStudies");

QString normalised(const QString& path) {
  return QFileInfo(path).absoluteFilePath();
}

void store(const QStringList& files) {
  QSettings settings;
  settings.setValue(kKey, files);
}
}  // namespace

QStringList RecentFiles::list() {
  return QSettings().value(kKey).toStringList();
}

void RecentFiles::add(const QString& path) {
  QStringList files = list();
  const QString full = normalised(path);
  files.removeAll(full);
  files.prepend(full);
  while (files.size() > kMax) files.removeLast();
  store(files);
}

void RecentFiles::remove(const QString& path) {
  QStringList files = list();
  files.removeAll(normalised(path));
  store(files);
}

void RecentFiles::clear() {
  store({});
}

}  // namespace pairlab::studio
