// The shape palettes' gesture tools share AbstractTool's life cycle: the
// partner-path tool is active exactly while a normal stroke waits for its
// partner (the placement tool otherwise), the palettes relay the active
// tool's status hint and cursor, and a language change retranslates both.

#include "palette/PartnerPathTool.h"
#include "palette/PlacementTool.h"
#include "palette/ShapePalettes.h"
#include "tools/ToolEnvironment.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTranslator>

#include <gtest/gtest.h>

namespace ts::test {

namespace {

/// Marks every text of the palettes' tools, as a translation would change them.
class MarkingTranslator : public QTranslator
{
public:
    QString translate(const char *context, const char *sourceText, const char *, int) const override
    {
        const QByteArray c(context);
        if (c == "ts::PartnerPathTool" || c == "ts::PlacementTool")
            return QStringLiteral("[T] ") + QString::fromUtf8(sourceText);
        return {};
    }
    bool isEmpty() const override { return false; }
};

} // namespace

TEST(PaletteTools, PartnerPathToolIsActiveExactlyWhileAStrokeWaits)
{
    ToolEnvironment env;
    ShapePalettes palettes(&env);
    palettes.resize(320, 560);
    PartnerPathTool *partner = palettes.partnerPathTool();
    PlacementTool *placement = palettes.placementTool();
    ASSERT_NE(partner, nullptr);
    ASSERT_NE(placement, nullptr);

    EXPECT_FALSE(partner->isActive());
    EXPECT_TRUE(placement->isActive());
    EXPECT_EQ(palettes.activeTool(), placement);
    EXPECT_FALSE(placement->statusHint().isEmpty());
    EXPECT_EQ(palettes.statusHint(), placement->statusHint());

    QSignalSpy hints(&palettes, &ShapePalettes::statusHintChanged);
    env.setPendingStroke(PendingStroke{QStringLiteral("r1"), Polyline{{10, 10}, {40, 40}}});
    EXPECT_TRUE(partner->isActive());
    EXPECT_FALSE(placement->isActive());
    EXPECT_EQ(palettes.activeTool(), partner);
    EXPECT_FALSE(partner->statusHint().isEmpty());
    EXPECT_NE(partner->statusHint(), placement->statusHint());
    ASSERT_EQ(hints.count(), 1);
    EXPECT_EQ(hints.takeFirst().at(0).toString(), partner->statusHint());
    EXPECT_EQ(palettes.cursor().shape(), Qt::CrossCursor);

    env.setPendingStroke(std::nullopt);
    EXPECT_FALSE(partner->isActive());
    EXPECT_TRUE(placement->isActive());
    ASSERT_EQ(hints.count(), 1);
    EXPECT_EQ(hints.takeFirst().at(0).toString(), placement->statusHint());
}

TEST(PaletteTools, ALanguageChangeRetranslatesTheTools)
{
    ToolEnvironment env;
    ShapePalettes palettes(&env);
    env.setPendingStroke(PendingStroke{QStringLiteral("r1"), Polyline{{10, 10}, {40, 40}}});
    PartnerPathTool *partner = palettes.partnerPathTool();
    const QString hint = partner->statusHint(), name = partner->name();
    const QString placementHint = palettes.placementTool()->statusHint();
    ASSERT_FALSE(hint.isEmpty());
    ASSERT_FALSE(name.isEmpty());

    QSignalSpy hints(&palettes, &ShapePalettes::statusHintChanged);
    MarkingTranslator translator;
    ASSERT_TRUE(QCoreApplication::installTranslator(&translator)); // posts QEvent::LanguageChange
    QCoreApplication::processEvents();
    EXPECT_EQ(partner->statusHint(), QStringLiteral("[T] ") + hint);
    EXPECT_EQ(partner->name(), QStringLiteral("[T] ") + name);
    EXPECT_EQ(palettes.placementTool()->statusHint(), QStringLiteral("[T] ") + placementHint);
    EXPECT_EQ(palettes.statusHint(), partner->statusHint());
    ASSERT_GE(hints.count(), 1);
    EXPECT_EQ(hints.last().at(0).toString(), partner->statusHint());

    QCoreApplication::removeTranslator(&translator);
    QCoreApplication::processEvents();
    EXPECT_EQ(partner->statusHint(), hint);
    EXPECT_EQ(partner->name(), name);
}

} // namespace ts::test
