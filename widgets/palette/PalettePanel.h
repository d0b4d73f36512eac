#pragma once

// The dock beside the canvas: the two shape palettes, with the choice of one
// placement per subregion or one for all, and a button to remove a placement.

#include <QWidget>

class QCheckBox;
class QPushButton;

namespace ts {

class ShapePalettes;
class ToolEnvironment;

class PalettePanel : public QWidget
{
    Q_OBJECT

public:
    explicit PalettePanel(ToolEnvironment *environment, QWidget *parent = nullptr);

    ShapePalettes *palettes() const { return m_palettes; }
    QCheckBox *forAllCheck() const { return m_forAll; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void updateButtons();

    ToolEnvironment *m_env;
    ShapePalettes *m_palettes;
    QCheckBox *m_forAll;
    QPushButton *m_remove;
};

} // namespace ts
