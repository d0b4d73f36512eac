#include "mainwindow/WelcomePage.h"

#include <QEvent>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QRadialGradient>
#include <QVBoxLayout>

#include <cmath>

namespace ts {
namespace {

constexpr int kPicture = 150;
constexpr int kMaxRecent = 6;

/// The photo of the steps' pictures: a ball on a table before a wall.
void paintScene(QPainter &p, const QRectF &r)
{
    p.fillRect(r, QColor(0xc9, 0xbf, 0xb2));
    p.fillRect(QRectF(r.left(), r.top() + r.height() * 0.62, r.width(), r.height() * 0.38), QColor(0x8a, 0x5a, 0x35));
}

QRectF ballRect(const QRectF &r)
{
    const double d = r.height() * 0.62;
    return {r.center().x() - d / 2, r.top() + r.height() * 0.18, d, d};
}

/// The ball, plain (step 1), as clay over a palette (step 2) or textured (step 3).
QPixmap stepPicture(int step, qreal dpr)
{
    QPixmap pix(QSize(kPicture, kPicture * 3 / 4) * dpr);
    pix.setDevicePixelRatio(dpr);
    QPainter p(&pix);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r(0, 0, kPicture, kPicture * 3 / 4);
    paintScene(p, r);
    const QRectF ball = ballRect(r);
    QRadialGradient shade(ball.center() - QPointF(ball.width() * 0.2, ball.height() * 0.2), ball.width() * 0.7);
    if (step == 0) {
        shade.setColorAt(0, QColor(0xe0, 0x6a, 0x4a));
        shade.setColorAt(1, QColor(0x7a, 0x28, 0x1c));
        p.setBrush(shade);
        p.setPen(Qt::NoPen);
        p.drawEllipse(ball);
        // The outline being drawn: most of the way round, with its anchors.
        p.setPen(QPen(QColor(0x3d, 0xae, 0xe9), 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawArc(ball.adjusted(-1, -1, 1, 1), 90 * 16, 290 * 16);
        p.setBrush(Qt::white);
        p.setPen(QPen(QColor(0x20, 0x20, 0x20), 1));
        for (double a : {90.0, 170.0, 250.0, 330.0, 20.0}) {
            const double t = a * M_PI / 180;
            const QPointF c =
                ball.center() + QPointF(std::cos(t) * (ball.width() / 2 + 1), -std::sin(t) * (ball.height() / 2 + 1));
            p.drawRect(QRectF(c - QPointF(2.5, 2.5), QSizeF(5, 5)));
        }
    } else if (step == 1) {
        shade.setColorAt(0, QColor(0xf2, 0xef, 0xe8));
        shade.setColorAt(1, QColor(0x55, 0x52, 0x4c));
        p.setBrush(shade);
        p.setPen(Qt::NoPen);
        p.drawEllipse(ball);
        // A normal stroke across it.
        p.setPen(QPen(QColor(0xf0, 0x8c, 0x28), 2.5, Qt::SolidLine, Qt::RoundCap));
        QPainterPath stroke;
        stroke.moveTo(ball.left() + ball.width() * 0.12, ball.center().y() + 4);
        stroke.quadTo(ball.center() + QPointF(0, -6),
                      QPointF(ball.right() - ball.width() * 0.12, ball.center().y() + 4));
        p.drawPath(stroke);
    } else {
        // A checker that follows the ball: squares shrink towards its rim.
        p.save();
        QPainterPath clip;
        clip.addEllipse(ball);
        p.setClipPath(clip);
        const int n = 8;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                auto warp = [&](double u, double v) {
                    // u, v in [-1, 1] on the surface -> the image of a sphere.
                    const double su = std::sin(u * M_PI / 2), sv = std::sin(v * M_PI / 2);
                    return ball.center() + QPointF(su * ball.width() / 2, sv * ball.height() / 2);
                };
                const double u0 = -1 + 2.0 * i / n, u1 = -1 + 2.0 * (i + 1) / n;
                const double v0 = -1 + 2.0 * j / n, v1 = -1 + 2.0 * (j + 1) / n;
                QPolygonF cell{warp(u0, v0), warp(u1, v0), warp(u1, v1), warp(u0, v1)};
                p.setPen(Qt::NoPen);
                p.setBrush((i + j) % 2 ? QColor(0x24, 0x3b, 0x6e) : QColor(0xf4, 0xf1, 0xea));
                p.drawPolygon(cell);
            }
        // The photo's light and shadow over the texture.
        QRadialGradient light(ball.center() - QPointF(ball.width() * 0.2, ball.height() * 0.2), ball.width() * 0.75);
        light.setColorAt(0, QColor(255, 255, 255, 60));
        light.setColorAt(1, QColor(0, 0, 0, 140));
        p.setBrush(light);
        p.drawEllipse(ball);
        p.restore();
    }
    return pix;
}

} // namespace

WelcomePage::WelcomePage(QWidget *parent)
    : QWidget(parent)
    , m_title(new QLabel(this))
    , m_lead(new QLabel(this))
    , m_demo(new QPushButton(this))
    , m_demoPhoto(new QPushButton(this))
    , m_new(new QPushButton(this))
    , m_open(new QPushButton(this))
    , m_recentTitle(new QLabel(this))
    , m_noRecent(new QLabel(this))
    , m_recentList(new QVBoxLayout)
{
    setObjectName(QStringLiteral("welcomePage"));
    setAutoFillBackground(true);
    m_demo->setObjectName(QStringLiteral("welcomeDemo"));
    m_demoPhoto->setObjectName(QStringLiteral("welcomeDemoPhoto"));
    m_new->setObjectName(QStringLiteral("welcomeNew"));
    m_open->setObjectName(QStringLiteral("welcomeOpen"));
    m_new->setDefault(true);
    QFont big = m_title->font();
    big.setPointSizeF(big.pointSizeF() * 1.8);
    big.setBold(true);
    m_title->setFont(big);
    m_title->setAlignment(Qt::AlignHCenter);
    m_lead->setAlignment(Qt::AlignHCenter);
    m_lead->setWordWrap(true);

    auto *steps = new QGridLayout;
    steps->setHorizontalSpacing(28);
    const qreal dpr = devicePixelRatioF();
    for (int k = 0; k < 3; ++k) {
        auto *picture = new QLabel(this);
        picture->setObjectName(QStringLiteral("welcomeStepPicture%1").arg(k + 1));
        picture->setPixmap(stepPicture(k, dpr));
        picture->setAlignment(Qt::AlignHCenter);
        m_stepTitle[k] = new QLabel(this);
        m_stepTitle[k]->setAlignment(Qt::AlignHCenter);
        QFont bold = m_stepTitle[k]->font();
        bold.setBold(true);
        m_stepTitle[k]->setFont(bold);
        m_stepText[k] = new QLabel(this);
        m_stepText[k]->setObjectName(QStringLiteral("welcomeStep%1").arg(k + 1));
        m_stepText[k]->setWordWrap(true);
        m_stepText[k]->setAlignment(Qt::AlignHCenter | Qt::AlignTop);
        m_stepText[k]->setFixedWidth(kPicture + 40);
        steps->addWidget(picture, 0, k, Qt::AlignHCenter);
        steps->addWidget(m_stepTitle[k], 1, k, Qt::AlignHCenter);
        steps->addWidget(m_stepText[k], 2, k, Qt::AlignHCenter | Qt::AlignTop);
    }

    auto *buttons = new QHBoxLayout;
    buttons->addStretch();
    for (QPushButton *b : {m_demo, m_demoPhoto, m_new, m_open}) {
        b->setMinimumWidth(150);
        buttons->addWidget(b);
    }
    buttons->addStretch();
    connect(m_demo, &QPushButton::clicked, this, &WelcomePage::openDemo);
    connect(m_demoPhoto, &QPushButton::clicked, this, &WelcomePage::openDemoPhoto);
    connect(m_new, &QPushButton::clicked, this, &WelcomePage::newFromImage);
    connect(m_open, &QPushButton::clicked, this, &WelcomePage::openProject);

    QFont bold = m_recentTitle->font();
    bold.setBold(true);
    m_recentTitle->setFont(bold);
    m_noRecent->setEnabled(false);
    auto *recent = new QVBoxLayout;
    recent->addWidget(m_recentTitle);
    recent->addLayout(m_recentList);
    recent->addWidget(m_noRecent);
    auto *recentRow = new QHBoxLayout;
    recentRow->addStretch();
    recentRow->addLayout(recent);
    recentRow->addStretch();

    auto *column = new QVBoxLayout(this);
    column->addStretch(2);
    column->addWidget(m_title);
    column->addWidget(m_lead);
    column->addSpacing(22);
    auto *stepsRow = new QHBoxLayout;
    stepsRow->addStretch();
    stepsRow->addLayout(steps);
    stepsRow->addStretch();
    column->addLayout(stepsRow);
    column->addSpacing(22);
    column->addLayout(buttons);
    column->addSpacing(26);
    column->addLayout(recentRow);
    column->addStretch(3);
    retranslateUi();
}

void WelcomePage::retranslateUi()
{
    m_title->setText(tr("Welcome to TexSketch"));
    m_lead->setText(tr("Paste a texture onto an object in a photo so that it follows the object's shape. "
                       "Or drop a photo anywhere on this window."));
    m_stepTitle[0]->setText(tr("1. Outline"));
    m_stepText[0]->setText(tr("Draw around the object with the Silhouette tool (S)."));
    m_stepTitle[1]->setText(tr("2. Shape"));
    m_stepText[1]->setText(tr("Place the outline on a shape palette, and add normal strokes (B) where it bends."));
    m_stepTitle[2]->setText(tr("3. Texture"));
    m_stepText[2]->setText(tr("Drop a texture on it, then move, turn and size it with the Texture tool (T)."));
    m_demo->setText(tr("Open the Demo"));
    m_demo->setToolTip(tr("A photo with a ball and a can, outlined and shaped, to try each tool on"));
    m_demoPhoto->setText(tr("Start from the Demo Photo"));
    m_demoPhoto->setToolTip(tr("The demo's photo alone, to follow the user guide step by step"));
    m_new->setText(tr("New from Image…"));
    m_open->setText(tr("Open Project…"));
    m_recentTitle->setText(tr("Recent"));
    m_noRecent->setText(tr("Projects and photos you open will be listed here."));
    setRecentFiles(m_recent);
}

void WelcomePage::setRecentFiles(const QStringList &files)
{
    m_recent = files;
    m_shownRecent.clear();
    while (QLayoutItem *item = m_recentList->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    for (const QString &file : files) {
        if (m_shownRecent.size() >= kMaxRecent)
            break;
        if (!QFileInfo::exists(file))
            continue;
        m_shownRecent << file;
        auto *b = new QPushButton(QFileInfo(file).fileName(), this);
        b->setObjectName(QStringLiteral("welcomeRecent%1").arg(m_shownRecent.size()));
        b->setFlat(true);
        b->setToolTip(file);
        b->setStyleSheet(QStringLiteral("text-align: left; padding: 2px 6px;"));
        connect(b, &QPushButton::clicked, this, [this, file] { emit openRecent(file); });
        m_recentList->addWidget(b);
    }
    m_noRecent->setVisible(m_shownRecent.isEmpty());
}

void WelcomePage::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace ts
