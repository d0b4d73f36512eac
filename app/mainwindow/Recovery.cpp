#include "mainwindow/Recovery.h"

#include "ErrorText.h"
#include "io/TskFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QSettings>
#include <QSocketNotifier>
#include <QStandardPaths>
#include <QUuid>

#include <algorithm>
#include <csignal>
#include <functional>

#include <sys/socket.h>
#include <unistd.h>

namespace ts {

namespace {

constexpr char kFormat[] = "texsketch-recovery";

std::optional<RecoveryInfo> readInfo(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly) || f.size() > (1 << 20))
        return std::nullopt;
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    if (o.value(QStringLiteral("format")).toString() != QLatin1String(kFormat))
        return std::nullopt;
    RecoveryInfo info;
    info.originalFile = o.value(QStringLiteral("file")).toString();
    info.displayName = o.value(QStringLiteral("name")).toString();
    info.savedAt = QDateTime::fromString(o.value(QStringLiteral("saved")).toString(), Qt::ISODateWithMs);
    if (!info.savedAt.isValid())
        return std::nullopt;
    return info;
}

Expected<void> writeInfo(const QString &path, const RecoveryInfo &info)
{
    QJsonObject o;
    o.insert(QStringLiteral("format"), QLatin1String(kFormat));
    o.insert(QStringLiteral("version"), 1);
    o.insert(QStringLiteral("file"), info.originalFile);
    o.insert(QStringLiteral("name"), info.displayName);
    o.insert(QStringLiteral("saved"), info.savedAt.toUTC().toString(Qt::ISODateWithMs));
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return failure(f.errorString());
    f.write(QJsonDocument(o).toJson());
    if (!f.commit())
        return failure(f.errorString());
    return {};
}

} // namespace

QString defaultRecoveryDirectory()
{
    const QString env = qEnvironmentVariable("TEXSKETCH_RECOVERY_DIR");
    if (!env.isEmpty())
        return env;
    const QString set = QSettings().value(QStringLiteral("recovery/directory")).toString();
    if (!set.isEmpty())
        return set;
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
        .filePath(QStringLiteral("recovery"));
}

Expected<void> writeRecoveryCopy(const QString &dir, const QString &session, const ProjectFile &file,
                                 const QImage &thumbnail, const RecoveryInfo &info)
{
    const QDir d(dir);
    if (Expected<void> written = writeTsk(d.filePath(session + QStringLiteral(".tsk")), file, thumbnail); !written)
        return written;
    if (const Expected<void> written = writeInfo(d.filePath(session + QStringLiteral(".json")), info); !written)
        return failure(QStringLiteral("cannot write %1: %2")
                           .arg(d.filePath(session + QStringLiteral(".json")), errorText(written)));
    return {};
}

std::optional<RecoveryCopy> recoveryToOffer(const QList<RecoveryCopy> &orphans)
{
    if (orphans.isEmpty())
        return std::nullopt;
    return *std::max_element(orphans.begin(), orphans.end(),
                             [](const RecoveryCopy &a, const RecoveryCopy &b) { return a.savedAt < b.savedAt; });
}

RecoveryStore::RecoveryStore(const QString &dir)
    : m_dir(dir)
    , m_session(QUuid::createUuid().toString(QUuid::WithoutBraces))
{
    if (m_dir.isEmpty() || !QDir().mkpath(m_dir))
        return;
    m_lock = std::make_unique<QLockFile>(pathFor(m_session, ".lock"));
    m_usable = m_lock->tryLock(0);
}

RecoveryStore::~RecoveryStore()
{
    // The copy stays: only a save, a clean exit or a discard removes it.
    m_orphanLocks.clear();
}

QString RecoveryStore::pathFor(const QString &session, const char *suffix) const
{
    return QDir(m_dir).filePath(session + QLatin1String(suffix));
}

QString RecoveryStore::copyPath() const
{
    return pathFor(m_session, ".tsk");
}

bool RecoveryStore::hasCopy() const
{
    return QFileInfo::exists(copyPath());
}

void RecoveryStore::removeOwnCopy()
{
    // The description first: a .tsk without one is never offered.
    QFile::remove(pathFor(m_session, ".json"));
    QFile::remove(pathFor(m_session, ".tsk"));
}

QList<RecoveryCopy> RecoveryStore::orphans()
{
    QList<RecoveryCopy> out;
    if (!m_usable)
        return out;
    const QStringList infos = QDir(m_dir).entryList({QStringLiteral("*.json")}, QDir::Files);
    for (const QString &name : infos) {
        const QString session = QFileInfo(name).completeBaseName();
        if (session == m_session)
            continue;
        auto held = m_orphanLocks.find(session);
        if (held == m_orphanLocks.end()) {
            // A live editor holds its own lock; a dead one's is stale (Qt
            // checks that its process is gone) and we take it.
            auto lock = std::make_unique<QLockFile>(pathFor(session, ".lock"));
            if (!lock->tryLock(0))
                continue;
            held = m_orphanLocks.emplace(session, std::move(lock)).first;
        }
        const std::optional<RecoveryInfo> info = readInfo(pathFor(session, ".json"));
        if (!info || !QFileInfo::exists(pathFor(session, ".tsk"))) {
            discard({session, pathFor(session, ".tsk"), {}, {}, {}});
            continue;
        }
        out.push_back({session, pathFor(session, ".tsk"), info->originalFile, info->displayName, info->savedAt});
    }
    std::sort(out.begin(), out.end(),
              [](const RecoveryCopy &a, const RecoveryCopy &b) { return a.savedAt > b.savedAt; });
    return out;
}

void RecoveryStore::release(const QString &session)
{
    auto it = m_orphanLocks.find(session);
    if (it != m_orphanLocks.end()) {
        it->second->unlock(); // removes the lock file
        m_orphanLocks.erase(it);
    } else {
        QFile::remove(pathFor(session, ".lock"));
    }
}

void RecoveryStore::discard(const RecoveryCopy &copy)
{
    if (copy.session == m_session || copy.session.isEmpty())
        return;
    QFile::remove(pathFor(copy.session, ".json"));
    QFile::remove(pathFor(copy.session, ".tsk"));
    release(copy.session);
}

bool RecoveryStore::adopt(const RecoveryCopy &copy)
{
    if (!m_usable || copy.session == m_session)
        return false;
    removeOwnCopy();
    const bool ok = QFile::rename(pathFor(copy.session, ".tsk"), copyPath());
    if (ok) {
        std::optional<RecoveryInfo> info = readInfo(pathFor(copy.session, ".json"));
        if (info)
            (void)writeInfo(pathFor(m_session, ".json"), *info); // without it the copy is still offered, undated
    }
    QFile::remove(pathFor(copy.session, ".json"));
    QFile::remove(pathFor(copy.session, ".tsk"));
    release(copy.session);
    return ok;
}

// ---- Termination signals, through a self-pipe ----

namespace {

int g_signalPipe[2] = {-1, -1};

extern "C" void onTerminationSignal(int signal)
{
    // Only async-signal-safe calls here: one write of the number.
    const char byte = static_cast<char>(signal);
    [[maybe_unused]] const ssize_t n = ::write(g_signalPipe[0], &byte, 1);
}

} // namespace

void installTerminationHandler(std::function<void(int signal)> handler)
{
    if (g_signalPipe[0] >= 0 || ::socketpair(AF_UNIX, SOCK_STREAM, 0, g_signalPipe) != 0)
        return;
    auto *notifier = new QSocketNotifier(g_signalPipe[1], QSocketNotifier::Read, QCoreApplication::instance());
    QObject::connect(notifier, &QSocketNotifier::activated, notifier, [notifier, handler = std::move(handler)] {
        notifier->setEnabled(false);
        char byte = 0;
        if (::read(g_signalPipe[1], &byte, 1) == 1)
            handler(static_cast<unsigned char>(byte));
        notifier->setEnabled(true);
    });
    struct sigaction action = {};
    action.sa_handler = onTerminationSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (int s : {SIGTERM, SIGHUP, SIGINT})
        ::sigaction(s, &action, nullptr);
}

} // namespace ts
