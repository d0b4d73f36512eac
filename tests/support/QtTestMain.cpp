// main() for GoogleTest binaries that need a Qt application object: a
// QApplication for widget tests (TEXSKETCH_GUI_TEST_MAIN), else a QCoreApplication.

#include <gtest/gtest.h>

#ifdef TEXSKETCH_GUI_TEST_MAIN
#include <QApplication>
using TestApplication = QApplication;
#else
#include <QCoreApplication>
using TestApplication = QCoreApplication;
#endif

int main(int argc, char **argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    // Widget tests need no display; test discovery runs the binary too.
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    TestApplication app(argc, argv);
    TestApplication::setOrganizationName(QStringLiteral("TexSketch"));
    TestApplication::setApplicationName(QStringLiteral("TexSketchTests"));
    return RUN_ALL_TESTS();
}
