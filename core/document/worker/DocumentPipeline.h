#pragma once

// Runs the engine for a Document off the GUI thread and keeps the results the
// views show.
//
// Every change of the document posts an immutable snapshot to one worker
// thread. A newer snapshot cancels the job that is running (its solve stops
// at the next iteration) and replaces any snapshot still waiting, so a drag
// never queues up work. The worker keeps one RegionPipeline per region and
// reruns only the stages an edit made stale. Results come back as data by
// queued signal, tagged with the revision of the snapshot they were computed
// from; a result older than the region's last change is dropped. The
// composite comes back as patches of the pixels a job changed (only the tiles
// an edit touched are recomposited). Results never touch the undo stack.

#include "Document.h"
#include "depth/DepthMap.h"
#include "normals/NormalField.h"
#include "pipeline/RegionPreview.h"

#include <QHash>
#include <QImage>
#include <QObject>
#include <QPointer>

#include <memory>

namespace ts {

struct RegionGrid;
struct DistortionMap;

/// What the worker computed for one region.
struct RegionResult {
    quint64 revision = 0; ///< document revision of the snapshot
    QString regionId;
    std::shared_ptr<const RegionGrid> grid;
    std::shared_ptr<const NormalField> normals;
    int normalsLevel = 0; ///< 0: full resolution; > 0: a coarse preview
    std::shared_ptr<const DepthMap> depth; ///< null until the depth stage ran
    /// Texture distortion per pixel (uv/UvDistortion.h); null without a texture.
    std::shared_ptr<const DistortionMap> distortion;
    /// The quick low-resolution preview (pipeline/RegionPreview.h): the exact
    /// grid with coarse normals brought up to it, no depth; the full result
    /// of the same revision follows.
    bool preview = false;
};

class DocumentPipeline : public QObject
{
    Q_OBJECT

public:
    explicit DocumentPipeline(QObject *parent = nullptr);
    ~DocumentPipeline() override;

    /// Follows `document` (null: none). Posts a first snapshot at once.
    void setDocument(Document *document);
    const Document *document() const { return m_document; }

    /// The latest accepted result of a region, or null.
    const RegionResult *result(const QString &regionId) const;

    /// The relative residual the normal solves stop at (the preview quality
    /// of Preferences): 1e-6 (the default, as exports) down to 1e-3 for the
    /// quickest. Exports always solve at the default.
    void setNormalTolerance(double tolerance);
    double normalTolerance() const { return m_normalTolerance; }

    /// When and how big regions get a quick preview before their full result
    /// (pipeline/RegionPreview.h); previews on by default. Exports and the
    /// command line never make one.
    void setPreviewOptions(const RegionPreviewOptions &options, bool enabled = true);

    bool isBusy() const { return m_busy; }
    /// Stops the running job; what was computed so far stays shown.
    void cancel();
    /// Processes events until the worker is idle with every result
    /// delivered, or the timeout passes. For the command line and tests.
    bool waitUntilIdle(int timeoutMs);

    /// Jobs the worker finished or cancelled (for tests and diagnostics).
    int jobsRun() const { return m_jobsRun; }
    /// Bytes the worker's caches held when its last job ended: the region
    /// pipelines (solvers included) and the composite. A job for another
    /// document first drops everything computed for the previous one.
    std::size_t workerMemoryBytes() const;

signals:
    /// A region's result changed (also when it was removed: result() is null).
    void regionUpdated(const QString &regionId);
    /// Pixels of the composite changed: `patch` (8-bit RGBA) goes at image
    /// pixel `topLeft`, computed from the document at `revision`. Patches
    /// arrive in order, their revisions never decrease; each is right for its
    /// job. After an edit that changes a big region's pixels, the first patch
    /// of a job is its quick preview (pipeline/RegionPreview.h), which a later
    /// patch always covers again with the full result.
    void compositeUpdated(const QImage &patch, const QPoint &topLeft, quint64 revision);
    /// Progress of the running job: a fraction in [0, 1] and a short text.
    void progress(double fraction, const QString &text);
    void busyChanged(bool busy);

private:
    class Worker;

    void post();
    void onDocumentChanged(const ChangeEvent &event);
    void accept(quint64 generation, const RegionResult &result);
    void acceptPatch(quint64 generation, quint64 revision, const QImage &patch, const QPoint &topLeft);
    void onJobDone(quint64 serial, bool cancelled);

    QPointer<Document> m_document;
    std::unique_ptr<Worker> m_worker;
    QHash<QString, RegionResult> m_results;
    QHash<QString, quint64> m_changedAt; ///< revision of each region's last change
    quint64 m_postedRevision = 0;
    quint64 m_postedSerial = 0; ///< jobs posted; busy until the last is done
    quint64 m_generation = 0; ///< documents followed; older results are dropped
    quint64 m_patchRevision = 0; ///< of the last composite patch shown
    bool m_busy = false;
    double m_normalTolerance = 1e-6;
    RegionPreviewOptions m_previewOptions;
    bool m_previewEnabled = true;
    int m_jobsRun = 0;
};

} // namespace ts

Q_DECLARE_METATYPE(ts::RegionResult)
