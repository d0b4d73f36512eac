// Saving cannot lose work: a child process saves two versions of a file to
// the same target in a loop (SaveLoop.cpp) and is killed (SIGKILL) after a
// random delay, many times. After every kill the target must be exactly the
// old file or the new one, whole, never a mix or a broken file.

#include "IoTestSupport.h"
#include "ErrorText.h"

#include "export/FlattenedExport.h"
#include "image/ImageIO.h"
#include "io/TskFile.h"

#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QProcess>
#include <QThread>

#include <algorithm>
#include <functional>
#include <random>

namespace ts::test {
namespace {

QByteArray sha(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256)
                                       : QByteArray();
}

ProjectFile projectAround(const Bytes &png)
{
    ProjectFile file;
    file.project.image = "image.png";
    EncodedImage image;
    image.bytes = std::make_shared<const Bytes>(png);
    Expected<ImageBuffer> decoded = decodeImage(png, "image.png");
    EXPECT_TRUE(decoded) << decoded.message();
    image.pixels = std::make_shared<const ImageBuffer>(std::move(*decoded));
    file.images.emplace("image.png", std::move(image));
    return file;
}

/// The kill delays span about four saves, however fast this machine saves:
/// `oneSaveMs` is one save timed here, and at least `floorMs`.
int delaySpan(qint64 oneSaveMs, int floorMs)
{
    return static_cast<int>(std::max<qint64>(floorMs, 4 * oneSaveMs));
}

struct KillCounts {
    int kills = 0;
    int interrupted = 0; ///< kills that left a temporary: the kill came in the middle of a save
    int sawA = 0, sawB = 0;
};

/// How many kills must land in the middle of a save (leave a temporary).
constexpr int kMinInterrupted = 10;

/// Starts the loop at least `runs` times, kills it after 0 to `maxDelayMs`
/// ms, and checks the target after each kill with `valid`; goes on (up to
/// four times `runs`) until kMinInterrupted kills have landed in the middle
/// of a save. Where a save's file is written varies with the machine and its
/// load (a loaded 2-core CI machine spends more of each save encoding in
/// memory, before the temporary exists): 7 of 60 kills once.
KillCounts killRepeatedly(const QString &mode, const QString &a, const QString &b, const QString &target, int runs,
                          int maxDelayMs, const std::function<void(const QString &)> &valid)
{
    const QByteArray shaA = sha(a), shaB = sha(b);
    const QString folder = QFileInfo(target).absolutePath();
    const QString name = QFileInfo(target).fileName();
    std::mt19937 random(20240611);
    std::uniform_int_distribution<int> delay(0, maxDelayMs);
    KillCounts counts;
    for (int run = 0; run < 4 * runs && (run < runs || counts.interrupted < kMinInterrupted); ++run) {
        SCOPED_TRACE(run);
        QProcess child;
        child.start(QStringLiteral(TEXSKETCH_SAVE_LOOP_PATH), {mode, a, b, target});
        EXPECT_TRUE(child.waitForStarted(10000));
        // "ready": both versions are in memory; from now on it only saves.
        QByteArray out;
        while (!out.contains("ready") && child.state() == QProcess::Running && child.waitForReadyRead(20000))
            out += child.readAllStandardOutput();
        EXPECT_TRUE(out.contains("ready")) << child.readAllStandardError().constData();
        QThread::msleep(static_cast<unsigned long>(delay(random)));
        EXPECT_EQ(child.state(), QProcess::Running) << "the loop stopped: " << child.readAllStandardError().constData();
        child.kill(); // SIGKILL: no clean-up of any kind
        EXPECT_TRUE(child.waitForFinished(10000));
        ++counts.kills;

        const QByteArray now = sha(target);
        EXPECT_TRUE(now == shaA || now == shaB) << "after a kill the target is neither the old file nor the new one";
        counts.sawA += now == shaA;
        counts.sawB += now == shaB;
        valid(target);
        // A kill during a save leaves its hidden temporary (and only that).
        QStringList others = QDir(folder).entryList(QDir::Files | QDir::Hidden);
        others.removeAll(name);
        for (const QString &other : others) {
            EXPECT_TRUE(other.startsWith(QLatin1Char('.') + name + QLatin1Char('-'))) << other.toStdString();
            QFile::remove(folder + QLatin1Char('/') + other);
        }
        counts.interrupted += others.isEmpty() ? 0 : 1;
    }
    return counts;
}

TEST(SaveKill, AKilledProjectSaveLeavesTheOldFileOrTheNewOne)
{
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.tsk")), b = dir.filePath(QStringLiteral("b.tsk"));
    ASSERT_EQ(errorText(writeTsk(a, projectAround(noisePng(900, 700)))), QString());
    ASSERT_EQ(errorText(writeTsk(b, projectAround(noisePng(900, 701)))), QString());
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("target")));
    const QString target = dir.filePath(QStringLiteral("target/project-a-b.tsk"));
    ASSERT_TRUE(QFile::copy(a, target));
    QElapsedTimer timer;
    timer.start();
    ASSERT_EQ(errorText(writeTsk(dir.filePath(QStringLiteral("timed.tsk")), projectAround(noisePng(900, 700)))),
              QString());
    const int span = delaySpan(timer.elapsed(), 250);

    const KillCounts counts = killRepeatedly(QStringLiteral("tsk"), a, b, target, 60, span, [](const QString &t) {
        const Expected<ProjectFile> r = readTsk(t);
        EXPECT_TRUE(r) << r.message();
    });
    RecordProperty("interrupted", counts.interrupted);
    std::printf("%d kills, %d in the middle of a save; target was A %d times, B %d times\n", counts.kills,
                counts.interrupted, counts.sawA, counts.sawB);
    // The kills did land inside saves, and saves did complete between them.
    EXPECT_GE(counts.interrupted, kMinInterrupted);
    EXPECT_GE(counts.sawA, 5);
    EXPECT_GE(counts.sawB, 5);
}

TEST(SaveKill, AKilledImageExportLeavesTheOldFileOrTheNewOne)
{
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.png")), b = dir.filePath(QStringLiteral("b.png"));
    writeAll(a, noisePng(700, 500));
    writeAll(b, noisePng(700, 501));
    // The loop writes what exportFlattened encodes; the reference files are
    // made the same way, so that the bytes can be compared.
    QElapsedTimer timer;
    timer.start();
    for (const QString &p : {a, b}) {
        Expected<ImageBuffer> img = readImageFile(p.toStdString());
        ASSERT_TRUE(img) << img.message();
        ASSERT_TRUE(exportFlattened(p, *img));
    }
    const int span = delaySpan(timer.elapsed() / 2, 250);
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("target")));
    const QString target = dir.filePath(QStringLiteral("target/render.png"));
    ASSERT_TRUE(QFile::copy(a, target));

    const KillCounts counts = killRepeatedly(QStringLiteral("png"), a, b, target, 50, span, [](const QString &t) {
        const Expected<ImageBuffer> r = readImageFile(t.toStdString());
        EXPECT_TRUE(r) << r.message();
    });
    std::printf("%d kills, %d in the middle of an export; target was A %d times, B %d times\n", counts.kills,
                counts.interrupted, counts.sawA, counts.sawB);
    EXPECT_GE(counts.interrupted, kMinInterrupted);
    EXPECT_GE(counts.sawA, 3);
    EXPECT_GE(counts.sawB, 3);
}

} // namespace
} // namespace ts::test
