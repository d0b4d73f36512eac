#pragma once

// The current region's texture transform as numbers: the pin (image point
// and texture point), scale, rotation, wrap mode and how the texture
// coordinates are computed (propagate from the pin, or global). Editing a
// field pushes a command; the fields follow the document.

#include <QPointer>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace ts {

class Document;
class ToolEnvironment;
struct ChangeEvent;
struct TextureBinding;

class TextureTransformPanel : public QWidget
{
    Q_OBJECT

public:
    explicit TextureTransformPanel(ToolEnvironment *environment, QWidget *parent = nullptr);

    QDoubleSpinBox *pinImageX() const { return m_pinX; }
    QDoubleSpinBox *pinImageY() const { return m_pinY; }
    QDoubleSpinBox *pinTextureS() const { return m_pinS; }
    QDoubleSpinBox *pinTextureT() const { return m_pinT; }
    /// One tile of the texture on the object, in image pixels (the file's
    /// scale is the texture's width over it).
    QDoubleSpinBox *tileSizeBox() const { return m_scale; }
    QDoubleSpinBox *rotationBox() const { return m_rotation; }
    QComboBox *wrapBox() const { return m_wrap; }
    QComboBox *uvModeBox() const { return m_uv; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void refresh();
    void editBinding(const char *text, void (*change)(TextureBinding &, double), double value);
    void setWrap(int index);
    void setUvMode(int index);

    QPointer<ToolEnvironment> m_env;
    QWidget *m_fields;
    QLabel *m_textureLabel;
    QLabel *m_pinImageLabel;
    QLabel *m_pinTextureLabel;
    QLabel *m_scaleLabel;
    QLabel *m_rotationLabel;
    QLabel *m_wrapLabel;
    QLabel *m_uvLabel;
    QDoubleSpinBox *m_pinX;
    QDoubleSpinBox *m_pinY;
    QDoubleSpinBox *m_pinS;
    QDoubleSpinBox *m_pinT;
    QDoubleSpinBox *m_scale;
    /// The current region's texture's width in texels (1 when unknown).
    double textureWidth() const;
    QDoubleSpinBox *m_rotation;
    QComboBox *m_wrap;
    QComboBox *m_uv;
    bool m_updating = false;
};

} // namespace ts
