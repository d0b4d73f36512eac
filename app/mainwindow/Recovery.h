#pragma once

// Recovery copies of unsaved work (docs/architecture.md, "Autosave and
// recovery"). Each running editor is a *session* with an id; its copy is
//
//   <dir>/<id>.tsk    the document, an ordinary .tsk file, replaced atomically
//   <dir>/<id>.json   what it is: the document's own file (or none), the time
//   <dir>/<id>.lock   a QLockFile the session holds while it runs
//
// A copy whose lock no live process holds belongs to an editor that crashed
// or was killed: that is what the next start offers back. No widgets here.

#include "io/ProjectFile.h"
#include "model/Expected.h"

#include <QDateTime>
#include <QImage>
#include <QList>
#include <QString>

#include <functional>
#include <map>
#include <memory>
#include <optional>

class QLockFile;

namespace ts {

/// A recovery copy found on disk.
struct RecoveryCopy {
    QString session; ///< the id of the session that wrote it
    QString tskPath; ///< the copy itself
    QString originalFile; ///< the document's own file; empty for an untitled one
    QString displayName; ///< as the title bar showed it
    QDateTime savedAt; ///< when the copy was written (UTC)
};

/// What the copy is of: written next to the .tsk as <id>.json.
struct RecoveryInfo {
    QString originalFile;
    QString displayName;
    QDateTime savedAt;
};

/// The recovery folder: TEXSKETCH_RECOVERY_DIR when set (tests), else the
/// "recovery/directory" setting, else <AppLocalDataLocation>/recovery.
QString defaultRecoveryDirectory();

/// Writes a recovery copy of `file` for session `session` into `dir`: the
/// .tsk first, atomically, then the .json, atomically. Safe on any thread
/// (it touches only its arguments and the files). An error's message names
/// the file and the problem.
Expected<void> writeRecoveryCopy(const QString &dir, const QString &session, const ProjectFile &file,
                                 const QImage &thumbnail, const RecoveryInfo &info);

/// The copy to offer at start: the newest of `orphans`, or none.
std::optional<RecoveryCopy> recoveryToOffer(const QList<RecoveryCopy> &orphans);

/// One session's recovery folder. GUI thread only, except writeRecoveryCopy().
class RecoveryStore
{
public:
    /// Creates `dir` when needed and takes this session's lock.
    explicit RecoveryStore(const QString &dir);
    ~RecoveryStore();
    RecoveryStore(const RecoveryStore &) = delete;
    RecoveryStore &operator=(const RecoveryStore &) = delete;

    QString directory() const { return m_dir; }
    QString session() const { return m_session; }
    /// False when the folder cannot be made or locked (then nothing is written).
    bool isUsable() const { return m_usable; }
    QString copyPath() const;
    bool hasCopy() const;

    /// Removes this session's copy (after a save, a clean exit, a discard).
    void removeOwnCopy();

    /// Copies left by sessions that no running editor holds, newest first.
    /// Their locks are taken, so that another editor starting at the same
    /// time cannot offer them too; discard() or adopt() lets each go.
    QList<RecoveryCopy> orphans();
    /// Deletes an orphan's files.
    void discard(const RecoveryCopy &copy);
    /// Makes an orphan this session's own copy (after it was restored), so
    /// that it is still there if this session crashes too.
    bool adopt(const RecoveryCopy &copy);

private:
    QString pathFor(const QString &session, const char *suffix) const;
    void release(const QString &session);

    QString m_dir;
    QString m_session;
    bool m_usable = false;
    std::unique_ptr<QLockFile> m_lock;
    std::map<QString, std::unique_ptr<QLockFile>> m_orphanLocks;
};

/// Makes SIGTERM, SIGHUP and SIGINT arrive as a call of `handler` on the GUI
/// thread (through a self-pipe and a QSocketNotifier), so a recovery copy can
/// be written before the program ends. Call once, after the QApplication
/// exists. Crashes (SIGSEGV, SIGABRT, ...) are not caught: nothing can be
/// serialised safely from a broken process, so the last timed copy is what
/// the next start offers.
void installTerminationHandler(std::function<void(int signal)> handler);

} // namespace ts
