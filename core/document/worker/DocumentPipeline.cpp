#include "worker/DocumentPipeline.h"

#include "QImageConversion.h"
#include "detail/TsanSync.h"
#include "pipeline/ProjectRenderer.h"
#include "pipeline/RegionPipeline.h"
#include "pipeline/RegionPreview.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <cmath>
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
        RegionPreviewOptions previewOptions;
        bool previews = true; ///< quick previews of big regions first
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
    /// Setting up solvers after a job (see run()).
    bool preparing() const { return m_preparing.load(); }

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
                m_previews.clear();
                m_previewMips.clear();
                m_previewImage = ImageBuffer();
                m_previewArea = {};
                m_shownBounds.clear();
            }
            m_generation = next.generation;
            m_revision = next.snapshot.revision;
            const bool finished = runJob(next);
            m_memoryBytes.store(m_renderer->memoryBytes(), std::memory_order_relaxed);
            if (finished && !m_cancel)
                m_preparing.store(true);
            postToGui(m_owner,
                      [owner = m_owner, serial = next.serial, finished] { owner->onJobDone(serial, !finished); });
            if (m_preparing.load()) {
                // Everything is shown and the editor is idle: the normal
                // solvers that a placement alone (or a flat region) did not
                // need are set up now, while the user looks, so that the
                // first stroke is a quick update of them. Not a job (no
                // progress, nothing to stop); a newer edit stops it.
                m_renderer->prepareSolvers(&m_cancel);
                m_memoryBytes.store(m_renderer->memoryBytes(), std::memory_order_relaxed);
                m_preparing.store(false);
            }
        }
    }

    bool runJob(const Job &next)
    {
        const DocumentSnapshot &job = next.snapshot;
        const double normalTolerance = next.normalTolerance;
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
        for (auto it = m_previews.begin(); it != m_previews.end();)
            it = job.project.findRegion(it->first) ? std::next(it) : m_previews.erase(it);
        for (auto it = m_shownBounds.begin(); it != m_shownBounds.end();)
            it = job.project.findRegion(it->first) ? std::next(it) : m_shownBounds.erase(it);

        // First a quick composite (trilinear), so a drag follows the mouse;
        // then, unless a newer edit is already waiting, the full quality one
        // (anisotropic) over the same pixels.
        control.compositing.sampling.filter = TextureFilter::Trilinear;
        if (next.previews && !runPreviews(job, next.previewOptions, control.compositing))
            return false;
        const ProjectRenderResult r = m_renderer->update(job.project, job.baseImage, job.textures, control);
        PixelRect dirty = r.dirty;
        if (r.finished) {
            for (const Region &region : job.project.regions)
                if (const RegionPipeline *p = m_renderer->pipeline(region.id))
                    m_shownBounds[region.id] = p->bounds();
            if (!m_previewArea.isEmpty()) {
                // Every pixel a preview drew is drawn again from the full
                // result, also where the update found nothing changed.
                coverPreviewArea(job, control.compositing);
                dirty = dirty.united(m_previewArea);
                m_previewArea = {};
                for (auto &[id, preview] : m_previews)
                    preview.releaseFullResolution();
            }
        }
        if (!dirty.isEmpty()) {
            sendPatch(dirty);
            if (r.finished && !m_cancel && m_renderer->refine(job.project, dirty, CompositeOptions{}, &m_cancel))
                sendPatch(dirty);
        }
        return r.finished;
    }

    /// The quick previews of the big regions whose pixels this job changes
    /// (their grid, normals, depth or uv is stale): one composite patch over
    /// them, then their preview results. False when cancelled.
    bool runPreviews(const DocumentSnapshot &job, const RegionPreviewOptions &options, const CompositeOptions &quick)
    {
        if (!job.baseImage || job.baseImage->isEmpty())
            return true;
        const ImageBuffer &base = *job.baseImage;
        const int w = base.width(), h = base.height();
        PipelineInputs inputs;
        inputs.base = &base;
        inputs.texture = [&](const std::string &id) { return previewMip(id, job.textures); };
        struct Done {
            const Region *region;
            RegionPreview *preview;
            PipelineStage stale;
        };
        std::vector<Done> done;
        for (const Region &region : job.project.regions) {
            const RegionPipeline *p = m_renderer->pipeline(region.id);
            const PipelineStage stale = p ? p->staleStage(region, w, h) : PipelineStage::Grid;
            if (stale > PipelineStage::Uv)
                continue;
            auto it = m_previews.find(region.id);
            if (it == m_previews.end())
                it = m_previews.emplace(region.id, RegionPreview(options)).first;
            RegionPreview &preview = it->second;
            if (preview.scaleFor(region, w, h) <= 0.0)
                continue;
            if (m_cancel)
                return false;
            if (!preview.update(region, inputs, &m_cancel, p)) {
                if (m_cancel)
                    return false;
                continue;
            }
            done.push_back({&region, &preview, stale});
        }
        if (done.empty())
            return true;

        // The regions in order: the previews, and the others as last shown.
        std::vector<RegionLayer> layers;
        PixelRect rect;
        for (const Region &region : job.project.regions) {
            const auto d = std::find_if(done.begin(), done.end(), [&](const Done &x) { return x.region == &region; });
            if (d != done.end()) {
                layers.push_back(d->preview->layer());
                rect = rect.united(d->preview->bounds());
                if (auto shown = m_shownBounds.find(region.id); shown != m_shownBounds.end())
                    rect = rect.united(shown->second); // where its last full result was drawn
            } else if (const RegionPipeline *p = m_renderer->pipeline(region.id); p && p->isUpToDate()) {
                layers.push_back(p->layer());
            }
        }
        rect = rect.intersected({0, 0, w, h});
        if (rect.isEmpty())
            return true;
        if (m_previewImage.width() != w || m_previewImage.height() != h || m_previewImage.channels() != base.channels()
            || m_previewImage.type() != base.type())
            m_previewImage = ImageBuffer(w, h, base.channels(), base.type());
        // Bilinear: the preview's uv map has no stored Jacobian, and the
        // mip levels would be taken from the neighbours pixel by pixel.
        CompositeOptions previewComposite = quick;
        previewComposite.sampling.filter = TextureFilter::Bilinear;
        compositeRectParallel(base, layers, rect, m_previewImage, previewComposite);
        if (m_cancel)
            return false;
        m_previewArea = m_previewArea.united(rect);
        sendImagePatch(m_previewImage, rect);

        // The preview results: the exact grid with the coarse normals, where
        // the edit changed them (a pin or gap edit keeps the full normals shown).
        for (const Done &d : done) {
            if (d.stale > PipelineStage::Normals)
                continue;
            if (m_cancel)
                return false;
            RegionResult result;
            result.revision = job.revision;
            result.regionId = QString::fromStdString(d.region->id);
            result.grid = d.preview->grid();
            result.normals = d.preview->normals();
            result.normalsLevel = std::max(1, static_cast<int>(std::lround(std::log2(1.0 / d.preview->scale()))));
            result.preview = true;
            m_delivered.erase(d.region->id); // the full result is delivered after it, whatever it is
            deliver(result);
        }
        return true;
    }

    /// Composites the pixels previews drew from the renderer's current
    /// layers (into its composite, as update() would have).
    void coverPreviewArea(const DocumentSnapshot &job, const CompositeOptions &quick)
    {
        const ImageBuffer &c = m_renderer->composite();
        if (c.width() > 0 && c.height() > 0) {
            m_renderer->refine(job.project, m_previewArea, quick);
            return;
        }
        // No composite yet (no layer draws anything): the base's pixels.
        if (job.baseImage && m_previewImage.width() == job.baseImage->width()
            && m_previewImage.height() == job.baseImage->height()) {
            compositeRectParallel(*job.baseImage, {}, m_previewArea, m_previewImage, quick);
            sendImagePatch(m_previewImage, m_previewArea);
        }
        m_previewArea = {};
    }

    SharedMipTexture previewMip(const std::string &id, const std::map<std::string, SharedImage> &textures)
    {
        auto t = textures.find(id);
        if (t == textures.end() || !t->second)
            return nullptr;
        auto &cached = m_previewMips[id];
        if (cached.first != t->second) {
            cached.first = t->second;
            cached.second = std::make_shared<const MipTexture>(*t->second);
        }
        return cached.second;
    }

    void sendPatch(const PixelRect &dirty) { sendImagePatch(m_renderer->composite(), dirty); }

    void sendImagePatch(const ImageBuffer &image, const PixelRect &dirty)
    {
        const QRect rect(dirty.x, dirty.y, dirty.width, dirty.height);
        QImage patch = toQImage(image, rect);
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
    std::atomic<bool> m_preparing{false};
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
    // Worker thread only: the previews (RegionPreview.h) of the regions, the
    // mip pyramids they sample, the buffer they are composited into, the
    // pixels they drew that no full result has drawn again yet, and where
    // each region's last full result was drawn.
    std::map<std::string, RegionPreview> m_previews;
    std::map<std::string, std::pair<SharedImage, SharedMipTexture>> m_previewMips;
    ImageBuffer m_previewImage;
    PixelRect m_previewArea;
    std::map<std::string, PixelRect> m_shownBounds;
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
        Worker::Job empty;
        empty.generation = m_generation;
        empty.serial = ++m_postedSerial;
        m_worker->post(std::move(empty));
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

void DocumentPipeline::setPreviewOptions(const RegionPreviewOptions &options, bool enabled)
{
    m_previewOptions = options;
    m_previewEnabled = enabled;
}

void DocumentPipeline::cancel()
{
    m_worker->cancel();
}

bool DocumentPipeline::waitUntilIdle(int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (m_busy || m_worker->preparing()
           || m_postedRevision != (m_document ? m_document->revision() : m_postedRevision)) {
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
    m_worker->post({m_document->snapshot(), m_generation, ++m_postedSerial, m_normalTolerance, m_previewOptions,
                    m_previewEnabled});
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
