#include "worker/DocumentPipeline.h"

#include "QImageConversion.h"
#include "detail/TsanSync.h"
#include "pipeline/ProjectRenderer.h"
#include "pipeline/RegionPipeline.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace ts {

namespace {

/// A call queued to the GUI thread, with the hand-off visible to
/// ThreadSanitizer: Qt's event queue (not instrumented) orders the worker's
/// construction of the call before the GUI thread runs it. The call's final
/// copy, the one Qt stores and posts, releases its own sync point when it is
/// made; running it acquires that point before reading what it carries.
template <class F>
struct QueuedCall {
    F call;
    char sync = 0;
    explicit QueuedCall(F f)
        : call(std::move(f))
    {
        detail::tsanRelease(&sync);
    }
    QueuedCall(QueuedCall &&o)
        : call(std::move(o.call))
    {
        detail::tsanRelease(&sync);
    }
    QueuedCall(const QueuedCall &o)
        : call(o.call)
    {
        detail::tsanRelease(&sync);
    }
    QueuedCall &operator=(const QueuedCall &) = delete;
    void operator()()
    {
        detail::tsanAcquire(&sync);
        call();
    }
};

template <class F>
void postToGui(QObject *context, F f)
{
    QMetaObject::invokeMethod(context, QueuedCall<F>(std::move(f)), Qt::QueuedConnection);
}

} // namespace

// The worker thread, after Qt's Mandelbrot example: it copies its input,
// restarts on a new request, aborts on a flag and reports by queued signal.
class DocumentPipeline::Worker
{
public:
    explicit Worker(DocumentPipeline *owner)
        : m_owner(owner)
        , m_thread([this] { run(); })
    { }

    ~Worker()
    {
        {
            std::lock_guard lock(m_mutex);
            m_quit = true;
            m_cancel = true;
        }
        m_wake.notify_one();
        m_thread.join();
    }

    struct Job {
        DocumentSnapshot snapshot;
        quint64 generation = 0; ///< which document (setDocument count)
        quint64 serial = 0; ///< which post
        double normalTolerance = 1e-6; ///< the preview quality (setNormalTolerance)
    };

    void post(Job job)
    {
        {
            std::lock_guard lock(m_mutex);
            m_pending = std::move(job);
            m_cancelPending = false;
            m_cancel = true; // the running job is stale now
        }
        m_wake.notify_one();
    }

    /// Stops the running job, and the waiting one when the thread has not
    /// taken it yet (it then ends at once, as cancelled).
    void cancel()
    {
        std::lock_guard lock(m_mutex);
        m_cancelPending = m_pending.has_value();
        m_cancel = true;
    }
    std::size_t memoryBytes() const { return m_memoryBytes.load(std::memory_order_relaxed); }

private:
    void run()
    {
        for (;;) {
            Job next;
            {
                std::unique_lock lock(m_mutex);
                m_wake.wait(lock, [this] { return m_quit || m_pending.has_value(); });
                if (m_quit)
                    return;
                next = std::move(*m_pending);
                m_pending.reset();
                m_cancel = m_cancelPending;
                m_cancelPending = false;
            }
            if (next.generation != m_generation || !m_renderer) {
                // Another document: nothing computed for the last one is of
                // use, and none of it is kept (its solvers, its composite).
                m_renderer.emplace();
                m_delivered.clear();
            }
            m_generation = next.generation;
            m_revision = next.snapshot.revision;
            const bool finished = runJob(next.snapshot, next.normalTolerance);
            m_memoryBytes.store(m_renderer->memoryBytes(), std::memory_order_relaxed);
            postToGui(m_owner,
                      [owner = m_owner, serial = next.serial, finished] { owner->onJobDone(serial, !finished); });
        }
    }

    bool runJob(const DocumentSnapshot &job, double normalTolerance)
    {
        ProjectRenderControl control;
        control.cancel = &m_cancel;
        control.normalTolerance = normalTolerance;
        control.progress = [&](double f, const std::string &id) { emitProgress(f, QString::fromStdString(id)); };
        control.normalsPreview = [&](const std::string &id, std::shared_ptr<const NormalField> field, int level) {
            RegionResult preview;
            preview.revision = job.revision;
            preview.regionId = QString::fromStdString(id);
            if (const RegionPipeline *p = m_renderer->pipeline(id))
                preview.grid = p->grid();
            preview.normals = std::move(field);
            preview.normalsLevel = level;
            deliver(preview);
        };
        control.regionDone = [&](const std::string &id, const RegionPipeline &p) {
            Delivered &last = m_delivered[id];
            if (last.grid == p.grid() && last.normals == p.normals() && last.depth == p.depth()
                && last.distortion == p.distortion())
                return;
            last = {p.grid(), p.normals(), p.depth(), p.distortion()};
            RegionResult result;
            result.revision = job.revision;
            result.regionId = QString::fromStdString(id);
            result.grid = p.grid();
            result.normals = p.normals();
            result.depth = p.depth();
            result.distortion = p.distortion();
            deliver(result);
        };
        for (auto it = m_delivered.begin(); it != m_delivered.end();)
            it = job.project.findRegion(it->first) ? std::next(it) : m_delivered.erase(it);

        // First a quick composite (trilinear), so a drag follows the mouse;
        // then, unless a newer edit is already waiting, the full quality one
        // (anisotropic) over the same pixels.
        control.compositing.sampling.filter = TextureFilter::Trilinear;
        const ProjectRenderResult r = m_renderer->update(job.project, job.baseImage, job.textures, control);
        if (!r.dirty.isEmpty()) {
            sendPatch(r.dirty);
            if (r.finished && !m_cancel && m_renderer->refine(job.project, r.dirty, CompositeOptions{}, &m_cancel))
                sendPatch(r.dirty);
        }
        // Everything is shown; the normal solvers that a placement alone did
        // not need are set up now, while the user looks, so that the first
        // stroke is a quick update of them. A newer edit stops this.
        if (r.finished && !m_cancel)
            m_renderer->prepareSolvers(&m_cancel);
        return r.finished;
    }

    void sendPatch(const PixelRect &dirty)
    {
        const QRect rect(dirty.x, dirty.y, dirty.width, dirty.height);
        QImage patch = toQImage(m_renderer->composite(), rect);
        postToGui(m_owner, [owner = m_owner, patch, at = rect.topLeft(), g = m_generation, r = m_revision] {
            owner->acceptPatch(g, r, patch, at);
        });
    }

    void deliver(const RegionResult &result)
    {
        postToGui(m_owner, [owner = m_owner, result, g = m_generation] { owner->accept(g, result); });
    }

    void emitProgress(double fraction, const QString &regionId)
    {
        // At most ~30 updates a second reach the GUI.
        if (m_progressTimer.isValid() && m_progressTimer.elapsed() < 33)
            return;
        m_progressTimer.start();
        postToGui(m_owner, [owner = m_owner, fraction, regionId] {
            emit owner->progress(fraction,
                                 QCoreApplication::translate("DocumentPipeline", "Computing %1…").arg(regionId));
        });
    }

    DocumentPipeline *m_owner;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::optional<Job> m_pending;
    quint64 m_generation = 0; // worker thread only
    quint64 m_revision = 0; // worker thread only: of the running job
    std::atomic<std::size_t> m_memoryBytes{0};
    std::atomic<bool> m_cancel{false};
    bool m_cancelPending = false; // guarded by m_mutex
    bool m_quit = false;
    struct Delivered {
        std::shared_ptr<const RegionGrid> grid;
        std::shared_ptr<const NormalField> normals;
        std::shared_ptr<const DepthMap> depth;
        std::shared_ptr<const DistortionMap> distortion;
    };
    std::optional<ProjectRenderer> m_renderer; // worker thread only; one per document
    std::map<std::string, Delivered> m_delivered; // worker thread only
    QElapsedTimer m_progressTimer;
    std::thread m_thread; // last: starts after the members above exist
};

DocumentPipeline::DocumentPipeline(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<RegionResult>();
    m_worker = std::make_unique<Worker>(this);
}

DocumentPipeline::~DocumentPipeline()
{
    m_worker.reset(); // joins the thread; queued calls to us are dropped with us
}

void DocumentPipeline::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    ++m_generation; // results still coming for the old document are dropped
    m_patchRevision = 0;
    const QList<QString> ids = m_results.keys();
    m_results.clear();
    m_changedAt.clear();
    for (const QString &id : ids)
        emit regionUpdated(id);
    if (!m_document) {
        // An empty job of the new generation: the worker lets go of what it
        // computed for the old document.
        m_worker->post({DocumentSnapshot{}, m_generation, ++m_postedSerial});
        return;
    }
    connect(m_document, &Document::changed, this, &DocumentPipeline::onDocumentChanged);
    for (const Region &r : m_document->project().regions)
        m_changedAt.insert(QString::fromStdString(r.id), m_document->revision());
    post();
}

const RegionResult *DocumentPipeline::result(const QString &regionId) const
{
    auto it = m_results.constFind(regionId);
    return it == m_results.constEnd() ? nullptr : &it.value();
}

void DocumentPipeline::setNormalTolerance(double tolerance)
{
    if (!(tolerance > 0.0) || tolerance == m_normalTolerance)
        return;
    m_normalTolerance = tolerance;
    post(); // a tighter tolerance solves the fields again; a looser one waits for the next edit
}

void DocumentPipeline::cancel()
{
    m_worker->cancel();
}

bool DocumentPipeline::waitUntilIdle(int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (m_busy || m_postedRevision != (m_document ? m_document->revision() : m_postedRevision)) {
        if (timer.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(1);
    }
    QCoreApplication::processEvents();
    return true;
}

void DocumentPipeline::post()
{
    if (!m_document)
        return;
    m_postedRevision = m_document->revision();
    m_worker->post({m_document->snapshot(), m_generation, ++m_postedSerial, m_normalTolerance});
    if (!m_busy) {
        m_busy = true;
        emit busyChanged(true);
    }
}

void DocumentPipeline::onDocumentChanged(const ChangeEvent &event)
{
    const quint64 now = m_document->revision();
    switch (event.type) {
    case ChangeEvent::Type::Reset:
        m_changedAt.clear();
        for (const Region &r : m_document->project().regions)
            m_changedAt.insert(QString::fromStdString(r.id), now);
        break;
    case ChangeEvent::Type::RegionRemoved:
        m_changedAt.remove(event.regionId);
        if (m_results.remove(event.regionId))
            emit regionUpdated(event.regionId);
        break;
    case ChangeEvent::Type::RegionAdded:
    case ChangeEvent::Type::RegionChanged:
        // Results from before a change that invalidates any stage are stale;
        // a rename leaves them valid.
        if (firstStaleStage(event.parts) != PipelineStage::UpToDate)
            m_changedAt.insert(event.regionId, now);
        break;
    case ChangeEvent::Type::RegionMoved:
    case ChangeEvent::Type::TexturesChanged: break;
    }
    post();
}

void DocumentPipeline::accept(quint64 generation, const RegionResult &result)
{
    if (generation != m_generation)
        return;
    // Drop what was computed before the region's last change, and what
    // belongs to a region that no longer exists.
    auto changed = m_changedAt.constFind(result.regionId);
    if (changed == m_changedAt.constEnd() || result.revision < changed.value())
        return;
    RegionResult accepted = result;
    if (result.normalsLevel > 0) {
        // A coarse preview of the normals: keep what the last full result
        // showed of the later stages until new ones arrive.
        if (auto old = m_results.constFind(result.regionId); old != m_results.constEnd() && old->grid == result.grid) {
            accepted.depth = old->depth;
            accepted.distortion = old->distortion;
        }
    }
    m_results.insert(result.regionId, accepted);
    emit regionUpdated(result.regionId);
}

std::size_t DocumentPipeline::workerMemoryBytes() const
{
    return m_worker->memoryBytes();
}

void DocumentPipeline::acceptPatch(quint64 generation, quint64 revision, const QImage &patch, const QPoint &topLeft)
{
    // Patches come in the order the single worker made them, so an older
    // one after a newer one cannot happen; were it to, it would be dropped.
    if (generation != m_generation || revision < m_patchRevision)
        return;
    m_patchRevision = revision;
    emit compositeUpdated(patch, topLeft, revision);
}

void DocumentPipeline::onJobDone(quint64 serial, bool cancelled)
{
    ++m_jobsRun;
    // Busy until the latest posted job is done (or cancelled
    // by the user with nothing newer waiting).
    if (serial == m_postedSerial && m_busy) {
        m_busy = false;
        emit busyChanged(false);
        emit progress(1.0, cancelled ? tr("Stopped") : QString());
    }
}

} // namespace ts
