// A child process for the kill-during-save tests: saves two versions of a
// file to the same target, one after the other, for ever, until it is killed.
//
//   texsketch_save_loop tsk A.tsk B.tsk TARGET   project saves (writeTsk)
//   texsketch_save_loop png A.png B.png TARGET   image exports (exportFlattened)
//
// It prints "ready" once both versions are in memory, then only saves.

#include "export/FlattenedExport.h"
#include "ErrorText.h"
#include "image/ImageIO.h"
#include "io/TskFile.h"

#include <QCoreApplication>
#include <QString>

#include <cstdio>

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    if (argc != 5) {
        std::fprintf(stderr, "usage: %s tsk|png A B TARGET\n", argv[0]);
        return 2;
    }
    const QString mode = QString::fromLocal8Bit(argv[1]);
    const QString target = QString::fromLocal8Bit(argv[4]);
    if (mode == QLatin1String("tsk")) {
        ts::Expected<ts::ProjectFile> a = ts::readTsk(QString::fromLocal8Bit(argv[2]));
        ts::Expected<ts::ProjectFile> b = ts::readTsk(QString::fromLocal8Bit(argv[3]));
        if (!a || !b) {
            std::fprintf(stderr, "%s\n", qPrintable(ts::errorText(a) + ts::errorText(b)));
            return 1;
        }
        std::puts("ready");
        std::fflush(stdout);
        for (;;)
            for (const ts::ProjectFile *f : {&*b, &*a})
                if (const QString e = ts::errorText(ts::writeTsk(target, *f)); !e.isEmpty()) {
                    std::fprintf(stderr, "%s\n", qPrintable(e));
                    return 1;
                }
    }
    if (mode == QLatin1String("png")) {
        ts::Expected<ts::ImageBuffer> a = ts::readImageFile(argv[2]);
        ts::Expected<ts::ImageBuffer> b = ts::readImageFile(argv[3]);
        if (!a || !b) {
            std::fprintf(stderr, "%s%s\n", a.message().c_str(), b.message().c_str());
            return 1;
        }
        std::puts("ready");
        std::fflush(stdout);
        for (;;)
            for (const ts::ImageBuffer *img : {&*b, &*a})
                if (const ts::Expected<void> r = ts::exportFlattened(target, *img); !r) {
                    std::fprintf(stderr, "%s\n", qPrintable(ts::errorText(r)));
                    return 1;
                }
    }
    return 2;
}
