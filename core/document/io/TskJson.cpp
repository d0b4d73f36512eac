#include "io/TskJson.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QJsonValue>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace ts {
namespace {

// ---------------------------------------------------------------------------
// Syntax errors: Qt gives a byte offset; the user wants a line and a column.

struct TextPosition {
    int line = 1;
    int column = 1;
};

/// 1-based line and column (in characters, not bytes) of byte `offset`.
TextPosition positionOf(const QByteArray &bytes, qsizetype offset)
{
    TextPosition pos;
    offset = std::clamp<qsizetype>(offset, 0, bytes.size());
    for (qsizetype i = 0; i < offset; ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (c == '\n') {
            ++pos.line;
            pos.column = 1;
        } else if ((c & 0xC0) != 0x80) { // not a UTF-8 continuation byte
            ++pos.column;
        }
    }
    return pos;
}

bool isNumberChar(char c)
{
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

bool isWordChar(char c)
{
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

/// Qt reports NaN, Infinity and numbers too large for a double alike as an
/// "illegal number", with an offset at or just after the token. Tells them
/// apart, so the message says what is wrong, and moves `offset` to the token.
QString describeIllegalNumber(const QByteArray &bytes, qsizetype &offset)
{
    const qsizetype n = bytes.size();
    qsizetype begin = std::min(offset, n);
    // A word such as NaN or Infinity, possibly signed, starting at the offset.
    qsizetype end = begin;
    if (end < n && (bytes[end] == '-' || bytes[end] == '+'))
        ++end;
    qsizetype wordEnd = end;
    while (wordEnd < n && isWordChar(bytes[wordEnd]))
        ++wordEnd;
    if (wordEnd > end) {
        const QByteArray word = bytes.mid(end, wordEnd - end).toLower();
        offset = begin;
        if (word == "nan" || word == "infinity" || word == "inf")
            return QStringLiteral("NaN and infinite numbers are not allowed");
        return QStringLiteral("illegal value");
    }
    // A numeric token that ends at (or contains) the offset.
    while (begin > 0 && isNumberChar(bytes[begin - 1]))
        --begin;
    end = begin;
    while (end < n && isNumberChar(bytes[end]))
        ++end;
    if (end > begin) {
        const std::string token = bytes.mid(begin, end - begin).toStdString();
        char *stop = nullptr;
        errno = 0;
        const double value = std::strtod(token.c_str(), &stop);
        const bool outOfRange = errno == ERANGE;
        offset = begin;
        if (stop == token.c_str() + token.size() && std::isinf(value))
            return QStringLiteral("the number %1 is too large (it would be infinite)")
                .arg(QString::fromStdString(token));
        if (stop == token.c_str() + token.size() && outOfRange)
            return QStringLiteral("the number %1 is too small for a double").arg(QString::fromStdString(token));
    }
    return QStringLiteral("illegal number");
}

// ---------------------------------------------------------------------------
// Reading, with JSON paths in the messages.

QString member(const QString &path, const char *key)
{
    return path.isEmpty() ? QString::fromLatin1(key) : path + QLatin1Char('.') + QLatin1String(key);
}

QString element(const QString &path, qsizetype i)
{
    return path + QLatin1Char('[') + QString::number(i) + QLatin1Char(']');
}

QString describe(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Bool: return QStringLiteral("a boolean");
    case QJsonValue::Double: return QStringLiteral("a number");
    case QJsonValue::String: return QStringLiteral("a string");
    case QJsonValue::Array: return QStringLiteral("an array");
    case QJsonValue::Object: return QStringLiteral("an object");
    case QJsonValue::Undefined: break;
    }
    return QStringLiteral("nothing");
}

class Reader
{
public:
    QString error;

    bool fail(const QString &path, const QString &what)
    {
        if (error.isEmpty())
            error = path.isEmpty() ? what : path + QStringLiteral(": ") + what;
        return false;
    }

    /// The value of `key`, or fails (unless `optional`) when it is absent.
    bool field(const QJsonObject &o, const QString &path, const char *key, QJsonValue &out, bool optional = false)
    {
        const auto it = o.constFind(QLatin1String(key));
        if (it == o.constEnd()) {
            if (optional) {
                out = QJsonValue(QJsonValue::Undefined);
                return true;
            }
            return fail(path, QStringLiteral("missing required field \"%1\"").arg(QLatin1String(key)));
        }
        out = it.value();
        return true;
    }

    bool expect(bool ok, const QString &path, const QString &expected, const QJsonValue &found)
    {
        return ok || fail(path, QStringLiteral("expected %1, found %2").arg(expected, describe(found)));
    }

    bool string(const QJsonObject &o, const QString &path, const char *key, std::string &out)
    {
        QJsonValue v;
        if (!field(o, path, key, v) || !expect(v.isString(), member(path, key), QStringLiteral("a string"), v))
            return false;
        out = v.toString().toStdString();
        return true;
    }

    bool number(const QJsonObject &o, const QString &path, const char *key, double &out)
    {
        QJsonValue v;
        if (!field(o, path, key, v) || !expect(v.isDouble(), member(path, key), QStringLiteral("a number"), v))
            return false;
        out = v.toDouble();
        return true;
    }

    bool boolean(const QJsonObject &o, const QString &path, const char *key, bool &out, bool optional = false)
    {
        QJsonValue v;
        if (!field(o, path, key, v, optional))
            return false;
        if (v.isUndefined())
            return true; // optional and absent: keep the default
        if (!expect(v.isBool(), member(path, key), QStringLiteral("true or false"), v))
            return false;
        out = v.toBool();
        return true;
    }

    bool object(const QJsonObject &o, const QString &path, const char *key, QJsonObject &out)
    {
        QJsonValue v;
        if (!field(o, path, key, v) || !expect(v.isObject(), member(path, key), QStringLiteral("an object"), v))
            return false;
        out = v.toObject();
        return true;
    }

    bool array(const QJsonObject &o, const QString &path, const char *key, QJsonArray &out)
    {
        QJsonValue v;
        if (!field(o, path, key, v) || !expect(v.isArray(), member(path, key), QStringLiteral("an array"), v))
            return false;
        out = v.toArray();
        return true;
    }

    /// `[a, b]`: exactly two numbers. `axes` names them in the message ("x, y").
    bool point(const QJsonValue &v, const QString &path, const char *axes, Vec2 &out)
    {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
            return fail(path, QStringLiteral("expected [%1] numbers").arg(QLatin1String(axes)));
        out = {a[0].toDouble(), a[1].toDouble()};
        return true;
    }

    bool point(const QJsonObject &o, const QString &path, const char *key, const char *axes, Vec2 &out)
    {
        QJsonValue v;
        return field(o, path, key, v) && point(v, member(path, key), axes, out);
    }

    /// null or a point; an absent key counts as null only when `optional`.
    bool nullablePoint(const QJsonObject &o, const QString &path, const char *key, const char *axes,
                       std::optional<Vec2> &out, bool optional = false)
    {
        QJsonValue v;
        if (!field(o, path, key, v, optional))
            return false;
        if (v.isNull() || v.isUndefined()) {
            out.reset();
            return true;
        }
        if (!v.isArray())
            return fail(member(path, key), QStringLiteral("expected null or [%1] numbers").arg(QLatin1String(axes)));
        Vec2 p;
        if (!point(v, member(path, key), axes, p))
            return false;
        out = p;
        return true;
    }

    bool polyline(const QJsonObject &o, const QString &path, const char *key, const char *axes, Polyline &out)
    {
        QJsonArray a;
        if (!array(o, path, key, a))
            return false;
        const QString p = member(path, key);
        out.clear();
        out.reserve(static_cast<std::size_t>(a.size()));
        for (qsizetype i = 0; i < a.size(); ++i) {
            Vec2 pt;
            if (!point(a[i], element(p, i), axes, pt))
                return false;
            out.push_back(pt);
        }
        return true;
    }

    template <typename Enum>
    bool enumeration(const QJsonObject &o, const QString &path, const char *key,
                     std::optional<Enum> (*fromString)(const std::string &), const char *choices, Enum &out)
    {
        QJsonValue v;
        if (!field(o, path, key, v))
            return false;
        const QString p = member(path, key);
        const std::optional<Enum> e = v.isString() ? fromString(v.toString().toStdString()) : std::nullopt;
        if (!e) {
            const QString found = v.isString() ? QLatin1Char('"') + v.toString() + QLatin1Char('"') : describe(v);
            return fail(p, QStringLiteral("expected %1, found %2").arg(QLatin1String(choices), found));
        }
        out = *e;
        return true;
    }

    /// Each element of array `key` must be an object; `each` reads it.
    template <typename T, typename Each>
    bool objects(const QJsonObject &o, const QString &path, const char *key, std::vector<T> &out, Each each)
    {
        QJsonArray a;
        if (!array(o, path, key, a))
            return false;
        const QString p = member(path, key);
        out.clear();
        out.reserve(static_cast<std::size_t>(a.size()));
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString ep = element(p, i);
            if (!expect(a[i].isObject(), ep, QStringLiteral("an object"), a[i]))
                return false;
            T item;
            if (!(this->*each)(a[i].toObject(), ep, item))
                return false;
            out.push_back(std::move(item));
        }
        return true;
    }

    bool split(const QJsonObject &o, const QString &path, Split &s)
    {
        return polyline(o, path, "points", "x, y", s.points) && number(o, path, "gap", s.gap)
            && nullablePoint(o, path, "far", "x, y", s.far, /*optional=*/true);
    }

    bool placement(const QJsonObject &o, const QString &path, Placement &pl)
    {
        return nullablePoint(o, path, "seed", "x, y", pl.seed)
            && enumeration(o, path, "palette", paletteKindFromString, "\"convex\" or \"concave\"", pl.palette)
            && point(o, path, "anchor", "x, y", pl.anchor) && point(o, path, "center", "u, v", pl.center)
            && number(o, path, "scale", pl.scale) && number(o, path, "rotation", pl.rotation);
    }

    bool stroke(const QJsonObject &o, const QString &path, NormalStroke &s)
    {
        return polyline(o, path, "canvas", "x, y", s.canvas)
            && enumeration(o, path, "palette", paletteKindFromString, "\"convex\" or \"concave\"", s.palette)
            && polyline(o, path, "path", "u, v", s.path);
    }

    bool depth(const QJsonObject &o, const QString &path, std::optional<DepthRange> &out)
    {
        QJsonValue v;
        if (!field(o, path, "depth", v))
            return false;
        const QString p = member(path, "depth");
        if (v.isNull()) {
            out.reset();
            return true;
        }
        if (!expect(v.isObject(), p, QStringLiteral("null or an object"), v))
            return false;
        DepthRange d;
        if (!number(v.toObject(), p, "nearest", d.nearest) || !number(v.toObject(), p, "furthest", d.furthest))
            return false;
        out = d;
        return true;
    }

    bool texture(const QJsonObject &o, const QString &path, std::optional<TextureBinding> &out)
    {
        QJsonValue v;
        if (!field(o, path, "texture", v))
            return false;
        const QString p = member(path, "texture");
        if (v.isNull()) {
            out.reset();
            return true;
        }
        if (!expect(v.isObject(), p, QStringLiteral("null or an object"), v))
            return false;
        const QJsonObject t = v.toObject();
        TextureBinding b;
        if (!string(t, p, "id", b.id) || !point(t, p, "pin_image", "x, y", b.pinImage)
            || !point(t, p, "pin_texture", "s, t", b.pinTexture) || !number(t, p, "scale", b.scale)
            || !number(t, p, "rotation", b.rotation)
            || !enumeration(t, p, "wrap", textureWrapFromString, "\"repeat\", \"mirror\" or \"clamp\"", b.wrap))
            return false;
        out = std::move(b);
        return true;
    }

    bool region(const QJsonObject &o, const QString &path, Region &r)
    {
        QJsonObject blend;
        return string(o, path, "id", r.id) && string(o, path, "name", r.name) && boolean(o, path, "visible", r.visible)
            && polyline(o, path, "silhouette", "x, y", r.silhouette)
            && objects(o, path, "splits", r.splits, &Reader::split)
            && objects(o, path, "placements", r.placements, &Reader::placement)
            && objects(o, path, "strokes", r.strokes, &Reader::stroke) && depth(o, path, r.depth)
            && texture(o, path, r.texture)
            && enumeration(o, path, "uv", uvModeFromString, "\"propagate\" or \"global\"", r.uv)
            && object(o, path, "blend", blend) && number(blend, member(path, "blend"), "opacity", r.blend.opacity)
            && number(blend, member(path, "blend"), "shading", r.blend.shading)
            && boolean(o, path, "contour", r.contour, /*optional=*/true) && extension(o, path, r);
    }

    /// The region's own "x-texsketch" object (optional, and so is each key):
    /// "stroke_reach", a number.
    bool extension(const QJsonObject &o, const QString &path, Region &r)
    {
        QJsonValue v;
        if (!field(o, path, "x-texsketch", v, /*optional=*/true))
            return false;
        if (!v.isObject())
            return true; // an older file (or another writer's value): the defaults
        const QString p = member(path, "x-texsketch");
        const QJsonObject x = v.toObject();
        if (x.contains(QLatin1String("stroke_reach")))
            return number(x, p, "stroke_reach", r.strokeReach);
        return true;
    }

    bool header(const QJsonObject &o)
    {
        if (!o.contains(QLatin1String("format")))
            return fail({}, QStringLiteral("not a TexSketch project: missing field \"format\""));
        const QJsonValue v = o.value(QLatin1String("format"));
        if (!v.isString() || v.toString() != QLatin1String("texsketch")) {
            const QString found = v.isString() ? QLatin1Char('"') + v.toString() + QLatin1Char('"') : describe(v);
            return fail(QStringLiteral("format"),
                        QStringLiteral("not a TexSketch project: expected \"texsketch\", found %1").arg(found));
        }
        QJsonValue versionValue;
        if (!field(o, {}, "version", versionValue)
            || !expect(versionValue.isDouble(), QStringLiteral("version"), QStringLiteral("a number"), versionValue))
            return false;
        const double version = versionValue.toDouble();
        if (version > kTskFormatVersion)
            return fail({},
                        QStringLiteral("made by a newer version of TexSketch (file format version %1; this "
                                       "version reads version %2)")
                            .arg(version, 0, 'g', 17)
                            .arg(kTskFormatVersion));
        if (version != kTskFormatVersion)
            return fail(QStringLiteral("version"),
                        QStringLiteral("unsupported version %1 (this version reads version %2)")
                            .arg(version, 0, 'g', 17)
                            .arg(kTskFormatVersion));
        return true;
    }

    bool project(const QJsonObject &o, Project &p)
    {
        if (!header(o) || !string(o, {}, "image", p.image))
            return false;
        QJsonObject textures;
        if (!object(o, {}, "textures", textures))
            return false;
        for (auto it = textures.constBegin(); it != textures.constEnd(); ++it) {
            const QString tp = QStringLiteral("textures.") + it.key();
            if (!expect(it.value().isString(), tp, QStringLiteral("an entry path string"), it.value()))
                return false;
            p.textures[it.key().toStdString()] = it.value().toString().toStdString();
        }
        return objects(o, {}, "regions", p.regions, &Reader::region);
    }
};

// ---------------------------------------------------------------------------
// Validation of the model.

class Validator
{
public:
    QString error;

    bool fail(const QString &path, const QString &what)
    {
        if (error.isEmpty())
            error = path + QStringLiteral(": ") + what;
        return false;
    }

    bool finite(double v, const QString &path)
    {
        return std::isfinite(v) || fail(path, QStringLiteral("NaN and infinite numbers are not allowed"));
    }

    bool finite(Vec2 p, const QString &path)
    {
        return (std::isfinite(p.x) && std::isfinite(p.y))
            || fail(path, QStringLiteral("NaN and infinite numbers are not allowed"));
    }

    bool polyline(const Polyline &line, const QString &path, std::size_t minPoints)
    {
        for (std::size_t i = 0; i < line.size(); ++i)
            if (!finite(line[i], element(path, static_cast<qsizetype>(i))))
                return false;
        if (line.size() < minPoints)
            return fail(path, QStringLiteral("needs at least %1 points, has %2").arg(minPoints).arg(line.size()));
        return true;
    }

    bool unitInterval(double v, const QString &path)
    {
        return (finite(v, path) && v >= 0.0 && v <= 1.0)
            || fail(path, QStringLiteral("must be between 0 and 1, is %1").arg(v, 0, 'g', 17));
    }

    bool region(const Project &project, const Region &r, const QString &path)
    {
        if (!(r.strokeReach >= Region::kMinStrokeReach && r.strokeReach <= Region::kMaxStrokeReach))
            return fail(member(member(path, "x-texsketch"), "stroke_reach"),
                        QStringLiteral("must be between %1 and %2, is %3")
                            .arg(Region::kMinStrokeReach)
                            .arg(Region::kMaxStrokeReach)
                            .arg(r.strokeReach, 0, 'g', 17));
        if (!isValidRegionId(r.id))
            return fail(member(path, "id"),
                        QStringLiteral("\"%1\" is not a valid region id (1 to 64 of A-Z a-z 0-9 _ -)")
                            .arg(QString::fromStdString(r.id)));
        if (!polyline(r.silhouette, member(path, "silhouette"), 3))
            return false;
        for (std::size_t i = 0; i < r.splits.size(); ++i) {
            const Split &s = r.splits[i];
            const QString sp = element(member(path, "splits"), static_cast<qsizetype>(i));
            if (!polyline(s.points, member(sp, "points"), 2) || !finite(s.gap, member(sp, "gap")))
                return false;
            if (s.gap < 0.0)
                return fail(member(sp, "gap"), QStringLiteral("must be >= 0, is %1").arg(s.gap, 0, 'g', 17));
            if (s.far && !finite(*s.far, member(sp, "far")))
                return false;
            if (s.gap > 0.0 && !s.far)
                return fail(member(sp, "far"),
                            QStringLiteral("a split with a gap > 0 needs a \"far\" point, found null"));
        }
        for (std::size_t i = 0; i < r.placements.size(); ++i) {
            const Placement &pl = r.placements[i];
            const QString pp = element(member(path, "placements"), static_cast<qsizetype>(i));
            if ((pl.seed && !finite(*pl.seed, member(pp, "seed"))) || !finite(pl.anchor, member(pp, "anchor"))
                || !finite(pl.center, member(pp, "center")) || !finite(pl.scale, member(pp, "scale"))
                || !finite(pl.rotation, member(pp, "rotation")))
                return false;
        }
        for (std::size_t i = 0; i < r.strokes.size(); ++i) {
            const NormalStroke &s = r.strokes[i];
            const QString sp = element(member(path, "strokes"), static_cast<qsizetype>(i));
            if (!polyline(s.canvas, member(sp, "canvas"), 2) || !polyline(s.path, member(sp, "path"), 2))
                return false;
        }
        if (r.depth) {
            const QString dp = member(path, "depth");
            if (!finite(r.depth->nearest, member(dp, "nearest")) || !finite(r.depth->furthest, member(dp, "furthest")))
                return false;
            if (r.depth->nearest <= 0.0 || r.depth->furthest <= 0.0)
                return fail(dp,
                            QStringLiteral("nearest and furthest must be > 0, are %1 and %2")
                                .arg(r.depth->nearest, 0, 'g', 17)
                                .arg(r.depth->furthest, 0, 'g', 17));
            if (r.depth->nearest > r.depth->furthest)
                return fail(dp,
                            QStringLiteral("nearest (%1) must not be larger than furthest (%2)")
                                .arg(r.depth->nearest, 0, 'g', 17)
                                .arg(r.depth->furthest, 0, 'g', 17));
        }
        if (r.texture) {
            const TextureBinding &t = *r.texture;
            const QString tp = member(path, "texture");
            if (project.textures.find(t.id) == project.textures.end())
                return fail(member(tp, "id"),
                            QStringLiteral("unknown texture id \"%1\" (not in \"textures\")")
                                .arg(QString::fromStdString(t.id)));
            if (!finite(t.pinImage, member(tp, "pin_image")) || !finite(t.pinTexture, member(tp, "pin_texture"))
                || !finite(t.scale, member(tp, "scale")) || !finite(t.rotation, member(tp, "rotation")))
                return false;
        }
        return unitInterval(r.blend.opacity, member(member(path, "blend"), "opacity"))
            && unitInterval(r.blend.shading, member(member(path, "blend"), "shading"));
    }

    bool project(const Project &p)
    {
        for (const auto &[id, entry] : p.textures)
            if (id.empty())
                return fail(QStringLiteral("textures"), QStringLiteral("a texture id must not be empty"));
        for (std::size_t i = 0; i < p.regions.size(); ++i) {
            const QString rp = element(QStringLiteral("regions"), static_cast<qsizetype>(i));
            if (!region(p, p.regions[i], rp))
                return false;
            for (std::size_t j = 0; j < i; ++j)
                if (p.regions[j].id == p.regions[i].id)
                    return fail(member(rp, "id"),
                                QStringLiteral("duplicate region id \"%1\" (also regions[%2])")
                                    .arg(QString::fromStdString(p.regions[i].id))
                                    .arg(j));
        }
        return true;
    }
};

// ---------------------------------------------------------------------------
// Writing.

QJsonArray toJson(Vec2 p)
{
    return QJsonArray{p.x, p.y};
}

QJsonValue toJson(const std::optional<Vec2> &p)
{
    return p ? QJsonValue(toJson(*p)) : QJsonValue(QJsonValue::Null);
}

QJsonArray toJson(const Polyline &line)
{
    QJsonArray a;
    for (const Vec2 &p : line)
        a.append(toJson(p));
    return a;
}

QString str(const std::string &s)
{
    return QString::fromStdString(s);
}

QJsonObject toJson(const Region &r)
{
    QJsonArray splits;
    for (const Split &s : r.splits)
        splits.append(QJsonObject{{"points", toJson(s.points)}, {"gap", s.gap}, {"far", toJson(s.far)}});
    QJsonArray placements;
    for (const Placement &pl : r.placements)
        placements.append(QJsonObject{{"seed", toJson(pl.seed)},
                                      {"palette", toString(pl.palette)},
                                      {"anchor", toJson(pl.anchor)},
                                      {"center", toJson(pl.center)},
                                      {"scale", pl.scale},
                                      {"rotation", pl.rotation}});
    QJsonArray strokes;
    for (const NormalStroke &s : r.strokes)
        strokes.append(
            QJsonObject{{"canvas", toJson(s.canvas)}, {"palette", toString(s.palette)}, {"path", toJson(s.path)}});
    QJsonValue depth(QJsonValue::Null);
    if (r.depth)
        depth = QJsonObject{{"nearest", r.depth->nearest}, {"furthest", r.depth->furthest}};
    QJsonValue texture(QJsonValue::Null);
    if (r.texture)
        texture = QJsonObject{{"id", str(r.texture->id)},
                              {"pin_image", toJson(r.texture->pinImage)},
                              {"pin_texture", toJson(r.texture->pinTexture)},
                              {"scale", r.texture->scale},
                              {"rotation", r.texture->rotation},
                              {"wrap", toString(r.texture->wrap)}};
    QJsonObject o{{"id", str(r.id)},
                  {"name", str(r.name)},
                  {"visible", r.visible},
                  {"silhouette", toJson(r.silhouette)},
                  {"splits", splits},
                  {"placements", placements},
                  {"strokes", strokes},
                  {"depth", depth},
                  {"texture", texture},
                  {"uv", toString(r.uv)},
                  {"blend", QJsonObject{{"opacity", r.blend.opacity}, {"shading", r.blend.shading}}},
                  {"contour", r.contour}};
    // The editor's own settings, only where they differ from the defaults
    // (so a file that had none keeps exactly the spec's fields).
    if (r.strokeReach != Region::kDefaultStrokeReach)
        o.insert(QStringLiteral("x-texsketch"), QJsonObject{{"stroke_reach", r.strokeReach}});
    return o;
}

} // namespace

TskJsonResult projectFromJson(const QByteArray &bytes)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        qsizetype offset = parseError.offset;
        QString what = parseError.errorString();
        if (parseError.error == QJsonParseError::IllegalNumber)
            what = describeIllegalNumber(bytes, offset);
        const TextPosition pos = positionOf(bytes, offset);
        TskJsonResult result;
        result.error = QStringLiteral("line %1, column %2: %3").arg(pos.line).arg(pos.column).arg(what);
        result.line = pos.line;
        result.column = pos.column;
        return result;
    }
    if (!doc.isObject())
        return {std::nullopt, QStringLiteral("expected a JSON object at the top level")};
    return projectFromJsonObject(doc.object());
}

TskJsonResult projectFromJsonObject(const QJsonObject &object)
{
    Reader reader;
    Project project;
    if (!reader.project(object, project))
        return {std::nullopt, reader.error};
    QString invalid = validateProject(project);
    if (!invalid.isEmpty())
        return {std::nullopt, invalid};
    return {std::move(project), {}};
}

QJsonObject projectToJsonObject(const Project &project)
{
    QJsonObject textures;
    for (const auto &[id, path] : project.textures)
        textures.insert(str(id), str(path));
    QJsonArray regions;
    for (const Region &r : project.regions)
        regions.append(toJson(r));
    return QJsonObject{{"format", "texsketch"},
                       {"version", kTskFormatVersion},
                       {"image", str(project.image)},
                       {"textures", textures},
                       {"regions", regions}};
}

QByteArray projectToJson(const Project &project)
{
    // Qt writes doubles in their shortest round-trip form, and an object's
    // keys in sorted order: the output depends on the Project alone.
    return QJsonDocument(projectToJsonObject(project)).toJson(QJsonDocument::Indented);
}

QString validateProject(const Project &project)
{
    Validator v;
    v.project(project);
    return v.error;
}

QString projectLimitsError(const Project &project, const FileLimits &limits)
{
    auto tooMany = [](const QString &path, std::size_t n, const char *what, std::int64_t limit) {
        return QStringLiteral("%1: %2 %3, more than the limit of %4")
            .arg(path)
            .arg(n)
            .arg(QLatin1String(what))
            .arg(limit);
    };
    if (project.regions.size() > static_cast<std::size_t>(limits.maxRegions))
        return tooMany(QStringLiteral("regions"), project.regions.size(), "regions", limits.maxRegions);
    if (project.textures.size() > static_cast<std::size_t>(limits.maxTextures))
        return tooMany(QStringLiteral("textures"), project.textures.size(), "textures", limits.maxTextures);
    std::int64_t total = 0;
    QString error;
    auto points = [&](const Polyline &line, const QString &path) {
        total += static_cast<std::int64_t>(line.size());
        if (line.size() > static_cast<std::size_t>(limits.maxPointsPerPolyline))
            error = tooMany(path, line.size(), "points", limits.maxPointsPerPolyline);
        else if (total > limits.maxTotalPoints)
            error = QStringLiteral("%1: the project has more than the limit of %2 points in all")
                        .arg(path)
                        .arg(limits.maxTotalPoints);
        return error.isEmpty();
    };
    auto count = [&](const QString &rp, const char *key, std::size_t n) {
        if (n > static_cast<std::size_t>(limits.maxPolylinesPerRegion))
            error = tooMany(member(rp, key), n, key, limits.maxPolylinesPerRegion);
        return error.isEmpty();
    };
    for (std::size_t i = 0; i < project.regions.size(); ++i) {
        const Region &r = project.regions[i];
        const QString rp = element(QStringLiteral("regions"), static_cast<qsizetype>(i));
        if (!count(rp, "splits", r.splits.size()) || !count(rp, "placements", r.placements.size())
            || !count(rp, "strokes", r.strokes.size()) || !points(r.silhouette, member(rp, "silhouette")))
            return error;
        for (std::size_t k = 0; k < r.splits.size(); ++k)
            if (!points(r.splits[k].points, member(element(member(rp, "splits"), static_cast<qsizetype>(k)), "points")))
                return error;
        for (std::size_t k = 0; k < r.strokes.size(); ++k) {
            const QString sp = element(member(rp, "strokes"), static_cast<qsizetype>(k));
            if (!points(r.strokes[k].canvas, member(sp, "canvas")) || !points(r.strokes[k].path, member(sp, "path")))
                return error;
        }
    }
    return {};
}

} // namespace ts
