// Settings that belong to one study (the last page shown, a page's form, a device address):
// kept in QSettings under a group keyed by the study file's canonical path, so opening another
// study never carries them over. Settings of the person (the annotator's name, recent files)
// stay global.
#pragma once

#include <QString>
#include <QVariant>
#include <filesystem>

namespace pairlab::studio {

// "studies/<hex of the canonical path>": the group every per-study key lives under.
QString studySettingsGroup(const std::filesystem::path& study);

QVariant studySetting(const std::filesystem::path& study, const QString& key,
                      const QVariant& fallback = {});
void setStudySetting(const std::filesystem::path& study, const QString& key, const QVariant& value);

// studio.conf (QSettings' file) readable by its owner only: it names studies, servers and
// annotators. Made 600 at start; Qt's writes replace the file keeping its mode.
void keepSettingsPrivate();

}  // namespace pairlab::studio
