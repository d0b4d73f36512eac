// Undo integrity, as a seeded property test: thousands of random edits go
// through the real commands (the ones the tools and panels push, with their
// drags merged by merge key, their macros, undos and redos in between), then
// everything is undone and the document must serialise byte for byte as it
// started; everything is redone and it must be what it was before the undos.
// Every change signal on the way must also describe the change it reports.

#include "TestDocuments.h"
#include "ErrorText.h"

#include "commands/RegionCommands.h"
#include "commands/TextureCommands.h"
#include "commands/UndoBudget.h"
#include "io/TskFile.h"
#include "io/TskJson.h"

#include <QFile>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <random>

using namespace ts;

namespace {

/// The whole .tsk file the document would be saved as.
QByteArray serialise(const Document &doc, const QString &path)
{
    const QString error = errorText(writeTsk(path, doc.projectFile(), doc.baseQImage()));
    EXPECT_TRUE(error.isEmpty()) << error.toStdString();
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

/// The parts a change from `a` to `b` must name (ChangeEvent.h).
RegionParts requiredParts(const Region &a, const Region &b)
{
    RegionParts p;
    if (a.name != b.name)
        p |= RegionPart::Name;
    if (a.visible != b.visible)
        p |= RegionPart::Visibility;
    if (a.silhouette != b.silhouette)
        p |= RegionPart::Silhouette;
    if (a.splits.size() != b.splits.size())
        p |= RegionPart::Splits;
    for (size_t k = 0; k < std::min(a.splits.size(), b.splits.size()); ++k) {
        if (a.splits[k].points != b.splits[k].points)
            p |= RegionPart::Splits;
        if (a.splits[k].gap != b.splits[k].gap || a.splits[k].far != b.splits[k].far)
            p |= RegionPart::SplitGaps;
    }
    if (a.placements != b.placements)
        p |= RegionPart::Placements;
    if (a.strokes != b.strokes)
        p |= RegionPart::Strokes;
    if (a.contour != b.contour)
        p |= RegionPart::Contour;
    if (a.depth != b.depth)
        p |= RegionPart::Depth;
    if (a.uv != b.uv)
        p |= RegionPart::UvMode;
    if (a.blend != b.blend)
        p |= RegionPart::Blend;
    if (a.texture.has_value() != b.texture.has_value()) {
        p |= RegionPart::TextureChoice | RegionPart::PinImage | RegionPart::TextureTransform;
    } else if (a.texture) {
        if (a.texture->id != b.texture->id || a.texture->wrap != b.texture->wrap)
            p |= RegionPart::TextureChoice;
        if (a.texture->pinImage != b.texture->pinImage)
            p |= RegionPart::PinImage;
        if (a.texture->pinTexture != b.texture->pinTexture || a.texture->scale != b.texture->scale
            || a.texture->rotation != b.texture->rotation)
            p |= RegionPart::TextureTransform;
    }
    return p;
}

class RandomEditor
{
public:
    RandomEditor(Document *doc, unsigned seed)
        : m_doc(doc)
        , m_rng(seed)
    { }

    /// One random user action: an edit (maybe a drag of several merged
    /// steps, maybe a macro), an undo or a redo. True for an undo or a redo.
    bool step()
    {
        QUndoStack *stack = m_doc->undoStack();
        const int what = uniform(0, 99);
        if (what < 8) {
            stack->undo();
            return true;
        } else if (what < 12) {
            stack->redo();
            return true;
        } else if (what < 17) {
            addRegion();
        } else if (what < 20) {
            if (const QString id = anyRegion(); !id.isEmpty())
                stack->push(new RemoveRegion(m_doc, id));
        } else if (what < 24) {
            const int n = regionCount();
            if (n > 0)
                stack->push(new MoveRegion(m_doc, uniform(0, n - 1), uniform(0, n - 1)));
        } else if (what < 28) {
            addTexture();
        } else if (what < 31) {
            if (!m_doc->project().textures.empty()) {
                auto it = m_doc->project().textures.begin();
                std::advance(it, uniform(0, static_cast<int>(m_doc->project().textures.size()) - 1));
                stack->push(new RemoveTexture(m_doc, it->first));
            }
        } else {
            const QString id = anyRegion();
            if (!id.isEmpty())
                editRegion(id, what);
        }
        return false;
    }

private:
    int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_rng); }
    double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_rng); }
    /// Coordinates on a 1/8 pixel grid, so a drag can come back exactly.
    double coord(double lo, double hi) { return std::round(real(lo, hi) * 8.0) / 8.0; }
    Vec2 point() { return {coord(0, 64), coord(0, 48)}; }
    Polyline polyline(int minPoints)
    {
        Polyline p;
        const int n = uniform(minPoints, minPoints + 4);
        for (int k = 0; k < n; ++k)
            p.push_back(point());
        return p;
    }
    int regionCount() const { return static_cast<int>(m_doc->project().regions.size()); }
    QString anyRegion()
    {
        const int n = regionCount();
        if (n == 0)
            return {};
        return QString::fromStdString(m_doc->project().regions[static_cast<size_t>(uniform(0, n - 1))].id);
    }

    void addRegion()
    {
        Region r = test::squareRegion(uniqueRegionId(m_doc->project()), coord(0, 40), coord(0, 30), coord(4, 20));
        const int index = uniform(-1, regionCount() + 1);
        if (uniform(0, 1)) {
            // As the silhouette tool does: the add inside a named parent.
            auto *parent = new QUndoCommand(QStringLiteral("Draw silhouette"));
            new AddRegion(m_doc, std::move(r), index, parent);
            m_doc->undoStack()->push(parent);
        } else {
            m_doc->undoStack()->push(new AddRegion(m_doc, std::move(r), index));
        }
    }

    void addTexture()
    {
        const std::string id = "tex" + std::to_string(m_textures++);
        // As the texture panel names its entries: unique among the images.
        std::string path = "textures/" + id + ".png";
        for (int n = 2; m_doc->projectFile().images.count(path); ++n)
            path = "textures/" + id + "-" + std::to_string(n) + ".png";
        EncodedImage image = test::makeImage(uniform(2, 9), uniform(2, 9));
        QUndoStack *stack = m_doc->undoStack();
        const QString region = anyRegion();
        if (region.isEmpty() || uniform(0, 1)) {
            stack->push(new AddTexture(m_doc, id, path, std::move(image)));
            return;
        }
        // As a paste of a sample texture does: import and bind in one macro.
        stack->beginMacro(QStringLiteral("Paste texture"));
        stack->push(new AddTexture(m_doc, id, path, std::move(image)));
        TextureBinding b = m_doc->region(region)->texture.value_or(TextureBinding{});
        b.id = id;
        b.pinImage = point();
        stack->push(edit::setTexture(m_doc, region, b, QStringLiteral("Paste texture")));
        stack->endMacro();
    }

    std::optional<TextureBinding> randomBinding(const Region &r)
    {
        if (m_doc->project().textures.empty() || uniform(0, 5) == 0)
            return std::nullopt;
        TextureBinding b = r.texture.value_or(TextureBinding{});
        const int change = uniform(0, 5);
        if (change == 0 || !r.texture) {
            auto it = m_doc->project().textures.begin();
            std::advance(it, uniform(0, static_cast<int>(m_doc->project().textures.size()) - 1));
            b.id = it->first;
        }
        if (change == 1)
            b.pinImage = point();
        if (change == 2)
            b.pinTexture = point();
        if (change == 3)
            b.scale = coord(0.25, 4);
        if (change == 4)
            b.rotation = coord(-180, 180);
        if (change == 5)
            b.wrap = static_cast<TextureWrap>(uniform(0, 2));
        return b;
    }

    /// A drag: `steps` commands with one merge key; sometimes the last step
    /// brings the value back to where it began (the command then goes).
    template <typename Make>
    void drag(Make make)
    {
        const int key = nextMergeKey();
        const int steps = uniform(1, 4);
        for (int s = 0; s < steps; ++s)
            m_doc->undoStack()->push(make(key, s == steps - 1 && uniform(0, 3) == 0));
    }

    void editRegion(const QString &id, int what)
    {
        const Region start = *m_doc->region(id);
        QUndoStack *stack = m_doc->undoStack();
        switch (what % 13) {
        case 0: stack->push(edit::renameRegion(m_doc, id, "name " + std::to_string(uniform(0, 9)))); break;
        case 1: stack->push(edit::setVisible(m_doc, id, uniform(0, 1) != 0)); break;
        case 2:
            drag([&](int key, bool back) {
                Polyline p = back ? start.silhouette : m_doc->region(id)->silhouette;
                if (!back)
                    p[static_cast<size_t>(uniform(0, static_cast<int>(p.size()) - 1))] = point();
                // As the silhouette tool's point drag does.
                return edit::setSilhouette(m_doc, id, std::move(p), key, QStringLiteral("Move silhouette point"));
            });
            break;
        case 3: {
            std::vector<Split> splits = start.splits;
            if (splits.empty() || uniform(0, 1)) {
                splits.push_back({polyline(2), 0.0, std::nullopt});
            } else {
                splits.erase(splits.begin() + uniform(0, static_cast<int>(splits.size()) - 1));
            }
            stack->push(edit::setSplits(m_doc, id, std::move(splits), QStringLiteral("Edit split")));
            break;
        }
        case 4:
            if (start.splits.empty())
                break;
            drag([&](int key, bool back) {
                std::vector<Split> splits = back ? start.splits : m_doc->region(id)->splits;
                if (!back) {
                    Split &s = splits[static_cast<size_t>(uniform(0, static_cast<int>(splits.size()) - 1))];
                    s.gap = coord(0, 30);
                    s.far = s.gap > 0 ? std::optional<Vec2>(point()) : std::nullopt;
                }
                return edit::setSplitGaps(m_doc, id, std::move(splits), key);
            });
            break;
        case 5:
            drag([&](int key, bool back) {
                std::vector<Placement> placements = back ? start.placements : m_doc->region(id)->placements;
                if (!back) {
                    if (placements.empty() || uniform(0, 2) == 0)
                        placements.push_back({});
                    Placement &p = placements.back();
                    p.anchor = point();
                    p.center = {real(-1, 1), real(-1, 1)};
                    p.scale = coord(0.01, 0.1);
                    p.rotation = coord(-90, 90);
                    p.palette = static_cast<PaletteKind>(uniform(0, 1));
                }
                return edit::setPlacements(m_doc, id, std::move(placements), QStringLiteral("Place"), key);
            });
            break;
        case 6: {
            std::vector<NormalStroke> strokes = start.strokes;
            if (strokes.empty() || uniform(0, 2))
                strokes.push_back({polyline(2), static_cast<PaletteKind>(uniform(0, 1)), polyline(2)});
            else
                strokes.erase(strokes.begin() + uniform(0, static_cast<int>(strokes.size()) - 1));
            stack->push(edit::setStrokes(m_doc, id, std::move(strokes), QStringLiteral("Add normal stroke")));
            break;
        }
        case 7: stack->push(edit::setContour(m_doc, id, uniform(0, 1) != 0)); break;
        case 8:
            drag([&](int key, bool back) {
                std::optional<DepthRange> d = back ? start.depth : std::optional<DepthRange>();
                if (!back && uniform(0, 4)) {
                    const double nearest = coord(0.5, 2);
                    d = DepthRange{nearest, nearest + coord(0, 2)};
                }
                return edit::setDepth(m_doc, id, d, key);
            });
            break;
        case 9:
        case 10:
            // A texture drag: move the pin, rotate or scale, or choose another.
            drag([&](int key, bool back) {
                const Region &now = *m_doc->region(id);
                return edit::setTexture(m_doc, id, back ? start.texture : randomBinding(now),
                                        QStringLiteral("Move texture"), key);
            });
            break;
        case 11: stack->push(edit::setUvMode(m_doc, id, static_cast<UvMode>(uniform(0, 1)))); break;
        case 12:
            drag([&](int key, bool back) {
                Blend b = back ? start.blend : Blend{coord(0, 1), coord(0, 1)};
                return edit::setBlend(m_doc, id, b, key);
            });
            break;
        }
    }

    Document *m_doc;
    std::mt19937 m_rng;
    int m_textures = 0;
};

/// Checks that every change signal describes its change: a region change
/// names every part that differs and nothing else changed; an add, remove or
/// move is exactly that.
class ChangeChecker
{
public:
    explicit ChangeChecker(Document *doc)
        : m_doc(doc)
        , m_mirror(doc->project())
    {
        QObject::connect(doc, &Document::changed, [this](const ChangeEvent &e) { check(e); });
    }
    int failures() const { return m_failures; }
    int events() const { return m_events; }

private:
    void fail(const std::string &what)
    {
        if (++m_failures <= 5)
            ADD_FAILURE() << "event " << m_events << ": " << what;
    }

    void check(const ChangeEvent &e)
    {
        ++m_events;
        const Project &now = m_doc->project();
        Project expected = m_mirror;
        const std::string id = e.regionId.toStdString();
        switch (e.type) {
        case ChangeEvent::Type::RegionAdded:
            if (e.index < 0 || e.index >= static_cast<int>(now.regions.size()) || now.regions[e.index].id != id)
                return fail("added region not at its index");
            expected.regions.insert(expected.regions.begin() + e.index, now.regions[e.index]);
            break;
        case ChangeEvent::Type::RegionRemoved:
            if (e.index < 0 || e.index >= static_cast<int>(expected.regions.size())
                || expected.regions[e.index].id != id)
                return fail("removed region was not at its index");
            expected.regions.erase(expected.regions.begin() + e.index);
            break;
        case ChangeEvent::Type::RegionMoved: {
            Region r = expected.regions.at(e.fromIndex);
            expected.regions.erase(expected.regions.begin() + e.fromIndex);
            expected.regions.insert(expected.regions.begin() + e.index, r);
            break;
        }
        case ChangeEvent::Type::RegionChanged: {
            Region *before = expected.findRegion(id);
            const Region *after = now.findRegion(id);
            if (!before || !after)
                return fail("changed region " + id + " does not exist");
            const RegionParts need = requiredParts(*before, *after);
            if ((need & ~e.parts) != RegionParts())
                fail("region " + id + " changed parts " + std::to_string(need.toInt()) + " but the event names "
                     + std::to_string(e.parts.toInt()));
            *before = *after;
            break;
        }
        case ChangeEvent::Type::TexturesChanged: expected.textures = now.textures; break;
        case ChangeEvent::Type::Reset: expected = now; break;
        }
        if (!(expected == now))
            fail("the document changed more than its event says");
        m_mirror = now;
    }

    Document *m_doc;
    Project m_mirror;
    int m_failures = 0;
    int m_events = 0;
};

class UndoProperty : public ::testing::TestWithParam<unsigned>
{ };

} // namespace

TEST_P(UndoProperty, UndoingEverythingGivesTheSameBytesAndRedoingGivesTheEnd)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("doc.tsk"));

    std::unique_ptr<Document> doc = test::makeDocument();
    // A texture in the library from the start, so removals and bindings have one.
    doc->addTexture("start", "textures/start.png", test::makeImage(5, 7));
    const QByteArray start = serialise(*doc, file);
    ASSERT_FALSE(start.isEmpty());

    ChangeChecker checker(doc.get());
    RandomEditor editor(doc.get(), GetParam());
    QUndoStack *stack = doc->undoStack();
    for (int k = 0; k < 3000; ++k) {
        editor.step();
        ASSERT_TRUE(validateProject(doc->project()).isEmpty())
            << "step " << k << ": " << validateProject(doc->project()).toStdString();
    }
    // Whatever was undone last stays undone: the end is where the index is.
    const QByteArray end = serialise(*doc, file);
    const int endIndex = stack->index();
    ASSERT_GT(stack->count(), 200); // thousands of steps, hundreds of entries
    ASSERT_GT(checker.events(), 2000);

    stack->setIndex(0);
    EXPECT_EQ(serialise(*doc, file), start);
    EXPECT_EQ(stack->index(), 0);

    stack->setIndex(endIndex);
    EXPECT_EQ(serialise(*doc, file), end);
    stack->setIndex(stack->count());
    stack->setIndex(0);
    EXPECT_EQ(serialise(*doc, file), start);
    EXPECT_EQ(checker.failures(), 0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, UndoProperty, ::testing::Values(1u, 2u, 20251216u));

namespace {

/// The document as data: project.json and every image's bytes.
std::string state(const Document &doc)
{
    std::string s = projectToJson(doc.project()).toStdString();
    for (const auto &[path, image] : doc.projectFile().images) {
        s += "\n" + path + ":";
        if (image.bytes)
            s.append(image.bytes->begin(), image.bytes->end());
    }
    return s;
}

class UndoPropertyWithBudget : public ::testing::TestWithParam<unsigned>
{ };

} // namespace

// The same random editing with a small memory budget, which keeps dropping
// the oldest entries: every undo and redo must still land exactly on the
// state that position had, and the drops never change the document.
TEST_P(UndoPropertyWithBudget, DroppingOldEntriesNeverChangesWhatUndoGives)
{
    std::unique_ptr<Document> doc = test::makeDocument();
    doc->addTexture("start", "textures/start.png", test::makeImage(5, 7));
    QUndoStack *stack = doc->undoStack();
    RandomEditor editor(doc.get(), GetParam());
    std::vector<std::string> states{state(*doc)}; // states[i]: the document at index i
    int drops = 0;
    int checked = 0;
    for (int k = 0; k < 2000; ++k) {
        const int indexBefore = stack->index();
        const bool undoOrRedo = editor.step();
        const std::string now = state(*doc);
        if (undoOrRedo && stack->index() != indexBefore) {
            // An undo or a redo: it must give the state that position had.
            ASSERT_EQ(now, states[static_cast<size_t>(stack->index())]) << "step " << k;
            ++checked;
        }
        states.resize(static_cast<size_t>(stack->count()) + 1);
        states[static_cast<size_t>(stack->index())] = now;

        const int index = stack->index();
        const int count = stack->count();
        const int dropped = trimUndoHistory(doc.get(), 6000);
        if (dropped > 0) {
            ++drops;
            ASSERT_EQ(state(*doc), now) << "a drop changed the document";
            const int from = index - stack->index();
            ASSERT_GE(from, 0);
            ASSERT_EQ(dropped, count - stack->count());
            states.erase(states.begin(), states.begin() + from);
            states.resize(static_cast<size_t>(stack->count()) + 1);
            // What is kept fits 3/4 of the budget, unless the two entries
            // always kept (the last done, the next to redo) are larger alone.
            if (stack->count() > 2) {
                ASSERT_LE(undoHistoryBytes(*doc), std::size_t(6000 / 4 * 3))
                    << "step " << k << ", " << stack->count() << " entries kept of " << count;
            }
        }
    }
    EXPECT_GT(drops, 10);
    EXPECT_GT(checked, 100);
    // Everything still in the history undoes to the oldest kept state and back.
    const std::string end = state(*doc);
    const int endIndex = stack->index();
    stack->setIndex(0);
    EXPECT_EQ(state(*doc), states.front());
    stack->setIndex(endIndex);
    EXPECT_EQ(state(*doc), end);
}

INSTANTIATE_TEST_SUITE_P(Seeds, UndoPropertyWithBudget, ::testing::Values(5u, 6u));
