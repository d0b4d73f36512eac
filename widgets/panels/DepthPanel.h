#pragma once

// Perspective of the current region: whether it has any ("Perspective"), and
// the relative depths D_view,object / D_view,plane of its estimated nearest
// and furthest points, as two linked sliders (nearest <= furthest) with number
// fields. Dragging a slider previews live and is one undo entry. The panel
// also marks the estimated nearest and furthest points on the canvas.

#include <QPointer>
#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace ts {

class DocumentPipeline;
class ToolEnvironment;
struct DepthRange;

class DepthPanel : public QWidget
{
    Q_OBJECT

public:
    /// The slider range of the ratios, on a log scale: 3.3 doublings over
    /// the panel's width (at least 200 px), so 10 px of drag change a ratio
    /// by about 8 % at the narrowest. The boxes take 0.05 to 20 typed.
    static constexpr double kMinRatio = 0.5;
    static constexpr double kMaxRatio = 5.0;
    static constexpr int kSliderSteps = 500;

    DepthPanel(ToolEnvironment *environment, DocumentPipeline *pipeline, QWidget *parent = nullptr);

    QCheckBox *perspectiveBox() const { return m_perspective; }
    QSlider *nearestSlider() const { return m_nearSlider; }
    QSlider *furthestSlider() const { return m_farSlider; }
    QDoubleSpinBox *nearestBox() const { return m_nearBox; }
    QDoubleSpinBox *furthestBox() const { return m_farBox; }
    QCheckBox *markersBox() const { return m_markers; }

    static int sliderValue(double ratio);
    static double sliderRatio(int value);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void refresh();
    void updateMarkers();
    void setRange(double nearest, double furthest, int mergeKey);
    void onSlider(bool nearest, int value);

    QPointer<ToolEnvironment> m_env;
    QPointer<DocumentPipeline> m_pipeline;
    QCheckBox *m_perspective;
    QLabel *m_nearLabel;
    QLabel *m_farLabel;
    QSlider *m_nearSlider;
    QSlider *m_farSlider;
    QDoubleSpinBox *m_nearBox;
    QDoubleSpinBox *m_farBox;
    QCheckBox *m_markers;
    QLabel *m_estimate;
    int m_dragKey = -1;
    bool m_updating = false;
};

} // namespace ts
