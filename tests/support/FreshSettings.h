#pragma once

// Each test starts from no stored settings: a member constructed before the
// window (declare it first), so that what one test leaves behind (a view
// option, a folder, a preference) cannot change the next one's window.
// The settings live in a folder of this test process's own, away from the
// user's and from the other test processes CTest runs at the same time
// (each test is a process of its own, two at once with -j2).

#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace ts::test {

struct FreshSettings {
    FreshSettings()
    {
        QStandardPaths::setTestModeEnabled(true);
        static const QTemporaryDir folder; // removed when the process ends
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, folder.path());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, folder.path());
        QSettings().clear();
    }
};

} // namespace ts::test
