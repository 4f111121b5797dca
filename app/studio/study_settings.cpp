#include "app/studio/study_settings.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace pairlab::studio {

QString studySettingsGroup(const std::filesystem::path& study) {
  std::error_code error;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(study, error);
  if (error) canonical = std::filesystem::absolute(study);
  // Hex, not the path itself: QSettings keys must not contain '/' runs or odd characters.
  return QStringLiteral("studies/") +
         QString::fromLatin1(QByteArray::fromStdString(canonical.string()).toHex());
}

void keepSettingsPrivate() {
  const std::string file = QSettings().fileName().toStdString();
  QDir().mkpath(QFileInfo(QString::fromStdString(file)).absolutePath());
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
  if (fd >= 0) ::close(fd);
  ::chmod(file.c_str(), 0600);
}

QVariant studySetting(const std::filesystem::path& study, const QString& key,
                      const QVariant& fallback) {
  return QSettings().value(studySettingsGroup(study) + QLatin1Char('/') + key, fallback);
}

void setStudySetting(const std::filesystem::path& study, const QString& key,
                     const QVariant& value) {
  QSettings().setValue(studySettingsGroup(study) + QLatin1Char('/') + key, value);
}

}  // namespace pairlab::studio
