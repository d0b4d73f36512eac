#pragma once

// Each test starts from no stored settings: a member constructed before the
// window (declare it first), so that what one test leaves behind (a view
// option, a folder, a preference) cannot change the next one's window.
// QStandardPaths' test mode keeps the settings away from the user's own.

#include <QSettings>
#include <QStandardPaths>

namespace ts::test {

struct FreshSettings {
    FreshSettings()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }
};

} // namespace ts::test
